#!/usr/bin/python3
"""Renders geometry_demo's JSON (two polygons, their overlap, crossings, contact line, normal) as a PNG.

usage: /usr/bin/python3 examples/geometry_demo/plot.py out/demo/geometry_overlap.json out/demo/geometry_overlap.png
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402


def main(src, dst):
    with open(src) as f:
        d = json.load(f)
    fig, ax = plt.subplots(figsize=(6.4, 5.6), dpi=150)
    ax.add_patch(Polygon(d["a"], closed=True, fc="#4c72b0", alpha=0.25, ec="#4c72b0", lw=2, label="a"))
    ax.add_patch(Polygon(d["b"], closed=True, fc="#dd8452", alpha=0.25, ec="#dd8452", lw=2, label="b"))
    if d["region"]:
        ax.add_patch(Polygon(d["region"], closed=True, fc="#c44e52", alpha=0.6, ec="#c44e52", label="a ∩ b"))
    for c in d["crossings"]:
        x, y = c["point"]
        ax.plot(x, y, "ko", ms=5)
        ax.annotate("$P_{out}$" if c["exit"] else "$P_{in}$", (x, y), textcoords="offset points", xytext=(6, 6))
    if len(d["crossings"]) == 2:
        p_in = next(c["point"] for c in d["crossings"] if not c["exit"])
        ax.annotate("", xy=(p_in[0] + d["line"][0], p_in[1] + d["line"][1]), xytext=p_in,
                    arrowprops=dict(arrowstyle="->", lw=2, color="black"))
        ax.text(p_in[0] + 0.5 * d["line"][0], p_in[1] + 0.5 * d["line"][1], "  S", va="center")
    if d["area"] > 0:
        cx, cy = d["centroid"]
        s = 0.5 * d["length"]
        ax.plot(cx, cy, "o", color="#55a868", ms=5)
        ax.annotate("", xy=(cx + s * d["normal"][0], cy + s * d["normal"][1]), xytext=(cx, cy),
                    arrowprops=dict(arrowstyle="->", lw=2.5, color="#55a868"))
        ax.text(cx + s * d["normal"][0], cy + s * d["normal"][1], "  n", color="#55a868")
    pts = d["a"] + d["b"]
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    pad = 0.08 * max(max(xs) - min(xs), max(ys) - min(ys))
    ax.set_xlim(min(xs) - pad, max(xs) + pad)
    ax.set_ylim(min(ys) - pad, max(ys) + pad)
    ax.set_aspect("equal")
    ax.legend(loc="upper left")
    ax.set_title(f"area {d['area']:.4g}, |S| {d['length']:.4g}, δ = area/|S| {d['depth']:.4g}", fontsize=10)
    fig.tight_layout()
    tmp = dst + ".tmp.png"
    fig.savefig(tmp)
    os.replace(tmp, dst)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
