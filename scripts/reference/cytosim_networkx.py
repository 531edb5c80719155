#!/usr/bin/python3
"""NetworkX's order parameters of frames of a Cytosim run, from its report files, for acto's tests.

Run from anywhere: python3 scripts/reference/cytosim_networkx.py (needs python3-networkx, numpy).
Reads tests/fixtures/cytosim/reports/ (Cytosim's `report` output: fiber_points.txt, couple_link.txt,
couple_anatomy.txt, single_link.txt, solid_hand.txt, simul_time.txt; format in its README.md) on
its own, without acto, and writes tests/fixtures/cytosim/networkx_frame<K>.json for frames 2 and 4:
the keys of `acto_order_parameters --cytosim DIR --frame K`, in its order, then the frame, its time
and the number of linked filament pairs per kind. Reals are written as Python's repr (an exact
round trip); an undefined value as null.

The graphs, as acto defines them (docs/graphs.md, docs/cytosim.md):
- proximity: filaments (Cytosim fiber identity - 1) joined when two of their segment centres,
  0.5 * (p_i + p_i+1), are closer than 0.2 µm: the squared distance, summed axis by axis from 0,
  < 0.2 * 0.2, the same floating-point operations as acto's;
- binding: a doubly bound couple joins its two fibers (kind motor when a hand is named `motor` in
  couple_anatomy.txt, else crosslinker); a solid joins every pair of the distinct fibers its
  bound singles hold, single s being on solid (s - 1) // nb_hand + 1 (nb_hand from solid_hand.txt).
The order parameters themselves: networkx_order_parameters.py (beside this script), as
tests/graph/fixtures/make_fixtures.py computes them.

Options: --reports DIR, --frames K [K ...], --out DIR (defaults: the fixtures above).
"""
import argparse
import itertools
import json
import math
import os
import time

import networkx as nx
import numpy as np

from networkx_order_parameters import gelation, network_values, polymer

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FIXTURES = os.path.join(ROOT, "tests", "fixtures", "cytosim")
CUTOFF = 0.2


def blocks(path):
    """{frame: [rows as lists of words]} of a report file; '%' lines and blank lines skipped."""
    out, frame = {}, None
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[:2] == ["%", "frame"]:
                frame = int(words[2])
                out[frame] = []
            elif not words[0].startswith("%"):
                out[frame].append(words)
    return out


def anatomy_tables(path):
    """The couple table of couple_anatomy.txt: {class: (hand1, hand2)}."""
    couples, table = {}, 0
    with open(path) as f:
        for line in f:
            words = line.split()
            if words[:2] == ["%", "couple_id"]:
                table = 2
            elif words and not words[0].startswith("%") and table == 2:
                couples[int(words[0])] = (words[2], words[3])
    return couples


def fibers(rows):
    """{identity: [vertex (x, y, z) as floats]} from the rows of fiber_points.txt."""
    out = {}
    for r in rows:
        out.setdefault(int(r[0]), []).append(tuple(float(x) for x in r[1:4]))
    return out


def proximity(snap, cutoff):
    n = len(snap)
    G = nx.Graph()
    G.add_nodes_from(range(n))
    centres = [np.array([[0.5 * (p[i][d] + p[i + 1][d]) for d in range(3)] for i in range(len(p) - 1)]) for p in snap]
    cut2 = cutoff * cutoff
    for a in range(n):
        for b in range(a + 1, n):
            diff = centres[a][:, None, :] - centres[b][None, :, :]
            # ((0 + tx*tx) + ty*ty) + tz*tz: numpy adds the three squares in order, as acto does
            s2 = diff[:, :, 0] * diff[:, :, 0] + diff[:, :, 1] * diff[:, :, 1] + diff[:, :, 2] * diff[:, :, 2]
            if (s2 < cut2).any():
                G.add_edge(a, b)
    return G


def links(reports, frame):
    """{kind: set of (a, b), a < b} at `frame`: couples by kind, then the solids' pairs."""
    kinds = {c: "motor" if "motor" in hands else "crosslinker"
             for c, hands in anatomy_tables(os.path.join(reports, "couple_anatomy.txt")).items()}
    out = {"crosslinker": set(), "motor": set(), "multilinker": set()}
    for r in blocks(os.path.join(reports, "couple_link.txt"))[frame]:
        a, b = int(r[2]) - 1, int(r[4]) - 1
        if a != b:
            out[kinds[int(r[0])]].add((min(a, b), max(a, b)))
    nb_hand = {int(r[5]) for r in blocks(os.path.join(reports, "solid_hand.txt"))[frame]}
    assert len(nb_hand) == 1, nb_hand
    nb = nb_hand.pop()
    held = {}
    for r in blocks(os.path.join(reports, "single_link.txt"))[frame]:
        held.setdefault((int(r[1]) - 1) // nb + 1, set()).add(int(r[8]) - 1)
    for f in held.values():
        out["multilinker"].update(itertools.combinations(sorted(f), 2))
    return out


def frame_values(reports, frame):
    rows = blocks(os.path.join(reports, "fiber_points.txt"))[frame]
    by_id = fibers(rows)
    assert sorted(by_id) == list(range(1, len(by_id) + 1))
    snap = [by_id[i] for i in range(1, len(by_id) + 1)]
    values = network_values(proximity(snap, CUTOFF))
    values.update(polymer(snap))
    pairs = links(reports, frame)
    values.update(gelation(len(snap), set().union(*pairs.values())))
    values["frame"] = frame
    values["time"] = float(blocks(os.path.join(reports, "simul_time.txt"))[frame][0][0])
    for kind, p in pairs.items():
        values["pairs_" + kind] = len(p)
    return values


def as_json(values):
    def number(v):
        if isinstance(v, (int, np.integer)):
            return str(int(v))
        v = float(v)
        return "null" if not math.isfinite(v) else repr(v)
    return "{" + ", ".join(f"{json.dumps(k)}: {number(v)}" for k, v in values.items()) + "}\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reports", default=os.path.join(FIXTURES, "reports"))
    parser.add_argument("--frames", type=int, nargs="+", default=[2, 4])
    parser.add_argument("--out", default=FIXTURES)
    args = parser.parse_args()
    for frame in args.frames:
        start = time.perf_counter()
        values = frame_values(args.reports, frame)
        path = os.path.join(args.out, f"networkx_frame{frame}.json")
        with open(path, "w") as f:
            f.write(as_json(values))
        print(f"wrote {path} ({time.perf_counter() - start:.2f} s)")


if __name__ == "__main__":
    main()
