#!/usr/bin/env python3
"""Make the mode-tracking test cases of tests/data/tracking/ (tests/tracking.rs).

Input: the IABSE TG3.1 step 2a model as encoded in the MIT-licensed test suite
of wawi (K. A. Kvale, github.com/knutankv/wawi, tests/models/model_2a:
modal.json, element.json) and the BB3 deck's derivatives in the Politecnico di
Milano form (Zasso 1996) as that suite encodes them (a CSV with columns
U/(fB)_z, U/(fB)_theta, h1..h6, a1..a6, p1..p6).

    python3 make_iabse_2a.py MODEL_2A_DIR BB3_POLIMI_CSV OUT_DIR

Writes iabse-2a-modal.json (the 12 modes as given) and
iabse-2a-close-pairs.json (modes 2/3 and 5/6 moved to 1 % apart). Plain
Python, no numpy. These are test data for mode tracking, not a validation
of the benchmark's flutter speed.

Geometry of the model: x along the span, z up, wind towards +y; phi has six
rows per node (ux, uy, uz, rx, ry, rz). pkflutter's heave is down (h = -uz),
sway downwind (p = uy), twist nose-up (alpha = -rx). Stations are the node
x, sorted.

Derivatives: Polimi -> Scanlan with v = (U/fB)/(2 pi): H1 = -v h1, H2 = -v h2,
H3 = v^2 h3, H4 = (pi/2) h4, H5 = -v h5, H6 = (pi/2) h6, A1..A6 likewise from
a1..a6, P1 = -v p5, P2 = -v p2, P3 = v^2 p3, P4 = (pi/2) p6, P5 = -v p1,
P6 = (pi/2) p4 (heave up). Heave up -> down flips H2, H3, H5, H6, A1, A4, P5,
P6; the step-2a encoding also flips the twist-coupled A1, A4, A5, A6, H2, H3,
P2, P3 (its "sign convention"), so H5, H6, A5, A6, P2, P3, P5, P6 end up
flipped. Coefficients of twist (h2, h3, a2, a3, p2, p3) are read at
U/(fB)_theta, the others at U/(fB)_z, each interpolated linearly and held
constant outside its range (the Polimi rule), sampled at 71 reduced
velocities from 0.2 to 60 so that pkflutter's linear interpolation between
rows is close to it.
"""

import csv
import json
import math
import sys

TWIST = {"h2", "h3", "a2", "a3", "p2", "p3"}
FLIP = {"H5", "H6", "A5", "A6", "P2", "P3", "P5", "P6"}


def interp(x, xs, ys):
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    for i in range(1, len(xs)):
        if x <= xs[i]:
            t = (x - xs[i - 1]) / (xs[i] - xs[i - 1])
            return ys[i - 1] + t * (ys[i] - ys[i - 1])
    return ys[-1]


def derivatives(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    head, body = rows[0], [[float(x) for x in r] for r in rows[1:]]
    col = {name: [r[i] for r in body] for i, name in enumerate(head)}
    vz, vt = col["U/(fB)_z"], col["U/(fB)_theta"]
    grid = [0.2 + 0.4 * i for i in range(50)] + [20.0 + 2.0 * i for i in range(21)]
    table = {"reduced_velocity": grid}
    for name in [f"{c}{i}" for c in "HAP" for i in range(1, 7)]:
        table[name] = []
    for vr in grid:
        c = {n: interp(vr, vt if n in TWIST else vz, col[n]) for n in col if n[0] in "hap"}
        v = vr / (2.0 * math.pi)
        s = {}
        for f in "ha":
            s[f.upper() + "1"] = -v * c[f + "1"]
            s[f.upper() + "2"] = -v * c[f + "2"]
            s[f.upper() + "3"] = v * v * c[f + "3"]
            s[f.upper() + "4"] = math.pi / 2 * c[f + "4"]
            s[f.upper() + "5"] = -v * c[f + "5"]
            s[f.upper() + "6"] = math.pi / 2 * c[f + "6"]
        s["P1"] = -v * c["p5"]
        s["P2"] = -v * c["p2"]
        s["P3"] = v * v * c["p3"]
        s["P4"] = math.pi / 2 * c["p6"]
        s["P5"] = -v * c["p1"]
        s["P6"] = math.pi / 2 * c["p4"]
        for n, x in s.items():
            table[n].append(round(-x if n in FLIP else x, 12) + 0.0)
    return table


def modes(model):
    with open(f"{model}/modal.json") as f:
        modal = json.load(f)
    with open(f"{model}/element.json") as f:
        nodes = json.load(f)["node_matrix"]
    phi = modal["phi"]["full"]
    order = sorted(range(len(nodes)), key=lambda n: nodes[n][1])
    stations = [nodes[n][1] for n in order]
    out = []
    for j, (m, k) in enumerate(zip(modal["m"], modal["k"])):
        row = lambda n, d: phi[6 * n + d][j]
        out.append({
            "name": f"mode {j + 1}",
            "frequency_hz": math.sqrt(k / m) / (2.0 * math.pi),
            "damping_ratio": 0.003,
            "generalized_mass": m,
            "heave": [-row(n, 2) + 0.0 for n in order],
            "sway": [row(n, 1) + 0.0 for n in order],
            "torsion": [-row(n, 3) + 0.0 for n in order],
        })
    return stations, out


def case(name, description, stations, ms, table):
    return {
        "name": name,
        "description": description,
        "air_density": 1.22,
        "deck_width": 31.0,
        "derivative_convention": "simiu-scanlan",
        "derivatives": {"bb3": {"table": table}},
        "structure": {"modal": {"stations": stations, "derivatives": "bb3", "modes": ms}},
        "wind": {"u_min": 5, "u_max": 90, "u_step": 1},
    }


def main():
    model, csv_path, out = sys.argv[1:4]
    table = derivatives(csv_path)
    stations, ms = modes(model)
    base = ("Test data for mode tracking (docs/method.md §4 step 8), not a validation: the IABSE TG3.1 step 2a "
            "bridge (12 modes, the BB3 deck's Polimi derivatives converted to simiu-scanlan with "
            "heave down and sampled at 71 reduced velocities) as encoded in the wawi test suite, "
            "made by tests/data/tracking/make_iabse_2a.py.")
    with open(f"{out}/iabse-2a-modal.json", "w") as f:
        json.dump(case("IABSE step 2a, modal (test data)", base, stations, ms, table), f, indent=1)
        f.write("\n")
    # modes 2/3 and 5/6 (indices 1/2, 4/5) 1 % apart about their mean
    close = json.loads(json.dumps(ms))
    for a, b in [(1, 2), (4, 5)]:
        mean = 0.5 * (ms[a]["frequency_hz"] + ms[b]["frequency_hz"])
        close[a]["frequency_hz"] = mean / 1.005
        close[b]["frequency_hz"] = mean * 1.005
    with open(f"{out}/iabse-2a-close-pairs.json", "w") as f:
        text = base + " Modes 2/3 and 5/6 moved to 1 % apart about their mean frequencies."
        json.dump(case("IABSE step 2a, close pairs (test data)", text, stations, close, table), f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
