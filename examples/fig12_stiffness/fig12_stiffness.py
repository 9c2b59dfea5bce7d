#!/usr/bin/python3
"""Fig. 12: (a) the fraction of sliding contacts n_s before each avalanche and (b) its released
energy E_r against the stiffness at failure Δτ/Δγ, one colour per run (from fig12_events.csv and
fig12_fits.csv of fig12_stiffness). Usage: fig12_stiffness.py --out DIR"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "figures"))
import figures as F  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main():
    args = F.arguments(__doc__.splitlines()[0])
    ev = F.read(args.out, "fig12_events.csv", ["run", "label", "stiffness", "sliding_fraction_before",
                                              "released_energy"])
    fits = F.read(args.out, "fig12_fits.csv", ["run", "label", "spearman_sliding", "spearman_log_energy", "n_used",
                                              "stiffness_source"])
    F.style()
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(11, 4.6), gridspec_kw={"wspace": 0.25})
    colours, markers = F.colours(), F.markers()
    for k, run in enumerate(fits["run"]):
        d = ev.where("run", run)
        c, m = colours[k % len(colours)], markers[k % len(markers)]
        label = fits["label"][k]
        ax_a.plot(d["stiffness"], d["sliding_fraction_before"], marker=m, ls="none", mfc="none", color=c,
                  label=f"{label}: Spearman ρ = {F.fmt(fits['spearman_sliding'][k], 2)} (n = {int(fits['n_used'][k])})")
        x, e = F.finite(d["stiffness"], d["released_energy"])
        ax_b.semilogy(x, [v if v > 0 else float("nan") for v in e], marker=m, ls="none", mfc="none", color=c,
                      label=f"{label}: Spearman ρ = {F.fmt(fits['spearman_log_energy'][k], 2)}")
    source = fits["stiffness_source"][0] if fits.rows else ""
    for ax in (ax_a, ax_b):
        ax.set_xlabel(r"stiffness at failure $\Delta\tau/\Delta\gamma$ (N/m$^2$)")
        ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.14), frameon=False, fontsize=7.5)
    ax_a.set_ylabel("$n_s$ before the avalanche")
    ax_b.set_ylabel("released energy $E_r$ (J/m)")
    ax_a.set_title(f"(a) stiffness from {source}", fontsize=9, loc="left")
    ax_b.set_title("(b)", fontsize=9, loc="left")
    F.save(fig, Path(args.out) / "fig12_stiffness.png")


main()
