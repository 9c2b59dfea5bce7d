#!/usr/bin/python3
"""Checks one figure command (scripts/figure N) on the short run of the test fixture: it exits 0,
writes its CSV files with the numbers that the run's own files imply, and a PNG; `bad` checks that
bad input stops a program with a message naming the file and the column, and writes nothing.

usage: /usr/bin/python3 check_figures.py N|bad SCRIPTS_FIGURE BUILD_DIR RUN_DIR WORK_DIR
"""
import csv
import json
import math
import re
import shutil
import subprocess
import sys
from pathlib import Path


def fail(message):
    print(f"check_figures: {message}", file=sys.stderr)
    sys.exit(1)


def expect(condition, message):
    if not condition:
        fail(message)


def read(path):
    """Rows of a CSV file with a '# units' line, as dicts (numbers as floats, empty cells NaN)."""
    with open(path, newline="", encoding="utf-8") as f:
        lines = [r for r in csv.reader(f)]
    expect(len(lines) >= 2 and lines[1] and lines[1][0].startswith("#"), f"{path}: no '# units' line")
    names = lines[0]
    rows = []
    for r in lines[2:]:
        expect(len(r) == len(names), f"{path}: a row of {len(r)} cells for {len(names)} columns")
        row = {}
        for n, v in zip(names, r):
            try:
                row[n] = float(v) if v != "" else math.nan
            except ValueError:
                row[n] = v
        rows.append(row)
    return rows


def close(a, b, what, rel=1e-9):
    expect(abs(a - b) <= rel * max(abs(a), abs(b), 1e-300), f"{what}: {a} != {b}")


class Check:
    def __init__(self, script, build, run, work):
        self.script, self.build, self.run, self.work = script, build, Path(run), Path(work)
        shutil.rmtree(self.work, ignore_errors=True)
        self.work.mkdir(parents=True)
        self.events = read(self.run / "events.csv")
        self.series = read(self.run / "timeseries.csv")
        self.summary = json.loads((self.run / "summary.json").read_text())
        self.config = (self.run / "config.toml").read_text()

    def key(self, name):
        m = re.search(rf"^{name}\s*=\s*([^\s#]+)", self.config, re.M)
        expect(m, f"config.toml: no key {name}")
        return float(m.group(1))

    def figure(self, number, *args, out="out", status=0):
        """Runs scripts/figure NUMBER ARGS --out WORK/OUT; returns (out dir, stderr)."""
        directory = self.work / out
        env = {"GOUGE_BUILD_DIR": str(self.build), "PATH": "/usr/bin:/bin"}
        r = subprocess.run([self.script, str(number), *map(str, args), "--out", str(directory)],
                           capture_output=True, text=True, env=env)
        expect(r.returncode == status, f"scripts/figure {number} {' '.join(map(str, args))}: exit {r.returncode} "
                                       f"(expected {status})\n{r.stdout}\n{r.stderr}")
        return directory, r.stderr

    def png(self, path):
        expect(path.is_file(), f"{path}: not written")
        data = path.read_bytes()
        expect(data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000, f"{path}: not a PNG with content ({len(data)} B)")

    def copy_run(self, name):
        """A copy of the run's files (not the snapshots) to modify."""
        target = self.work / name
        target.mkdir()
        for f in ("config.toml", "timeseries.csv", "events.csv", "summary.json"):
            shutil.copy(self.run / f, target / f)
        return target


def with_column(path, name, values):
    """Sets column `name` of a CSV file with a units line (replacing it, or appended); values None
    removes it."""
    rows = [l.split(",") for l in path.read_text().splitlines()]
    if name in rows[0]:
        k = rows[0].index(name)
        rows = [r[:k] + r[k + 1:] for r in rows]
    if values is not None:
        rows = [rows[0] + [name], rows[1] + ["-"]] + [r + [str(v)] for r, v in zip(rows[2:], values)]
    path.write_text("\n".join(",".join(r) for r in rows) + "\n")


def fig5(c):
    kept = sorted(int(m.group(1)) for p in (c.run / "snapshots").glob("before_event_*_particles.vtp")
                  if (m := re.match(r"before_event_(\d+)_particles", p.name)))
    expect(len(kept) >= 2, f"{c.run}: the fixture run kept {len(kept)} pre-event snapshots, the test needs 2")
    out, _ = c.figure(5, c.run)
    c.png(out / "fig05_avalanche.png")
    event = read(out / "fig05_event.csv")
    expect(len(event) == 1, "fig05_event.csv: one row")
    e = event[0]
    largest = max(kept, key=lambda k: c.events[k]["released_energy"])
    expect(int(e["event"]) == largest, f"fig05: event {e['event']}, the largest kept is {largest}")
    close(e["released_energy"], c.events[largest]["released_energy"], "fig05 released_energy")
    expect(e["snapshot_time"] <= e["start_time"], "fig05: the snapshot is not before the event")
    particles = read(out / "fig05_particles.csv")
    expect(len(particles) == c.summary["n_particles"],
           f"fig05_particles.csv: {len(particles)} rows, summary.json n_particles = {c.summary['n_particles']}")
    expect(sum(1 for p in particles if p["kind"] != 0) == c.summary["n_wall"], "fig05: wall particles")
    vertices = read(out / "fig05_vertices.csv")
    expect(len(vertices) == sum(int(p["vertices"]) for p in particles), "fig05: vertex count")
    contacts = read(out / "fig05_contacts.csv")
    header = (c.run / "snapshots" / f"before_event_{largest:06}_contacts.vtp").read_bytes()[:2000].decode("latin-1")
    lines = int(re.search(r'NumberOfLines="(\d+)"', header).group(1))
    expect(len(contacts) == lines and lines > 100, f"fig05_contacts.csv: {len(contacts)} rows for {lines} contacts")
    expect(all(0 < k["normal_strain"] < 1 for k in contacts), "fig05: a normal strain outside (0, 1)")
    series = read(out / "fig05_series.csv")
    expect(series and all(abs(r["strain"] - e["start_strain"]) <= 0.02 for r in series), "fig05: series window")
    other = [k for k in kept if k != largest][0]
    out2, _ = c.figure(5, c.run, "--event", other, "--window", 0.01, out="other")
    expect(int(read(out2 / "fig05_event.csv")[0]["event"]) == other, "fig05 --event")


def fig67(c, number):
    runs = [c.run, c.run]
    args = []
    if number == 7:  # --only-steady: a copy with every other event steady, and one without the column
        steady = c.copy_run("steady")
        with_column(steady / "events.csv", "steady", [k % 2 for k in range(len(c.events))])
        plain = c.copy_run("plain")
        with_column(plain / "events.csv", "steady", None)
        runs, args = [steady, plain], ["--only-steady"]
    out, err = c.figure(number, *runs, *args, "--bootstrap", 50)
    stem = f"fig{number:02}"
    c.png(out / f"{stem}_energy_distribution.png")
    h = read(out / f"{stem}_histogram.csv")
    fits = read(out / f"{stem}_fits.csv")
    expect(len(fits) == 2, f"{stem}_fits.csv: {len(fits)} rows for 2 runs")
    energies = [r["released_energy"] for r in c.events if r["released_energy"] > 0]
    expected = [len(energies), len(energies)] if number == 6 else [len(energies[1::2]), len(energies)]
    for run in (0, 1):
        counts = sum(int(r["count"]) for r in h if r["run"] == run)
        expect(counts == expected[run], f"{stem}: run {run} histogram holds {counts} events, expected {expected[run]}")
        f = fits[run]
        close(f["alpha_per_bin"], 1 - f["slope_per_bin"], f"{stem} alpha_per_bin")
        close(f["slope_per_unit_e"], f["slope_per_bin"] - 1, f"{stem} per-unit slope = per-bin slope - 1", 1e-6)
        expect(f["alpha_lower"] < f["alpha_upper"] and f["bootstrap_sets"] == 50, f"{stem}: bootstrap interval")
        expect(f["alpha_mle"] > 1 and f["xmin"] >= min(energies), f"{stem}: MLE")
    labels = {r["label"] for r in h}
    if number == 6:
        expect(labels == {"λ = 1, μ = 0.5 (run 1)", "λ = 1, μ = 0.5 (run 2)"}, f"fig06 labels {labels}")
    else:
        expect("no column 'steady'" in err, "fig07: no warning for the run without a steady column")


def mainshocks(energies, ratio):
    main, count = None, 0
    for e in energies:
        if main is None or e > ratio * main:
            main, count = e, count + 1
    return count


def fig8(c):
    energies = [r["released_energy"] for r in c.events]
    paths = set()
    for ratio, out_name in ((1.0, "ratio1"), (0.1, "default")):
        out, _ = c.figure(8, c.run, "--ratio", ratio, out=out_name)
        c.png(out / "fig08_aftershocks.png")
        fits = read(out / "fig08_fits.csv")
        expect(len(fits) == 1, "fig08_fits.csv: one row")
        f = fits[0]
        n_main = mainshocks(energies, ratio)
        expect(f["n_sequences"] == n_main and f["n_aftershocks"] == len(energies) - n_main,
               f"fig08 (ratio {ratio}): {f['n_sequences']} sequences and {f['n_aftershocks']} aftershocks, expected "
               f"{n_main} and {len(energies) - n_main}")
        h = read(out / "fig08_histogram.csv")
        if h:
            expect(sum(int(r["count"]) for r in h) == f["n_aftershocks"], "fig08: histogram counts")
            expect(math.isfinite(f["p"]), "fig08: histogram without its fit")
        else:
            expect(f["warnings"] != "", "fig08: no histogram and no warning")
        if f["mle_converged"] != 1:
            expect(f["warnings"] != "", "fig08: an MLE not converged without a warning")
        if f["n_aftershocks"] >= 3:
            expect(h and math.isfinite(f["mle_p"]), f"fig08 at ratio {ratio}: {f['n_aftershocks']} aftershocks, no fits")
            paths.add("fits")
        if f["n_aftershocks"] == 0:  # every event a mainshock: no fit, said so, still a figure
            expect(not h and math.isnan(f["mle_converged"]) and "Omori MLE" in f["warnings"],
                   f"fig08 at ratio {ratio}: {f}")
            paths.add("no fit")
    expect(paths == {"fits", "no fit"}, f"fig08: the fixture run exercised only {paths}")


def fig9(c):
    out, _ = c.figure(9, c.run)
    c.png(out / "fig09_time_series.png")
    s = read(out / "fig09_series.csv")
    expect(len(s) == len(c.series), f"fig09_series.csv: {len(s)} rows, timeseries.csv {len(c.series)}")
    close(s[-1]["stored_energy"], c.series[-1]["stored_energy"], "fig09 stored_energy")
    e = read(out / "fig09_events.csv")
    expect(len(e) == len(c.events), "fig09_events.csv: one row per event")
    expect(all(r["end_strain"] > r["start_strain"] for r in e), "fig09: an event ends before it starts")


def fig1011(c, number):
    out, _ = c.figure(number, c.run)
    c.png(out / f"fig{number}_conditional.png")
    t = read(out / f"fig{number}_conditional.csv")
    f = read(out / f"fig{number}_fits.csv")[0]
    dt = 0.0016 / c.key("shear_rate")
    close(f["dt"], dt, f"fig{number} dt", 1e-6)
    times = [r["time"] for r in c.series]
    intervals = int((times[-1] - times[0]) / dt + 1e-9)
    expect(f["n_intervals"] + f["n_outside"] == intervals - 1,
           f"fig{number}: {f['n_intervals']} + {f['n_outside']} pairs, expected {intervals - 1}")
    expect(sum(int(r["count_x"]) for r in t) == f["n_intervals"], f"fig{number}: count_x")
    expect(sum(int(r["count_xa"]) for r in t) == f["n_avalanches"] > 0, f"fig{number}: count_xa")
    close(f["p_a"], f["n_avalanches"] / f["n_intervals"], f"fig{number} P(A)")
    close(sum(r["p_x_given_a"] for r in t), 1.0, f"fig{number} sum of P(x|A)")
    for r in t:
        if r["count_x"] > 0:
            close(r["p_a_given_x"], r["count_xa"] / r["count_x"], f"fig{number} Bayes = direct")
    expect(f["binning"] == ("log" if number == 10 else "linear"), f"fig{number}: binning {f['binning']}")
    if number == 11:
        expect(math.isfinite(f["normal_mean"]) and 0 < f["normal_mean"] < 2, "fig11: normal fit")


def fig12(c):
    # gouge-shear's own stiffness column is used as it is
    out0, _ = c.figure(12, c.run, out="native")
    native = read(out0 / "fig12_events.csv")
    expect(read(out0 / "fig12_fits.csv")[0]["stiffness_source"] == "events.csv", "fig12: native source")
    expect([r["stiffness"] for r in native] == [e["stiffness"] for e in c.events], "fig12: native stiffness")
    # without it, the stiffness comes from timeseries.csv
    bare = c.copy_run("bare")
    with_column(bare / "events.csv", "stiffness", None)
    out, _ = c.figure(12, bare)
    c.png(out / "fig12_stiffness.png")
    rows = read(out / "fig12_events.csv")
    f = read(out / "fig12_fits.csv")[0]
    expect(f["stiffness_source"].startswith("timeseries.csv"), "fig12: stiffness source")
    expect(len(rows) == len(c.events) == f["n_used"], f"fig12: {len(rows)} events with a stiffness")
    # An independent computation of the first event's stiffness: (tau(t) - tau(t - dgamma/rate)) / dgamma.
    t = [r["time"] for r in c.series]
    rate = c.key("shear_rate")

    def at(column, x):
        for k in range(1, len(t)):
            if t[k] >= x:
                w = (x - t[k - 1]) / (t[k] - t[k - 1])
                return c.series[k - 1][column] + w * (c.series[k][column] - c.series[k - 1][column])
        fail("time outside the series")

    e0 = c.events[0]["start_time"]
    t0 = e0 - 0.0016 / rate
    k = (at("shear_stress", e0) - at("shear_stress", t0)) / (at("strain", e0) - at("strain", t0))
    close(rows[0]["stiffness"], k, "fig12 stiffness of event 0", 1e-6)
    close(rows[0]["sliding_fraction_before"], c.events[0]["sliding_fraction_before"], "fig12 n_s")
    # A stiffness column in events.csv is used as it is.
    copy = c.copy_run("column")
    with_column(copy / "events.csv", "stiffness", [10.0 * (i + 1) for i in range(len(c.events))])
    out2, _ = c.figure(12, copy, out="column")
    rows2 = read(out2 / "fig12_events.csv")
    expect([r["stiffness"] for r in rows2] == [10.0 * (i + 1) for i in range(len(c.events))], "fig12 column")
    expect(read(out2 / "fig12_fits.csv")[0]["stiffness_source"] == "events.csv", "fig12: column source")


def bad(c):
    broken = c.copy_run("broken")
    lines = (broken / "timeseries.csv").read_text().splitlines()
    cut = [",".join(l.split(",")[:6]) for l in lines]  # time .. normal_force: no stored_energy, sliding_fraction
    (broken / "timeseries.csv").write_text("\n".join(cut) + "\n")
    out, err = c.figure(9, broken, out="broken_out", status=1)
    expect("timeseries.csv" in err and "sliding_fraction" in err, f"fig09 on a broken run: {err}")
    expect(not out.exists(), f"{out}: written although the program failed")
    out, err = c.figure(5, broken, out="broken_out", status=1)
    expect("snapshots" in err and "output.snapshots_before_events" in err, f"fig05 without snapshots: {err}")
    out, err = c.figure(6, c.work / "missing", out="broken_out", status=1)
    expect("missing" in err and "not a run directory" in err, f"fig06 on a missing directory: {err}")
    out, err = c.figure(12, broken, "--dgamma", "-1", out="broken_out", status=2)
    out, err = c.figure(13, c.run, out="broken_out", status=2)
    expect(not out.exists(), f"{out}: written although every program failed")


def main():
    if len(sys.argv) != 6:
        fail(__doc__)
    which, script, build, run, work = sys.argv[1:]
    c = Check(script, build, run, work)
    expect(len(c.events) >= 5, f"{run}: the fixture run has {len(c.events)} events; the checks need 5")
    checks = {"5": lambda: fig5(c), "6": lambda: fig67(c, 6), "7": lambda: fig67(c, 7), "8": lambda: fig8(c),
              "9": lambda: fig9(c), "10": lambda: fig1011(c, 10), "11": lambda: fig1011(c, 11),
              "12": lambda: fig12(c), "bad": lambda: bad(c)}
    if which not in checks:
        fail(f"no check '{which}'")
    checks[which]()
    print(f"check_figures {which}: ok")


if __name__ == "__main__":
    main()
