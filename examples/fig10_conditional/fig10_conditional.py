#!/usr/bin/python3
"""Figs. 10 and 11: (a) P(A_E | x) and (b) P(x | A_E) for x = Δτ/Δγ (Fig. 10) or F_s/F_n (Fig. 11),
one curve per run; Fig. 10a with the fit P = q log10 x + r, Fig. 11b with the normal fit (from
figNN_conditional.csv and figNN_fits.csv of fig10_conditional).
Usage: fig10_conditional.py --out DIR [--figure 10|11]"""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "figures"))
import figures as F  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main():
    args = F.arguments(__doc__.splitlines()[0], figures=[10, 11])
    stem = f"fig{args.figure}"
    t = F.read(args.out, f"{stem}_conditional.csv", ["run", "label", "lower", "upper", "centre", "p_x_given_a",
                                                    "p_a_given_x"])
    fits = F.read(args.out, f"{stem}_fits.csv", ["run", "q", "r", "q_bins", "p_a", "normal_mean", "normal_sd",
                                                "normal_p_value", "n_avalanches", "dt", "binning", "n_outside",
                                                "n_intervals"])
    stiffness = args.figure == 10
    xname = r"$\Delta\tau/\Delta\gamma$ (N/m$^2$)" if stiffness else "$F_s/F_n$"
    short = r"\Delta\tau/\Delta\gamma" if stiffness else "F_s/F_n"
    F.style()
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(11, 4.6), gridspec_kw={"wspace": 0.25})
    colours, markers = F.colours(), F.markers()
    fit_of = {r: i for i, r in enumerate(fits["run"])}
    for k, (run, label) in enumerate(t.runs()):
        d = t.where("run", run)
        c, m = colours[k % len(colours)], markers[k % len(markers)]
        i = fit_of[run]
        x, pa = F.finite(d["centre"], d["p_a_given_x"])
        q, r = fits["q"][i], fits["r"][i]
        extra = f", q = {F.fmt(q, 3)}" if stiffness else ""
        outside = int(fits["n_outside"][i])
        left_out = f"\n  {outside} of {outside + int(fits['n_intervals'][i])} intervals out of range" if outside else ""
        ax_a.plot(x, pa, marker=m, ls="-", lw=0.7, mfc="none", color=c,
                  label=f"{label}: P(A) = {F.fmt(fits['p_a'][i], 2)}, {int(fits['n_avalanches'][i])} avalanches{extra}"
                        f"{left_out}")
        positive = [v for v in x if v > 0]
        if stiffness and math.isfinite(q) and positive:  # the fit is over the bins with a positive centre
            lo, hi = min(positive), max(positive)
            xs = [lo * (hi / lo) ** (j / 50) for j in range(51)] if hi > lo else [lo]
            ax_a.plot(xs, [q * math.log10(v) + r for v in xs], ls="--", lw=1.0, color=c)
        xb, pb = F.finite(d["centre"], d["p_x_given_a"])
        ax_b.plot(xb, pb, marker=m, ls="-" if stiffness else "none", lw=0.7, mfc="none", color=c, label=label)
        mean, sd = fits["normal_mean"][i], fits["normal_sd"][i]
        if not stiffness and math.isfinite(mean) and math.isfinite(sd) and sd > 0:
            width = d["upper"][0] - d["lower"][0]  # equal-width bins: probability per bin = pdf × width
            lo, hi = min(d["lower"]), max(d["upper"])
            xs = [lo + (hi - lo) * j / 200 for j in range(201)]
            ax_b.plot(xs, [width * math.exp(-0.5 * ((v - mean) / sd) ** 2) / (sd * math.sqrt(2 * math.pi)) for v in xs],
                      lw=1.2, color=c,
                      label=f"normal: mean {F.fmt(mean, 3)}, sd {F.fmt(sd, 2)}, AD p = {F.fmt(fits['normal_p_value'][i], 2)}")
    logx = fits.rows and fits["binning"][0] == "log"
    for ax in (ax_a, ax_b) if logx else ():
        ax.set_xscale("log")
    ax_a.set_xlabel(xname)
    ax_a.set_ylabel(f"$P(A_E\\,|\\,{short})$")
    ax_b.set_xlabel(xname)
    ax_b.set_ylabel(f"$P({short}\\,|\\,A_E)$ (per bin)")
    dt = fits["dt"][0] if fits.rows else math.nan
    binning = fits["binning"][0] if fits.rows else ""
    ax_a.set_title(f"(a) intervals of dt = {F.fmt(dt, 3)} s, {binning} bins"
                   + (": dashed, q log$_{10}$ x + r" if stiffness else ""),
                   fontsize=9, loc="left")
    ax_b.set_title("(b)" + ("" if stiffness else " lines: normal fit"), fontsize=9, loc="left")
    for ax in (ax_a, ax_b):
        ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.14), frameon=False, fontsize=7.5)
    F.save(fig, Path(args.out) / f"{stem}_conditional.png")


main()
