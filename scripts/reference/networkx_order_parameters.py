"""acto's order parameters as NetworkX and numpy compute them, for the scripts that write the
reference values acto's tests compare with: tests/graph/fixtures/make_fixtures.py and
scripts/reference/cytosim_networkx.py. Keys in the order acto writes them (docs/graphs.md).

Eigenvector centrality is taken from numpy.linalg.eigh (exact to rounding), not from NetworkX's
power iteration, whose tolerance (1e-6 · n) is far looser than the tests' 1e-9.
"""
import math

import networkx as nx
import numpy as np


def network_values(G, unnormalized_betweenness=False):
    """The graph's order parameters; with `unnormalized_betweenness`, also betweenness's mean and
    maximum unnormalised (after the normalised ones)."""
    n = G.number_of_nodes()
    m = G.number_of_edges()
    out = {"nodes": n, "edges": m, "density": nx.density(G), "mean_degree": 2 * m / n}
    out["average_clustering"] = nx.average_clustering(G)
    out["clique_number"] = max(len(c) for c in nx.find_cliques(G))
    comms = nx.algorithms.community.greedy_modularity_communities(G)
    out["communities"] = len(comms)
    out["modularity"] = nx.algorithms.community.modularity(G, comms, weight=None) if m else float("nan")
    with np.errstate(all="ignore"):
        out["assortativity"] = nx.degree_assortativity_coefficient(G) if m else float("nan")
    knn = nx.average_neighbor_degree(G)
    out["mean_neighbor_degree"] = sum(knn.values()) / n
    b = nx.betweenness_centrality(G)
    out["betweenness_mean"] = sum(b.values()) / n
    out["betweenness_max"] = max(b.values())
    if unnormalized_betweenness:
        bu = nx.betweenness_centrality(G, normalized=False)
        out["betweenness_mean_unnormalized"] = sum(bu.values()) / n
        out["betweenness_max_unnormalized"] = max(bu.values())
    A = nx.to_numpy_array(G, nodelist=range(n))
    w, V = np.linalg.eigh(A)
    v = V[:, -1] * (1 if V[:, -1].sum() >= 0 else -1)
    if n > 1 and w[-1] - w[-2] < 1e-6:
        raise RuntimeError("degenerate leading eigenvalue: the centrality is not unique")
    out["eigenvector_mean"] = v.mean()
    out["spectral_radius"] = w[-1]
    # The largest component, the one with the smallest vertex among equals (the nodes are 0..n-1).
    comps = sorted(nx.connected_components(G), key=lambda c: (-len(c), min(c)))
    out["mean_shortest_path"] = nx.average_shortest_path_length(G.subgraph(comps[0]))
    out["components"] = len(comps)
    out["largest_component"] = len(comps[0])
    return out


def polymer(snap):
    """Rg, asphericity and shape of all the filaments' vertices (snap: a list of vertex lists)."""
    X = np.array([p for f in snap for p in f])
    T = np.cov(X.T, bias=True)
    lam = np.linalg.eigvalsh(T)
    tr = lam.sum()
    dev = lam - tr / 3
    return {"rg": math.sqrt(tr), "asphericity": 1.5 * (dev ** 2).sum() / tr ** 2, "shape": dev.prod() / (tr / 3) ** 3}


def gelation(n, pairs):
    """The clusters (components of two or more) of n filaments joined by `pairs`."""
    G = nx.Graph()
    G.add_nodes_from(range(n))
    G.add_edges_from(pairs)
    sizes = [len(c) for c in nx.connected_components(G) if len(c) >= 2]
    out = {"clusters": len(sizes), "gel_fraction": sum(sizes) / n}
    out["mean_cluster"] = np.mean(sizes) / n if sizes else float("nan")
    out["largest_cluster"] = max(sizes) / n if sizes else 0.0
    out["cluster_std"] = np.std(sizes) / n if sizes else float("nan")
    return out
