#!/usr/bin/env python3
"""Write the IABSE TG3.1 benchmark's steps 11a, 11c and 2a as pkflutter cases.

    python3 scripts/iabse_examples.py [DATA_DIR]

DATA_DIR holds the benchmark's inputs as encoded in the MIT-licensed test suite of
the Python toolbox wawi (K. A. Kvaale, `knutankv/wawi`, `tests/models/`): per step a
folder `model_11a/`, `model_11c/`, `model_2a/` with `modal.json` (modal masses `m`,
stiffnesses `k`, mode shapes `phi.full`: 6 rows per node, ux uy uz rx ry rz of the
global axes, one column per mode) and `element.json` (`node_matrix`: id, x, y, z),
and the Polimi-form derivative tables `storebaelt-polimi.csv` (11c) and
`bb3-polimi.csv` (2a). The default DATA_DIR is the folder the project was handed
them in (`../shared/benchmarks/iabse-tg31`); the cases written are committed in
`examples/`, so nothing reads DATA_DIR at test time.

Axes of the encoding: x along the span, z up, the wind blowing towards +y. In
pkflutter's directions (docs/method.md §1) heave h = -uz (down), sway p = uy
(downwind) and twist alpha = -rx (nose-up: for the right-handed triple span x,
wind y, up z, a positive rotation about +x lowers the upwind edge).

The derivative tables are written in their own form, `{"form": "polimi", "heave":
"up"}` (docs/case-format.md): the encoding's coefficients with heave and lift positive
upward, sway downwind, twist nose-up (2a: nose-down, the set the benchmark's test uses; see
its description). bb3-polimi.csv gives the coefficients of
torsional motion (h2, h3, a2, a3, p2, p3) at their own reduced velocities U/(fB)_theta
and the others at U/(fB)_z; a case table has one abscissa, so every column is
written on the union of the two grids, each interpolated linearly on its own grid and
held constant beyond it: exactly the function the two grids define, since a
piecewise-linear function sampled at a superset of its knots, and held constant
beyond its ends, is the same function.
"""

import csv
import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DATA = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT.parent / "shared" / "benchmarks" / "iabse-tg31"

B = 31.0
RHO = 1.22
ZETA = 0.003
POLIMI = [f"{c}{i}" for c in "hap" for i in range(1, 7)]
TORSIONAL = {"h2", "h3", "a2", "a3", "p2", "p3"}
PROVENANCE = (
    "Inputs of the IABSE Task Group 3.1 benchmark (Diana et al., Structural Engineering International, "
    "2019-2022) as encoded in the MIT-licensed test suite of the Python toolbox wawi (K. A. Kvaale, "
    "knutankv/wawi, tests/models/), converted by scripts/iabse_examples.py: B = 31 m, air density "
    "1.22 kg/m3, structural damping 0.3 % in every mode, frequencies from the modal stiffnesses and masses."
)


def rows(path):
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(lines))


def frequencies(modal):
    return [math.sqrt(k / m) / (2 * math.pi) for k, m in zip(modal["k"], modal["m"])]


def interp_held(x, xs, ys):
    """Linear in xs, held constant beyond the ends (the Polimi form's rule)."""
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    for i in range(len(xs) - 1):
        if xs[i] <= x <= xs[i + 1]:
            t = (x - xs[i]) / (xs[i + 1] - xs[i])
            return (1 - t) * ys[i] + t * ys[i + 1]
    raise ValueError(x)


def storebaelt_table():
    r = rows(DATA / "storebaelt-polimi.csv")
    table = {"reduced_velocity": [float(x["U/(fB)"]) for x in r]}
    for c in POLIMI:
        table[c] = [float(x[c]) for x in r]
    return table


def bb3_table():
    r = rows(DATA / "bb3-polimi.csv")
    xz = [float(x["U/(fB)_z"]) for x in r]
    xt = [float(x["U/(fB)_theta"]) for x in r]
    grid = sorted(set(xz) | set(xt))
    table = {"reduced_velocity": grid}
    for c in POLIMI:
        own = xt if c in TORSIONAL else xz
        ys = [float(x[c]) for x in r]
        table[c] = [interp_held(g, own, ys) for g in grid]
    return table


def section_modes(step, names_dofs):
    modal = json.loads((DATA / step / "modal.json").read_text())
    f = frequencies(modal)
    modes = []
    for i, (name, dof) in enumerate(names_dofs):
        modes.append({"name": name, "dof": dof, "frequency_hz": f[i], "damping_ratio": ZETA})
    return modal, modes


def case_11a():
    modal, modes = section_modes("model_11a", [("heave", "heave"), ("torsion", "torsion")])
    return {
        "$schema": "../schema/case.schema.json",
        "name": "IABSE TG3.1 step 11a: flat plate section, Great Belt East properties",
        "description": PROVENANCE
        + " Step 11a: a 2-DOF section (per metre: m = 22 740 kg/m, I = 2.47e6 kg m2/m, f_h = 0.100 Hz, "
        "f_alpha = 0.278 Hz) with Theodorsen's flat plate. IABSE: flutter at 77.45 m/s (1 %). pkflutter's "
        "flat plate includes the apparent-mass term K^2/32 in A3*, which the benchmark's encoding leaves out "
        "(about -0.3 % on U_f). The in-wind frequencies and damping follow the complex root, as the benchmark "
        "states them (aerodynamic_damping complex).",
        "air_density": RHO,
        "deck_width": B,
        "aerodynamic_damping": "complex",
        "derivatives": {"plate": {"theodorsen": {}}},
        "structure": {
            "section": {
                "mass": modal["m"][0],
                "inertia": modal["m"][1],
                "derivatives": "plate",
                "modes": modes,
            }
        },
        "wind": {"u_min": 5, "u_max": 100, "u_step": 1},
    }


def case_11c():
    modal, modes = section_modes(
        "model_11c", [("sway", "sway"), ("heave", "heave"), ("torsion", "torsion")]
    )
    assert modal["m"][0] == modal["m"][1]
    return {
        "$schema": "../schema/case.schema.json",
        "name": "IABSE TG3.1 step 11c: Storebaelt box girder section, measured derivatives",
        "description": PROVENANCE
        + " Step 11c: a 3-DOF section (sway 0.052 Hz, heave 0.100 Hz, torsion 0.278 Hz; m = 22 740 kg/m, "
        "I = 2.47e6 kg m2/m) with the Storebaelt (Great Belt East) box girder's measured derivatives in the "
        "Politecnico di Milano form (Zasso 1996), heave and lift positive upward, interpolated linearly in "
        "U/(fB) and held constant outside the table. IABSE: flutter at 72.3 m/s (1 %).",
        "air_density": RHO,
        "deck_width": B,
        "aerodynamic_damping": "complex",
        "derivative_convention": {"form": "polimi", "heave": "up"},
        "derivatives": {"storebaelt": {"table": storebaelt_table()}},
        "structure": {
            "section": {
                "mass": modal["m"][1],
                "inertia": modal["m"][2],
                "derivatives": "storebaelt",
                "modes": modes,
            }
        },
        "wind": {"u_min": 5, "u_max": 100, "u_step": 1},
    }


def case_2a():
    modal = json.loads((DATA / "model_2a" / "modal.json").read_text())
    nodes = json.loads((DATA / "model_2a" / "element.json").read_text())["node_matrix"]
    phi = modal["phi"]["full"]
    assert len(phi) == 6 * len(nodes)
    order = sorted(range(len(nodes)), key=lambda n: nodes[n][1])
    stations = [float(nodes[n][1]) for n in order]
    f = frequencies(modal)
    modes = []
    for j in range(len(f)):
        col = lambda n, d: phi[6 * n + d][j]
        heave = [-col(n, 2) + 0.0 for n in order]
        sway = [col(n, 1) + 0.0 for n in order]
        twist = [-col(n, 3) + 0.0 for n in order]
        modes.append(
            {
                "name": f"mode {j + 1}",
                "frequency_hz": f[j],
                "damping_ratio": ZETA,
                "generalized_mass": modal["m"][j],
                "heave": heave,
                "sway": sway,
                "torsion": twist,
            }
        )
    return {
        "$schema": "../schema/case.schema.json",
        "name": "IABSE TG3.1 step 2a: 12-mode suspension bridge with the BB3 deck",
        "description": PROVENANCE
        + " Step 2a: a suspension bridge's 12 lowest modes (0.052 to 0.398 Hz; mode 9, 0.278 Hz, is the "
        "first torsional) at its 71 deck nodes (x from -1348 to 1348 m), with the 'BB3' deck's measured "
        "derivatives in the Politecnico di Milano form (Zasso 1996), heave and lift positive upward, the "
        "torsional coefficients at their own reduced velocities (written on the union of the two grids, "
        "exactly). Mode shapes in pkflutter's directions: heave = -uz, sway = uy, twist = -rx (wind to +y, z up). "
        "The benchmark's own test reverses A1, A4, A5, A6, H2, H3, P2 and P3 of the converted set ('sign "
        "convention'), which is the table read with twist nose-down: that is the set that reproduces the "
        "published flutter speed, so it is the one written here (twist nose-down); with the encoding's directions "
        "taken literally (twist nose-up) the flutter speed is 67.96 m/s instead. IABSE: flutter at 69.8 m/s (1 %).",
        "air_density": RHO,
        "deck_width": B,
        "aerodynamic_damping": "complex",
        "derivative_convention": {"form": "polimi", "heave": "up", "twist": "nose-down"},
        "derivatives": {"bb3": {"table": bb3_table()}},
        "structure": {"modal": {"derivatives": "bb3", "stations": stations, "modes": modes}},
        "wind": {"u_min": 5, "u_max": 90, "u_step": 1},
    }


def main():
    for name, case in [
        ("iabse-11a-flat-plate.json", case_11a()),
        ("iabse-11c-storebaelt.json", case_11c()),
        ("iabse-2a-bb3.json", case_2a()),
    ]:
        path = ROOT / "examples" / name
        path.write_text(json.dumps(case, indent=2, ensure_ascii=False) + "\n")
        print(f"wrote {path.relative_to(ROOT)}", file=sys.stderr)


if __name__ == "__main__":
    main()
