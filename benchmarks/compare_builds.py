#!/usr/bin/env python3
"""Side-by-side timing of one benchmark binary in two builds (e.g. a `git worktree` of the old
commit and the working tree): runs them interleaved, REPS times each, and prints the best CPU
time of each benchmark with its counters. This machine's timings drift by 5-10% between runs;
only interleaved ratios are worth quoting.

  benchmarks/compare_builds.py OLD_BUILD NEW_BUILD [--binary bench_paper_scene] [--filter RE] [--reps 3]
"""
import argparse
import collections
import csv
import io
import subprocess
import sys


def run(build, binary, pattern):
    out = subprocess.run([f"{build}/benchmarks/{binary}", f"--benchmark_filter={pattern}", "--benchmark_format=csv"],
                         capture_output=True, text=True, check=True).stdout
    rows = [line for line in out.splitlines() if line.startswith("name") or line.startswith('"')]
    return list(csv.DictReader(io.StringIO("\n".join(rows))))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--binary", default="bench_paper_scene")
    parser.add_argument("--filter", default=".")
    parser.add_argument("--reps", type=int, default=3)
    a = parser.parse_args()
    best = collections.defaultdict(lambda: None)
    for _ in range(a.reps):
        for label, build in (("old", a.old), ("new", a.new)):
            for row in run(build, a.binary, a.filter):
                key = (row["name"], label)
                if best[key] is None or float(row["cpu_time"]) < float(best[key]["cpu_time"]):
                    best[key] = row
    names = sorted({name for name, _ in best})
    print(f"{'benchmark':40s} {'old':>10s} {'new':>10s} {'new/old':>8s}  counters (new)")
    for name in names:
        old, new = best[(name, "old")], best[(name, "new")]
        if old is None or new is None:
            continue
        t0, t1 = float(old["cpu_time"]), float(new["cpu_time"])
        extra = {k: v for k, v in new.items() if k not in ("name", "iterations", "real_time", "cpu_time", "time_unit",
                                                           "bytes_per_second", "items_per_second", "label",
                                                           "error_occurred", "error_message") and v}
        print(f"{name:40s} {t0:8.2f}{old['time_unit']:2s} {t1:8.2f}{new['time_unit']:2s} {t1 / t0:8.3f}  {extra}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
