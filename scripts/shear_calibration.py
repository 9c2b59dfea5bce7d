#!/usr/bin/python3
"""Summarises gouge-shear runs for the damping calibration (docs/calibration.md): for each run
directory, the damping (eps_n, nu_n), K0, the baseline of K after the transient (median and 10th
percentile, in units of K0), the fraction of time above K0, the events and the range of their
released energy E_r, and F_s/F_n at the end. Prints one Markdown table row per directory.

usage: /usr/bin/python3 scripts/shear_calibration.py DIR [DIR...]
"""
import csv
import json
import math
import statistics
import sys
from pathlib import Path


def column_table(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header, data = rows[0], rows[1:]
    return {name: [float(r[i]) for r in data] for i, name in enumerate(header)}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| run | eps_n | nu_n (1/s) | strain | K0 (J/m) | median K/K0 | p10 K/K0 | time above K0 | events | E_r min | E_r max | decades | F_s/F_n end | steps/CPU s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for d in map(Path, sys.argv[1:]):
        s = json.loads((d / "summary.json").read_text())
        ts = column_table(d / "timeseries.csv")
        ev = column_table(d / "events.csv")
        k0 = s["k0"]
        window = s["transient_strain"]
        k = [kk for kk, g in zip(ts["kinetic_energy"], ts["strain"]) if g >= window]
        ratio = sorted(kk / k0 for kk in k) if k0 > 0 else []
        above = sum(1 for r in ratio if r > 1) / len(ratio) if ratio else float("nan")
        er = ev.get("released_energy", [])
        lo, hi = (min(er), max(er)) if er else (float("nan"), float("nan"))
        decades = math.log10(hi / lo) if er and lo > 0 else float("nan")
        fr = ts["friction_ratio"][-1]
        p = s["parameters"]["material"]
        print(f"| {d.name} | {p['restitution_n']} | {s['nu_n']:.4g} | {s['final_strain']:.4g} | {k0:.3g} | "
              f"{statistics.median(ratio):.3g} | {ratio[len(ratio) // 10]:.3g} | {above:.2f} | {len(er)} | "
              f"{lo:.2g} | {hi:.2g} | {decades:.1f} | {fr:.2f} | {s.get('steps_per_cpu_second', float('nan')):.0f} |")


if __name__ == "__main__":
    main()
