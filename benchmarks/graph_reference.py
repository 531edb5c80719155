#!/usr/bin/python3
"""acto's graph analytics against igraph (and NetworkX on the 250-filament graphs), same graphs,
same run, CPU time of one core.

usage: benchmarks/graph_reference.py BUILD/benchmarks/bench_graph [--timeout S] [--min-time S]

1. bench_graph with ACTO_GRAPH_DUMP writes every configuration's graph as an edge list;
2. bench_graph runs its Google benchmarks (cpu_time per order parameter and configuration);
3. igraph (python3-igraph) and NetworkX (python3-networkx) compute the same order parameters on
   the same edge lists, each call in a child process with a timeout, timed by process_time;
4. a table of milliseconds and ratios (reference / acto) is printed.
"""
import argparse
import json
import multiprocessing as mp
import os
import subprocess
import sys
import tempfile
import time


def load_edges(path):
    with open(path) as f:
        next(f)
        return [tuple(map(int, line.split(","))) for line in f if line.strip()]


def igraph_ops(n, edges):
    import igraph as ig
    g = ig.Graph(n=n, edges=edges)
    giant = lambda: g.connected_components().giant()
    return {
        "density": lambda: g.density(),
        "clustering": lambda: g.transitivity_avglocal_undirected(mode="zero"),
        "clique": lambda: g.clique_number(),
        "cnm": lambda: g.modularity(g.community_fastgreedy().as_clustering()),
        "assortativity": lambda: g.assortativity_degree(directed=False),
        "neighbor_degree": lambda: sum(x if x == x else 0 for x in g.knn()[0]) / n,
        "betweenness": lambda: max(g.betweenness(directed=False)),
        "eigenvector": lambda: g.eigenvector_centrality(scale=False, return_eigenvalue=True),
        "shortest_path": lambda: giant().average_path_length(),
        "components": lambda: len(g.connected_components()),
    }


def networkx_ops(n, edges):
    import networkx as nx
    G = nx.Graph()
    G.add_nodes_from(range(n))
    G.add_edges_from(edges)
    return {
        "density": lambda: nx.density(G),
        "clustering": lambda: nx.average_clustering(G),
        "clique": lambda: max(len(c) for c in nx.find_cliques(G)),
        "cnm": lambda: nx.algorithms.community.greedy_modularity_communities(G),
        "assortativity": lambda: nx.degree_assortativity_coefficient(G),
        "neighbor_degree": lambda: sum(nx.average_neighbor_degree(G).values()) / n,
        "betweenness": lambda: max(nx.betweenness_centrality(G).values()),
        "eigenvector": lambda: nx.eigenvector_centrality_numpy(G),
        "shortest_path": lambda: nx.average_shortest_path_length(G.subgraph(max(nx.connected_components(G), key=len))),
        "components": lambda: nx.number_connected_components(G),
    }


def _worker(lib, n, edge_file, op, queue):
    edges = load_edges(edge_file)
    ops = igraph_ops(n, edges) if lib == "igraph" else networkx_ops(n, edges)
    t = time.process_time()
    ops[op]()
    queue.put(time.process_time() - t)


def timed(lib, n, edge_file, op, timeout):
    """CPU seconds of one call, or None after `timeout` wall seconds."""
    queue = mp.Queue()
    p = mp.Process(target=_worker, args=(lib, n, edge_file, op, queue))
    p.start()
    p.join(timeout)
    if p.is_alive():
        p.kill()
        p.join()
        return None
    return queue.get() if not queue.empty() else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bench_graph")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per reference call")
    ap.add_argument("--min-time", default="0.2", help="Google Benchmark min time per benchmark (s)")
    ap.add_argument("--filter", default=".*", help="configurations to run (regex on names)")
    args = ap.parse_args()

    work = tempfile.mkdtemp(prefix="acto_graph_bench_")
    env = dict(os.environ, ACTO_GRAPH_DUMP=work)
    print(subprocess.run([args.bench_graph], env=env, check=True, capture_output=True, text=True).stdout)
    out = subprocess.run([args.bench_graph, "--benchmark_format=json", f"--benchmark_min_time={args.min_time}",
                          f"--benchmark_filter=/({args.filter})$"], check=True, capture_output=True, text=True).stdout
    acto = {}
    for b in json.loads(out)["benchmarks"]:
        op, config = b["name"].split("/")[:2]
        acto[(op, config)] = b["cpu_time"]  # ms (benchmarks use kMillisecond)
    configs = sorted({c for _, c in acto}, key=lambda c: (c.split("_")[0], int(c.split("_N")[1])))
    ops = ["construction", "density", "clustering", "clique", "cnm", "assortativity", "neighbor_degree",
           "betweenness", "eigenvector", "shortest_path", "components"]

    def fmt(x):
        return f"{x:10.2f}" if x is not None else "   timeout"

    print(f"{'config':10} {'order parameter':18} {'acto ms':>10} {'igraph ms':>10} {'ratio':>8} {'networkx ms':>11} {'ratio':>8}")
    for c in configs:
        n = int(c.split("_N")[1])
        edge_file = os.path.join(work, c + "_edges.csv")
        total = {"igraph": 0.0, "networkx": 0.0}
        complete = {"igraph": True, "networkx": n <= 250}
        for op in ops:
            a = acto.get((op, c))
            ref = {}
            for lib in ("igraph", "networkx"):
                if op == "construction" or (lib == "networkx" and n > 250):
                    ref[lib] = None
                    continue
                s = timed(lib, n, edge_file, op, args.timeout)
                ref[lib] = None if s is None else 1000 * s
                if s is None:
                    complete[lib] = False
                else:
                    total[lib] += 1000 * s
            ratio = {k: (f"{v / a:8.1f}" if v is not None and a else "       -") for k, v in ref.items()}
            nx_ms = fmt(ref["networkx"]) if n <= 250 and op != "construction" else "         -"
            print(f"{c:10} {op:18} {fmt(a)} {fmt(ref['igraph']) if op != 'construction' else '         -'} "
                  f"{ratio['igraph']} {nx_ms:>11} {ratio['networkx']}", flush=True)
        a_all, a_full = acto.get(("all", c)), acto.get(("all_from_vertices", c))
        tot = lambda lib: (f"{total[lib]:10.2f}" if complete[lib] else f">{total[lib]:9.0f}")
        print(f"{c:10} {'ALL (graph given)':18} {fmt(a_all)} {tot('igraph')} {total['igraph'] / a_all:8.1f} "
              f"{tot('networkx') if n <= 250 else '         -':>11} "
              f"{(total['networkx'] / a_all) if n <= 250 else float('nan'):8.1f}")
        print(f"{c:10} {'ALL from vertices':18} {fmt(a_full)}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
