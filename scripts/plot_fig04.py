#!/usr/bin/python3
"""Renders the paper's Fig. 4 from a gouge-shear run: the kinetic energy K (log scale) against the
strain, with the threshold level K0 and the avalanches of events.csv shaded, and F_s/F_n against
the strain.

usage: /usr/bin/python3 scripts/plot_fig04.py DIR [--out-dir OUT]

Reads DIR/timeseries.csv (columns strain, kinetic_energy, k0 and friction_ratio, or shear_force
and normal_force) and, if present, DIR/events.csv (start_strain, end_strain). Writes
OUT/fig04_kinetic_energy.png and OUT/fig04_friction_ratio.png (OUT defaults to DIR) and prints
their paths. Exits with status 1 and a message naming the file and line on bad input.
"""
import argparse
import csv
import math
import sys
from pathlib import Path


class InputError(Exception):
    pass


def read_table(path, required):
    """Columns of a gouge CSV (names line, '#' comment lines, numbers) as lists of floats."""
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    with open(path, newline="") as f:
        rows = [(n, r) for n, r in enumerate(csv.reader(f), start=1) if r and not r[0].startswith("#")]
    if not rows:
        raise InputError(f"{path}: empty (expected a header line of column names)")
    (_, header), data = rows[0], rows[1:]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)} (found: {', '.join(header)})")
    columns = {name: [] for name in header}
    for line, row in data:
        if len(row) != len(header):
            raise InputError(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        for name, cell in zip(header, row):
            try:
                value = float(cell)
            except ValueError:
                raise InputError(f"{path}:{line}: column {name}: {cell!r} is not a number") from None
            if not math.isfinite(value):
                raise InputError(f"{path}:{line}: column {name}: {cell!r} is not finite")
            columns[name].append(value)
    return columns


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dir", type=Path, help="output directory of gouge-shear")
    parser.add_argument("--out-dir", type=Path, help="where to write the PNG files (default: DIR)")
    args = parser.parse_args()
    out = args.out_dir or args.dir

    ts = read_table(args.dir / "timeseries.csv", ["strain", "kinetic_energy", "k0"])
    if not ts["strain"]:
        raise InputError(f"{args.dir / 'timeseries.csv'}: no data rows")
    if "friction_ratio" in ts:
        ratio = ts["friction_ratio"]
    elif "shear_force" in ts and "normal_force" in ts:
        ratio = [s / n if n != 0 else math.nan for s, n in zip(ts["shear_force"], ts["normal_force"])]
    else:
        raise InputError(f"{args.dir / 'timeseries.csv'}: needs friction_ratio, or shear_force and normal_force")
    events_path = args.dir / "events.csv"
    events = read_table(events_path, ["start_strain", "end_strain"]) if events_path.exists() else None

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    strain = ts["strain"]
    # the peaks between rows when the file has them (gouge-shear detects on every step)
    k = [x if x > 0 else math.nan for x in ts.get("kinetic_energy_max", ts["kinetic_energy"])]
    # K0 (and the threshold) where detection runs: after the warm-up when the file says where it ends
    live = [t > 0 for t in ts["threshold"]] if "threshold" in ts else [True] * len(strain)
    fig, ax = plt.subplots(figsize=(8, 4))
    if events:
        for i, (a, b) in enumerate(zip(events["start_strain"], events["end_strain"])):
            ax.axvspan(a, b, color="tab:orange", alpha=0.3, lw=0, label="avalanches" if i == 0 else None)
    ax.semilogy(strain, k, color="tab:blue", lw=0.8, label="K")
    ax.semilogy(strain, [x if x > 0 and on else math.nan for x, on in zip(ts["k0"], live)], "k--", lw=1.0, label="K0")
    if "threshold" in ts:
        ax.semilogy(strain, [x if x > 0 else math.nan for x in ts["threshold"]], color="tab:red", lw=0.8,
                    label="threshold")
    ax.set_xlabel("shear strain γ")
    ax.set_ylabel("kinetic energy K (J/m)")
    ax.set_title(f"Fig. 4: kinetic energy against strain ({len(events['start_strain']) if events else 0} events)")
    ax.legend(loc="upper right")
    fig.tight_layout()
    k_png = out / "fig04_kinetic_energy.png"
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(k_png, dpi=150)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 3))
    ax.plot(strain, ratio, color="tab:green", lw=0.8)
    ax.set_xlabel("shear strain γ")
    ax.set_ylabel("F_s / F_n")
    fig.tight_layout()
    r_png = out / "fig04_friction_ratio.png"
    fig.savefig(r_png, dpi=150)
    plt.close(fig)
    print(k_png)
    print(r_png)


if __name__ == "__main__":
    try:
        main()
    except InputError as e:
        sys.exit(f"plot_fig04.py: {e}")
