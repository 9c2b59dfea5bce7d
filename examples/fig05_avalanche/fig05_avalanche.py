#!/usr/bin/python3
"""Fig. 5: one avalanche: (a) K and (b) F_s/F_n against the strain with the snapshot instant marked,
(c) the configuration before it coloured by accumulated rotation, (d) the contact elastic strain
before it as dots of diameter proportional to the strain (from the fig05_*.csv files of
fig05_avalanche). Usage: fig05_avalanche.py --out DIR"""
import math
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "figures"))
import figures as F  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402


def polygons(cells, vertices, width):
    """Polygons by particle id, with the copies shifted by ±width of those that cross the periodic edges."""
    points = defaultdict(list)
    for p, x, y in zip(vertices["particle"], vertices["x"], vertices["y"]):
        points[p].append((x, y))
    polys, values, kinds = [], [], []
    for p, kind, theta in zip(cells["particle"], cells["kind"], cells["accumulated_rotation"]):
        poly = points[p]
        xs = [x for x, _ in poly]
        for shift in (-width, 0.0, width):
            if max(xs) + shift < 0 or min(xs) + shift > width:
                continue
            polys.append([(x + shift, y) for x, y in poly])
            values.append(abs(theta))
            kinds.append(kind)
    return polys, values, kinds


def main():
    args = F.arguments(__doc__.splitlines()[0])
    ev = F.read(args.out, "fig05_event.csv", ["event", "start_strain", "end_strain", "snapshot_strain",
                                             "snapshot_kinetic_energy", "snapshot_friction_ratio", "k0", "box_width",
                                             "released_energy"])
    s = F.read(args.out, "fig05_series.csv", ["strain", "kinetic_energy", "k0", "friction_ratio"])
    cells = F.read(args.out, "fig05_particles.csv", ["particle", "kind", "accumulated_rotation"])
    vertices = F.read(args.out, "fig05_vertices.csv", ["particle", "x", "y"])
    contacts = F.read(args.out, "fig05_contacts.csv", ["x", "y", "normal_strain"])
    if ev.rows != 1:
        F.fail(f"{ev.path}: expected one event row, found {ev.rows}")
    e = {n: c[0] for n, c in ev.columns.items()}
    width = e["box_width"]
    F.style()
    fig = plt.figure(figsize=(11, 9))
    grid = fig.add_gridspec(2, 2, height_ratios=[1, 1.35], hspace=0.28, wspace=0.3)
    ax_k, ax_f = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[0, 1])
    ax_r, ax_s = fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])

    for ax in (ax_k, ax_f):
        ax.axvspan(e["start_strain"], e["end_strain"], color="C1", alpha=0.2, lw=0)
    k, g = F.finite(s["kinetic_energy"], s["strain"])
    ax_k.semilogy(g, k, color="C0", lw=0.9)
    ax_k.plot(s["strain"], s["k0"], "k--", lw=0.8, label="$K_0$")
    ax_k.plot([e["snapshot_strain"]], [e["snapshot_kinetic_energy"]], "o", mfc="none", mec="red", ms=9, mew=1.5,
              label="snapshot (c, d)")
    ax_k.set_xlabel(r"$\gamma$")
    ax_k.set_ylabel("$K$ (J/m)")
    ax_k.legend(loc="best", frameon=True, framealpha=0.85, edgecolor="none")
    ax_k.set_title(f"(a) event {int(e['event'])}: $E_r$ = {F.fmt(e['released_energy'])} J/m", fontsize=10, loc="left")
    ax_f.plot(s["strain"], s["friction_ratio"], color="C2", lw=0.9)
    ax_f.plot([e["snapshot_strain"]], [e["snapshot_friction_ratio"]], "o", mfc="none", mec="red", ms=9, mew=1.5)
    ax_f.set_xlabel(r"$\gamma$")
    ax_f.set_ylabel("$F_s/F_n$")
    ax_f.set_title("(b)", fontsize=10, loc="left")
    for ax in (ax_k, ax_f):
        ax.set_xlim(min(s["strain"]), max(s["strain"]))

    polys, values, kinds = polygons(cells, vertices, width)
    bulk = [v for v, kd in zip(values, kinds) if kd == 0]
    vmax = sorted(bulk)[int(0.99 * (len(bulk) - 1))] if bulk else 1.0
    colour = PolyCollection([p for p, kd in zip(polys, kinds) if kd == 0], cmap="magma", edgecolors="k",
                            linewidths=0.3)
    colour.set_array([v for v, kd in zip(values, kinds) if kd == 0])
    colour.set_clim(0, vmax if vmax > 0 else 1.0)
    ax_r.add_collection(colour)
    ax_r.add_collection(PolyCollection([p for p, kd in zip(polys, kinds) if kd != 0], facecolors="0.75",
                                       edgecolors="k", linewidths=0.3))
    bar = fig.colorbar(colour, cax=ax_r.inset_axes([1.02, 0.0, 0.035, 1.0]))
    bar.set_label("|accumulated rotation| (rad)")
    ax_r.set_title("(c) before the avalanche: accumulated rotation", fontsize=10, loc="left")

    ax_s.add_collection(PolyCollection(polys, facecolors="none", edgecolors="0.6", linewidths=0.3))
    strain = contacts["normal_strain"]
    top = max((v for v in strain if math.isfinite(v)), default=0.0)
    xs = [x % width for x in contacts["x"]]
    sizes = [(9.0 * v / top) ** 2 if top > 0 and v > 0 else 0.0 for v in strain]  # marker area: diameter ∝ strain
    ax_s.scatter(xs, contacts["y"], s=sizes, color="red", alpha=0.8, lw=0)
    if top > 0:  # the scale of the dots
        for f in (0.25, 0.5, 1.0):
            ax_s.scatter([], [], s=(9.0 * f) ** 2, color="red", alpha=0.8, lw=0, label=F.fmt(f * top, 2))
        ax_s.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), frameon=False, title="strain", fontsize=8,
                    title_fontsize=8)
    ax_s.set_title(rf"(d) contact elastic strain $\delta/|l|$ (largest {F.fmt(top)})", fontsize=10, loc="left")

    ys = [y for p in polys for _, y in p]
    for ax in (ax_r, ax_s):
        ax.set_xlim(0, width)
        ax.set_ylim(min(ys), max(ys))
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    F.save(fig, Path(args.out) / "fig05_avalanche.png")


main()
