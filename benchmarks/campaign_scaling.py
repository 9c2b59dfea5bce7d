#!/usr/bin/python3
"""Runs per hour of gouge-campaign: the local pool on 1 and on N processes, and N MPI ranks.

    benchmarks/campaign_scaling.py GOUGE_CAMPAIGN [--jobs N] [--seeds S] [--mpirun PATH] [--work DIR]

The campaign is the miniature one of `gouge-campaign --print-example` with S seeds (2 S runs of
an 8x8 sample to strain 0.5). Each executor starts from an empty directory. Prints one line per
executor (wall seconds, runs per hour, ratio to one process) and checks that every executor's
catalogue is byte-identical to the one-process pool's. Run it on an otherwise idle machine.
"""
import argparse
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

ap = argparse.ArgumentParser()
ap.add_argument("exe")
ap.add_argument("--jobs", type=int, default=os.cpu_count())
ap.add_argument("--seeds", type=int, default=4)
ap.add_argument("--mpirun", default=shutil.which("mpirun") or "")
ap.add_argument("--work", default="/tmp/gouge_campaign_scaling")
a = ap.parse_args()
work = Path(a.work)
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
text = subprocess.run([a.exe, "--print-example"], capture_output=True, text=True, check=True).stdout
seeds = ", ".join(str(s) for s in range(1, a.seeds + 1))
campaign = work / "scaling.toml"
campaign.write_text(text.replace("values = [1, 2]", f"values = [{seeds}]"))
runs = 2 * a.seeds
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
executors = [("pool, 1 process", [a.exe, campaign, "--jobs", "1"]),
             (f"pool, {a.jobs} processes", [a.exe, campaign, "--jobs", str(a.jobs)])]
if a.mpirun:
    executors.append((f"mpirun -np {a.jobs}", [a.mpirun, "--oversubscribe", "-np", str(a.jobs), a.exe, campaign]))
reference, base = None, None
print(f"{runs} runs ({campaign}), {os.cpu_count()} cores")
for name, cmd in executors:
    out = work / name.replace(" ", "_").replace(",", "")
    t = time.perf_counter()
    subprocess.run([*map(str, cmd), "--out", str(out), "--progress-every", "0"], check=True, capture_output=True, env=env)
    seconds = time.perf_counter() - t
    catalogue = (out / "catalogue.csv").read_bytes()
    reference = reference or catalogue
    base = base or seconds
    same = "identical" if catalogue == reference else "DIFFERENT"
    print(f"{name:>22}: {seconds:7.1f} s, {3600 * runs / seconds:7.0f} runs/h, x{base / seconds:.2f}; catalogue {same}")
    if catalogue != reference:
        sys.exit(1)
