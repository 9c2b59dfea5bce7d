#!/usr/bin/python3
"""Avalanche detection in the nine configurations of the paper (λ ∈ {1, 2.3 H, 2.3 V} × μ ∈ {0, 0.5, 5}).

Runs `gouge-shear` (the default experiment: the running-baseline K0, threshold 2 K0, gap 5 s;
snapshots off) for every configuration and seed, skipping runs already complete in OUT, then
prints two Markdown tables and draws one figure:

1. per configuration and seed: events, events per unit strain, the fraction of time inside
   events, the decades spanned by E_r and by the waiting times (steady events, strain ≥
   events.transient_strain), the open event at the end, and the steady baseline K0 against K0
   of the mean velocity profile;
2. the merge rule: `gouge-stats avalanches` on the time series of each run of the first
   configuration with gaps of 0, 2.5, 5, 10 and 20 s: events, the shortest waiting time, the
   decades of the waiting times and the fraction of waiting times under 10 s;
3. OUT/detection_nine.png: K against strain with the threshold and the events, one panel per
   configuration (first seed).

    /usr/bin/python3 scripts/detection_study.py --exe build/release/examples/gouge-shear/gouge-shear \
        --stats build/release/examples/gouge-stats/gouge-stats --out build/detection --strain 0.5 --seeds 1
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys

LAMBDAS = [("1", 1.0, "H"), ("2.3H", 2.3, "H"), ("2.3V", 2.3, "V")]
FRICTIONS = [0.5, 0.0, 5.0]
GAPS = [0.0, 2.5, 5.0, 10.0, 20.0]


def table(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def run(exe, out, name, lam, orient, mu, seed, strain, extra):
    d = os.path.join(out, f"{name}_mu{mu:g}_s{seed}")
    summary = os.path.join(d, "summary.json")
    if os.path.exists(summary) and json.load(open(summary)).get("completed"):
        return d
    args = [exe, "--strain", str(strain), "--set", f"sample.lambda={lam}", "--set", f'sample.orientation="{orient}"',
            "--set", f"material.friction={mu}", "--set", f"sample.seed={seed}", "--set", "output.snapshot_every=0",
            "--set", "output.snapshots_before_events=0", "--out", d, "--force"] + extra
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"detection_study: {' '.join(args)} failed: {r.stderr}")
    return d


def decades(xs):
    xs = [x for x in xs if x > 0]
    return math.log10(max(xs) / min(xs)) if len(xs) > 1 else 0.0


def metrics(d, steady_from=None):
    s = json.load(open(os.path.join(d, "summary.json")))
    ev = table(os.path.join(d, "events.csv"))
    ts = table(os.path.join(d, "timeseries.csv"))
    steady = [e for e in ev if (e["steady"] == "1" if steady_from is None else float(e["start_strain"]) >= steady_from)]
    starts = [float(e["start_time"]) for e in steady]
    waits = [b - a for a, b in zip(starts, starts[1:])]
    t_total = float(ts[-1]["time"]) - float(ts[0]["time"])
    start = s["transient_strain"] if steady_from is None else steady_from
    k0_ratio = [float(r["k0"]) / float(r["k0_profile"]) for r in ts
                if float(r["strain"]) >= start and float(r["k0_profile"]) > 0]
    return {"events": len(ev), "steady": len(steady), "per_strain": len(ev) / s["final_strain"],
            "inside": sum(float(e["duration"]) for e in ev) / t_total,
            "er_decades": decades([float(e["released_energy"]) for e in steady]),
            "wait_decades": decades(waits), "open": int(s["event_open_at_end"]),
            "k0_over_profile": statistics.median(k0_ratio) if k0_ratio else float("nan"),
            "cpu": s["session_cpu_seconds"]}


def merge_rule(stats_exe, d, rate, out):
    rows = []
    for gap in GAPS:
        events = os.path.join(out, f"gap{gap:g}_{os.path.basename(d)}.csv")
        args = [stats_exe, "avalanches", os.path.join(d, "timeseries.csv"), "--threshold-factor", "2",
                "--baseline-window", "400", "--min-gap", str(gap), "--shear-rate", str(rate), "--events", events,
                "--json"]
        r = subprocess.run(args, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"detection_study: {' '.join(args)} failed: {r.stderr}")
        ev = [e for e in table(events) if e["steady"] == "1"]
        starts = [float(e["start_time"]) for e in ev]
        waits = [b - a for a, b in zip(starts, starts[1:])]
        rows.append((gap, len(ev), min(waits) if waits else float("nan"), decades(waits),
                     sum(1 for w in waits if w < 10) / len(waits) if waits else float("nan")))
    return rows


def figure(runs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 3, figsize=(15, 9), sharex=True)
    for ax, (label, d) in zip(axes.flat, runs):
        ts = table(os.path.join(d, "timeseries.csv"))
        g = [float(r["strain"]) for r in ts]
        ax.semilogy(g, [float(r["kinetic_energy_max"]) for r in ts], lw=0.4, color="C0", label="K (max over a row)")
        ax.semilogy(g, [float(r["threshold"]) if float(r["threshold"]) > 0 else float("nan") for r in ts], lw=0.8,
                    color="C3", label="threshold 2 K0(t)")
        ax.semilogy(g, [float(r["k0_profile"]) for r in ts], lw=0.6, color="k", ls=":", label="K0 of the mean profile")
        for e in table(os.path.join(d, "events.csv")):
            ax.axvspan(float(e["start_strain"]), float(e["end_strain"]), color="C1", alpha=0.25, lw=0)
        ax.set_title(label, fontsize=9)
    for ax in axes[-1]:
        ax.set_xlabel("shear strain γ")
    for ax in axes[:, 0]:
        ax.set_ylabel("K (J/m)")
    axes[0, 0].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--exe", required=True, help="gouge-shear")
    p.add_argument("--stats", required=True, help="gouge-stats")
    p.add_argument("--out", required=True)
    p.add_argument("--strain", type=float, default=0.5)
    p.add_argument("--seeds", default="1")
    p.add_argument("--set", action="append", default=[], help="extra key=value for every run")
    p.add_argument("--configs", default="", help="only these, e.g. 1:0.5,2.3H:0 (default: all nine)")
    p.add_argument("--steady-from", type=float, help="count events from this strain as steady (default: the "
                   "steady column, i.e. events.transient_strain)")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    extra = [x for kv in a.set for x in ("--set", kv)]
    seeds = [int(s) for s in a.seeds.split(",")]
    print("| λ | μ | seed | events | per unit strain | steady | time in events | E_r decades | waiting-time decades "
          "| open at end | K0 / K0 of profile | CPU s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    panels, first = [], []
    only = {tuple(c.split(":")) for c in a.configs.split(",") if c}
    for name, lam, orient in LAMBDAS:
        for mu in FRICTIONS:
            if only and (name, f"{mu:g}") not in only:
                continue
            for seed in seeds:
                d = run(a.exe, a.out, name, lam, orient, mu, seed, a.strain, extra)
                m = metrics(d, a.steady_from)
                print(f"| {name} | {mu:g} | {seed} | {m['events']} | {m['per_strain']:.0f} | {m['steady']} | "
                      f"{m['inside']:.2f} | {m['er_decades']:.1f} | {m['wait_decades']:.1f} | {m['open']} | "
                      f"{m['k0_over_profile']:.2f} | {m['cpu']:.0f} |", flush=True)
                if seed == seeds[0]:
                    panels.append((f"λ = {name}, μ = {mu:g} (seed {seed})", d))
                if name == "1" and mu == FRICTIONS[0]:
                    first.append(d)
    if not first:
        return
    rate = json.load(open(os.path.join(first[0], "summary.json")))["parameters"]["run"]["shear_rate"]
    print()
    print("| run | min gap (s) | steady events | shortest wait (s) | waiting-time decades | waits < 10 s |")
    print("|---|---|---|---|---|---|")
    for d in first:
        for gap, n, wmin, wdec, short in merge_rule(a.stats, d, rate, a.out):
            print(f"| {os.path.basename(d)} | {gap:g} | {n} | {wmin:.1f} | {wdec:.1f} | {short:.2f} |")
    if len(panels) == 9:
        figure(panels, os.path.join(a.out, "detection_nine.png"))
    print(f"\nfigure: {os.path.join(a.out, 'detection_nine.png')}")


if __name__ == "__main__":
    main()
