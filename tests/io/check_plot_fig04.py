"""scripts/plot_fig04.py renders the synthetic run of gouge_io_fixture and rejects bad input with
a message naming the file. Usage: check_plot_fig04.py FIXTURE PLOT_SCRIPT OUTDIR"""
import shutil
import subprocess
import sys
from pathlib import Path

fixture, script, out = sys.argv[1], sys.argv[2], Path(sys.argv[3])
subprocess.run([fixture, str(out)], check=True)
run = out / "run"


def plot(directory):
    return subprocess.run(["/usr/bin/python3", script, str(directory)], capture_output=True, text=True)


ok = plot(run)
if ok.returncode != 0:
    sys.exit(f"plot failed: {ok.stderr}")
for name in ("fig04_kinetic_energy.png", "fig04_friction_ratio.png"):
    png = run / name
    if str(png) not in ok.stdout.split("\n"):
        sys.exit(f"{png} not printed: {ok.stdout!r}")
    data = png.read_bytes()
    if not data.startswith(b"\x89PNG\r\n\x1a\n") or len(data) < 10_000:
        sys.exit(f"{png}: not a plausible PNG ({len(data)} bytes)")


def expect_error(directory, *fragments):
    r = plot(directory)
    if r.returncode == 0:
        sys.exit(f"{directory}: accepted, expected an error with {fragments}")
    for f in fragments:
        if f not in r.stderr:
            sys.exit(f"{directory}: message {r.stderr!r} lacks {f!r}")
    if "Traceback" in r.stderr:
        sys.exit(f"{directory}: a traceback instead of a message: {r.stderr}")


expect_error(out / "nowhere", "nowhere/timeseries.csv: no such file")
bad = out / "bad"
bad.mkdir(exist_ok=True)
lines = (run / "timeseries.csv").read_text().splitlines()
(bad / "timeseries.csv").write_text("\n".join(lines[:5] + [lines[5].replace(",", ",x", 1)] + lines[6:]) + "\n")
expect_error(bad, "bad/timeseries.csv:6: column", "is not a number")
(bad / "timeseries.csv").write_text("\n".join(lines[:4] + [lines[4] + ",1"]) + "\n")
n = len(lines[0].split(","))
expect_error(bad, f"bad/timeseries.csv:5: {n + 1} fields, the header has {n}")
(bad / "timeseries.csv").write_text(lines[0].replace("k0", "kzero") + "\n" + "\n".join(lines[1:]) + "\n")
expect_error(bad, "missing column(s) k0")
shutil.copy(run / "timeseries.csv", bad / "timeseries.csv")
(bad / "events.csv").write_text("start_time,end_time\n1,2\n")
expect_error(bad, "bad/events.csv: missing column(s) start_strain, end_strain")
print("plot_fig04.py: renders the synthetic run and rejects bad input: OK")
