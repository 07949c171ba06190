#!/usr/bin/env python3
"""Compare two pkflutter result documents (or two folders of them) number by number.

    python3 scripts/compare-results.py BEFORE.json AFTER.json
    python3 scripts/compare-results.py BEFORE_DIR AFTER_DIR [--tol 1e-9]

Every number is compared by its relative difference |a - b| / max(|a|, |b|)
(absolute below 1e-300). Three maxima are printed per file:

- `flutter`: the speeds and frequencies of every flutter point (any object
  under a key "flutter" or "onsets", fields `velocity_m_s`, `velocity_km_h`,
  `frequency_hz`, `reduced_frequency`, `reduced_velocity`) and Scanlan's
  speeds (`scanlan`);
- `curves`: the sweep's curves (any number under a key "curve");
- `all`: every other number.

Strings, booleans, array lengths and keys must be equal; lists of records
are matched by their string fields (ties in a sorted list may swap). The exit status is
1 when a `flutter` difference exceeds --tol (default 1e-9) or the structure
differs, else 0. Used to check speed work against results saved before it
(BENCHMARKS.md, "Checking that results do not move").
"""

import json
import os
import sys

POINT_KEYS = {
    "velocity_m_s",
    "velocity_km_h",
    "frequency_hz",
    "reduced_frequency",
    "reduced_velocity",
}


def rel(a, b):
    d = abs(a - b)
    s = max(abs(a), abs(b))
    return d if s < 1e-300 else d / s


def names(x):
    return tuple(sorted((k, v) for k, v in x.items() if isinstance(v, str)))


def sorted_by_names(xs):
    """A list of records sorted by magnitude (energy terms, sensitivities)
    may order two equal magnitudes either way at round-off: records are
    matched by their string fields (set, derivative, path) when these name
    each record once."""
    if not xs or not all(isinstance(x, dict) for x in xs):
        return xs
    keys = [names(x) for x in xs]
    if not keys[0] or len(set(keys)) != len(keys):
        return xs
    return [x for _, x in sorted(zip(keys, xs), key=lambda t: t[0])]


def walk(a, b, path, in_point, in_curve, out, problems):
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            problems.append(f"{path}: keys {sorted(set(a) ^ set(b))}")
        for k in sorted(set(a) & set(b)):
            point = in_point or k in ("flutter", "onsets", "scanlan")
            walk(a[k], b[k], f"{path}/{k}", point, in_curve or k == "curve", out, problems)
    elif isinstance(a, list) and isinstance(b, list):
        a, b = sorted_by_names(a), sorted_by_names(b)
        if len(a) != len(b):
            problems.append(f"{path}: lengths {len(a)} vs {len(b)}")
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{path}/{i}", in_point, in_curve, out, problems)
    elif isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or a is None:
        if a != b:
            problems.append(f"{path}: {a!r} vs {b!r}")
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)):
        r = rel(float(a), float(b))
        leaf = path.rsplit("/", 1)[-1]
        if in_curve:
            kind = "curves"
        elif in_point and (leaf in POINT_KEYS or "scanlan" in path):
            kind = "flutter"
        else:
            kind = "all"
        if r > out[kind][0]:
            out[kind] = (r, path)
    else:
        problems.append(f"{path}: {type(a).__name__} vs {type(b).__name__}")


def compare(fa, fb, tol):
    with open(fa) as f:
        a = json.load(f)
    with open(fb) as f:
        b = json.load(f)
    out = {"flutter": (0.0, ""), "curves": (0.0, ""), "all": (0.0, "")}
    problems = []
    walk(a, b, "", False, False, out, problems)
    bad = bool(problems) or out["flutter"][0] > tol
    name = os.path.basename(fb)
    print(
        f"{'FAIL' if bad else 'ok  '} {name}: flutter {out['flutter'][0]:.2e} ({out['flutter'][1]}), "
        f"curves {out['curves'][0]:.2e}, all {out['all'][0]:.2e} ({out['all'][1]})"
    )
    for p in problems[:10]:
        print(f"     differs: {p}")
    return not bad


def main():
    args = sys.argv[1:]
    tol = 1e-9
    if "--tol" in args:
        i = args.index("--tol")
        tol = float(args[i + 1])
        del args[i : i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    a, b = args
    if os.path.isdir(a):
        names = sorted(n for n in os.listdir(a) if n.endswith(".json"))
        ok = all([compare(os.path.join(a, n), os.path.join(b, n), tol) for n in names])
    else:
        ok = compare(a, b, tol)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
