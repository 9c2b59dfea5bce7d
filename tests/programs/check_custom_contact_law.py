#!/usr/bin/env python3
"""End-to-end check of examples/custom_contact_law, a user's program built on gouge::experiment.

    check_custom_contact_law.py EXE WORKDIR

Runs EXE (built in the tree or out of it against the installed package) on an 8x8 sample and
checks that it takes gouge-shear's command line and writes its outputs with the law's own [law]
table: --help lists law.cohesion; an out-of-range --set law.cohesion=-1 is refused (non-zero exit,
nothing written); a short run writes timeseries.csv, events.csv, summary.json and a config.toml
with [law] cohesion; --resume continues it; and cohesion changes the physics (law.cohesion=0 gives
another stored energy). Exits non-zero with a message on the first failure. Takes a few seconds.
"""
import csv
import json
import pathlib
import shutil
import subprocess
import sys

SMALL = ["--set", "sample.nx=8", "--set", "sample.ny=8"]


def fail(message):
    print(f"check_custom_contact_law: {message}", file=sys.stderr)
    sys.exit(1)


def run(exe, *args, refused=False):
    p = subprocess.run([str(exe), *args], capture_output=True, text=True)
    if (p.returncode != 0) != refused:
        fail(f"{' '.join(args)}: exit {p.returncode} (expected {'non-zero' if refused else '0'})\n"
             f"stdout: {p.stdout}\nstderr: {p.stderr}")
    return p


def last_row(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail(f"{path}: no rows")
    return rows[-1], len(rows)


def main():
    if len(sys.argv) != 3:
        fail("usage: check_custom_contact_law.py EXE WORKDIR")
    exe, work = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)

    help_text = run(exe, "--help").stdout
    if "law.cohesion" not in help_text:
        fail("--help does not list law.cohesion")

    refused = work / "refused"
    p = run(exe, *SMALL, "--set", "law.cohesion=-1", "--steps", "10", "--out", str(refused), refused=True)
    if "law.cohesion" not in p.stderr:
        fail(f"the refusal of law.cohesion=-1 does not name the key: {p.stderr!r}")
    if refused.exists():
        fail("a refused configuration wrote its output directory")

    out = work / "run"
    run(exe, *SMALL, "--steps", "2000", "--out", str(out), "--force")
    for name in ("timeseries.csv", "events.csv", "summary.json", "config.toml", "checkpoint.bin"):
        if not (out / name).is_file():
            fail(f"{out / name} was not written")
    config = (out / "config.toml").read_text()
    if "[law]" not in config or "cohesion" not in config.split("[law]", 1)[1]:
        fail("config.toml has no [law] table with cohesion")
    summary = json.loads((out / "summary.json").read_text())
    if summary["steps"] != 2000 or summary.get("cohesion") != 1.0:
        fail(f"summary.json: steps {summary['steps']}, cohesion {summary.get('cohesion')} (expected 2000, 1.0)")
    row, n_rows = last_row(out / "timeseries.csv")
    stored = float(row["stored_energy"])

    run(exe, "--resume", str(out), "--steps", "3000")
    summary = json.loads((out / "summary.json").read_text())
    resumed_row, resumed_rows = last_row(out / "timeseries.csv")
    if summary["steps"] != 3000 or int(resumed_row["step"]) != 3000 or resumed_rows <= n_rows:
        fail(f"--resume did not continue to step 3000 (summary {summary['steps']}, last row {resumed_row['step']})")

    plain = work / "no_cohesion"
    run(exe, *SMALL, "--set", "law.cohesion=0", "--steps", "2000", "--out", str(plain))
    plain_row, _ = last_row(plain / "timeseries.csv")
    plain_stored = float(plain_row["stored_energy"])
    if not stored > 2 * plain_stored:
        fail(f"cohesion does not change the physics: stored energy {stored} J/m with c = 1 N/m^2, "
             f"{plain_stored} J/m with c = 0")
    print(f"check_custom_contact_law: passed (stored energy at step 2000: {stored:.4g} J/m with cohesion, "
          f"{plain_stored:.4g} J/m without)")


if __name__ == "__main__":
    main()
