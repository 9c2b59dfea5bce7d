#!/usr/bin/python3
"""End-to-end check of gouge-campaign on its miniature campaign (--print-example).

    check_campaign.py GOUGE_CAMPAIGN WORKDIR [MPIRUN] [--report SCRIPTS_REPORT BUILD_DIR] [--strain G]

- the local pool on two processes makes the four runs and the merged tables;
- a second call has nothing to do and leaves the tables as they were;
- a campaign stopped by SIGTERM in the middle of a run continues from the checkpoints and gives
  byte-identical tables;
- raising the strain extends the finished runs, keeping the events they had;
- under `mpirun -np 2` (when MPIRUN is given) the catalogue is byte-identical to the pool's;
- bad campaign files are refused with the file, line and key, and nothing is written;
- with --report, scripts/report makes every figure and the report from the pool's campaign.
--strain G runs the example to G instead of 0.5 (the sanitizer build, 40 times slower, uses 0.1;
then a run may have no event, and only the total is checked).
Exits non-zero on the first failed check.
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

args = sys.argv[1:]
report = build = ""
strain = 0.5
if "--strain" in args:
    i = args.index("--strain")
    strain = float(args[i + 1])
    del args[i : i + 2]
if "--report" in args:
    i = args.index("--report")
    report, build = args[i + 1], args[i + 2]
    del args[i : i + 3]
exe, work = args[0], Path(args[1])
mpirun = args[2] if len(args) > 2 else ""
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)


def check(ok, what):
    if not ok:
        print(f"FAILED: {what}", file=sys.stderr)
        sys.exit(1)
    print(f"ok: {what}")


def run(*args, env=None, expect=0):
    r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, env=env)
    if r.returncode != expect:
        print(r.stdout, r.stderr, file=sys.stderr)
    check(r.returncode == expect, f"gouge-campaign {' '.join(map(str, args))} exits {expect} (got {r.returncode})")
    return r


def rows(path):
    with open(path) as f:
        return [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]


example = run("--print-example").stdout
check("strain = 0.5 " in example, "the example's strain is 0.5")
example = example.replace("strain = 0.5 ", f"strain = {strain} ")
mini = work / "mini.toml"
mini.write_text(example)

# the local pool
a = work / "a"
out = run(mini, "--out", a, "--jobs", 2, "--progress-every", 0).stdout
check("4 of 4 runs to make" in out, "the pool starts the four runs")
runs = rows(a / "runs.csv")
check(len(runs) == 4 and all(r["status"] == "done" for r in runs), "runs.csv lists four finished runs")
events = sum(int(r["n_events"]) for r in runs)
catalogue = rows(a / "catalogue.csv")
check((strain < 0.5 or all(int(r["n_events"]) > 0 for r in runs)) and len(catalogue) == events, f"the catalogue holds every run's events ({events})")
for r in runs:
    own = rows(a / "runs" / r["run"] / "events.csv")
    mine = [c for c in catalogue if c["run"] == r["run"]]
    check(len(own) == len(mine) and all(o["start_time"] == m["start_time"] for o, m in zip(own, mine)),
          f"the catalogue rows of {r['run']} are its events.csv")
    check(all(m["sample.seed"] == r["sample.seed"] for m in mine), f"the catalogue carries {r['run']}'s keys")
intervals = rows(a / "intervals.csv")
check(len(intervals) > 100 and {r["avalanche_starts"] for r in intervals} <= {"0", "1"}, "intervals.csv has the intervals")
check((a / "campaign.toml").read_text() == example, "DIR/campaign.toml is the campaign as run")
tables = {n: (a / n).read_bytes() for n in ("catalogue.csv", "intervals.csv")}

# nothing left to do
out = run(mini, "--out", a).stdout
check("0 of 4 runs to make" in out, "a finished campaign has nothing to do")
check(all((a / n).read_bytes() == b for n, b in tables.items()), "and its tables stay the same")
listing = run(mini, "--out", a, "--list").stdout
check(listing.count(" done ") == 4, "--list shows the four runs done")

# stopped in the middle of a run, then continued
b = work / "b"
p = subprocess.Popen([exe, mini, "--out", b, "--jobs", "1", "--progress-every", "0"], stdout=subprocess.PIPE,
                     stderr=subprocess.PIPE, text=True)
first = b / "runs" / "lambda=1.0_orientation=H_seed=1" / "summary.json"
deadline = time.time() + 120
while not first.exists() and time.time() < deadline and p.poll() is None:
    time.sleep(0.05)
p.send_signal(signal.SIGTERM)
stdout, stderr = p.communicate()
check(p.returncode == 130, f"SIGTERM stops the campaign with status 130 (got {p.returncode}: {stderr})")
check("continue from their checkpoints" in stdout, "and says the runs continue next time")
sessions = b / "runs" / "lambda=1.0_orientation=H_seed=1" / "sessions.csv"
stopped = rows(sessions) if sessions.exists() else []
check(len(stopped) == 1 and float(stopped[0]["cpu_seconds"]) > 0,
      f"the stopped worker's session is recorded with its CPU time ({stopped})")
run(mini, "--out", b, "--progress-every", 0, "--threads", 2)
check(all((b / n).read_bytes() == v for n, v in tables.items()),
      "the campaign continued on 2 threads a run has byte-identical tables")
check(len(rows(sessions)) == 2, "and the continuation adds its own session")

# extended to a larger strain
c = work / "c"
shutil.copytree(a, c)
longer = work / "longer.toml"
longer.write_text(example.replace(f"strain = {strain} ", f"strain = {1.2 * strain} "))
run(longer, "--out", c, "--progress-every", 0)
runs_c = rows(c / "runs.csv")
check(all(r["status"] == "done" and abs(float(r["strain"]) - 1.2 * strain) < 1e-9 for r in runs_c), "the runs are extended by a fifth")
old = [l for l in (a / "catalogue.csv").read_text().splitlines()]
new = (c / "catalogue.csv").read_text().splitlines()
for r in runs:
    o = [l for l in old if l.startswith(r["run"] + ",")]
    n = [l for l in new if l.startswith(r["run"] + ",")]
    check(n[: len(o)] == o, f"{r['run']} keeps its events when extended")

# MPI ranks
if mpirun:
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
    # OpenMPI's components leak at MPI_Finalize (frames in libmpi and in components it has
    # unloaded, which no LeakSanitizer suppression can name): no leak check under mpirun; the same
    # code's leaks are checked in the pool runs above
    if "ASAN_OPTIONS" in env:
        env["ASAN_OPTIONS"] = env["ASAN_OPTIONS"].replace("detect_leaks=1", "detect_leaks=0")
    d = work / "d"
    r = subprocess.run([mpirun, "--oversubscribe", "-np", "2", exe, mini, "--out", d], capture_output=True, text=True, env=env)
    if r.returncode != 0:
        print(r.stdout, r.stderr, file=sys.stderr)
    check(r.returncode == 0, "mpirun -np 2 gouge-campaign exits 0")
    check("rank 1 of 2" in r.stdout, "the runs are shared over two ranks")
    check(all((d / n).read_bytes() == v for n, v in tables.items()), "the MPI catalogue and intervals are byte-identical")

# bad input: message with file, line and key; nothing written
bad = work / "bad.toml"
bad.write_text(example.replace(f"strain = {strain} ", f"strain = {strain}\nspeed = 3 "))
e = work / "e"
r = run(bad, "--out", e, expect=2)
line = example[: example.index(f"strain = {strain} ")].count("\n") + 2
check(f"{bad}:{line}: campaign.speed: unknown key" in r.stderr, f"an unknown key is named with its line ({r.stderr.strip()})")
bad.write_text(example.replace('values = [1, 2]', 'values = [1, -2]'))
r = run(bad, "--out", e, expect=2)
check("sample.seed" in r.stderr, f"a value the schema refuses is named ({r.stderr.strip()})")
check(not e.exists(), "nothing is written for a bad campaign")
r = run(mini, "--out", a, "--only", "nine", expect=2)
check("--only nine: no run of that id" in r.stderr, "--only names a run that does not exist")
# the figures and the report from the campaign
if report:
    docs = work / "docs"
    r = subprocess.run(["/usr/bin/python3", report, "--results", a, "--out", docs, "--build-dir", build, "--bootstrap", "50"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout, r.stderr, file=sys.stderr)
    check(r.returncode == 0, "scripts/report makes the report from the miniature campaign")
    md = (docs / "reproduction.md").read_text()
    for section in ("Fig. 2", "Fig. 4", "Fig. 5", "Fig. 6a", "Fig. 6b", "Fig. 7a", "Fig. 8", "Fig. 9", "Fig. 10", "Fig. 11", "Fig. 12"):
        check(f"## {section}" in md, f"the report has a section {section}")
    pngs = [l.split("](")[1].rstrip(")") for l in md.splitlines() if l.startswith("![")]
    check(len(pngs) >= 10 and all((docs / p).stat().st_size > 0 for p in pngs), f"every figure of the report exists ({len(pngs)})")
print("all checks passed")
