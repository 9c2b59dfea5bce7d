#!/usr/bin/python3
"""Why the frictionless packing (μ = 0) heats at the default damping, and what makes it quiet.

Runs `gouge-shear` (the default 16×16 experiment, snapshots and checkpoints off unless a case needs
them) for the cases of docs/calibration.md, "Frictionless packings (μ = 0)", skipping runs already
complete (or already failed, for the ladder) in OUT, and prints the Markdown tables of that section:

1. the sheared runs (μ = 0.5 for reference; μ = 0 at several Δt, integrators, shear rates and
   dampings; μ = 0.001–0.05): over the second half of each run's strain, the median of K/K0 and
   of K, the share of K that is rotation, the sliding fraction, F_s/F_n, F_n, the wall's input
   power P_in = F_s γ̇ h, the net dissipation D = P_in − Δ(K + E_s)/Δt and D/K; K over the strain
   0.075–0.15 that every run covers, with the exponent p of K ∝ γ̇^p between the shear rates; the
   events and the first 0.005 of strain whose median K exceeds 10 K0;
2. where the kinetic energy of the μ = 0 run sits (its ASCII snapshots every 40,000 steps);
3. the undamped balance (μ = 0, ν_n = ν_t = 0): the excess energy
   W_x = K + E_s − (K + E_s)(0) − ∫ P_in dt (zero for a conservative law; E_s undercounts the work
   stored in a vertex contact, so W_x > 0 proves that energy was created) for Δt = 0.005, 0.0025,
   0.00125 s (Verlet) and Gear at 0.0025 s;
4. the same balance with the normal dashpot on, ε_n from 1 to 0.5, to strain 0.03;
5. whether ε_t/ε_n changes anything at μ = 0 (the time series compared row by row).

    /usr/bin/python3 scripts/frictionless_study.py --exe build/release/examples/gouge-shear/gouge-shear \
        --out build/frictionless

All cases together take about 20 CPU minutes (the paper's shear rate alone about 4); --cases
NAME,NAME runs and prints a subset (the ladder's names are ladder_eps1.0 ... ladder_eps0.5).
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import xml.etree.ElementTree as ET

GAP = 15.04  # m: the gap h of the default 16×16 sample (centre lines of the wall layers), docs/model.md
MU0 = ["material.friction=0"]
OFF = ["output.snapshot_every=0", "output.snapshots_before_events=0", "output.checkpoint_every=0"]

# the μ = 0 reference run also writes ASCII snapshots, for where the kinetic energy sits
SNAPSHOTS = ["output.snapshot_every=40000", "output.vtk_encoding=ascii"]
# name, --set overrides, strain, steps between time-series rows at Δt = 0.005 s (scaled with Δt)
SHEAR = [
    ("mu0.5", [], 0.3, 100),
    ("mu0", MU0 + SNAPSHOTS, 0.3, 100),
    ("mu0_dt0.0025", MU0 + ["run.dt=0.0025"], 0.3, 100),
    ("mu0_gear5_dt0.0025", MU0 + ["run.integrator=gear5", "run.dt=0.0025"], 0.3, 100),
    ("mu0_rate1.25e-3", MU0 + ["run.shear_rate=1.25e-3"], 0.3, 10),
    ("mu0_rate1.25e-5", MU0 + ["run.shear_rate=1.25e-5"], 0.15, 1000),
    ("mu0_eps0.9", MU0 + ["material.restitution_n=0.9"], 0.3, 100),
    ("mu0_eps0.3", MU0 + ["material.restitution_n=0.3"], 0.3, 100),
    ("mu0_eps0.1", MU0 + ["material.restitution_n=0.1"], 0.3, 100),
    ("mu0_nu20_dt0.0025", MU0 + ["material.damping=rate", "material.damping_n=20", "run.dt=0.0025"], 0.3, 100),
    ("mu0.01", ["material.friction=0.01"], 0.3, 100),
    ("mu0.05", ["material.friction=0.05"], 0.3, 100),
    ("mu0.001", ["material.friction=0.001"], 0.3, 100),
    ("mu0.01_nut0", ["material.friction=0.01", "material.restitution_t_over_n=2"], 0.3, 100),  # ε_t = 1: ν_t = 0
    ("mu0_seed2", MU0 + ["sample.seed=2"], 0.3, 100),
    ("mu0.01_seed2", ["material.friction=0.01", "sample.seed=2"], 0.3, 100),
]
# the undamped balance: strain 0.008 (t = 64 s), one row every 10 steps at Δt = 0.005 s
BALANCE = [
    ("undamped_verlet_dt0.005", []),
    ("undamped_verlet_dt0.0025", ["run.dt=0.0025"]),
    ("undamped_verlet_dt0.00125", ["run.dt=0.00125"]),
    ("undamped_gear5_dt0.0025", ["run.integrator=gear5", "run.dt=0.0025"]),
]
BALANCE_TIMES = [8, 16, 32, 48, 64]
# the same balance with the normal dashpot on (μ = 0, ε_n from 1 down to the default 0.5), strain 0.03
LADDER = [1.0, 0.99, 0.95, 0.9, 0.7, 0.5]
# ε_t/ε_n at μ = 0: derived (the default) against 1.0 and 0.5, strain 0.05
TANGENTIAL = [("mu0_short", []), ("mu0_short_epst1.0", ["material.restitution_t_over_n=1.0"]),
              ("mu0_short_epst0.5", ["material.restitution_t_over_n=0.5"])]


def table(path):
    with open(path) as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return {name: [float(r[i]) for r in rows[1:]] for i, name in enumerate(rows[0])}


def dt_of(sets):
    for s in sets:
        if s.startswith("run.dt="):
            return float(s.split("=")[1])
    return 0.005


def failed(d):
    """The step at which the run in d failed (a SimulationError, exit status 3), or None."""
    path = os.path.join(d, "failure.txt")
    return open(path).read().strip() if os.path.exists(path) else None


def run(exe, out, name, sets, strain, every, may_fail=False):
    d = os.path.join(out, name)
    summary = os.path.join(d, "summary.json")
    if (os.path.exists(summary) and json.load(open(summary)).get("completed")) or (may_fail and failed(d)):
        return d
    every = max(1, round(every * 0.005 / dt_of(sets)))  # the same time between rows at every Δt
    args = [exe]
    for s in OFF + [f"output.timeseries_every={every}"] + sets:  # the case's own keys win
        args += ["--set", s]
    args += ["--strain", str(strain), "--out", d, "--force"]
    print(f"frictionless_study: running {name}", file=sys.stderr, flush=True)
    r = subprocess.run(["nice"] + args, capture_output=True, text=True)
    if r.returncode == 3 and may_fail:  # the simulation failed: keep its message
        with open(os.path.join(d, "failure.txt"), "w") as f:
            f.write(r.stderr.splitlines()[0].split(": ", 1)[1] + "\n")
        return d
    if r.returncode != 0:
        sys.exit(f"frictionless_study: {' '.join(args)} failed: {r.stderr}")
    return d


def balance(ts, rate):
    """Input work ∫ F_s γ̇ h dt (trapezoid over the rows) and the excess K + E_s − E(0) − W_in."""
    t, fs = ts["time"], ts["shear_force"]
    w = [0.0]
    for j in range(1, len(t)):
        w.append(w[-1] + 0.5 * (fs[j] + fs[j - 1]) * rate * GAP * (t[j] - t[j - 1]))
    e = [k + s for k, s in zip(ts["kinetic_energy"], ts["stored_energy"])]
    return w, [e[j] - e[0] - w[j] for j in range(len(t))]


def window(ts, lo, hi):
    """Row indices with lo ≤ strain ≤ hi."""
    return [j for j, g in enumerate(ts["strain"]) if lo <= g <= hi + 1e-12]


def shear_metrics(d):
    """Over the second half of the run's strain: K statistics, the energy balance and the forces;
    also K over the strain 0.075–0.15 that every run covers (for the shear rates), and F_s/F_n
    over 0.01–0.05 (before the μ = 0 packing heats)."""
    s = json.load(open(os.path.join(d, "summary.json")))
    ts = table(os.path.join(d, "timeseries.csv"))
    rate = s["parameters"]["run"]["shear_rate"]
    k0 = s["k0"]
    end = ts["strain"][-1]
    idx = window(ts, 0.5 * end, end)
    a, b = idx[0], idx[-1]
    k = [ts["kinetic_energy"][j] for j in idx]
    rot = [ts["rotational_energy"][j] / ts["kinetic_energy"][j] for j in idx if ts["kinetic_energy"][j] > 0]
    w, _ = balance(ts, rate)
    span = ts["time"][b] - ts["time"][a]
    p_in = (w[b] - w[a]) / span
    e = [ts["kinetic_energy"][j] + ts["stored_energy"][j] for j in (a, b)]
    dissipation = p_in - (e[1] - e[0]) / span
    common = [ts["kinetic_energy"][j] for j in window(ts, 0.075, 0.15)]
    onset, fn_onset, g = None, None, s["transient_strain"]
    while g + 0.005 <= end and onset is None:  # the first 0.005 of strain whose median K exceeds 10 K0
        w5 = window(ts, g, g + 0.005)
        if statistics.median(ts["kinetic_energy"][j] for j in w5) > 10 * k0:
            onset, fn_onset = g, statistics.median(ts["normal_force"][j] for j in w5)
        g += 0.0025
    return {"window": f"{0.5 * end:.3g}–{end:.3g}", "k0": k0, "kk0": statistics.median(k) / k0,
            "k": statistics.median(k), "kmax": max(k), "rot": statistics.median(rot), "p_in": p_in,
            "d": dissipation, "dk": dissipation / statistics.mean(k),
            "k_common": statistics.median(common), "kk0_common": statistics.median(common) / k0,
            "onset": "none" if onset is None else f"{onset:.4g} ({fn_onset:.3g} N/m)",
            "ns": statistics.median(ts["sliding_fraction"][j] for j in idx),
            "ratio": statistics.median(ts["friction_ratio"][j] for j in idx),
            "ratio_early": statistics.median(ts["friction_ratio"][j] for j in window(ts, 0.01, 0.05)),
            "fn": statistics.median(ts["normal_force"][j] for j in idx), "events": s["n_events"],
            "nu_n": s["nu_n"], "nu_t": s["nu_t"], "rate": rate, "mu": s["parameters"]["material"]["friction"],
            "dt": s["parameters"]["run"]["dt"], "integrator": s["parameters"]["run"]["integrator"]}


def read_particles(path):
    """Bulk particles of an ASCII .vtp snapshot: mass, moment of inertia, centroid y, v, ω, and the
    wall lines' heights."""
    root = ET.parse(path).getroot()
    piece = root.find("PolyData/Piece")
    arrays = {a.get("Name"): [float(x) for x in a.text.split()] for a in piece.find("CellData")}
    pts = [float(x) for x in piece.find("Points/DataArray").text.split()]
    polys = {a.get("Name"): [int(x) for x in a.text.split()] for a in piece.find("Polys")}
    rho = 10.0  # kg/m², the default density
    out, walls = [], {1: [], 2: []}
    start = 0
    for k, end in enumerate(polys["offsets"]):
        ids = polys["connectivity"][start:end]
        start = end
        xs = [pts[3 * q] for q in ids]
        ys = [pts[3 * q + 1] for q in ids]
        a = cx = cy = jxx = 0.0
        for q in range(len(ids)):
            x0, y0, x1, y1 = xs[q], ys[q], xs[(q + 1) % len(ids)], ys[(q + 1) % len(ids)]
            c = x0 * y1 - x1 * y0
            a += c / 2
            cx += (x0 + x1) * c / 6
            cy += (y0 + y1) * c / 6
            jxx += (x0 * x0 + x0 * x1 + x1 * x1 + y0 * y0 + y0 * y1 + y1 * y1) * c / 12
        cx, cy = cx / a, cy / a
        kind = int(arrays["kind"][k])
        if kind != 0:
            walls[kind].append(cy)
            continue
        out.append({"m": rho * a, "I": rho * (jxx - a * (cx * cx + cy * cy)), "y": cy,
                    "vx": arrays["velocity"][3 * k], "vy": arrays["velocity"][3 * k + 1],
                    "w": arrays["angular_velocity"][k]})
    return out, statistics.mean(walls[1]), statistics.mean(walls[2])


def snapshot_metrics(path, rows=14):
    """K of one snapshot split into the mean flow of each of `rows` bins across the gap and the
    fluctuations about it; the share of K in the 5 most energetic particles, and where in the gap
    the hottest bin lies (0 bottom wall, 1 top wall)."""
    ps, y0, y1 = read_particles(path)
    h = y1 - y0
    bins = [min(rows - 1, max(0, int((p["y"] - y0) / h * rows))) for p in ps]
    mean_flow = 0.0
    for b in range(rows):
        sel = [p for p, q in zip(ps, bins) if q == b]
        if not sel:
            continue
        m = sum(p["m"] for p in sel)
        vx = sum(p["m"] * p["vx"] for p in sel) / m
        vy = sum(p["m"] * p["vy"] for p in sel) / m
        mean_flow += 0.5 * m * (vx * vx + vy * vy)
    ke = [0.5 * p["m"] * (p["vx"] ** 2 + p["vy"] ** 2) + 0.5 * p["I"] * p["w"] ** 2 for p in ps]
    k = sum(ke)
    by_bin = [sum(e for e, q in zip(ke, bins) if q == b) for b in range(rows)]
    hottest = max(range(rows), key=lambda b: by_bin[b])
    return {"k": k, "rot": sum(0.5 * p["I"] * p["w"] ** 2 for p in ps) / k, "mean_flow": mean_flow / k,
            "top5": sum(sorted(ke)[-5:]) / k, "participation": k * k / sum(e * e for e in ke) / len(ke),
            "hot_bin": by_bin[hottest] / k, "hot_y": (hottest + 0.5) / rows}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--exe", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--cases", default="", help="comma-separated case names (default: all)")
    a = p.parse_args()
    wanted = set(a.cases.split(",")) if a.cases else None
    pick = lambda name: wanted is None or name in wanted  # noqa: E731
    os.makedirs(a.out, exist_ok=True)

    print("| case | μ | integrator, Δt (s) | γ̇ (1/s) | ν_n (1/s) | ν_t (1/s) | K0 (J/m) | strain window | median K/K0 "
          "| median K (J/m) | max K (J/m) | E_rot/K | n_s | F_s/F_n | F_s/F_n, strain 0.01–0.05 | F_n (N/m) "
          "| P_in = F_s γ̇ h (W/m) | D (W/m) | D/K (1/s) | median K/K0, strain 0.075–0.15 | median K (J/m), strain 0.075–0.15 "
          "| events | first strain with median K > 10 K0 over 0.005 (F_n there) |")
    print("|" + "---|" * 23)
    common = {}
    for name, sets, strain, every in SHEAR:
        if not pick(name):
            continue
        m = shear_metrics(run(a.exe, a.out, name, sets, strain, every))
        if name in ("mu0", "mu0_rate1.25e-3", "mu0_rate1.25e-5"):
            common[m["rate"]] = m["k_common"]
        print(f"| {name} | {m['mu']:g} | {m['integrator']}, {m['dt']:g} | {m['rate']:.3g} | {m['nu_n']:.3g} | "
              f"{m['nu_t']:.3g} | {m['k0']:.3g} | {m['window']} | {m['kk0']:.3g} | {m['k']:.2e} | {m['kmax']:.2e} | "
              f"{m['rot']:.2f} | {m['ns']:.2f} | {m['ratio']:.3f} | {m['ratio_early']:.3f} | {m['fn']:.3g} | "
              f"{m['p_in']:.2e} | {m['d']:.2e} | {m['dk']:.3g} | {m['kk0_common']:.3g} | {m['k_common']:.2e} | "
              f"{m['events']} | {m['onset']} |", flush=True)
    rates = sorted(common)
    if len(rates) > 1:
        print()
        print("K ∝ γ̇^p (median K over strain 0.075–0.15, μ = 0): " + ", ".join(
            f"p = {math.log(common[r1] / common[r0]) / math.log(r1 / r0):.2f} from γ̇ = {r0:.3g} to {r1:.3g} 1/s"
            for r0, r1 in zip(rates, rates[1:])) + " (2 for a state driven as K0, 0 for a rate-independent one)")

    snaps = sorted(f for f in os.listdir(os.path.join(a.out, "mu0", "snapshots")) if f.startswith("step_")
                   and f.endswith("_particles.vtp")) if pick("mu0") else []
    if snaps:
        print()
        print("| mu0 snapshot: step | strain | K (J/m) | E_rot/K | mean flow of the 14 rows / K | 5 most energetic of 224 "
              "particles / K | participation ratio | hottest row / K | hottest row at y/h |")
        print("|---|---|---|---|---|---|---|---|---|")
    for f in snaps:
        step = int(f.split("_")[1])
        if step == 0:
            continue
        m = snapshot_metrics(os.path.join(a.out, "mu0", "snapshots", f))
        run_params = json.load(open(os.path.join(a.out, "mu0", "summary.json")))["parameters"]["run"]
        strain = step * run_params["dt"] * run_params["shear_rate"]
        print(f"| {step} | {strain:.3g} | {m['k']:.2e} | {m['rot']:.2f} | {m['mean_flow']:.3f} | {m['top5']:.2f} | "
              f"{m['participation']:.2f} | {m['hot_bin']:.2f} | {m['hot_y']:.2f} |", flush=True)

    rows = [(n, s) for n, s in BALANCE if pick(n)]
    if rows:
        print()
        print("| undamped, μ = 0 | " + " | ".join(f"t = {t} s: K, W_in, W_x (J/m)" for t in BALANCE_TIMES) +
              " | growth rate of W_x, 16–48 s (1/s) |")
        print("|---|" + "---|" * (len(BALANCE_TIMES) + 1))
    for name, sets in rows:
        d = run(a.exe, a.out, name, MU0 + ["material.restitution_n=1"] + sets, 0.008, 10)
        ts = table(os.path.join(d, "timeseries.csv"))
        rate = json.load(open(os.path.join(d, "summary.json")))["parameters"]["run"]["shear_rate"]
        w, x = balance(ts, rate)
        at = {}
        for t in BALANCE_TIMES:
            j = min(range(len(ts["time"])), key=lambda q: abs(ts["time"][q] - t))
            at[t] = (ts["kinetic_energy"][j], w[j], x[j])
        cells = " | ".join(f"{at[t][0]:.3g}, {at[t][1]:.3g}, {at[t][2]:.3g}" for t in BALANCE_TIMES)
        growth = math.log(at[48][2] / at[16][2]) / 32 if at[16][2] > 0 and at[48][2] > 0 else math.nan
        print(f"| {name} | {cells} | {growth:.3f} |", flush=True)

    rows = [e for e in LADDER if pick(f"ladder_eps{e}")]
    if rows:
        print()
        print("| μ = 0, to strain 0.03 (t = 240 s) | ν_n (1/s) | max K (J/m) | K at the end (J/m) | E_s at the end (J/m) "
              "| F_n at the end (N/m) | W_in (J/m) | W_x at the end (J/m) | max W_x (J/m) |")
        print("|---|---|---|---|---|---|---|---|---|")
    for e in rows:
        d = run(a.exe, a.out, f"ladder_eps{e}", MU0 + [f"material.restitution_n={e}"], 0.03, 10, may_fail=True)
        ts = table(os.path.join(d, "timeseries.csv"))
        s = json.load(open(os.path.join(d, "summary.json")))
        w, x = balance(ts, s["parameters"]["run"]["shear_rate"])
        why = "a particle inside another" if failed(d) and "inside" in failed(d) else "non-finite"
        end = f"fails at strain {ts['strain'][-1]:.3g} ({why})" if failed(d) else f"{ts['kinetic_energy'][-1]:.3g}"
        print(f"| ε_n = {e} | {s['nu_n']:.3g} | {max(ts['kinetic_energy']):.3g} | {end} | "
              f"{ts['stored_energy'][-1]:.3g} | {ts['normal_force'][-1]:.3g} | {w[-1]:.3g} | {x[-1]:.3g} | {max(x):.3g} |",
              flush=True)

    rows = [(n, s) for n, s in TANGENTIAL if pick(n)]
    if rows:
        print()
        print("| μ = 0, strain 0.05 | ν_t (1/s) | rows | rows identical to the default's | max K (J/m) |")
        print("|---|---|---|---|---|")
    ref = None
    for name, sets in rows:
        d = run(a.exe, a.out, name, MU0 + sets, 0.05, 100)
        with open(os.path.join(d, "timeseries.csv")) as f:
            lines = f.read().splitlines()
        ref = lines if ref is None else ref
        same = sum(1 for x, y in zip(lines, ref) if x == y)
        nu_t = json.load(open(os.path.join(d, "summary.json")))["nu_t"]
        kmax = max(table(os.path.join(d, "timeseries.csv"))["kinetic_energy"])
        print(f"| {name} | {nu_t:.3g} | {len(lines) - 2} | {same - 2} | {kmax:.3e} |", flush=True)


if __name__ == "__main__":
    main()
