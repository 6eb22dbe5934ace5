#!/usr/bin/env python3
"""Checks that two `iac run ... --out DIR` directories hold the same results.

    scripts/compare-runs.py OLD_DIR NEW_DIR

Every OLD_DIR/NAME.csv must have a NEW_DIR/NAME.csv with the same header, the same number
of rows and, cell by cell, the same double: the text may differ (17 significant digits
against the shortest round-trip digits) but float() of both must be equal (Python's
float() rounds correctly, as strtod and std::from_chars do). Every NAME.summary.json must
be byte-identical except its wall_time_s line. Prints one line per file; exits 1 on any
difference.
"""
import math
import pathlib
import sys


def same_value(a, b):
    x, y = float(a), float(b)
    return x == y and math.copysign(1, x) == math.copysign(1, y) or (x != x and y != y)


def compare_csv(old, new):
    with open(old) as f_old, open(new) as f_new:
        header_old, header_new = f_old.readline(), f_new.readline()
        if header_old != header_new:
            return "headers differ"
        names = header_old.rstrip("\n").split(",")
        rows = 0
        for line_old, line_new in zip(f_old, f_new):
            rows += 1
            a, b = line_old.rstrip("\n").split(","), line_new.rstrip("\n").split(",")
            if len(a) != len(b):
                return f"row {rows}: {len(a)} against {len(b)} cells"
            for name, x, y in zip(names, a, b):
                if not same_value(x, y):
                    return f"row {rows} column {name}: {x} against {y}"
        if f_old.readline() or f_new.readline():
            return f"different numbers of rows (same for the first {rows})"
    return f"same values ({rows} rows x {len(names)} columns)"


def compare_json(old, new):
    strip = lambda p: [l for l in p.read_text().splitlines() if '"wall_time_s"' not in l]
    return "same bytes but wall_time_s" if strip(old) == strip(new) else "differs"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    old_dir, new_dir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    failures = 0
    files = sorted(old_dir.glob("*.csv")) + sorted(old_dir.glob("*.summary.json"))
    if not files:
        sys.exit(f"no *.csv or *.summary.json in {old_dir}")
    for old in files:
        new = new_dir / old.name
        if not new.exists():
            verdict = "missing"
        elif old.suffix == ".csv":
            verdict = compare_csv(old, new)
        else:
            verdict = compare_json(old, new)
        ok = verdict.startswith("same")
        failures += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {old.name}: {verdict}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
