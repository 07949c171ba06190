#!/usr/bin/env python3
"""Independent reference flutter speeds for tests/reference.rs.

Shares no code with the pkflutter crate: it reads the case JSON files
(docs/case-format.md), builds its own generalized aerodynamic matrices from
the flutter derivatives, and finds the flutter point with numpy/scipy
(LAPACK's QZ for the eigenvalues, Brent's method for the crossing).

The equations are those of Namini, Albrecht & Bosch (1992) as restated in
docs/case-format.md (forces, conventions, widths, trapezoid lumping of
eqs. 4-6) and the method notes (eq. 15 at delta = 0, eqs. 16-17):

For harmonic motion xi = x exp(i w t) the self-excited forces per unit
length in the simiu-scanlan convention are, with K = B w / U and a deck
portion of width Bg read at Kg = K Bg / B,

    L = 1/2 rho U^2 Kg^2 [(H4 + i H1) h + Bg (H3 + i H2) a + (H6 + i H5) p]
    D = 1/2 rho U^2 Kg^2 [(P6 + i P5) h + Bg (P3 + i P2) a + (P4 + i P1) p]
    M = 1/2 rho U^2 Kg^2 [Bg (A4 + i A1) h + Bg^2 (A3 + i A2) a + Bg (A6 + i A5) p]

and 1/2 rho U^2 Kg^2 = 1/2 rho w^2 Bg^2. So at fixed K the flutter equation

    [-w^2 (Mg + 1/2 rho Q(K)) + i w Dg + Kg] x = 0,
    Q_ij(K) = sum over portions Bg^2 * integral of phi_i . (forces of phi_j)

is a quadratic eigenproblem in the circular frequency w (not in 1/U as the
crate's oracle, not in p as its eigen solver). A flutter point is a K at
which some eigenvalue w is real and positive; then U = B w / K. The script
sweeps K on a logarithmic grid, follows the eigenvalues with Re w > 0 by an
optimal assignment between neighbouring grid points, brackets the sign
changes of Im w (Im w > 0 is a decaying motion) and refines each with
Brent's method in K. The reported point is the lowest speed in the wind
range at which a branch goes from damped to undamped as U increases.

Run from the repository root:

    python3 tests/reference/flutter_reference.py > tests/reference/flutter_reference.json

numpy and scipy are needed (pip install numpy scipy); CI does not run this
script, the Rust test reads the committed JSON.
"""

import json
import math
import sys
from pathlib import Path

import numpy as np
import scipy
import scipy.linalg
import scipy.optimize
import scipy.special

ROOT = Path(__file__).resolve().parents[2]

CASES = [
    "examples/flat-plate-section.json",
    "tests/data/validation/flat-plate-b.json",
    "tests/data/validation/modal-coupled.json",
    "examples/table3-box-luling.json",
    "tests/data/validation/single-torsion.json",
    "tests/data/validation/three-mode-sway-drag.json",
    "examples/quasi-steady-box.json",
    "examples/luling-like-profile.json",
    "examples/frame-deck-stages.json",
    "examples/iabse-11a-flat-plate.json",
    "examples/iabse-11c-storebaelt.json",
    "examples/iabse-2a-bb3.json",
]

# The in-wind frequencies and damping of the complex-root definition at the
# speeds the IABSE TG3.1 benchmark quotes them, per mode.
IN_WIND = {
    "examples/iabse-11a-flat-plate.json": [15, 30, 45, 60, 75],
    "examples/iabse-11c-storebaelt.json": [45, 60, 72],
    "examples/iabse-2a-bb3.json": [15, 30, 45, 60, 68],
}

NAMES = [f"{g}{n}" for g in "HPA" for n in range(1, 7)]
NAMINI_NAMES = {f"{g}{n}" for g in "HPA" for n in range(1, 4)}


# ---------------------------------------------------------------- derivatives


def theodorsen(k_full):
    """Theodorsen's flat plate, simiu-scanlan, C(k) = F + iG at k = K/2."""
    k = k_full / 2.0
    h1 = scipy.special.hankel2(1, k)
    h0 = scipy.special.hankel2(0, k)
    c = h1 / (h1 + 1j * h0)
    f, g = c.real, c.imag
    K = k_full
    pi = math.pi
    return {
        "H1": -2 * pi * f / K,
        "H2": -(pi / (2 * K)) * (1 + f + 4 * g / K),
        "H3": -(pi / K**2) * (2 * f - g * K / 2),
        "H4": (pi / 2) * (1 + 4 * g / K),
        "A1": pi * f / (2 * K),
        "A2": -(pi / (8 * K)) * (1 - f - 4 * g / K),
        "A3": (pi / (2 * K**2)) * (K**2 / 32 + f - g * K / 4),
        "A4": -pi * g / (2 * K),
    }


def quasi_steady(q, K):
    """Quasi-steady derivatives from static coefficients, simiu-scanlan."""
    m = q.get("rotation_lag", 0.0)
    cl, cd, cm = q["cl"], q["cd"], q["cm"]
    clp, cdp, cmp_ = q["dcl_dalpha"], q["dcd_dalpha"], q["dcm_dalpha"]
    h1 = -(clp + cd) / K
    return {
        "H1": h1,
        "H2": m * h1,
        "H3": -clp / K**2,
        "H5": 2 * cl / K,
        "P1": -2 * cd / K,
        "P2": m * (cdp - cl) / K,
        "P3": cdp / K**2,
        "P5": (cdp - cl) / K,
        "A1": cmp_ / K,
        "A2": m * cmp_ / K,
        "A3": cmp_ / K**2,
        "A5": -2 * cm / K,
    }


POLIMI_NAMES = [f"{g}{n}" for g in "hap" for n in range(1, 7)]


def form_of(convention):
    """(form, signs) of a derivative_convention: the name or the object
    {"form", "heave", "sway", "twist"}; signs (s_h, s_p, s_a) are -1 where the
    lab's direction is opposite to pkflutter's (heave down, sway downwind,
    twist nose-up)."""
    if convention is None or isinstance(convention, str):
        form = {"simiu-scanlan": "scanlan", None: "scanlan"}.get(convention, convention)
        return form, (1.0, 1.0, 1.0)
    signs = (
        -1.0 if convention.get("heave", "down") == "up" else 1.0,
        -1.0 if convention.get("sway", "downwind") == "upwind" else 1.0,
        -1.0 if convention.get("twist", "nose-up") == "nose-down" else 1.0,
    )
    return convention.get("form", "scanlan"), signs


def abscissa(table):
    """U/(NB) of every row, from whichever of the three keys the table has."""
    keys = [k for k in ("reduced_velocity", "reduced_velocity_omega", "reduced_frequency") if k in table]
    assert len(keys) == 1, keys
    x = np.asarray(table[keys[0]], dtype=float)
    if keys[0] == "reduced_velocity_omega":
        return 2 * math.pi * x
    if keys[0] == "reduced_frequency":
        return 2 * math.pi / x
    return x


def polimi_to_scanlan(c, v):
    """The Polimi coefficients (Zasso 1996) as Scanlan's 18 derivatives
    (forces on 1/2 rho U^2 B, K = B w / U) at v = U/(w B), in the lab's own
    directions."""
    out = {}
    for g, G in (("h", "H"), ("a", "A")):
        out[G + "1"] = -v * c[g + "1"]
        out[G + "2"] = -v * c[g + "2"]
        out[G + "3"] = v * v * c[g + "3"]
        out[G + "4"] = (math.pi / 2) * c[g + "4"]
        out[G + "5"] = -v * c[g + "5"]
        out[G + "6"] = (math.pi / 2) * c[g + "6"]
    out["P1"] = -v * c["p5"]
    out["P2"] = -v * c["p2"]
    out["P3"] = v * v * c["p3"]
    out["P4"] = (math.pi / 2) * c["p6"]
    out["P5"] = -v * c["p1"]
    out["P6"] = (math.pi / 2) * c["p4"]
    return out


class TableSet:
    """A derivative table. Scanlan and namini1992 forms: linear inter- and
    extrapolation of the derivatives in U/(NB) = 2 pi / K. Polimi form: the
    coefficients linear in U/(NB) and held constant beyond the ends, then
    turned into Scanlan's derivatives at that K. Rows in any order; the
    abscissa U/(NB), U/(w B) or K. Returns simiu-scanlan values in the lab's
    directions (System.q turns them into pkflutter's)."""

    def __init__(self, table, convention):
        self.form, self.signs = form_of(convention)
        x = abscissa(table)
        order = np.argsort(x)
        self.vr = x[order]
        names = POLIMI_NAMES if self.form == "polimi" else NAMES
        scale = 2.0 if self.form == "namini1992" else 1.0
        if self.form == "namini1992":
            bad = [n for n in NAMES if n in table and n not in NAMINI_NAMES]
            assert not bad, bad
        self.cols = {
            n: scale * np.asarray(table[n], dtype=float)[order] for n in names if n in table
        }

    def __call__(self, K):
        vr = 2 * math.pi / K
        x = self.vr
        if self.form == "polimi":
            vr_held = min(max(vr, x[0]), x[-1])
            c = {n: float(np.interp(vr_held, x, self.cols.get(n, np.zeros(len(x))))) for n in POLIMI_NAMES}
            return polimi_to_scanlan(c, 1.0 / K)
        i = int(np.searchsorted(x, vr)) - 1
        i = min(max(i, 0), len(x) - 2)
        t = (vr - x[i]) / (x[i + 1] - x[i])
        return {n: c[i] + t * (c[i + 1] - c[i]) for n, c in self.cols.items()}


class Plain:
    """A computed set (Theodorsen, quasi-steady): pkflutter's directions."""

    signs = (1.0, 1.0, 1.0)

    def __init__(self, f):
        self.f = f

    def __call__(self, K):
        return self.f(K)


def derivative_set(spec, convention):
    if "theodorsen" in spec:
        return Plain(theodorsen)
    if "quasi_steady" in spec:
        q = spec["quasi_steady"]
        return Plain(lambda K: quasi_steady(q, K))
    return TableSet(spec["table"], convention)


# ------------------------------------------------------------------ structure


class Portion:
    """Deck points with one derivative set and width: integration weight w
    and per mode the (h, p, a) components at each point."""

    def __init__(self, set_name, width):
        self.set_name = set_name
        self.width = width
        self.weights = []
        self.shapes = []  # one array (modes x 3) per point

    def add(self, weight, shape):
        self.weights.append(weight)
        self.shapes.append(np.asarray(shape, dtype=float))
        self._integrals = None

    def integrals(self):
        """T[a, b, i, j] = sum over points of w phi_i^a phi_j^b: the shape
        integrals of every pair of components (h, p, a), so that
        sum_points w phi c phi^T = sum_ab c_ab T[a, b]."""
        if getattr(self, "_integrals", None) is None:
            w = np.asarray(self.weights)
            s = np.stack(self.shapes)  # points x modes x 3
            self._integrals = np.einsum("p,pia,pjb->abij", w, s, s)
        return self._integrals


def section_model(s, deck_width):
    modes = s["modes"]
    dof = {"heave": 0, "sway": 1, "torsion": 2}
    shape = np.zeros((len(modes), 3))
    masses = []
    for i, md in enumerate(modes):
        shape[i, dof[md["dof"]]] = 1.0
        masses.append(s["inertia"] if md["dof"] == "torsion" else s["mass"])
    portion = Portion(s["derivatives"], deck_width)
    portion.add(1.0, shape)
    return modes, np.array(masses), [portion]


def per_station(v, n):
    if v is None:
        return None
    if isinstance(v, list):
        return np.asarray(v, dtype=float)
    return np.full(n, float(v))


def modal_model(s, deck_width):
    x = np.asarray(s["stations"], dtype=float)
    n = len(x)
    modes = s["modes"]
    width = s.get("width", deck_width)
    shapes = np.zeros((len(modes), 3, n))
    for i, md in enumerate(modes):
        for c, key in enumerate(("heave", "sway", "torsion")):
            if key in md:
                shapes[i, c] = md[key]
    if "segments" in s:
        segs = s["segments"]
    else:
        segs = [{"from": x[0], "to": x[-1], "derivatives": s["derivatives"]}]
    portions = {}
    for a in range(n - 1):
        mid = 0.5 * (x[a] + x[a + 1])
        owner = None
        for seg in segs:  # the later segment wins where they overlap
            if seg["from"] <= mid <= seg["to"]:
                owner = seg
        assert owner is not None, f"interval {a} not covered"
        key = (owner["derivatives"], owner.get("width", width))
        p = portions.setdefault(key, Portion(*key))
        length = x[a + 1] - x[a]
        for b in (a, a + 1):
            p.add(0.5 * length, shapes[:, :, b])
    # generalized masses: given, or the trapezoid rule of m (h^2 + p^2) + I a^2
    mass = per_station(s.get("mass_per_length"), n)
    inertia = per_station(s.get("inertia_per_length"), n)
    masses = []
    for i, md in enumerate(modes):
        if "generalized_mass" in md:
            masses.append(md["generalized_mass"])
            continue
        h, p, a = shapes[i]
        f = mass * (h**2 + p**2) + inertia * a**2
        masses.append(float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(x))))
    return modes, np.array(masses), list(portions.values())


def frame_model(s, deck_width):
    nodes = s["nodes"]
    ids = {}
    for idx, nd in enumerate(nodes):
        ids[json.dumps(nd.get("id", idx))] = idx
    xyz = np.array([[nd["x"], nd["y"], nd["z"]] for nd in nodes], dtype=float)
    modes = s["modes"]
    shape = np.array([md["shape"] for md in modes], dtype=float)  # modes x nodes x 6
    portions = {}
    for mb in s["members"]:
        i, j = ids[json.dumps(mb["i"])], ids[json.dumps(mb["j"])]
        d = xyz[j] - xyz[i]
        length = float(np.linalg.norm(d))
        ex = d / length
        ey = np.array([0.0, 1.0, 0.0]) - ex[1] * ex
        ey /= np.linalg.norm(ey)
        ez = np.cross(ex, ey)
        if ez[2] < 0:  # listed from j to i: the wind decides which edge is upwind
            ex, ez = -ex, -ez
        key = (mb.get("derivatives", s.get("derivatives")), mb.get("width", deck_width))
        p = portions.setdefault(key, Portion(*key))
        for nd in (i, j):
            u = shape[:, nd, 0:3]
            r = shape[:, nd, 3:6]
            comp = np.stack([-(u @ ey), u @ ez, r @ ex], axis=1)  # h, p, a
            p.add(0.5 * length, comp)
    masses = np.array([md["generalized_mass"] for md in modes], dtype=float)
    return modes, masses, list(portions.values())


def structure_model(structure, deck_width):
    (kind, s), = structure.items()
    return {"section": section_model, "modal": modal_model, "frame": frame_model}[kind](
        s, deck_width
    )


# -------------------------------------------------------------- flutter point


class System:
    def __init__(self, case, structure, replace_set=None):
        self.b = case["deck_width"]
        self.rho = case.get("air_density", 1.25)
        convention = case.get("derivative_convention")
        self.sets = {
            name: derivative_set(spec, convention)
            for name, spec in case["derivatives"].items()
        }
        modes, masses, portions = structure_model(structure, self.b)
        if replace_set is not None:
            for p in portions:
                p.set_name = replace_set
        self.portions = portions
        self.omega = np.array([2 * math.pi * md["frequency_hz"] for md in modes])
        zeta = np.array([md["damping_ratio"] for md in modes])
        self.mg = np.diag(masses)
        self.kg = np.diag(self.omega**2 * masses)
        self.dg = np.diag(2 * zeta * self.omega * masses)
        self.m = len(modes)

    def q(self, K):
        """sum over portions Bg^2 * integral of phi_i . forces(phi_j)."""
        m = self.m
        out = np.zeros((m, m), dtype=complex)
        for p in self.portions:
            bg = p.width
            derivatives = self.sets[p.set_name]
            v = derivatives(K * bg / self.b)
            d = lambda n: v.get(n, 0.0)
            # rows: force (L, D, M); columns: motion (h, p, a)
            c = np.array(
                [
                    [d("H4") + 1j * d("H1"), d("H6") + 1j * d("H5"), bg * (d("H3") + 1j * d("H2"))],
                    [d("P6") + 1j * d("P5"), d("P4") + 1j * d("P1"), bg * (d("P3") + 1j * d("P2"))],
                    [
                        bg * (d("A4") + 1j * d("A1")),
                        bg * (d("A6") + 1j * d("A5")),
                        bg**2 * (d("A3") + 1j * d("A2")),
                    ],
                ]
            )
            # the lab's forces f' = S f on its motions u' = S u: f = S c S u
            sign = np.diag(derivatives.signs)
            c = sign @ c @ sign
            out += bg**2 * np.einsum("ab,abij->ij", c, p.integrals())
        return out

    def frequencies(self, K):
        """The 2m eigenvalues w of [-w^2 (Mg + rho/2 Q) + i w Dg + Kg] x = 0,
        from the QZ algorithm on a companion pencil, w scaled by w_ref."""
        m = self.m
        s = float(np.max(self.omega))
        a2 = -(self.mg + 0.5 * self.rho * self.q(K)) * s**2
        a1 = 1j * self.dg * s
        a0 = self.kg.astype(complex)
        # rows scaled by Kg_i (eigenvalues unchanged)
        scale = 1.0 / np.diag(self.kg)
        a2, a1, a0 = a2 * scale[:, None], a1 * scale[:, None], a0 * scale[:, None]
        eye, zero = np.eye(m), np.zeros((m, m))
        lhs = np.block([[zero, eye], [-a0, -a1]])
        rhs = np.block([[eye, zero], [zero, a2]])
        w = scipy.linalg.eig(lhs, rhs, right=False)
        return w * s

    def flutter_matrix(self, w, K):
        return -(w**2) * (self.mg + 0.5 * self.rho * self.q(K)) + 1j * w * self.dg + self.kg


def crossings(sys_, u_min, u_max, per_decade=1500):
    """Every (U, f, K) with Im w = 0 on a branch with Re w > 0, U in range."""
    w_lo, w_hi = np.min(sys_.omega), np.max(sys_.omega)
    k_lo = sys_.b * 0.2 * w_lo / u_max
    k_hi = sys_.b * 3.0 * w_hi / u_min
    n = int(math.ceil(math.log10(k_hi / k_lo) * per_decade))
    grid = np.geomspace(k_lo, k_hi, n + 1)
    prev = sys_.frequencies(grid[0])
    found = []
    for k0, k1 in zip(grid[:-1], grid[1:]):
        cur = sys_.frequencies(k1)
        cost = np.abs(prev[:, None] - cur[None, :])
        rows, cols = scipy.optimize.linear_sum_assignment(cost)
        for r, c in zip(rows, cols):
            a, b = prev[r], cur[c]
            if a.real <= 0 or b.real <= 0 or (a.imag > 0) == (b.imag > 0):
                continue
            if a.imag == 0 or b.imag == 0:
                continue
            found.append(refine(sys_, k0, a, k1, b))
        prev = cur
    out = []
    for pt in found:
        if pt is not None and u_min <= pt["velocity_m_s"] <= u_max:
            out.append(pt)
    return sorted(out, key=lambda p: p["velocity_m_s"])


def follow(sys_, k, ka, wa, kb, wb):
    """The eigenvalue at k nearest to the linear interpolation of the bracket."""
    guess = wa + (wb - wa) * (k - ka) / (kb - ka)
    w = sys_.frequencies(k)
    return w[np.argmin(np.abs(w - guess))]


def refine(sys_, ka, wa, kb, wb):
    def im_w(k):
        return follow(sys_, k, ka, wa, kb, wb).imag

    k = scipy.optimize.brentq(im_w, ka, kb, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)
    w = follow(sys_, k, ka, wa, kb, wb)
    # the followed eigenvalue must be continuous over the bracket
    if abs(w - wa) > 0.1 * abs(wa) or abs(w - wb) > 0.1 * abs(wb):
        return None
    u = sys_.b * w.real / k
    # Im w > 0 is damped; U grows as K falls along the branch: onset when the
    # branch is damped on the large-K (low-speed) side
    w_low_speed = wb if kb > ka else wa
    onset = w_low_speed.imag > 0
    # smallest singular value of the flutter matrix at the point, relative
    # to the size of its three terms (rows scaled by Kg_i)
    wr = w.real
    scale = np.diag(sys_.kg)[:, None]
    f = sys_.flutter_matrix(wr, k) / scale
    size = (
        np.linalg.norm(wr**2 * (sys_.mg + 0.5 * sys_.rho * sys_.q(k)) / scale, 2)
        + np.linalg.norm(wr * sys_.dg / scale, 2)
        + np.linalg.norm(sys_.kg / scale, 2)
    )
    sv = np.linalg.svd(f, compute_uv=False)
    return {
        "velocity_m_s": float(u),
        "frequency_hz": float(w.real / (2 * math.pi)),
        "reduced_frequency": float(k),
        "onset": bool(onset),
        "relative_singular_value": float(sv[-1] / size),
    }


def in_wind_roots(sys_, u, K):
    """The 2m roots mu of the in-wind eigenproblem at speed u with the
    aerodynamic matrices at K (the complex-root definition, docs/method.md
    section 3): mu^2 Mg + mu (Dg - C_ae) + (Kg - K_ae) = 0, the harmonic
    forces 1/2 rho w^2 Q(K) x at w = u K / B split into a stiffness
    K_ae = 1/2 rho w^2 Re Q and a damping C_ae = 1/2 rho w Im Q acting on the
    velocity mu x. Eigenvalues of the companion pencil by QZ."""
    m = sys_.m
    w = u * K / sys_.b
    q = sys_.q(K)
    c_ae = 0.5 * sys_.rho * w * q.imag
    k_ae = 0.5 * sys_.rho * w * w * q.real
    s = float(np.max(sys_.omega))
    a2 = sys_.mg * s**2
    a1 = (sys_.dg - c_ae) * s
    a0 = sys_.kg - k_ae
    eye, zero = np.eye(m), np.zeros((m, m))
    lhs = np.block([[zero, eye], [-a0, -a1]])
    rhs = np.block([[eye, zero], [zero, a2]])
    w, v = scipy.linalg.eig(lhs, rhs)
    return w * s, v[:m, :]


def mac(x, y):
    return abs(np.vdot(x, y)) ** 2 / (np.vdot(x, x).real * np.vdot(y, y).real)


def in_wind_branch(sys_, u, mu0, shape):
    """The root mu with Im mu > 0 that continues (mu0, shape): of the roots
    with Im mu > 0, the one whose eigenvector has the largest MAC with
    `shape` (a mode is its eigenvector: two modes of nearly equal frequency
    are told apart by it, not by their roots), K = B Im mu / u solved by
    fixed-point iteration (as multimode codes do), then by Brent's method on
    g(K) = B Im mu(K) / u - K if the iteration does not settle. Returns the
    root and its eigenvector."""

    def pick(K):
        r, v = in_wind_roots(sys_, u, K)
        up = np.flatnonzero(r.imag > 0)
        best = max(up, key=lambda j: mac(v[:, j], shape))
        return r[best], v[:, best]

    def root(K, near):
        return pick(K)[0]

    mu = mu0
    for _ in range(8):
        K = sys_.b * mu.imag / u
        new = root(K, mu)
        if abs(new - mu) <= 1e-13 * abs(new):
            return pick(K)
        mu = new

    # the fixed point contracts slowly: Brent's method on
    # g(K) = B Im mu(K) / u - K in a bracket widened around the last iterate
    def g(K):
        return sys_.b * root(K, mu).imag / u - K

    K = sys_.b * mu.imag / u
    d = 1e-6
    while g(K * (1 - d)) * g(K * (1 + d)) > 0:
        d *= 4
        if d > 0.5:
            raise RuntimeError(f"in-wind root at {u} m/s: no bracket")
    K = scipy.optimize.brentq(g, K * (1 - d), K * (1 + d), xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)
    return pick(K)


def in_wind_curves(sys_, speeds, step=0.25):
    """Per mode, the in-wind frequency |Im mu|/2 pi and damping ratio
    -Re mu/|mu| at each speed in `speeds`, each branch followed from its
    still-air root and unit eigenvector at 0.5 m/s upward in steps of `step`
    m/s by the MAC of its eigenvector."""
    out = []
    for i in range(sys_.m):
        wi = sys_.omega[i]
        zeta = sys_.dg[i, i] / (2 * sys_.mg[i, i] * wi)
        mu = complex(-zeta * wi, wi * math.sqrt(1 - zeta**2))
        shape = np.eye(sys_.m)[i]
        u, rows = 0.5, []
        for target in sorted(speeds):
            while u < target:
                u = min(u + step, target)
                mu, shape = in_wind_branch(sys_, u, mu, shape)
            rows.append(
                {
                    "velocity_m_s": float(target),
                    "frequency_hz": float(mu.imag / (2 * math.pi)),
                    "damping_ratio": float(-mu.real / abs(mu)),
                }
            )
        out.append(rows)
    return out


def lowest_onset(sys_, wind):
    factor = 1 / 3.6 if wind.get("unit", "m/s") == "km/h" else 1.0
    u_min, u_max = wind["u_min"] * factor, wind["u_max"] * factor
    pts = [p for p in crossings(sys_, u_min, u_max) if p["onset"]]
    if not pts:
        return None
    return pts[0]


def analyses(rel):
    case = json.loads((ROOT / rel).read_text())
    out = [("main", System(case, case["structure"]))]
    for inc in case.get("incidence", []):
        out.append(
            (f"incidence {inc['angle_deg']}", System(case, case["structure"], inc["derivatives"]))
        )
    for i, st in enumerate(case.get("stages", [])):
        out.append((f"stage {i}", System(case, st["structure"])))
    return case, out


def main():
    rows = []
    for rel in CASES:
        case, runs = analyses(rel)
        for label, sys_ in runs:
            pt = lowest_onset(sys_, case["wind"])
            row = {"case": rel, "analysis": label}
            if pt is None:
                row["flutter"] = None
            else:
                row.update(pt)
            if label == "main" and rel in IN_WIND:
                row["in_wind"] = in_wind_curves(sys_, IN_WIND[rel])
            rows.append(row)
            print(f"{rel} {label}: {pt}", file=sys.stderr)
    doc = {
        "generated_by": "python3 tests/reference/flutter_reference.py > tests/reference/flutter_reference.json",
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "results": rows,
    }
    json.dump(doc, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
