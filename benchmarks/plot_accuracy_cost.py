#!/usr/bin/python3
"""Accuracy against time from the CSV of accuracy_cost (Debian's python3-matplotlib).

    /usr/bin/python3 benchmarks/plot_accuracy_cost.py RESULTS.csv [OUT.png]

One panel per scene and observable: |relative error| against processor time per simulated
second (the program is single-threaded; on a shared machine wall time also measures the other
jobs), both logarithmic. Each sweep of the CSV is one series (time step for θ = 1 and θ = ½ with
Cytosim's noise, time step for θ = 1 with the compensated noise, and with it and the held solid
motion, solver tolerance, preconditioner, segmentation); points are labelled with the value varied. Error bars
are one standard error. Tolerance and preconditioner points show the paired difference (same random
numbers) from the tightest tolerance and from no preconditioner: the effect of that setting
alone, which the time step's error would hide. A hollow marker is an error smaller than two standard errors (not
resolved from zero). Settings that failed (acto::error) are red crosses along the top edge.

It also prints, per observable and scheme, the processor time per simulated second needed to
stay within 5% of the reference: that of the largest τ below which every τ of the sweep is within
5% (">" the smallest τ's when even that one is not). The reference row itself (the paper scene's
finest setting, error 0 by definition) counts for no scheme.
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
    ("motor_stiff_cargo", "speed", "motor, cargo κ × 10: speed"),
    ("paper", "multilinker_hands_bound", "paper scene: multilinker hands bound"),
    ("paper", "crosslinkers_bridging", "paper scene: crosslinkers bridging"),
    ("paper", "motors_bridging", "paper scene: motors bridging"),
    ("paper", "graph_density", "paper scene: graph density"),
]

# (sweep, theta or None, scheme) → style and how to label its points. The scheme is the noise,
# with "+held" when solids turn about their held anchors. A CSV without the noise column (before
# the compensated noise) is all Cytosim's; one without solid_motion is all best_fit.
SERIES = [
    ("dt", 1.0, "cytosim", dict(color="tab:blue", marker="o", label="τ, θ = 1 (backward Euler, Cytosim's noise)"), "dt"),
    ("dt", 0.5, "cytosim", dict(color="tab:orange", marker="s", label="τ, θ = ½ (trapezoidal)"), "dt"),
    ("dt", 1.0, "compensated", dict(color="tab:red", marker="P", label="τ, θ = 1, compensated noise (new)"), "dt"),
    ("dt", 1.0, "compensated+held", dict(color="black", marker="X", label="τ, θ = 1, compensated noise, held solids (new)"),
     "dt"),
    ("tolerance", None, "cytosim", dict(color="tab:green", marker="^", label="tolerance (τ = 4 ms), paired with the tightest"),
     "tolerance"),
    ("preconditioner", None, "cytosim",
     dict(color="tab:purple", marker="D", label="preconditioner or CG (τ = 4 ms), paired with plain BiCGStab"), "preconditioner"),
    ("segmentation", 1.0, "cytosim", dict(color="tab:brown", marker="*", label="segmentation, θ = 1"), "segmentation"),
    ("segmentation", 0.5, "cytosim", dict(color="tab:pink", marker="*", label="segmentation, θ = ½"), "segmentation"),
]
WITHIN = 0.05  # the accuracy the cost table asks for


def noise_of(row):
    held = (row.get("solid_motion") or "best_fit") == "held"
    return (row.get("noise") or "cytosim") + ("+held" if held else "")


def cost_within(rows, time_key):
    """Processor time per simulated second of the largest τ below which every τ is within WITHIN, and
    whether it was reached (False: the smallest τ's cost, a lower bound)."""
    ok = sorted((r for r in rows if r["status"] == "ok"), key=lambda r: number(r["dt_s"]))
    best = None
    for r in ok:
        if abs(number(r["relative_error"])) > WITHIN:
            break
        best = r
    if best is None:
        return (number(ok[0][time_key]), False) if ok else (math.nan, False)
    return number(best[time_key]), True


def print_costs(rows, time_key):
    schemes = [("θ = 1, cytosim", 1.0, "cytosim"), ("θ = ½, cytosim", 0.5, "cytosim"), ("θ = 1, compensated", 1.0, "compensated"),
               ("θ = 1, compensated+held", 1.0, "compensated+held")]
    print(f"processor s per simulated s to stay within {WITHIN:.0%} (τ sweep):")
    ratios = [("cytosim/compensated", 2), ("cytosim/held", 3)]
    print(f"{'observable':<42}" + "".join(f"{name:>26}" for name, _, _ in schemes) + "".join(f"{n:>22}" for n, _ in ratios))
    for scene, observable, title in PANELS:
        mine = [r for r in rows if r["scene"] == scene and r["observable"] == observable and r["sweep"] == "dt"]
        costs = []
        for _, theta, noise in schemes:
            costs.append(cost_within([r for r in mine if number(r["theta"]) == theta and noise_of(r) == noise], time_key))
        cells = "".join(f"{('—' if math.isnan(c) else ('' if reached else '>') + f'{c:.3g}'):>26}" for c, reached in costs)
        for _, k in ratios:
            ratio = costs[0][0] / costs[k][0] if costs[k][1] and math.isfinite(costs[0][0]) else math.nan
            cells += f"{('—' if math.isnan(ratio) else ('>' if not costs[0][1] else '') + f'{ratio:.3g}'):>22}"
        print(f"{title:<42}{cells}")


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
    fig, axes = plt.subplots(3, 3, figsize=(15, 12))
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
        for sweep, theta, noise, style, what in SERIES:
            pts = [r for r in mine if r["sweep"] == sweep and (theta is None or number(r["theta"]) == theta) and noise_of(r) == noise]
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
                ax.annotate(f"fails τ={1e3 * number(r['dt_s']):g} ms θ={number(r['theta']):g} {noise_of(r)}", (x, 7),
                            textcoords="offset points", xytext=(4, -10), fontsize=6.5, color="red")
        ax.set_xlabel(("processor" if time_key.startswith("cpu") else "wall") + " time per simulated second (s)", fontsize=8)
        ax.set_ylabel("|relative error|", fontsize=8)
        ax.tick_params(labelsize=7)
        plain = matplotlib.ticker.FuncFormatter(lambda v, _: f"{v:g}")
        ax.xaxis.set_major_formatter(plain)
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    legend_ax = axes[-1]
    legend_ax.axis("off")
    for sweep, theta, noise, style, what in SERIES:
        legend_ax.plot([], [], linestyle="-" if sweep in ("dt", "tolerance") else "none", **style)
    legend_ax.plot([], [], linestyle="none", marker="o", color="0.3", markerfacecolor="white",
                   label="hollow: |error| < 2 standard errors")
    legend_ax.plot([], [], linestyle="none", marker="x", color="red", mew=2, label="acto::error (unstable)")
    legend_ax.legend(loc="center", fontsize=9, frameon=False,
                     title="labels: τ in ms, tolerance, preconditioner, segmentation\ndotted: 1% and 10%")
    fig.suptitle("acto: what accuracy costs in time (accuracy_cost; the exact answer, or the paper scene at τ = 0.25 ms, tolerance 1e-4)",
                 fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.savefig(out, dpi=72)
    print_costs(rows, time_key)
    print(out)


if __name__ == "__main__":
    main()
