#!/usr/bin/python3
"""A small synthetic campaign directory in acto_campaign's formats (docs/campaigns.md), for the
figure tests: campaign.json, runs.csv, every run's order_parameters.csv, done marker and two
frames, and the summary CSVs that `acto_campaign collect` writes, computed here with
numpy/scipy by the formats' definitions.

usage: make_figure_fixture.py OUT_DIR VERTICES_CSV

The signals are made up (smooth rises with valency and motor content, plus noise, seeded), so
that every figure has something to draw; the frames are copies of VERTICES_CSV (a snapshot of
80 filaments), so the runs have 80 filaments.
"""
import csv
import json
import math
import os
import shutil
import sys

import numpy as np
from scipy import stats

FILAMENTS = 80
TIME, RECORD = 40, 1.0
PARAMETERS = ["box", "crosslinkers", "dt", "filaments", "motors", "multilinkers", "seed", "steric", "time", "valency"]
BASE = {"filaments": FILAMENTS, "crosslinkers": FILAMENTS, "multilinkers": FILAMENTS, "box": 0.86,
        "time": TIME, "dt": 0.004, "steric": "on"}
GRID = {"motors": [1, FILAMENTS], "valency": [2, 4, 6]}
# State-diagram points: multilinker content x motor content at V = 6, multilinker content x valency at high motor.
POINTS = ([{"valency": 6, "motors": m, "multilinkers": ml} for m in (1, 40, 80) for ml in (40, 160)]
          + [{"valency": 6, "motors": 40, "multilinkers": 80}]
          + [{"valency": v, "motors": 80, "multilinkers": ml} for v in (2, 4) for ml in (40, 160)])
SEEDS = 3
COLUMNS = ["nodes", "edges", "density", "mean_degree", "average_clustering", "clique_number", "communities",
           "modularity", "assortativity", "mean_neighbor_degree", "betweenness_mean", "betweenness_max",
           "eigenvector_mean", "spectral_radius", "mean_shortest_path", "components", "largest_component",
           "rg", "asphericity", "shape", "clusters", "gel_fraction", "mean_cluster", "largest_cluster", "cluster_std"]


def planned_runs():
    """The product (last key fastest), then the points, each with every seed; parameters by flag name."""
    sets = [dict(BASE, motors=m, valency=v) for m in GRID["motors"] for v in GRID["valency"]]
    sets += [dict(BASE, **p) for p in POINTS]
    return [dict(s, seed=seed) for s in sets for seed in range(1, SEEDS + 1)]


def signals(p, rng):
    """One run's order parameters at every record time: made-up saturating rises."""
    t = np.arange(0, TIME + RECORD / 2, RECORD)
    v, m = p["valency"], p["motors"] / FILAMENTS
    ml = p["multilinkers"] / FILAMENTS
    rise = 1 - np.exp(-t / (8 + 20 * (1 - m)))
    noise = lambda s: s * rng.standard_normal(t.size)  # noqa: E731
    density = 0.05 + (0.04 + 0.05 * v * (0.2 + m) * ml / (0.5 + ml)) * rise + noise(0.004)
    n = FILAMENTS
    edges = np.round(density * n * (n - 1) / 2)
    density = 2 * edges / (n * (n - 1))
    largest = np.clip(0.2 + (0.1 * v + 0.2 * m) * rise + noise(0.02), 0, 1)
    clusters = np.maximum(1, np.round(12 - 8 * rise * (0.5 + m) + noise(0.8)))
    rows = {
        "nodes": np.full(t.size, n), "edges": edges, "density": density, "mean_degree": density * (n - 1),
        "average_clustering": 0.45 + 0.3 * rise * (0.3 + m) + noise(0.01),
        "clique_number": np.round(4 + v * (0.5 + m) * rise + noise(0.4)),
        "communities": np.round(6 + 2 * v * m * rise + noise(0.5)),
        "modularity": 0.5 - 0.2 * rise + noise(0.01),
        "assortativity": 0.2 + 0.3 * rise * (1 - m * (v > 3)) + noise(0.02),
        "mean_neighbor_degree": density * (n - 1) * (1.2 + 0.1 * rise) + noise(0.2),
        "betweenness_mean": 0.02 / (1 + 3 * rise) + noise(0.001), "betweenness_max": 0.2 - 0.1 * rise + noise(0.01),
        "eigenvector_mean": 0.08 + 0.02 * rise + noise(0.002), "spectral_radius": density * n * 1.3 + noise(0.1),
        "mean_shortest_path": 4 - 1.5 * rise + noise(0.05),
        "components": np.maximum(1, np.round(3 - 2 * rise + noise(0.3))),
        "largest_component": np.minimum(n, np.round(n * (0.9 + 0.1 * rise))),
        "rg": 0.35 + noise(0.002 + 0.01 * m), "asphericity": 0.05 + np.abs(noise(0.01 + 0.02 * m)),
        "shape": 0.01 + noise(0.005 + 0.01 * m),
        "clusters": clusters, "gel_fraction": np.clip(largest + 0.1, 0, 1), "mean_cluster": largest / clusters,
        "largest_cluster": largest, "cluster_std": largest / (1 + clusters) + np.abs(noise(0.005)),
    }
    return t, rows


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)


def text(x):
    return "" if x is None or (isinstance(x, float) and not math.isfinite(x)) else repr(float(x)) if isinstance(x, float) else str(x)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    out, vertices = sys.argv[1], sys.argv[2]
    if os.path.exists(out):
        shutil.rmtree(out)
    os.makedirs(os.path.join(out, "summary"))
    campaign = {"base": BASE, "grid": GRID, "points": POINTS, "seeds": SEEDS,
                "record": {"frame-interval": TIME, "record-interval": RECORD, "checkpoint-interval": 10}}
    with open(os.path.join(out, "campaign.json"), "w") as f:
        json.dump(campaign, f, indent=2)
    runs = planned_runs()
    rng = np.random.RandomState(36)
    table, data = [], []
    for task, p in enumerate(runs):
        d = f"runs/{task:06d}"
        os.makedirs(os.path.join(out, d, "frames"))
        for frame in ("000000.csv", "000001.csv"):  # t = 0 and t = TIME (frame interval TIME)
            shutil.copy(vertices, os.path.join(out, d, "frames", frame))
        t, rows = signals(p, rng)
        write_csv(os.path.join(out, d, "order_parameters.csv"), ["time"] + COLUMNS,
                  [[text(float(t[i]))] + [text(float(rows[c][i])) for c in COLUMNS] for i in range(t.size)])
        with open(os.path.join(out, d, "done"), "w") as f:
            f.write("elapsed_s=1.5\n")
        table.append([task, d] + [p[k] for k in PARAMETERS])
        data.append((p, t, rows))
    write_csv(os.path.join(out, "runs.csv"), ["task", "dir"] + PARAMETERS, table)
    write_summary(os.path.join(out, "summary"), data)


def write_summary(out, data):
    group_keys = [k for k in PARAMETERS if k != "seed"]
    groups = {}
    for p, t, rows in data:
        groups.setdefault(tuple(p[k] for k in group_keys), []).append((t, rows))
    series, state, pmf, counts = [], [], [], []
    for key, members in groups.items():
        t = members[0][0]
        counts.append(list(key) + [len(members), len(members)])
        n = len(members)
        tq = stats.t.ppf(0.95, n - 1)
        for i in range(t.size):
            row = list(key) + [text(float(t[i])), n]
            for c in COLUMNS:
                x = np.array([rows[c][i] for _, rows in members], dtype=float)
                mean, sd = x.mean(), x.std(ddof=1)
                half = tq * sd / math.sqrt(n)
                row += [text(mean), text(sd), text(mean - half), text(mean + half)]
            series.append(row)
        last = t > t[-1] - 20
        row = list(key) + [n]
        for c in COLUMNS:
            x = np.array([rows[c][last].mean() for _, rows in members])
            row += [text(x.mean()), text(x.std(ddof=1))]
        state.append(row)
        for c in ("mean_neighbor_degree", "mean_cluster"):
            x = np.concatenate([rows[c] for _, rows in members])
            x = x[np.isfinite(x)]  # an undefined value (an empty field) is no sample
            grid = np.linspace(x.min(), x.max(), 200)
            density = stats.gaussian_kde(x)(grid)
            for g, d in zip(grid, density):
                pmf.append(list(key) + [c, text(g), text(d), text(-math.log(d / density.max()))])
    stat_columns = [f"{c}_{s}" for c in COLUMNS for s in ("mean", "sd", "lo", "hi")]
    write_csv(os.path.join(out, "timeseries.csv"), group_keys + ["time", "n"] + stat_columns, series)
    write_csv(os.path.join(out, "state.csv"), group_keys + ["n"] + [f"{c}_{s}" for c in COLUMNS for s in ("mean", "sd")], state)
    write_csv(os.path.join(out, "pmf.csv"), group_keys + ["observable", "x", "density", "pmf"], pmf)
    write_csv(os.path.join(out, "groups.csv"), group_keys + ["runs_done", "runs_planned"], counts)
    everything = np.array([[rows[c][i] for c in COLUMNS] for _, t, rows in data for i in range(t.size)], dtype=float)
    r = np.full((len(COLUMNS), len(COLUMNS)), np.nan)
    for i in range(len(COLUMNS)):  # over the rows where both are defined; a constant column: empty
        for j in range(len(COLUMNS)):
            both = np.isfinite(everything[:, i]) & np.isfinite(everything[:, j])
            a, b = everything[both, i], everything[both, j]
            if a.size > 1 and a.std() > 0 and b.std() > 0:
                r[i, j] = np.corrcoef(a, b)[0, 1]
    write_csv(os.path.join(out, "correlation.csv"), ["parameter"] + COLUMNS,
              [[c] + [text(float(v)) for v in r[i]] for i, c in enumerate(COLUMNS)])


if __name__ == "__main__":
    main()
