#!/usr/bin/python3
"""Figures of an acto_paper_scene run directory (Debian's python3-matplotlib).

usage: plot_run.py DIR [--times t1,t2,...]

Writes DIR/figures/order_parameters.png (time signals of the network order parameters, like
the paper's Figs. 6-8) and DIR/figures/filaments.png (the filaments at chosen times, coloured
by height, like Fig. 3; default times: start, middle, end).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_run.py: {path}: no rows")
    return rows


def number(text):
    return float(text) if text not in ("", None) else math.nan


def plot_signals(run, out):
    rows = read_csv(os.path.join(run, "order_parameters.csv"))
    t = [number(r["time"]) for r in rows]
    panels = [("density", "graph density"), ("average_clustering", "average clustering"),
              ("clique_number", "clique number"), ("modularity", "CNM modularity"),
              ("assortativity", "assortativity"), ("betweenness_mean", "mean betweenness"),
              ("eigenvector_mean", "mean eigenvector centrality"), ("mean_shortest_path", "mean shortest path"),
              ("gel_fraction", "gel fraction"), ("largest_cluster", "largest cluster / N"),
              ("rg", "radius of gyration (µm)"), ("asphericity", "asphericity")]
    panels = [(k, label) for k, label in panels if k in rows[0]]
    cols = 4
    fig, axes = plt.subplots(math.ceil(len(panels) / cols), cols, figsize=(14, 3 * math.ceil(len(panels) / cols)),
                             squeeze=False)
    for ax, (key, label) in zip(axes.flat, panels):
        ax.plot(t, [number(r[key]) for r in rows], lw=1.2)
        ax.set_title(label, fontsize=10)
        ax.set_xlabel("time (s)")
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "order_parameters.png"), dpi=90)
    plt.close(fig)


def plot_filaments(run, out, times):
    frames = sorted(f for f in os.listdir(os.path.join(run, "frames")) if f.endswith(".csv"))
    if not frames:
        sys.exit(f"plot_run.py: {run}/frames: no frames")
    interval = None
    rows = read_csv(os.path.join(run, "order_parameters.csv"))
    last_time = number(rows[-1]["time"])
    # Frame k is at k × frame interval; infer the interval from the frame count and last time.
    if len(frames) > 1:
        interval = last_time / (len(frames) - 1)
    chosen = []
    for t in times or [0, last_time / 2, last_time]:
        k = 0 if not interval else min(len(frames) - 1, round(t / interval))
        chosen.append((k * (interval or 0), frames[k]))
    fig = plt.figure(figsize=(5 * len(chosen), 5))
    for i, (t, name) in enumerate(chosen):
        ax = fig.add_subplot(1, len(chosen), i + 1, projection="3d")
        by_filament = {}
        for r in read_csv(os.path.join(run, "frames", name)):
            by_filament.setdefault(int(r["filament"]), []).append((float(r["x"]), float(r["y"]), float(r["z"])))
        for points in by_filament.values():
            xs, ys, zs = zip(*points)
            ax.plot(xs, ys, zs, lw=0.8, color=plt.cm.viridis(0.5 + 0.5 * sum(zs) / len(zs)))
        ax.set_title(f"t = {t:.0f} s", fontsize=11)
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_zticks([])
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    fig.savefig(os.path.join(out, "filaments.png"), dpi=80)
    plt.close(fig)


def main(argv):
    if len(argv) < 2 or argv[1].startswith("-"):
        sys.exit(__doc__)
    run = argv[1]
    times = None
    if len(argv) > 3 and argv[2] == "--times":
        times = [float(x) for x in argv[3].split(",")]
    out = os.path.join(run, "figures")
    os.makedirs(out, exist_ok=True)
    plot_signals(run, out)
    plot_filaments(run, out, times)
    print(f"figures written to {out}/order_parameters.png and {out}/filaments.png")


if __name__ == "__main__":
    main(sys.argv)
