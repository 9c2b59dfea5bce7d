#!/usr/bin/python3
"""Fig. 9: n_s, E_s and K against the strain, the avalanches shaded (from fig09_series.csv and
fig09_events.csv of fig09_time_series). Usage: fig09_time_series.py --out DIR"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "figures"))
import figures as F  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main():
    args = F.arguments(__doc__.splitlines()[0])
    s = F.read(args.out, "fig09_series.csv", ["strain", "sliding_fraction", "stored_energy", "kinetic_energy", "k0"])
    e = F.read(args.out, "fig09_events.csv", ["start_strain", "end_strain"])
    F.style()
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 7.5), gridspec_kw={"hspace": 0.08})
    strain = s["strain"]
    axes[0].plot(strain, s["sliding_fraction"], color="C0", lw=0.8)
    axes[0].set_ylabel("$n_s$")
    axes[1].plot(strain, s["stored_energy"], color="C2", lw=0.8)
    axes[1].set_ylabel("$E_s$ (J/m)")
    k, g = F.finite(s["kinetic_energy"], strain)
    axes[2].semilogy(g, k, color="C3", lw=0.8, label="$K$")
    axes[2].plot(strain, s["k0"], color="k", ls="--", lw=0.8, label="$K_0$")
    axes[2].set_ylabel("$K$ (J/m)")
    axes[2].set_xlabel(r"shear strain $\gamma$")
    axes[2].legend(loc="upper left", frameon=False)
    for a, b in zip(e["start_strain"], e["end_strain"]):
        b = b if b == b else a  # an event without an end strain: a line
        for ax in axes:
            ax.axvspan(a, max(b, a), color="C1", alpha=0.18, lw=0)
    axes[0].set_title(f"{e.rows} avalanches (shaded)", fontsize=9, loc="right")
    axes[2].set_xlim(min(strain), max(strain))
    F.save(fig, Path(args.out) / "fig09_time_series.png")


main()
