"""What the plot scripts of the figure programs share (examples/figNN_*/figNN_*.py): the command
line (--out DIR [--figure N]), reading the CSV files the programs write (names, then a "# units"
line), the style, and writing the PNG atomically with matplotlib's Agg backend. Run the scripts
with /usr/bin/python3 (Debian's python3-matplotlib)."""
import argparse
import csv
import math
import os
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PROGRAM = Path(sys.argv[0]).stem


def fail(message):
    """Stops with a message on stderr and exit status 1."""
    print(f"{PROGRAM}: {message}", file=sys.stderr)
    sys.exit(1)


def arguments(description, figures=None):
    """--out DIR (where the CSV files are and the PNG goes) and, when `figures` is given, --figure N."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--out", required=True, type=Path, help="directory of the program's CSV files; the PNG goes there")
    if figures:
        parser.add_argument("--figure", type=int, choices=figures, default=figures[0], help="figure number")
    return parser.parse_args()


class Table:
    """A CSV file of a figure program: columns by name, numbers as floats (empty cells NaN), text as str."""

    def __init__(self, path, required=()):
        self.path = Path(path)
        try:
            with open(self.path, newline="", encoding="utf-8") as f:
                rows = [r for r in csv.reader(f)]
        except OSError as e:
            fail(f"{self.path}: cannot read: {e.strerror}")
        if not rows:
            fail(f"{self.path}: empty file (expected a header line)")
        self.names = rows[0]
        body = [r for r in rows[1:] if r and not r[0].startswith("#")]
        self.units = rows[1] if len(rows) > 1 and rows[1] and rows[1][0].startswith("#") else []
        for line, r in enumerate(body, start=3):
            if len(r) != len(self.names):
                fail(f"{self.path}:{line}: {len(r)} cells for {len(self.names)} columns")
        missing = [c for c in required if c not in self.names]
        if missing:
            fail(f"{self.path}: no column {', '.join(repr(c) for c in missing)} (columns: {', '.join(self.names)})")
        self.columns = {}
        for k, name in enumerate(self.names):
            cells = [r[k] for r in body]
            self.columns[name] = _numbers(cells)
        self.rows = len(body)

    def __getitem__(self, name):
        if name not in self.columns:
            fail(f"{self.path}: no column {name!r} (columns: {', '.join(self.names)})")
        return self.columns[name]

    def where(self, name, value):
        """The rows whose column `name` equals `value`, as a new Table-like dict of lists."""
        keep = [i for i, v in enumerate(self[name]) if v == value]
        return {n: [c[i] for i in keep] for n, c in self.columns.items()}

    def runs(self):
        """(run index, label) of each run, in order of first appearance."""
        seen = []
        for r, label in zip(self["run"], self["label"]):
            if (r, label) not in seen:
                seen.append((r, label))
        return seen


def _numbers(cells):
    out = []
    for c in cells:
        if c == "":
            out.append(math.nan)
            continue
        try:
            out.append(float(c))
        except ValueError:
            return cells  # a text column
    return out


def read(directory, name, required=()):
    """The CSV file `name` of the output directory."""
    return Table(Path(directory) / name, required)


def finite(*columns):
    """The rows of the columns where every value is a finite number, as lists."""
    rows = [r for r in zip(*columns) if all(isinstance(v, float) and math.isfinite(v) for v in r)]
    return [list(c) for c in zip(*rows)] if rows else [[] for _ in columns]


def style():
    plt.rcParams.update({
        "font.size": 10, "axes.labelsize": 11, "legend.fontsize": 8, "axes.grid": False,
        "xtick.direction": "in", "ytick.direction": "in", "xtick.top": True, "ytick.right": True,
        "savefig.dpi": 150, "figure.dpi": 100,
    })


def colours():
    return plt.rcParams["axes.prop_cycle"].by_key()["color"]


def markers():
    return ["o", "s", "^", "v", "D", "<", ">", "p", "h", "*"]


def save(figure, path):
    """Writes the PNG through a temporary file renamed into place; prints the path."""
    path = Path(path)
    tmp = path.with_name(f"{path.name}.tmp.{os.getpid()}")
    try:
        figure.savefig(tmp, format="png", bbox_inches="tight")
        os.replace(tmp, path)
    except OSError as e:
        if tmp.exists():
            tmp.unlink()
        fail(f"{path}: cannot write: {e.strerror}")
    finally:
        plt.close(figure)
    print(path)


def fmt(value, digits=3):
    """A number for a legend ('—' when missing)."""
    if not isinstance(value, float) or not math.isfinite(value):
        return "—"
    return f"{value:.{digits}g}"
