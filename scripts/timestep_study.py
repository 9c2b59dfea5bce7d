#!/usr/bin/python3
"""Time-step convergence of the default experiment: seeds × {gear5, verlet} × {Δt, Δt/2}.

Runs `gouge-shear` (the default experiment, snapshots off, the time-step rule off so that the
refused Gear run can be shown) for each seed, integrator and time step, skipping runs already
complete in OUT, and prints one Markdown table: events, the median of K/K0 after the transient,
the fraction of time above the 2 K0 threshold, the largest rotational energy over strain
0.01–0.10, and where the fastest contact mode sits on the integrator's stability boundary.

    /usr/bin/python3 scripts/timestep_study.py --exe build/release/examples/gouge-shear/gouge-shear \
        --out build/timestep --seeds 1,2,3,4,5,6
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys

CONFIGS = [("gear5", 0.005), ("gear5", 0.0025), ("verlet", 0.005), ("verlet", 0.0025)]


def table(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def run(exe, out, seed, integrator, dt):
    d = os.path.join(out, f"s{seed}_{integrator}_{dt}")
    summary = os.path.join(d, "summary.json")
    if os.path.exists(summary) and json.load(open(summary)).get("completed"):
        return d
    every = round(100 * 0.005 / dt)  # the same time between rows at every Δt
    args = [exe, "--set", f"sample.seed={seed}", "--set", f"run.integrator={integrator}", "--set", f"run.dt={dt}",
            "--set", "run.time_step_check=off", "--set", f"output.timeseries_every={every}",
            "--set", "events.k0_method=profile", "--set", "events.transient_strain=0.005",
            "--set", "output.snapshot_every=0", "--set", "output.snapshots_before_events=0", "--out", d, "--force"]
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"timestep_study: {' '.join(args)} failed: {r.stderr}")
    return d


def metrics(d):
    s = json.load(open(os.path.join(d, "summary.json")))
    ts = table(os.path.join(d, "timeseries.csv"))
    k0 = s["k0"]
    post = [r for r in ts if float(r["strain"]) >= s["transient_strain"]]
    ratio = [float(r["kinetic_energy"]) / k0 for r in post]
    early = [float(r["rotational_energy"]) for r in ts if 0.01 <= float(r["strain"]) <= 0.10]
    return {"events": s["n_events"], "median": statistics.median(ratio),
            "above": sum(1 for x in ratio if x > s["threshold"] / k0) / len(ratio),
            "rot": max(early), "fraction": s.get("fraction_of_stability_boundary", float("nan")),
            "open": int(s["event_open_at_end"])}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--exe", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--seeds", default="1,2,3,4,5,6")
    a = p.parse_args()
    seeds = [int(x) for x in a.seeds.split(",")]
    os.makedirs(a.out, exist_ok=True)
    print("| seed | integrator | Δt (s) | fastest mode / stability boundary | events | median K/K0 | time above 2 K0 | max E_rot, strain 0.01–0.10 (J/m) |")
    print("|---|---|---|---|---|---|---|---|")
    for seed in seeds:
        for integrator, dt in CONFIGS:
            m = metrics(run(a.exe, a.out, seed, integrator, dt))
            print(f"| {seed} | {integrator} | {dt} | {m['fraction']:.2f} | {m['events']} | {m['median']:.3f} | "
                  f"{m['above']:.3f} | {m['rot']:.2e} |", flush=True)


if __name__ == "__main__":
    main()
