#!/usr/bin/python3
"""Summarises gouge-shear runs for the damping calibration (docs/calibration.md): for each run
directory, the damping (eps_n, nu_n), K0, the baseline of K after the transient (median and 10th
percentile, in units of K0), the fraction of time above K0, the events and the range of their
released energy E_r, and F_s/F_n at the end. Prints one Markdown table row per directory, then a
second table: the events that the paper's rule (K above the threshold, runs closer than
events.min_quiet_gap merged, E_r = shear_rate * sum K dt) finds in the written series after the
transient for thresholds of 1, 1.5, 2, 3 and 5 K0 (count, E_r range in decades, fraction of the
time inside events).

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


def detect(t, k, threshold, min_gap, rate):
    """Events of the series (the definition of gouge::stats::AvalancheDetector): list of
    (start, end, E_r); an event still open at the end is dropped."""
    events, start, end, energy, gap_energy = [], None, None, 0.0, 0.0
    for j in range(len(t) - 1):
        w = t[j + 1] - t[j]
        if k[j] > threshold:
            if start is not None and end is not None and t[j] - end >= min_gap:
                events.append((start, end, energy))
                start = None
            if start is None:
                start, energy = t[j], 0.0
            elif end is not None:
                energy += gap_energy
            end, gap_energy = None, 0.0
            energy += rate * k[j] * w
        elif start is not None:
            if end is None:
                end, gap_energy = t[j], 0.0
            gap_energy += rate * k[j] * w
            if t[j + 1] - end >= min_gap:
                events.append((start, end, energy))
                start, end = None, None
    return events


def sweep(dirs):
    factors = [1, 1.5, 2, 3, 5]
    print()
    print("| run | " + " | ".join(f"{f} K0: events, decades of E_r, time in events" for f in factors) + " |")
    print("|---|" + "---|" * len(factors))
    for d in dirs:
        s = json.loads((d / "summary.json").read_text())
        ts = column_table(d / "timeseries.csv")
        cfg = s["parameters"]
        rate, gap = cfg["run"]["shear_rate"], cfg["events"]["min_quiet_gap"]
        keep = [i for i, g in enumerate(ts["strain"]) if g >= s["transient_strain"]]
        t = [ts["time"][i] for i in keep]
        k = [ts["kinetic_energy"][i] for i in keep]
        cells = []
        for f in factors:
            ev = detect(t, k, f * s["k0"], gap, rate)
            er = [e[2] for e in ev if e[2] > 0]
            dec = math.log10(max(er) / min(er)) if len(er) > 1 else float("nan")
            inside = sum(e[1] - e[0] for e in ev) / (t[-1] - t[0]) if t else float("nan")
            cells.append(f"{len(ev)}, {dec:.1f}, {inside:.2f}")
        print(f"| {d.name} | " + " | ".join(cells) + " |")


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
    sweep(list(map(Path, sys.argv[1:])))


if __name__ == "__main__":
    main()
