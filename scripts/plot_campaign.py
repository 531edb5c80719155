#!/usr/bin/python3
"""Figures of a campaign directory, like the seed paper's (Debian's python3-matplotlib, numpy, scipy).

usage: plot_campaign.py DIR [--out FIGDIR] [--draw-graph EXE] [--format png[,pdf,svg]] [--dpi N]

Reads what `acto_campaign collect DIR` wrote (DIR/summary/*.csv), DIR/runs.csv, DIR/campaign.json
and the finished runs' order_parameters.csv (formats: docs/campaigns.md), and writes into FIGDIR
(default DIR/figures):
  fig4_graphs       proximity graphs of snapshots (with --draw-graph: acto_draw_graph's SVGs and
                    layouts in FIGDIR/fig4/, and this drawing of them)
  fig5_correlation  Pearson correlations, ordered by correlation distance, families marked
  fig6_network      average clustering, clique number, communities against time
  fig7_assortativity, fig8_density
  fig9_pmf          PMFs of the mean neighbour degree and the mean cluster size
  fig10_state       state diagrams from the last 20 s (where the campaign has the axes)
  figS1_rg_cdf, figS2_psd (Welch), figS3_gelation
  findings.md       the numbers behind the paper's comparisons, per valency and motor content
Time signals: one line per valency (the mean, with its 90% confidence band), one column per
motor content, low on the left. The groups drawn as series are the campaign's grid (base x
grid); points (state-diagram runs) enter Figs. 5 and 10 only. A figure whose data the campaign
does not have is skipped, with the reason on stdout.
One file, not a package: the figures share the campaign's reading and the series' styling.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import LinearSegmentedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from scipy import signal as sps  # noqa: E402
from scipy import stats  # noqa: E402
from scipy.cluster import hierarchy  # noqa: E402
from scipy.spatial.distance import squareform  # noqa: E402

LABEL = {
    "nodes": "nodes (filaments)", "edges": "edges (filament pairs)", "density": "graph density",
    "mean_degree": "mean degree (neighbours)", "average_clustering": "average clustering",
    "clique_number": "clique number (filaments)", "communities": "communities (CNM)", "modularity": "modularity Q",
    "assortativity": "degree assortativity", "mean_neighbor_degree": "mean neighbour degree (neighbours)",
    "betweenness_mean": "mean betweenness (normalised)", "betweenness_max": "largest betweenness (normalised)",
    "eigenvector_mean": "mean eigenvector centrality", "spectral_radius": "spectral radius λ_max",
    "mean_shortest_path": "mean shortest path (edges)", "components": "components",
    "largest_component": "largest component (filaments)", "rg": "radius of gyration R_g (µm)",
    "asphericity": "asphericity Δ", "shape": "shape parameter S", "clusters": "number of clusters",
    "gel_fraction": "gel fraction", "mean_cluster": "mean cluster size (fraction of filaments)",
    "largest_cluster": "largest cluster (fraction of filaments)", "cluster_std": "s.d. of cluster size (fraction of filaments)",
}
SHORT = {"rg": "R_g", "asphericity": "Δ", "shape": "S"}
PSD_UNIT = {"rg": "µm²/Hz", "asphericity": "1/Hz", "shape": "1/Hz"}
POLYMER = ["rg", "asphericity", "shape"]
GELATION = ["clusters", "gel_fraction", "mean_cluster", "largest_cluster", "cluster_std"]
FAMILY_COLOUR = {"network": "#d7301f", "polymer": "#7f7f7f", "gelation": "#7b3294"}
# acto_draw_graph's betweenness ramp, so that the PNG and the SVG agree.
PURPLES = LinearSegmentedColormap.from_list("acto_purples", ["#efedf5", "#9e9ac8", "#54278f", "#2d005a"])

plt.rcParams.update({"font.size": 10, "axes.titlesize": 10.5, "axes.labelsize": 10, "legend.fontsize": 9,
                     "figure.dpi": 100, "savefig.bbox": "tight"})


def fail(message):
    sys.stderr.write(f"plot_campaign.py: {message}\n")
    sys.exit(2)


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def canon(value):
    """A parameter's value as one comparable string: numbers by value ("2" = "2.0"), switches as on/off."""
    if isinstance(value, bool):
        return "on" if value else "off"
    text = str(value).strip()
    if text.lower() in ("true", "on"):
        return "on"
    if text.lower() in ("false", "off"):
        return "off"
    x = number(text)
    return repr(x) if math.isfinite(x) else text


def read_rows(path):
    """Header and rows of a CSV, as lists: a header may repeat a name (a `time` parameter beside the time column)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        fail(f"{path}: empty")
    return rows[0], rows[1:]


# acto_paper_scene's defaults: a flag that only some points set is an empty field in the other runs.
DEFAULTS = {"filaments": 1000, "motors": 1000, "crosslinkers": 1000, "multilinkers": 1000, "valency": 6, "box": 2,
            "time": 600, "run_time": 600}
# The summaries call the runs' length `run_time`, beside the rows' own `time`; runs.csv calls it `time`.
RUNS_COLUMN = {"run_time": "time"}


class Group:
    """The runs that share every parameter but the seed."""

    def __init__(self, names, values):
        self.names = tuple(names)
        self.values = tuple(canon(v) for v in values)
        self.param = dict(zip(self.names, self.values))

    def key(self):
        return self.values

    def num(self, name, default=math.nan):
        value = self.param.get(name, "")
        return number(value) if value != "" else DEFAULTS.get(name, default)

    def motor_content(self):
        return self.num("motors") / self.num("filaments", 1.0)

    def multilinker_content(self):
        return self.num("multilinkers") / self.num("filaments", 1.0)

    def valency(self):
        return int(self.num("valency", 0))


class Campaign:
    """DIR's plan, summaries and finished runs, read once."""

    def __init__(self, root):
        self.root = root
        header, rows = read_rows(os.path.join(root, "runs.csv"))
        if header[:2] != ["task", "dir"]:
            fail(f"{root}/runs.csv: expected the columns task,dir first, found {','.join(header[:2])}")
        self.parameters = header[2:]
        self.runs = [dict(zip(header, r)) for r in rows]
        spec_path = os.path.join(root, "campaign.json")
        self.spec = json.load(open(spec_path)) if os.path.exists(spec_path) else None
        self.summary = os.path.join(root, "summary")
        if not os.path.isdir(self.summary):
            fail(f"{self.summary}: no summary (run `acto_campaign collect {root}` first)")
        self.series = self._read_timeseries()
        self.groups = list(self.series.values())
        self.chosen = series_groups(self)
        self._run_cache = {}

    def path(self, name):
        return os.path.join(self.summary, name)

    def _read_timeseries(self):
        path = self.path("timeseries.csv")
        if not os.path.exists(path):
            fail(f"{path}: missing (run `acto_campaign collect {self.root}`)")
        header, rows = read_rows(path)
        n_at = header.index("n")
        names, columns = header[:n_at - 1], header[n_at + 1:]
        parameters = [c[:-5] for c in columns if c.endswith("_mean")]
        series = {}
        for r in rows:
            g = Group(names, r[:n_at - 1])
            entry = series.setdefault(g.key(), {"group": g, "rows": []})
            entry["rows"].append(r)
        for entry in series.values():
            body = np.array([[number(x) for x in r[n_at - 1:]] for r in entry["rows"]], dtype=float)
            entry["time"], entry["n"] = body[:, 0], body[:, 1]
            for i, p in enumerate(parameters):
                entry[p] = body[:, 2 + 4 * i: 6 + 4 * i].T  # mean, sd, lo, hi
            del entry["rows"]
        self.order_parameters = parameters
        return series

    def runs_of(self, group):
        """The finished runs (a `done` marker) of a group."""
        out = []
        for run in self.runs:
            values = [run.get(RUNS_COLUMN.get(n, n), "") for n in group.names]
            if tuple(canon(v) for v in values) == group.key() and os.path.exists(os.path.join(self.root, run["dir"], "done")):
                out.append(run)
        return out

    def run_table(self, run):
        """A run's order_parameters.csv: column name -> array."""
        d = run["dir"]
        if d not in self._run_cache:
            header, rows = read_rows(os.path.join(self.root, d, "order_parameters.csv"))
            body = np.array([[number(x) for x in r] for r in rows], dtype=float).reshape(len(rows), len(header))
            self._run_cache[d] = {h: body[:, i] for i, h in enumerate(header)}
        return self._run_cache[d]


def series_groups(c):
    """The groups of the campaign's grid (base x grid), without the state-diagram points."""
    groups = [e["group"] for e in c.series.values()]
    if not c.spec:
        return groups
    base, grid = c.spec.get("base", {}), c.spec.get("grid", {})
    keep = []
    for g in groups:
        param = {RUNS_COLUMN.get(k, k): v for k, v in g.param.items()}  # runs.csv's names, as the campaign file's
        fits = all(canon(v) == param[k] for k, v in base.items() if k not in grid and k in param)
        fits = fits and all(param[k] in {canon(x) for x in vs} for k, vs in grid.items() if k in param)
        if fits:
            keep.append(g)
    # A key only points set keeps its default in the grid's runs: the value most of them share.
    for k in {k for p in c.spec.get("points", []) for k in p} - set(base) - set(grid):
        k = {v: n for n, v in RUNS_COLUMN.items()}.get(k, k)
        values = [g.param.get(k) for g in keep]
        if values:
            mode = max(set(values), key=values.count)
            keep = [g for g in keep if g.param.get(k) == mode]
    return keep or groups


def ratio(m):
    """A content as the paper writes it: 0.01 -> "1 : 100", 2 -> "2 : 1"."""
    if not math.isfinite(m) or m <= 0:
        return "0"
    return f"1 : {1 / m:.3g}" if m < 1 else f"{m:.3g} : 1"


def motor_title(m, contents):
    words = ""
    if len(contents) == 2:
        words = "low motor content, " if m == min(contents) else "high motor content, "
    return f"{words}motor : filament = {ratio(m)}"


class Lines:
    """One line per valency (and per any other parameter the grid varies): colour by valency."""

    def __init__(self, groups):
        self.other = sorted({n for g in groups for n in g.names if n not in ("motors", "valency")
                             and len({h.param.get(n) for h in groups}) > 1})
        self.valencies = sorted({g.valency() for g in groups})
        cmap = plt.get_cmap("viridis")
        span = max(len(self.valencies) - 1, 1)
        self.colour = {v: cmap(0.8 * i / span) for i, v in enumerate(self.valencies)}  # viridis above 0.8 is too pale on white
        others = sorted({tuple(g.param.get(n) for n in self.other) for g in groups})
        self.dash = {o: ["-", "--", ":", "-."][i % 4] for i, o in enumerate(others)}

    def style(self, g):
        o = tuple(g.param.get(n) for n in self.other)
        label = f"V = {g.valency()}" + "".join(f", {n} {g.num(n):g}" for n in self.other)
        return {"color": self.colour[g.valency()], "linestyle": self.dash[o], "label": label}

    def legend(self, axes):
        """Every line's handle once, by valency (a panel may lack some)."""
        found = {}
        for ax in np.ravel(axes):
            for h, label in zip(*ax.get_legend_handles_labels()):
                found.setdefault(label, h)
        labels = sorted(found, key=lambda s: [int(w) if w.isdigit() else w for w in s.replace(",", " ").split()])
        return [found[x] for x in labels], labels

    @staticmethod
    def order(groups):
        return sorted(groups, key=lambda g: (g.valency(), g.values))


def panels(c):
    """Motor contents of the series (columns of the time-signal figures), and each one's groups."""
    contents = sorted({g.motor_content() for g in c.chosen})
    return [(m, Lines.order([g for g in c.chosen if g.motor_content() == m])) for m in contents]


def save(fig, out, name, formats, dpi, written):
    for ext in formats:
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=dpi)
    plt.close(fig)
    written.append(name)


def letter(ax, i):
    ax.text(0.01, 0.98, f"({chr(ord('a') + i)})", transform=ax.transAxes, va="top", ha="left", fontweight="bold")


def draw_signal(ax, c, g, name, lines):
    e = c.series[g.key()]
    mean, _, lo, hi = e[name]
    st = lines.style(g)
    ax.plot(e["time"], mean, lw=1.4, **st)
    if np.isfinite(lo).any():
        ax.fill_between(e["time"], lo, hi, color=st["color"], alpha=0.18, lw=0)


def pooled(c, g, name):
    values = [c.run_table(r).get(name, np.array([])) for r in c.runs_of(g)]
    x = np.concatenate(values) if values else np.array([])
    return x[np.isfinite(x)]


def draw_cdf(ax, c, g, name, lines):
    x = np.sort(pooled(c, g, name))
    if x.size:
        ax.step(x, np.arange(1, x.size + 1) / x.size, where="post", lw=1.4, **lines.style(g))


def mean_psd(c, g, name):
    """Welch's PSD of each finished run's signal, averaged over the group's runs."""
    spectra, freq = [], None
    for run in c.runs_of(g):
        t = c.run_table(run)
        x, time = t.get(name), t.get("time")
        if x is None or x.size < 8 or not np.isfinite(x).all():
            continue
        fs = 1.0 / np.median(np.diff(time))
        f, p = sps.welch(x, fs=fs, nperseg=min(x.size, 128), detrend="constant")
        if freq is None or (f.size == freq.size and np.allclose(f, freq)):
            freq = f
            spectra.append(p)
    return (freq, np.mean(spectra, axis=0)) if spectra else (None, None)


def draw_psd(ax, c, g, name, lines):
    f, p = mean_psd(c, g, name)
    if f is not None:
        ax.loglog(f[1:], p[1:], lw=1.3, **lines.style(g))


def row_label(kind, name):
    if kind == "signal":
        return LABEL.get(name, name), "time (s)"
    if kind == "cdf":
        return "cumulative probability", LABEL.get(name, name)
    return f"PSD of {SHORT.get(name, name)} ({PSD_UNIT.get(name, '1/Hz')})", "frequency (Hz)"


def panel_figure(c, rows, title):
    """Rows of (kind, order parameter), one column per motor content: the layout of Figs. 6-8, S1-S3."""
    cols = panels(c)
    lines = Lines(c.chosen)
    contents = [m for m, _ in cols]
    fig, axes = plt.subplots(len(rows), len(cols), figsize=(5.0 * len(cols) + 1.6, 2.9 * len(rows) + 0.6), squeeze=False)
    draw = {"signal": draw_signal, "cdf": draw_cdf, "psd": draw_psd}
    for r, (kind, name) in enumerate(rows):
        ylabel, xlabel = row_label(kind, name)
        for k, (m, groups) in enumerate(cols):
            ax = axes[r][k]
            for g in groups:
                draw[kind](ax, c, g, name, lines)
            ax.set_xlabel(xlabel)
            ax.set_ylabel(textwrap.fill(ylabel, 30))
            ax.grid(alpha=0.25)
            if r == 0:
                ax.set_title(motor_title(m, contents))
            letter(ax, r * len(cols) + k)
    fig.legend(*lines.legend(axes), loc="center right", frameon=False, title="multilinker\nvalency")
    fig.suptitle(title, fontsize=12)
    fig.tight_layout(rect=(0, 0, 1 - 1.4 / fig.get_figwidth(), 0.97))
    return fig


def family(name):
    return "polymer" if name in POLYMER else "gelation" if name in GELATION else "network"


def correlation_figure(c):
    path = c.path("correlation.csv")
    if not os.path.exists(path):
        return None, "no summary/correlation.csv"
    header, rows = read_rows(path)
    names = header[1:]
    r = np.array([[number(x) for x in row[1:]] for row in rows], dtype=float)
    keep = [i for i in range(len(names)) if np.isfinite(np.delete(r[i], i)).any()]  # constant parameters: empty rows
    names, r = [names[i] for i in keep], r[np.ix_(keep, keep)]
    if len(names) < 3:
        return None, "fewer than three non-constant order parameters"
    r = np.nan_to_num((r + r.T) / 2, nan=0.0)
    np.fill_diagonal(r, 1.0)
    distance = np.clip(1.0 - r, 0.0, 2.0)  # correlation distance
    link = hierarchy.linkage(squareform(distance, checks=False), method="average", optimal_ordering=True)
    order = hierarchy.leaves_list(link)
    names, r = [names[i] for i in order], r[np.ix_(order, order)]
    n = len(names)
    # Geometry in inches: labels left and below, the dendrogram above, the colour bar right.
    side, left, bottom, top, right = 0.3 * n, 2.3, 2.5, 1.5, 1.6
    width, height = left + side + right, bottom + side + top
    fig = plt.figure(figsize=(width, height))
    heat = fig.add_axes((left / width, bottom / height, side / width, side / height))
    image = heat.imshow(r, cmap="RdBu_r", vmin=-1, vmax=1, interpolation="nearest")
    labels = [LABEL.get(x, x).split(" (")[0] for x in names]
    heat.set_xticks(range(n), labels, rotation=90, fontsize=8)
    heat.set_yticks(range(n), labels, fontsize=8)
    for ticks in (heat.get_xticklabels(), heat.get_yticklabels()):
        for tick, name in zip(ticks, names):
            tick.set_color(FAMILY_COLOUR[family(name)])
    # The families as brackets of colour beside the rows (the paper's brackets).
    for i, name in enumerate(names):
        heat.add_patch(plt.Rectangle((n - 0.5 + 0.3, i - 0.5), 0.6, 1, color=FAMILY_COLOUR[family(name)], clip_on=False))
    bar = fig.colorbar(image, cax=fig.add_axes(((left + side + 0.45) / width, bottom / height, 0.18 / width, side / height)))
    bar.set_label("Pearson correlation r")
    fig.legend(handles=[Patch(color=v, label=f"{k} theory" if k != "polymer" else "polymer physics")
                        for k, v in FAMILY_COLOUR.items()], loc="upper left", bbox_to_anchor=(0.01, 0.99),
               frameon=False, title="family (tick and bracket colour)")
    tree = fig.add_axes((left / width, (bottom + side + 0.05) / height, side / width, (top - 0.45) / height))
    hierarchy.dendrogram(link, ax=tree, no_labels=True, color_threshold=0, above_threshold_color="#555555")
    tree.set_xlim(0, 10 * n)  # leaves at 5, 15, ...: one per heat-map column
    tree.set_axis_off()
    tree.set_title("order parameters by correlation distance 1 − r (average linkage)")
    return fig, None


def read_state(c):
    path = c.path("state.csv")
    if not os.path.exists(path):
        return None
    header, rows = read_rows(path)
    n_at = header.index("n")
    out = []
    for row in rows:
        g = Group(header[:n_at], row[:n_at])
        out.append((g, {h: number(x) for h, x in zip(header[n_at:], row[n_at:])}))
    return out


def best_slice(state, x_of, y_of, free):
    """The groups that share every parameter outside `free`, with the most distinct (x, y) cells."""
    slices = {}
    for g, values in state:
        rest = tuple((n, v) for n, v in zip(g.names, g.values) if n not in free)
        slices.setdefault(rest, {})[(x_of(g), y_of(g))] = (g, values)
    best = max(slices.items(), key=lambda kv: len(kv[1]), default=(None, {}))
    cells = best[1]
    xs, ys = sorted({k[0] for k in cells}), sorted({k[1] for k in cells})
    return (best[0], cells, xs, ys) if len(xs) >= 2 and len(ys) >= 2 else None


def slice_group(rest):
    """The parameters a slice's groups share, as a Group (for its contents and valency)."""
    return Group([n for n, _ in rest], [v for _, v in rest])


def draw_state(ax, fig, found, value, xlabel, ylabel, yticks, cbar, title):
    rest, cells, xs, ys = found
    grid = np.full((len(ys), len(xs)), np.nan)
    for (x, y), (g, values) in cells.items():
        grid[ys.index(y), xs.index(x)] = value(g, values)
    cmap = plt.get_cmap("magma").copy()
    cmap.set_bad("#d9d9d9")  # a condition the campaign did not run
    image = ax.imshow(np.ma.masked_invalid(grid), origin="lower", cmap=cmap, aspect="auto")
    finite = grid[np.isfinite(grid)]
    middle = (finite.min() + finite.max()) / 2 if finite.size else 0
    for i in range(len(ys)):
        for j in range(len(xs)):
            if np.isfinite(grid[i, j]):
                ax.text(j, i, f"{grid[i, j]:.3g}", ha="center", va="center", fontsize=8,
                        color="black" if grid[i, j] > middle else "white")
    ax.set_xticks(range(len(xs)), [ratio(x) for x in xs])
    ax.set_yticks(range(len(ys)), [yticks(y) for y in ys])
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    fig.colorbar(image, ax=ax, fraction=0.05).set_label(cbar)


def state_figure(c):
    state = read_state(c)
    if state is None:
        return None, "no summary/state.csv"
    ab = best_slice(state, Group.multilinker_content, Group.motor_content, {"multilinkers", "motors"})
    cc = best_slice(state, Group.multilinker_content, Group.valency, {"multilinkers", "valency"})
    if not ab and not cc:
        return None, "no two-dimensional slice (multilinker content x motor content or x valency)"
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.6))
    xl = "multilinker : filament"
    if ab:
        v = slice_group(ab[0]).valency()
        draw_state(axes[0], fig, ab, lambda g, s: s.get("density_mean", math.nan), xl, "motor : filament", ratio,
                   "graph density (last 20 s)", f"(a) graph density, V = {v}")
        draw_state(axes[1], fig, ab, lambda g, s: s.get("assortativity_mean", math.nan), xl, "motor : filament", ratio,
                   "degree assortativity (last 20 s)", f"(b) assortativity, V = {v}")
    else:
        for ax in axes[:2]:
            ax.text(0.5, 0.5, "no multilinker x motor content slice", ha="center", transform=ax.transAxes)
            ax.set_axis_off()
    if cc:
        content = slice_group(cc[0]).motor_content()
        draw_state(axes[2], fig, cc, lambda g, s: s.get("clique_number_mean", math.nan) / g.num("filaments", 1.0), xl,
                   "multilinker valency V", lambda y: f"{y:d}", "clique number / filaments (last 20 s)",
                   f"(c) clique number / filaments, motor : filament = {ratio(content)}")
    else:
        axes[2].text(0.5, 0.5, "no multilinker content x valency slice", ha="center", transform=axes[2].transAxes)
        axes[2].set_axis_off()
    fig.suptitle("State diagrams: means over each run's last 20 s, then over the runs", fontsize=12)
    fig.tight_layout()
    return fig, None


def pmf_figure(c):
    path = c.path("pmf.csv")
    if not os.path.exists(path):
        return None, "no summary/pmf.csv"
    header, rows = read_rows(path)
    at = header.index("observable")
    curves = {}
    for row in rows:
        key = (tuple(canon(v) for v in row[:at]), row[at])
        curves.setdefault(key, []).append((number(row[at + 1]), number(row[at + 3])))
    observables = [o for o in ("mean_neighbor_degree", "mean_cluster") if any(k[1] == o for k in curves)]
    if not observables:
        return None, "pmf.csv holds neither mean_neighbor_degree nor mean_cluster"
    cols, lines = panels(c), Lines(c.chosen)
    contents = [m for m, _ in cols]
    fig, axes = plt.subplots(len(observables), len(cols), figsize=(5.0 * len(cols) + 1.6, 3.1 * len(observables) + 0.6),
                             squeeze=False)
    for r, obs in enumerate(observables):
        for k, (m, groups) in enumerate(cols):
            ax = axes[r][k]
            for g in groups:
                xy = np.array(curves.get((g.key(), obs), []))
                if xy.size:
                    ax.plot(xy[:, 0], xy[:, 1], lw=1.4, **lines.style(g))
            ax.set_xlabel(LABEL[obs])
            ax.set_ylabel("PMF (k_BT)")
            ax.grid(alpha=0.25)
            if r == 0:
                ax.set_title(motor_title(m, contents))
            letter(ax, r * len(cols) + k)
    fig.legend(*lines.legend(axes), loc="center right", frameon=False, title="multilinker\nvalency")
    fig.suptitle("Potentials of mean force, −ln(P/P_max), from Gaussian KDEs of every recorded row", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1 - 1.4 / fig.get_figwidth(), 0.96))
    return fig, None


def frame_interval(c):
    record = (c.spec or {}).get("record", {})
    return float(record.get("frame-interval", 1.0))


def graph_snapshots(c):
    """The paper's Fig. 4: lowest and highest valency at the highest motor content, the first finished
    run of each, at the frame nearest t = 1 s and at its last frame."""
    cols = panels(c)
    if not cols:
        return []
    groups = cols[-1][1]
    picks = []
    for g in ([groups[0], groups[-1]] if len(groups) > 1 else groups):
        for run in sorted(c.runs_of(g), key=lambda r: int(r["task"])):
            frames_dir = os.path.join(c.root, run["dir"], "frames")
            frames = sorted(f for f in os.listdir(frames_dir) if f.endswith(".csv")) if os.path.isdir(frames_dir) else []
            if frames:
                at = {f: int(f[:-4]) * frame_interval(c) for f in frames}
                early = min(frames, key=lambda f: abs(at[f] - 1.0))  # the paper's t0 = 1 s, or the nearest frame
                for f in dict.fromkeys([early, frames[-1]]):
                    picks.append((g, run, os.path.join(frames_dir, f), at[f]))
                break
    return picks


def read_layout(prefix):
    _, nodes = read_rows(prefix + ".layout.csv")
    _, edges = read_rows(prefix + ".edges.csv")
    xy = np.array([[number(r[1]), number(r[2])] for r in nodes])
    degree = np.array([number(r[3]) for r in nodes])
    betweenness = np.array([number(r[4]) for r in nodes])
    pairs = np.array([[int(r[0]), int(r[1])] for r in edges], dtype=int).reshape(-1, 2)
    return xy, degree, betweenness, pairs


def draw_graph(ax, layout, b_max, title):
    xy, degree, betweenness, pairs = layout
    n = len(degree)
    if pairs.size:
        alpha = min(0.6, max(0.02, 1500.0 / len(pairs)))  # as acto_draw_graph's SVG
        ax.add_collection(LineCollection(xy[pairs], colors="#6b6b6b", linewidths=0.4, alpha=alpha, zorder=1))
    order = np.argsort(betweenness, kind="stable")
    area = 4 + 90 * degree / max(degree.max(), 1) * min(1.0, 30 / math.sqrt(n))
    image = ax.scatter(xy[order, 0], xy[order, 1], s=area[order], c=betweenness[order], cmap=PURPLES, vmin=0, vmax=b_max,
                       edgecolors="#202020", linewidths=0.25, zorder=2)
    density = 2 * len(pairs) / (n * (n - 1)) if n > 1 else 0
    ax.set_title(f"{title}\ndensity {density:.3g}, mean degree {2 * len(pairs) / max(n, 1):.1f}")
    ax.set_xlim(-0.02, 1.02)
    ax.set_ylim(1.02, -0.02)  # y downwards, as in the SVG
    ax.set_aspect("equal")
    ax.set_axis_off()
    return image


def graph_figure(c, exe, out):
    picks = graph_snapshots(c)
    if not exe:
        return None, "no --draw-graph EXE (acto_draw_graph) given"
    if not picks:
        return None, "no finished run with frames"
    folder = os.path.join(out, "fig4")
    os.makedirs(folder, exist_ok=True)
    prefixes = []
    for g, run, frame, t in picks:
        prefix = os.path.join(folder, f"v{g.valency()}_task{int(run['task']):06d}_t{t:g}")
        subprocess.run([exe, "--layout", prefix + ".layout.csv", "--edge-list", prefix + ".edges.csv", frame], check=True)
        prefixes.append(prefix)
    layouts = [read_layout(p) for p in prefixes]
    b_max = max([lay[2].max() for lay in layouts if lay[2].size] + [1e-12])
    for (g, run, frame, t), prefix in zip(picks, prefixes):  # the same layout (same seed), on the shared colour scale
        subprocess.run([exe, "--svg", prefix + ".svg", "--betweenness-max", f"{b_max:.17g}", "--title",
                        f"V = {g.valency()}, t = {t:g} s, motor : filament = {ratio(g.motor_content())}", frame], check=True)
    cols = len({p[0].key() for p in picks})
    rows = math.ceil(len(picks) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols + 1.0, 5.6 * rows), squeeze=False)
    # Panels as the paper's: low valency left, high right; the first frame above, the last below.
    ordered = sorted(range(len(picks)), key=lambda i: (picks[i][3] != min(p[3] for p in picks), picks[i][0].valency()))
    image = None
    for slot, i in enumerate(ordered):
        g, _, _, t = picks[i]
        ax = axes[slot // cols][slot % cols]
        image = draw_graph(ax, layouts[i], b_max, f"({chr(ord('a') + slot)}) V = {g.valency()}, t = {t:g} s")
    for ax in list(axes.flat)[len(picks):]:
        ax.set_axis_off()
    fig.colorbar(image, ax=axes.ravel().tolist(), fraction=0.03, pad=0.02).set_label("betweenness (normalised)")
    fig.suptitle(f"Proximity graphs, motor : filament = {ratio(picks[0][0].motor_content())} "
                 "(node colour: betweenness; area: degree)", fontsize=12)
    return fig, None


def spearman(xs, ys):
    ok = [(x, y) for x, y in zip(xs, ys) if math.isfinite(y)]
    if len(ok) < 3:
        return math.nan
    return stats.spearmanr([x for x, _ in ok], [y for _, y in ok])[0]


def mean_sd(mean, sd):
    if not math.isfinite(mean):
        return "–"
    return f"{mean:.3g} ± {sd:.2g}" if math.isfinite(sd) else f"{mean:.3g}"


def findings(c, out):
    """findings.md: per motor content and valency, the last-20-s means behind the paper's comparisons."""
    state = {g.key(): values for g, values in (read_state(c) or [])}
    quantities = [("density", "graph density"), ("assortativity", "assortativity"), ("clique_number", "clique number"),
                  ("largest_cluster", "largest cluster (fraction)")]
    lines = ["# The paper's comparisons in this campaign", "",
             "Means over each run's last 20 s, then over the group's runs (± s.d. across runs; n runs).", ""]
    for m, groups in panels(c):
        lines += [f"## motor : filament = {ratio(m)}", "", "| V | n | " + " | ".join(q for _, q in quantities) + " |",
                  "|---|---|" + "---|" * len(quantities)]
        table = {}
        for g in groups:
            s = state.get(g.key(), {})
            table[g.valency()] = [s.get(f"{p}_mean", math.nan) for p, _ in quantities]
            cells = [mean_sd(s.get(f"{p}_mean", math.nan), s.get(f"{p}_sd", math.nan)) for p, _ in quantities]
            lines.append(f"| {g.valency()} | {s.get('n', math.nan):g} | " + " | ".join(cells) + " |")
        vs = sorted(table)
        rho = [spearman(vs, [table[v][i] for v in vs]) for i in range(len(quantities))]
        lines.append("")
        if len(vs) >= 3:
            lines.append("Spearman's ρ against V: " + ", ".join(f"{q} {r:+.2f}" for (_, q), r in zip(quantities, rho)) + ".")
        if len(vs) >= 2 and table[vs[0]][0] > 0:
            lines.append(f"Density V = {vs[-1]} / V = {vs[0]}: {table[vs[-1]][0] / table[vs[0]][0]:.2f} (paper, high motor at 600 s: "
                         "0.42 / 0.14 = 3.0).")
        low, high = [table[v][1] for v in vs if v <= 3], [table[v][1] for v in vs if v > 3]
        if low and high:
            lines.append(f"Assortativity, mean over V ≤ 3: {np.nanmean(low):.3g}; over V > 3: {np.nanmean(high):.3g} "
                         "(paper, high motor: lower for V > 3).")
        lines.append("")
    with open(os.path.join(out, "findings.md"), "w") as f:
        f.write("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description="Figures of an acto campaign directory, like the seed paper's.")
    ap.add_argument("dir", help="the campaign directory (acto_campaign plan ... --out DIR)")
    ap.add_argument("--out", help="where the figures go [default: DIR/figures]")
    ap.add_argument("--draw-graph", help="acto_draw_graph, for Fig. 4")
    ap.add_argument("--format", default="png", help="comma-separated: png, pdf, svg [default: png]")
    ap.add_argument("--dpi", type=int, default=150)
    a = ap.parse_args()
    formats = [f for f in a.format.split(",") if f]
    if not formats or any(f not in ("png", "pdf", "svg") for f in formats):
        fail(f"--format = {a.format}: expected png, pdf or svg, comma-separated")
    if not os.path.isfile(os.path.join(a.dir, "runs.csv")):
        fail(f"{a.dir}: no runs.csv (not a planned campaign directory)")
    c = Campaign(a.dir)
    out = a.out or os.path.join(a.dir, "figures")
    os.makedirs(out, exist_ok=True)
    written, skipped = [], []
    panel_figures = [
        ("fig6_network", [("signal", "average_clustering"), ("signal", "clique_number"), ("signal", "communities")],
         "Network order parameters against time (mean and 90% confidence band over the runs)"),
        ("fig7_assortativity", [("signal", "assortativity")], "Degree assortativity against time"),
        ("fig8_density", [("signal", "density")], "Graph density against time"),
        ("figS1_rg_cdf", [("cdf", "rg")], "Cumulative distribution of the radius of gyration (every recorded row)"),
        ("figS2_psd", [("psd", "shape"), ("psd", "asphericity"), ("psd", "rg")],
         "Power spectral densities of the polymer order parameters (Welch, averaged over the runs)"),
        ("figS3_gelation", [("signal", "largest_cluster"), ("signal", "cluster_std"), ("signal", "clusters"),
                            ("cdf", "mean_cluster")], "Gelation order parameters against time, and the CDF of the mean cluster size"),
    ]
    for name, rows, title in panel_figures:
        missing = [p for _, p in rows if p not in c.order_parameters]
        if missing:
            skipped.append((name, f"no {', '.join(missing)} in the summary"))
            continue
        save(panel_figure(c, rows, title), out, name, formats, a.dpi, written)
    for name, make in (("fig4_graphs", lambda: graph_figure(c, a.draw_graph, out)), ("fig5_correlation", lambda: correlation_figure(c)),
                       ("fig9_pmf", lambda: pmf_figure(c)), ("fig10_state", lambda: state_figure(c))):
        fig, why = make()
        if fig is None:
            skipped.append((name, why))
        else:
            save(fig, out, name, formats, a.dpi, written)
    findings(c, out)
    done = sum(os.path.exists(os.path.join(a.dir, r["dir"], "done")) for r in c.runs)
    print(f"{out}: {', '.join(written)}, findings.md ({done} of {len(c.runs)} runs finished)")
    for name, why in skipped:
        print(f"  skipped {name}: {why}")


if __name__ == "__main__":
    main()
