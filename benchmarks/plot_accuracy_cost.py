#!/usr/bin/python3
"""Accuracy against time from the CSV of accuracy_cost (Debian's python3-matplotlib).

    /usr/bin/python3 benchmarks/plot_accuracy_cost.py RESULTS.csv [OUT.png]

One panel per scene and observable: |relative error| against processor time per simulated
second (the program is single-threaded; on a shared machine wall time also measures the other
jobs), both logarithmic. Each sweep of the CSV is one series (time step for θ = 1 and θ = ½, solver
tolerance, preconditioner, segmentation); points are labelled with the value varied. Error bars
are one standard error. Tolerance and preconditioner points show the paired difference (same random
numbers) from the tightest tolerance and from no preconditioner: the effect of that setting
alone, which the time step's error would hide. A hollow marker is an error smaller than two standard errors (not
resolved from zero). Settings that failed (acto::error) are red crosses along the top edge.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)
import matplotlib.ticker  # noqa: E402

PANELS = [
    ("thermal_fiber", "one_minus_cos", "thermal fiber: 1 − ⟨cos θ⟩ (≈ ℓ/Lp)"),
    ("crosslinker", "link_variance_per_axis", "crosslinker: ⟨d²⟩/3 = kT/k"),
    ("motor", "speed", "motor at F = Fs/2: speed"),
    ("paper", "multilinker_hands_bound", "paper scene: multilinker hands bound"),
    ("paper", "crosslinkers_bridging", "paper scene: crosslinkers bridging"),
    ("paper", "motors_bridging", "paper scene: motors bridging"),
    ("paper", "graph_density", "paper scene: graph density"),
]

# (sweep, theta or None) → style and how to label its points.
SERIES = [
    ("dt", 1.0, dict(color="tab:blue", marker="o", label="τ, θ = 1 (backward Euler)"), "dt"),
    ("dt", 0.5, dict(color="tab:orange", marker="s", label="τ, θ = ½ (trapezoidal)"), "dt"),
    ("tolerance", None, dict(color="tab:green", marker="^", label="tolerance (τ = 4 ms), paired with the tightest"),
     "tolerance"),
    ("preconditioner", None, dict(color="tab:purple", marker="D", label="preconditioner or CG (τ = 4 ms), paired with plain BiCGStab"),
     "preconditioner"),
    ("segmentation", 1.0, dict(color="tab:brown", marker="*", label="segmentation, θ = 1"), "segmentation"),
    ("segmentation", 0.5, dict(color="tab:pink", marker="*", label="segmentation, θ = ½"), "segmentation"),
]


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def point_label(row, what):
    if what == "dt":
        return f"{1e3 * number(row['dt_s']):g}"
    if what == "tolerance":
        return f"{number(row['tolerance']):.0e}".replace("e-0", "e-")
    if what == "preconditioner":
        return "cg" if row.get("solver") == "cg" else row["preconditioner"][:5]
    return f"{number(row['segmentation_um']):g}µm"


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    out = sys.argv[2] if len(sys.argv) == 3 else sys.argv[1].rsplit(".", 1)[0] + ".png"
    with open(sys.argv[1], newline="") as f:
        rows = list(csv.DictReader(f))

    time_key = "cpu_s_per_simulated_s" if rows and "cpu_s_per_simulated_s" in rows[0] else "wall_s_per_simulated_s"
    fig, axes = plt.subplots(2, 4, figsize=(17, 8.2))
    axes = axes.ravel()
    floor = 1e-5
    for ax, (scene, observable, title) in zip(axes, PANELS):
        mine = [r for r in rows if r["scene"] == scene and r["observable"] == observable]
        ax.set_title(title, fontsize=10)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.axhline(0.01, color="0.6", lw=0.8, ls=":")
        ax.axhline(0.1, color="0.6", lw=0.8, ls=":")
        failed = []
        for sweep, theta, style, what in SERIES:
            pts = [r for r in mine if r["sweep"] == sweep and (theta is None or number(r["theta"]) == theta)]
            # Tolerance and preconditioner: the paired difference (same random numbers) isolates
            # that setting's effect, which the τ error would hide.
            paired = sweep in ("tolerance", "preconditioner")
            err_key = "paired_difference" if paired else "relative_error"
            ok = [r for r in pts if r["status"] == "ok" and math.isfinite(number(r[err_key]))]
            failed += [r for r in pts if r["status"] != "ok"]
            if not ok:
                continue
            x = [number(r[time_key]) for r in ok]
            y = [max(abs(number(r[err_key])), floor) for r in ok]
            e = [number(r[err_key + "_uncertainty"]) for r in ok]
            e = [v if math.isfinite(v) else 0 for v in e]
            line = sweep in ("dt", "tolerance")
            ax.errorbar(x, y, yerr=e, color=style["color"], lw=1 if line else 0, elinewidth=0.8, capsize=0,
                        marker="none", label=None)
            for xi, yi, ei, r in zip(x, y, e, ok):
                resolved = yi > 2 * ei
                ax.plot([xi], [yi], linestyle="none", marker=style["marker"], ms=6, color=style["color"],
                        markerfacecolor=style["color"] if resolved else "white")
                ax.annotate(point_label(r, what), (xi, yi), textcoords="offset points", xytext=(3, 3), fontsize=6.5,
                            color=style["color"])
        ax.set_ylim(floor, 10)
        for r in failed:
            x = number(r[time_key])
            if math.isfinite(x) and x > 0:
                ax.plot([x], [7], marker="x", color="red", ms=8, mew=2)
                ax.annotate(f"fails τ={1e3 * number(r['dt_s']):g} ms θ={number(r['theta']):g}", (x, 7),
                            textcoords="offset points", xytext=(4, -10), fontsize=6.5, color="red")
        ax.set_xlabel(("processor" if time_key.startswith("cpu") else "wall") + " time per simulated second (s)", fontsize=8)
        ax.set_ylabel("|relative error|", fontsize=8)
        ax.tick_params(labelsize=7)
        plain = matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}")
        ax.xaxis.set_major_formatter(plain)
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    legend_ax = axes[-1]
    legend_ax.axis("off")
    for sweep, theta, style, what in SERIES:
        legend_ax.plot([], [], linestyle="-" if sweep in ("dt", "tolerance") else "none", **style)
    legend_ax.plot([], [], linestyle="none", marker="o", color="0.3", markerfacecolor="white",
                   label="hollow: |error| < 2 standard errors")
    legend_ax.plot([], [], linestyle="none", marker="x", color="red", mew=2, label="acto::error (unstable)")
    legend_ax.legend(loc="center", fontsize=9, frameon=False,
                     title="labels: τ in ms, tolerance, preconditioner, segmentation\ndotted: 1% and 10%")
    fig.suptitle("acto: what accuracy costs in time (accuracy_cost; the exact answer, or the paper scene at τ = 1 ms, tolerance 1e-4)",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(out, dpi=72)
    print(out)


if __name__ == "__main__":
    main()
