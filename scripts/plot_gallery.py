#!/usr/bin/env python3
"""The gallery's figures (docs/gallery/*.png) from full-size runs of its programs.

    scripts/plot_gallery.py [--build build/dev] [--runs gallery-runs] [--only NAME ...]

Runs each experiment's programs at the sizes docs/gallery/<name>.md quotes (a run whose JSON is
already in --runs is not run again), then draws docs/gallery/<name>.png from their frames and JSON
and prints the numbers the pages quote. NAME: contractile_network_2d, aster, gliding_assay,
clamped_filament. Needs numpy and matplotlib (scripts/install-deps.sh).
"""
import argparse
import glob
import json
import os
import subprocess
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCS = os.path.join(ROOT, "docs", "gallery")
KT = 0.0042  # pN·µm, acto's Medium{}


def run(args, name, program, flags):
    """The JSON of `program flags` in args.runs/name (run once; its recorder output beside it)."""
    path = os.path.join(args.runs, name + ".json")
    if not os.path.exists(path):
        exe = os.path.join(args.build, "examples", "gallery", "acto_" + program)
        out = subprocess.run([exe] + flags + ["--out", os.path.join(args.runs, name), "--overwrite"],
                             check=True, capture_output=True, text=True).stdout
        with open(path, "w") as f:
            f.write(out)
    with open(path) as f:
        return json.load(f)


def frames(args, name):
    """[(time, {filament: vertices})] of a run, every frame, from frames/NNNNNN.csv."""
    out = []
    for path in sorted(glob.glob(os.path.join(args.runs, name, "frames", "*.csv"))):
        a = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        ids = a[:, 0].astype(int)
        out.append((int(os.path.basename(path)[:6]), {k: a[ids == k, 2:] for k in np.unique(ids)}))
    return out


def draw_filaments(ax, fibers, title, ends=True):
    for v in fibers.values():
        ax.plot(v[:, 0], v[:, 1], "-", lw=0.5, color="tab:blue", alpha=0.7)
        if ends:
            ax.plot(v[-1, 0], v[-1, 1], ".", ms=2.5, color="tab:red")
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=9)
    ax.set_xticks([])
    ax.set_yticks([])


def over_time(args, name, measure):
    """(times, measure(filaments) in each frame) of a run."""
    series = frames(args, name)
    return [t for t, _ in series], [measure(f) for _, f in series]


def label(ax, x, y=None, title=None, legend=7):
    """Names an axes' axes (and its title) and draws its legend in `legend`-point type."""
    ax.set_xlabel(x)
    if y is not None:
        ax.set_ylabel(y)
    if title is not None:
        ax.set_title(title, fontsize=9)
    ax.legend(fontsize=legend)


def save(fig, name):
    """Lays out `fig` and writes it as docs/gallery/<name>.png."""
    fig.tight_layout()
    fig.savefig(os.path.join(DOCS, name + ".png"), dpi=110)


def gyration(fibers):
    x = np.concatenate(list(fibers.values()))
    return np.sqrt(((x - x.mean(0)) ** 2).sum(1).mean())


def contractile_network_2d(args):
    speeds = [0, 0.5, 1, 2]
    results = {v: run(args, f"network_v{v}", "contractile_network_2d", ["--motor-speed", str(v)]) for v in speeds}
    stiff = {v: run(args, f"network_stall40_v{v}", "contractile_network_2d", ["--motor-speed", str(v), "--stall-force", "40"])
             for v in speeds[1:]}
    no_dwell = run(args, "network_no_dwelling", "contractile_network_2d", ["--end-dwelling", "off"])
    fig = plt.figure(figsize=(11, 3.4))
    snaps = frames(args, "network_v1")
    for i, t in enumerate([0, 10, 30]):
        draw_filaments(fig.add_subplot(1, 4, i + 1), dict(snaps[t][1]), f"v0 = 1 µm/s, t = {t} s")
    ax = fig.add_subplot(1, 4, 4)
    for v in speeds:
        ax.plot(*over_time(args, f"network_v{v}", gyration), label=f"v0 = {v}" + (" (passive)" if v == 0 else ""))
    ax.plot(*over_time(args, "network_no_dwelling", gyration), "k--", lw=1, label="v0 = 1, no end-dwelling")
    label(ax, "time (s)", "Rg (µm)")
    save(fig, "contractile_network_2d")
    print("contractile_network_2d: v0, Rg end/start, t_half, rate (stall 4 pN) | t_half, rate (stall 40 pN)")
    for v in speeds:
        r = results[v]
        half = "   –  " if r["half_time"] is None else f"{r['half_time']:6.2f}"
        line = f"  {v:4}  {r['rg_ratio']:.3f}  {half}  {r['contraction_rate']:.4f}"
        if v in stiff:
            line += f"  | {stiff[v]['half_time']:6.2f}  {stiff[v]['contraction_rate']:.4f}"
        print(line)
    print(f"  no end-dwelling: Rg end/start {no_dwell['rg_ratio']:.3f}")


def aster_shape(fibers):
    plus = np.array([v[-1] for v in fibers.values()])
    minus = np.array([v[0] for v in fibers.values()])
    c = plus.mean(0)
    middle = np.array([v[len(v) // 2] for v in fibers.values()])
    out = minus - plus
    out /= np.linalg.norm(out, axis=1)[:, None]
    radial = middle - c
    radial /= np.linalg.norm(radial, axis=1)[:, None]
    return np.sqrt(((plus - c) ** 2).sum(1).mean()), (out * radial).sum(1).mean()


def aster(args):
    motors = run(args, "aster", "aster", [])
    control = run(args, "aster_control", "aster", ["--motor-speed", "0"])
    fig = plt.figure(figsize=(12, 3.6))
    snaps = frames(args, "aster")
    draw_filaments(fig.add_subplot(1, 4, 1), snaps[0][1], "t = 0 (x–y projection)")
    draw_filaments(fig.add_subplot(1, 4, 2), snaps[-1][1], f"motors, t = {snaps[-1][0]} s")
    ax = fig.add_subplot(1, 4, 3)
    for name, hands in [("aster", "motors"), ("aster_control", "passive")]:
        t, shape = over_time(args, name, aster_shape)
        shape = np.array(shape)
        ax.plot(t, shape[:, 0], label=f"{hands}: plus ends' RMS (µm)")
        ax.plot(t, shape[:, 1], "--", label=f"{hands}: ⟨cos⟩ with radial")
    label(ax, "time (s)", legend=6)
    ax = fig.add_subplot(1, 4, 4)
    for r, style, hands in [(motors, "-", "motors"), (control, ":", "passive")]:
        for key, colour, mark, ends in [("plus_density", "r", "o", "plus"), ("minus_density", "b", "s", "minus")]:
            d = np.array(r[key], dtype=float)
            ax.semilogy(np.array(r["r"])[d > 0], d[d > 0], colour + style, marker=mark, ms=3, label=f"{hands}: {ends} ends")
    label(ax, "r from the plus ends' centroid (µm)", "ends per µm³", legend=6)
    save(fig, "aster")
    print("aster: plus RMS start, end, ratio, alignment end | control ratio, alignment")
    print(f"  {motors['plus_rms_start']:.3f} {motors['plus_rms_end']:.3f} {motors['plus_rms_ratio']:.3f} "
          f"{motors['alignment_end']:.3f} | {control['plus_rms_ratio']:.3f} {control['alignment_end']:.3f}")
    print("  r:", motors["r"], "\n  plus:", motors["plus_density"], "\n  minus:", motors["minus_density"])


def gliding_assay(args):
    densities = [50, 100, 200, 400, 800]
    big = ["--filaments", "100", "--side", "14"]
    results = {d: run(args, f"gliding_{d}", "gliding_assay", big + ["--density", str(d)]) for d in densities}
    reach = {nm: run(args, f"gliding_{d}_reach{nm}nm", "gliding_assay", big + ["--density", str(d), "--binding-range", str(nm / 1000)])
             for d, nm in [(200, 10), (100, 20)]}
    fig, axes = plt.subplots(1, 4, figsize=(14, 3.5))
    v0 = results[400]["v0"]
    for d in [200, 400, 800]:
        r = results[d]
        line = axes[0].plot(r["loads"], np.array(r["speed"]) / v0, "o", ms=4, label=f"{d} /µm²")[0]
        axes[0].plot(r["loads"], np.array(r["predicted"]) / v0, "--", lw=0.8, color=line.get_color())
    label(axes[0], "load on the plus end (pN)", "gliding speed / v0", "points: measured; dashed: the law")
    for d in densities:
        r = results[d]
        axes[1].errorbar(np.array(r["predicted"]) / v0, np.array(r["speed"]) / v0, yerr=np.array(r["speed_error"]) / v0,
                         fmt="o", ms=4, label=f"{d} /µm²")
    axes[1].plot([0, 1], [0, 1], "k-", lw=0.6)
    axes[1].fill_between([0, 1], [0, 0.975], [0, 1.025], color="0.9")
    label(axes[1], "the law's speed / v0", "measured / v0", "every density and load (band: ±2.5 %)")
    free = [results[d]["speed"][0] / v0 for d in densities]
    axes[2].semilogx(densities, free, "o-", label="unloaded speed / v0")
    axes[2].axhspan(0.98, 1.02, color="0.9")
    axes[2].set_xlabel("motors per µm²")
    axes[2].set_ylim(0.9, 1.02)
    ax2 = axes[2].twinx()
    ax2.semilogx(densities, [results[d]["motors"][0] for d in densities], "s--", color="tab:orange")
    ax2.set_ylabel("motors holding a filament", color="tab:orange")
    axes[2].legend(fontsize=7, loc="lower right")
    snaps = frames(args, "gliding_400")
    for k in snaps[0][1]:
        path = np.array([f[k].mean(0) for _, f in snaps])
        axes[3].plot(path[:, 0], path[:, 1], "-", lw=0.8, color="tab:red")
        v = snaps[-1][1][k]
        axes[3].plot(v[:, 0], v[:, 1], "-", lw=0.8, color="tab:blue")
    axes[3].set_aspect("equal")
    axes[3].set_title("400 /µm²: at 10 s, centres' paths (red)", fontsize=9)
    save(fig, "gliding_assay")
    print("gliding_assay: density | per load: speed/v0 ± error, law/v0, motors, dwell")
    for d in densities + [10, 20]:
        r = results[d] if d in results else reach[d]
        rows = "  ".join(f"{s / v0:.4f}±{e / v0:.4f}/{p / v0:.4f}/{m:.1f}/{w:.2f}"
                         for s, e, p, m, w in zip(r["speed"], r["speed_error"], r["predicted"], r["motors"], r["dwell"]))
        print(f"  {d if d in results else f'reach {d} nm'}: {rows}")


def marko_siggia(x):
    """F Lp/kT at relative extension x (Marko & Siggia, Macromolecules 28, 8759, 1995)."""
    return 0.25 / (1 - x) ** 2 - 0.25 + x


def metric_chain(n, a, b, chains=2000, sweeps=1500, seed=1):
    """⟨x⟩/L of the chain acto's constrained dynamics samples: bond weights as the transfer matrix's,
    times the constraint manifold's measure √det(J W Jᵀ) (tests/physics/effect/test_clamps.cpp), by
    Metropolis over `chains` independent chains (single-bond turns and tail pivots)."""
    rng = np.random.default_rng(seed)
    t = np.zeros((chains, n, 3))
    t[:, :, 0] = 1

    def log_weight(u):
        c = np.einsum("cij,cij->ci", u[:, 1:], u[:, :-1])
        before, det = np.ones(chains), np.ones(chains)
        for i in range(n - 1):
            before, det = det, 2 * det - c[:, i] ** 2 * before
        return b * u[:, :, 0].sum(1) + a * c.sum(1) + 0.5 * np.log(det)

    def rotations(w):
        angle = np.linalg.norm(w, axis=1)
        k = w / angle[:, None]
        K = np.zeros((len(w), 3, 3))
        K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
        K -= K.transpose(0, 2, 1)
        s, c = np.sin(angle)[:, None, None], (1 - np.cos(angle))[:, None, None]
        return np.eye(3)[None] + s * K + c * K @ K

    current, step, samples = log_weight(t), 0.5 / np.sqrt(a + b + 1), []
    for sweep in range(sweeps):
        for move in range(2 * n):
            i = rng.integers(0, n, chains)
            turned = np.einsum("cij,cnj->cni", rotations(rng.normal(size=(chains, 3)) * step), t)
            mask = (np.arange(n)[None] >= i[:, None]) if move % 2 else (np.arange(n)[None] == i[:, None])
            trial = np.where(mask[:, :, None], turned, t)
            trial /= np.linalg.norm(trial, axis=2, keepdims=True)
            proposed = log_weight(trial)
            accept = np.log(rng.random(chains)) < proposed - current
            t[accept], current[accept] = trial[accept], proposed[accept]
        if sweep >= sweeps // 5:
            samples.append(t[:, :, 0].mean(1))
    means = np.array(samples).mean(0)
    return means.mean(), means.std() / np.sqrt(chains)


def clamped_filament(args):
    forces = [0.021, 0.042, 0.084, 0.21, 0.42, 0.84]
    main = run(args, "clamped", "clamped_filament",
               ["--forces", ",".join(map(str, forces)), "--per-force", "16", "--time", "300", "--equilibration", "20"])
    fine_forces = [0.084, 0.21, 0.42, 0.84]
    fine = run(args, "clamped_fine", "clamped_filament", ["--forces", ",".join(map(str, fine_forces)), "--per-force", "16",
                                                          "--time", "60", "--equilibration", "10", "--dt", "0.00025"])
    steps = [0.004, 0.002, 0.001, 0.0005, 0.00025, 0.000125]
    series = {dt: run(args, f"clamped_dt{dt}", "clamped_filament",
                      ["--forces", "0.42", "--per-force", "32", "--time", "20", "--dt", str(dt)]) for dt in steps}
    lp, n = main["persistence_length"], main["bonds"]
    bond = main["length"] / n
    a = lp / bond
    cache = os.path.join(args.runs, "clamped_metric.json")  # the Monte Carlo takes minutes: kept
    if not os.path.exists(cache):
        with open(cache, "w") as f:
            json.dump([metric_chain(n, a, force * bond / KT) for force in forces], f)
    with open(cache) as f:
        metric = json.load(f)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    scaled = np.array(forces) * lp / KT
    axes[0].errorbar(scaled, 1 - np.array(main["extension"]), yerr=main["error"], fmt="o", ms=4,
                     label=f"acto, τ = {main['dt'] * 1e3:g} ms")
    axes[0].errorbar(np.array(fine_forces) * lp / KT, 1 - np.array(fine["extension"]), yerr=fine["error"], fmt="s", ms=4,
                     label="acto, τ = 0.25 ms")
    axes[0].loglog(scaled, 1 - np.array(main["chain"]), "k-", label="discrete chain, exact (transfer matrix)")
    axes[0].loglog(scaled, 1 - np.array([m for m, _ in metric]), "k:", label="with the constraints' metric (Monte Carlo)")
    x = np.linspace(0.3, 0.995, 400)
    axes[0].loglog(marko_siggia(x), 1 - x, "--", color="0.6", label="Marko–Siggia (L ≫ Lp; here L = Lp)")
    axes[0].set_xlim(scaled[0] / 1.5, scaled[-1] * 1.5)
    axes[0].set_ylim(0.015, 0.5)
    label(axes[0], "F Lp / kT", "1 − ⟨x⟩/L")
    axes[1].errorbar(np.array(steps) * 1e3, [series[dt]["extension"][0] for dt in steps],
                     yerr=[series[dt]["error"][0] for dt in steps], fmt="o-", ms=4, label="acto")
    axes[1].axhline(series[steps[0]]["chain"][0], color="k", label="discrete chain")
    m, e = metric[forces.index(0.42)]
    axes[1].axhline(m, color="k", ls=":", label="with the metric")
    axes[1].set_xscale("log")
    axes[1].set_xticks(np.array(steps) * 1e3, [f"{dt * 1e3:g}" for dt in steps])
    label(axes[1], "time step τ (ms)", f"⟨x⟩/L at F = 0.42 pN (F Lp/kT = {0.42 * lp / KT:.0f})")
    save(fig, "clamped_filament")
    print("clamped_filament: F (pN), F Lp/kT, acto ± error, chain, chain with metric ± error")
    for f, s, x_, e_, c, (mm, me) in zip(forces, scaled, main["extension"], main["error"], main["chain"], metric):
        print(f"  {f:6}  {s:6.1f}  {x_:.4f} ± {e_:.4f}  {c:.4f}  {mm:.4f} ± {me:.4f}")
    print("  time step (ms): extension ± error at 0.42 pN")
    for dt in steps:
        print(f"  {dt * 1e3:6}  {series[dt]['extension'][0]:.4f} ± {series[dt]['error'][0]:.4f}")
    print("  at 0.25 ms:", ", ".join(f"{f}: {x:.4f} ± {e:.4f}" for f, x, e in zip(fine_forces, fine["extension"], fine["error"])))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "dev"), help="build directory (examples/gallery inside)")
    parser.add_argument("--runs", default="gallery-runs", help="where the full-size runs go")
    parser.add_argument("--only", nargs="*", help="these experiments only")
    args = parser.parse_args()
    os.makedirs(args.runs, exist_ok=True)
    experiments = [contractile_network_2d, aster, gliding_assay, clamped_filament]
    for experiment in experiments:
        if not args.only or experiment.__name__ in args.only:
            experiment(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
