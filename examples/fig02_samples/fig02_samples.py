#!/usr/bin/python3
"""Fig. 2 of the paper: the three 16 x 16 samples (lambda = 1, 2.3 H, 2.3 V), walls in colour.

Runs gouge-sample three times (sample files and SVG drawings in OUT), reads the sample files back
and draws them with matplotlib to OUT/fig02_<name>.png and OUT/fig02_samples.png (all three).

    /usr/bin/python3 examples/fig02_samples/fig02_samples.py \
        --gouge-sample build/release/examples/gouge-sample/gouge-sample --out docs/figures
"""
import argparse
import json
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

SAMPLES = [  # name, options, label
    ("lambda1", ["--lambda", "1"], r"$\lambda = 1$ (unstretched)"),
    ("H", ["--lambda", "2.3", "--orientation", "H"], r"$\lambda = 2.3$, H"),
    ("V", ["--lambda", "2.3", "--orientation", "V"], r"$\lambda = 2.3$, V"),
]
COLOURS = {"bulk": "#d9d9d9", "bottom_wall": "#4a7fc1", "top_wall": "#d9822b"}


def read_sample(path):
    """Parses the text format of docs/samples.md: (width, height, [(kind, [(x, y), ...]), ...])."""
    lines = [l.split() for l in path.read_text().splitlines() if l.strip() and not l.lstrip().startswith("#")]
    if lines[0] != ["gouge-sample-format", "1"]:
        sys.exit(f"{path}: not a gouge sample file of format 1")
    width, height, count = float(lines[1][1]), float(lines[2][1]), int(lines[3][1])
    cells = []
    for words in lines[4:4 + count]:
        n = int(words[1])
        xy = list(map(float, words[2:2 + 2 * n]))
        cells.append((words[0], list(zip(xy[0::2], xy[1::2]))))
    return width, height, cells


def draw(ax, path, report, label):
    width, height, cells = read_sample(path)
    polys = PolyCollection([c for _, c in cells], facecolors=[COLOURS[k] for k, _ in cells],
                           edgecolors="#222222", linewidths=0.5)
    ax.add_collection(polys)
    ax.plot([0, width, width, 0, 0], [0, 0, height, height, 0], color="#c00000", lw=0.8, ls="--")
    xs = [x for _, c in cells for x, _ in c]
    ax.set_xlim(min(xs + [0]) - 0.3, max(xs + [width]) + 0.3)
    ax.set_ylim(-0.3, height + 0.3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{label}\n" + r"$\langle\lambda\rangle$" +
                 f" = {report['mean_lambda']:.2f} ± {report['sd_lambda']:.2f}, S = {report['nematic_order']:.2f}",
                 fontsize=9)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gouge-sample", required=True, help="path of the gouge-sample program")
    ap.add_argument("--out", required=True, type=pathlib.Path, help="output folder")
    ap.add_argument("--seed", default="1")
    args = ap.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    runs = []
    for name, opts, label in SAMPLES:
        sample, svg = args.out / f"fig02_{name}.txt", args.out / f"fig02_{name}.svg"
        cmd = [args.gouge_sample, "--nx", "16", "--ny", "16", "--seed", args.seed, *opts,
               "--out", str(sample), "--svg", str(svg)]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            sys.exit(f"{' '.join(cmd)} failed: {done.stderr}")
        runs.append((name, sample, json.loads(done.stdout), label))
    for name, sample, report, label in runs:
        fig, ax = plt.subplots(figsize=(5, 5))
        draw(ax, sample, report, label)
        fig.tight_layout()
        fig.savefig(args.out / f"fig02_{name}.png", dpi=120)
        plt.close(fig)
    fig, axes = plt.subplots(1, 3, figsize=(14, 5.2))
    for ax, (name, sample, report, label) in zip(axes, runs):
        draw(ax, sample, report, label)
    fig.suptitle("16 × 16 Voronoi samples (bottom wall blue, top wall orange; dashed: the periodic box)")
    fig.tight_layout()
    fig.savefig(args.out / "fig02_samples.png", dpi=120)
    print(json.dumps({name: report for name, _, report, _ in runs}))


if __name__ == "__main__":
    main()
