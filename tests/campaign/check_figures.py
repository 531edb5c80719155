#!/usr/bin/python3
"""Checks of the campaign figures (docs/campaigns.md), run by CTest (tests/campaign/figures.cmake).

  check_figures.py draw-graph ACTO_DRAW_GRAPH VERTICES_CSV EXPECTED_CSV WORK_DIR
      acto_draw_graph on a snapshot fixture: one <circle> per filament in a well-formed SVG, the
      layout's and edge list's rows, the degrees and the largest betweenness against the fixture's
      reference values (tests/graph/fixtures/expected.csv), the same files again for the same seed.
  check_figures.py plot PLOT_CAMPAIGN ACTO_DRAW_GRAPH VERTICES_CSV WORK_DIR
      scripts/plot_campaign.py on a synthetic campaign (make_figure_fixture.py): every figure
      written as a PNG, Fig. 4's SVGs with one <circle> per filament, findings.md's rows; and on
      the same campaign without its state-diagram points, Fig. 10 skipped and said so.
Exit status 1 with every failed check listed.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
SVG = "{http://www.w3.org/2000/svg}"
problems = []


def check(ok, what):
    if not ok:
        problems.append(what)
    return ok


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def circles(svg_path):
    """The SVG's <circle> elements (the XML parser refuses a malformed file)."""
    return ET.parse(svg_path).getroot().findall(f".//{SVG}circle")


def filaments(vertices_csv):
    return len({int(r["filament"]) for r in rows(vertices_csv)})


def draw_graph(exe, vertices, expected_csv, work):
    os.makedirs(work, exist_ok=True)
    expected = {r["key"]: float(r["value"]) for r in rows(expected_csv) if r["graph"] == "snapshot_a"}
    out = {k: os.path.join(work, f"graph.{k}") for k in ("svg", "layout.csv", "edges.csv")}
    cmd = [exe, "--svg", out["svg"], "--layout", out["layout.csv"], "--edge-list", out["edges.csv"], "--title", "a <b> & c", vertices]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if not check(result.returncode == 0, f"{' '.join(cmd)}: exit {result.returncode}: {result.stderr}"):
        return
    n = filaments(vertices)
    check(n == expected["nodes"], f"fixture: {n} filaments, expected.csv says {expected['nodes']:g}")
    found = circles(out["svg"])
    check(len(found) == n, f"{out['svg']}: {len(found)} <circle> elements, expected one per filament ({n})")
    titles = [(c.findtext(f"{SVG}title") or "").split(":")[0] for c in found]
    check(sorted(titles) == sorted(f"filament {i}" for i in range(n)), "the circles' titles do not name every filament once")
    layout = rows(out["layout.csv"])
    check(len(layout) == n, f"layout.csv: {len(layout)} rows, expected {n}")
    check(all(0 <= float(r[k]) <= 1 for r in layout for k in ("x", "y")), "layout.csv: a coordinate outside [0, 1]")
    edges = rows(out["edges.csv"])
    check(len(edges) == expected["edges"], f"edges.csv: {len(edges)} rows, expected {expected['edges']:g}")
    degree_sum = sum(int(r["degree"]) for r in layout)
    check(degree_sum == 2 * len(edges), f"layout.csv: degrees sum to {degree_sum}, expected 2 x {len(edges)} edges")
    b_max = max(float(r["betweenness"]) for r in layout)
    check(math.isclose(b_max, expected["betweenness_max"], rel_tol=1e-8),
          f"layout.csv: largest betweenness {b_max!r}, expected {expected['betweenness_max']!r}")
    # A seed gives one layout: a second drawing is the same file, byte for byte.
    again = os.path.join(work, "again.layout.csv")
    subprocess.run([exe, "--layout", again, vertices], check=True)
    check(open(again, "rb").read() == open(out["layout.csv"], "rb").read(), "the same seed gave another layout")
    other = os.path.join(work, "other.layout.csv")
    subprocess.run([exe, "--layout", other, "--seed", "2", vertices], check=True)
    check(open(other, "rb").read() != open(out["layout.csv"], "rb").read(), "--seed 2 gave the same layout as seed 1")


FIGURES = ["fig4_graphs", "fig5_correlation", "fig6_network", "fig7_assortativity", "fig8_density", "fig9_pmf",
           "fig10_state", "figS1_rg_cdf", "figS2_psd", "figS3_gelation"]


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n"


def plot(script, exe, vertices, work):
    fixture = os.path.join(work, "campaign")
    subprocess.run([sys.executable, os.path.join(HERE, "make_figure_fixture.py"), fixture, vertices], check=True)
    result = subprocess.run([sys.executable, script, fixture, "--draw-graph", exe], capture_output=True, text=True)
    if not check(result.returncode == 0, f"plot_campaign.py: exit {result.returncode}: {result.stderr}"):
        return
    figures = os.path.join(fixture, "figures")
    for name in FIGURES:
        path = os.path.join(figures, name + ".png")
        check(os.path.exists(path) and is_png(path) and os.path.getsize(path) > 20000, f"{path}: missing, not a PNG or nearly empty")
    check("skipped" not in result.stdout, f"plot_campaign.py skipped a figure: {result.stdout}")
    svgs = sorted(f for f in os.listdir(os.path.join(figures, "fig4")) if f.endswith(".svg"))
    # The synthetic runs' frames are the fixture at t = 0 and at the end: V = 2 and V = 6, two times each.
    check(len(svgs) == 4, f"fig4/: {len(svgs)} SVGs, expected 4 ({svgs})")
    n = filaments(vertices)
    for s in svgs:
        count = len(circles(os.path.join(figures, "fig4", s)))
        check(count == n, f"fig4/{s}: {count} <circle> elements, expected {n}")
    findings = open(os.path.join(figures, "findings.md")).read()
    for v in (2, 4, 6):
        check(findings.count(f"\n| {v} | 3 |") == 2, f"findings.md: no row for V = {v} at both motor contents")
    # Without the state-diagram points the campaign has no Fig. 10 axes: skipped, and said.
    spec_path = os.path.join(fixture, "campaign.json")
    spec = json.load(open(spec_path))
    del spec["points"]
    json.dump(spec, open(spec_path, "w"))
    bare = os.path.join(work, "bare-figures")
    shutil.rmtree(bare, ignore_errors=True)
    state = os.path.join(fixture, "summary", "state.csv")
    with open(state, newline="") as f:
        table = list(csv.reader(f))
    at = table[0].index("motors"), table[0].index("multilinkers"), table[0].index("filaments")
    grid = [r for r in table[1:] if r[at[1]] == r[at[2]]]  # multilinker content 1 : 1, the grid's
    with open(state, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(table[:1] + grid)
    result = subprocess.run([sys.executable, script, fixture, "--out", bare], capture_output=True, text=True)
    check(result.returncode == 0, f"plot_campaign.py without points: exit {result.returncode}: {result.stderr}")
    check("skipped fig10_state" in result.stdout and not os.path.exists(os.path.join(bare, "fig10_state.png")),
          f"without multilinker-content points Fig. 10 was not skipped: {result.stdout}")
    check("skipped fig4_graphs: no --draw-graph" in result.stdout, f"without --draw-graph Fig. 4 was not skipped: {result.stdout}")


def main():
    if len(sys.argv) == 6 and sys.argv[1] == "draw-graph":
        draw_graph(*sys.argv[2:])
    elif len(sys.argv) == 6 and sys.argv[1] == "plot":
        plot(*sys.argv[2:])
    else:
        sys.exit(__doc__)
    if problems:
        print("\n".join(problems))
        sys.exit(1)


if __name__ == "__main__":
    main()
