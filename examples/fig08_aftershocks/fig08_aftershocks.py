#!/usr/bin/python3
"""Fig. 8: the waiting times n(t) of the aftershocks, one curve per run, with the paper's fit
n(t) = d/(1 + t)^p and the Omori MLE in the legend (from fig08_histogram.csv and fig08_fits.csv of
fig08_aftershocks). A fit that ended at a bound of its search, or could not be made, is flagged on
the plot. Usage: fig08_aftershocks.py --out DIR"""
import math
import sys
import textwrap
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "figures"))
import figures as F  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main():
    args = F.arguments(__doc__.splitlines()[0])
    h = F.read(args.out, "fig08_histogram.csv", ["run", "label", "t", "n", "count"])
    fits = F.read(args.out, "fig08_fits.csv", ["run", "label", "d", "p", "p_std", "mle_p", "mle_p_std", "mle_c",
                                              "mle_converged", "warnings", "n_aftershocks", "n_sequences", "ratio"])
    F.style()
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    colours, markers = F.colours(), F.markers()
    flags = []
    for k, run in enumerate(fits["run"]):
        label, c = fits["label"][k], colours[k % len(colours)]
        d = h.where("run", run)
        p, p_std, amp = fits["p"][k], fits["p_std"][k], fits["d"][k]
        mle_p, mle_std, conv = fits["mle_p"][k], fits["mle_p_std"][k], fits["mle_converged"][k]
        flag = "" if conv == 1.0 else " ⚠"
        text = (f"{label} ({int(fits['n_aftershocks'][k])} aftershocks in {int(fits['n_sequences'][k])} sequences)\n"
                f"  least squares: p = {F.fmt(p, 3)} ± {F.fmt(p_std, 2)}, d = {F.fmt(amp, 2)} 1/s\n"
                f"  Omori MLE: p = {F.fmt(mle_p, 3)} ± {F.fmt(mle_std, 2)}, c = {F.fmt(fits['mle_c'][k], 2)} s{flag}")
        if d["t"]:
            ax.loglog(d["t"], d["n"], marker=markers[k % len(markers)], ls="none", mfc="none", color=c, label=text)
            if math.isfinite(p):
                lo, hi = min(d["t"]), max(d["t"])
                ts = [lo * (hi / lo) ** (j / 60) for j in range(61)] if hi > lo else [lo]
                ax.loglog(ts, [amp / (1 + t) ** p for t in ts], ls="--", lw=1.0, color=c)
        else:
            ax.plot([], [], ls="none", label=text + " — no histogram")
        if flag:
            why = fits["warnings"][k] if isinstance(fits["warnings"][k], str) and fits["warnings"][k] else "no fit"
            flags.append(f"⚠ {label}: {why}")
    ax.set_xlabel("time since the mainshock $t$ (s)")
    ax.set_ylabel("$n(t)$: aftershocks per second per sequence")
    if not h.rows:  # no run has a histogram: say so instead of empty axes
        ax.text(0.5, 0.5, "no waiting-time histogram\n(too few aftershocks: see the warnings)",
                transform=ax.transAxes, ha="center", va="center", color="firebrick")
        ax.set_xticks([])
        ax.set_yticks([])
    for f in flags:  # below the curves' entries, in red
        ax.plot([], [], ls="none", label=textwrap.fill(f, 110, subsequent_indent="   "))
    legend = ax.legend(loc="upper left", bbox_to_anchor=(0.0, -0.13), frameon=False, fontsize=7.5)
    for text in legend.get_texts():
        if text.get_text().startswith("⚠"):
            text.set_color("firebrick")
    ratio = fits["ratio"][0] if fits.rows else 0.1
    ax.set_title(rf"Fig. 8: dashed, $n(t) = d/(1+t)^p$ (least squares); a mainshock when $E_r$ > {F.fmt(ratio, 3)} "
                 r"$E_{main}$", fontsize=9)
    F.save(fig, Path(args.out) / "fig08_aftershocks.png")


main()
