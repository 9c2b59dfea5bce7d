#!/usr/bin/python3
"""Figs. 6 and 7: D(E_r) on logarithmic bins, one curve per run, with the least-squares line of the
log-log histogram and the maximum-likelihood exponent (from figNN_histogram.csv and figNN_fits.csv
of fig06_energy_distribution). Usage: fig06_energy_distribution.py --out DIR [--figure 6|7]"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "figures"))
import figures as F  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main():
    args = F.arguments(__doc__.splitlines()[0], figures=[6, 7])
    stem = f"fig{args.figure:02}"
    h = F.read(args.out, f"{stem}_histogram.csv", ["run", "label", "lower", "upper", "centre", "count"])
    fits = F.read(args.out, f"{stem}_fits.csv", ["run", "slope_per_bin", "slope_per_bin_std", "intercept_per_bin",
                                                "ls_x0", "alpha_mle", "alpha_lower", "alpha_upper", "xmin",
                                                "n_used", "confidence_level", "bins_per_decade"])
    F.style()
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    colours, markers = F.colours(), F.markers()
    fit_of = {r: i for i, r in enumerate(fits["run"])}
    for k, (run, label) in enumerate(h.runs()):
        d = h.where("run", run)
        c = colours[k % len(colours)]
        text = label
        if run in fit_of:
            i = fit_of[run]
            slope, err, icpt, x0 = (fits[n][i] for n in ("slope_per_bin", "slope_per_bin_std", "intercept_per_bin",
                                                         "ls_x0"))
            if math.isfinite(slope):
                top = max(d["upper"])
                xs = [x0 * (top / x0) ** (j / 50) for j in range(51)]
                ax.loglog(xs, [10 ** (icpt + slope * math.log10(x)) for x in xs], ls="--", lw=1.0, color=c)
            level = fits["confidence_level"][i]
            text += (f"\n  least squares: c = {F.fmt(-slope, 3)} ± {F.fmt(err, 2)} (per bin; density slope "
                     f"{F.fmt(slope - 1, 3)})\n  MLE: α = {F.fmt(fits['alpha_mle'][i], 3)} "
                     f"[{F.fmt(fits['alpha_lower'][i], 3)}, {F.fmt(fits['alpha_upper'][i], 3)}]"
                     f"{'' if not math.isfinite(level) else f' ({level:.0%} bootstrap)'} above "
                     f"$E_{{min}}$ = {F.fmt(fits['xmin'][i], 2)} J/m; {int(fits['n_used'][i])} events")
        ax.loglog(d["centre"], d["count"], marker=markers[k % len(markers)], ls="-", lw=0.8, color=c, mfc="none",
                  label=text)
    b = fits["bins_per_decade"][0] if fits.rows else 5
    ax.set_xlabel("released energy $E_r$ (J/m)")
    ax.set_ylabel(f"$D(E_r)$: avalanches per bin ({F.fmt(1 / b, 2)} decade)")
    ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.13), frameon=False, fontsize=7.5)
    ax.set_title(f"Fig. {args.figure}: dashed, least squares; c = −slope per bin (paper: c = 0.87)", fontsize=9)
    F.save(fig, Path(args.out) / f"{stem}_energy_distribution.png")


main()
