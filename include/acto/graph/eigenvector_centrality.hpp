#pragma once
// Eigenvector centrality and spectral radius (paper SI Eq. 3): the principal eigenvector v of the
// adjacency matrix, A v = λ_max v, with ‖v‖₂ = 1 and Σ v > 0 (NetworkX's convention).
// The paper's SI Eq. 4 defines the order parameter as (1/|V|) Σ_i λ_i, the mean of the
// eigenvalues, which is trace(A)/|V| = 0 for every simple graph; we report the mean of the
// entries of v instead, as its text describes ("average eigenvector centrality").
//
// Method: Lanczos with full reorthogonalisation and explicit restarts, started from the all-ones
// vector. The Krylov space of 1 meets a degenerate leading eigenspace (e.g. two identical
// components) only in the projection of 1, so the result is that projection, normalised: what
// NetworkX's power iteration (also started from 1) converges to.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "acto/graph/detail/vertex_map.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

/// Principal eigenpair of the adjacency matrix.
struct EigenvectorCentrality {
  std::vector<double> centrality;  ///< unit L2 norm, non-negative sum
  double spectral_radius = 0;      ///< λ_max (= ρ(A) for a non-negative matrix)
  double mean = 0;                 ///< mean of `centrality`; NaN for the empty graph
};

namespace detail {
inline void adjacency_times(const NetworkGraph& g, const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  const auto& off = g.offsets();
  const auto* t = g.targets().data();
  for (Eigen::Index v = 0; v < x.size(); ++v) {
    double s = 0;
    for (auto k = off[std::size_t(v)]; k < off[std::size_t(v) + 1]; ++k) s += x[t[k]];
    y[v] = s;
  }
}

inline EigenvectorCentrality eigenvector_centrality(const NetworkGraph& g, double tolerance = 1e-13) {
  EigenvectorCentrality r;
  const auto n = Eigen::Index(g.vertex_count());
  if (n == 0) {
    r.mean = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const Eigen::Index k_max = std::min<Eigen::Index>(n, 48);
  Eigen::MatrixXd Q(n, k_max);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(n) / std::sqrt(double(n)), w(n);
  double theta = 0;
  // Ritz pair of the k+1 Lanczos vectors so far; its residual norm is β_k |s_k| (no extra product).
  Eigen::VectorXd alpha(k_max), beta(k_max), s;
  auto ritz = [&](Eigen::Index m) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
    const Eigen::VectorXd sub = beta.head(std::max<Eigen::Index>(m - 1, 0));
    eig.computeFromTridiagonal(alpha.head(m), sub);
    s = eig.eigenvectors().col(m - 1);
    theta = eig.eigenvalues()[m - 1];
    return beta[m - 1] * std::abs(s[m - 1]);
  };
  bool converged = false;
  for (int restart = 0; restart < 500 && !converged; ++restart) {
    Q.col(0) = x;
    Eigen::Index m = 0;
    for (Eigen::Index k = 0; k < k_max; ++k) {
      adjacency_times(g, Q.col(k), w);
      alpha[k] = Q.col(k).dot(w);
      // full reorthogonalisation, twice ("twice is enough", Parlett)
      for (int pass = 0; pass < 2; ++pass) w -= Q.leftCols(k + 1) * (Q.leftCols(k + 1).transpose() * w);
      beta[k] = w.norm();
      m = k + 1;
      const bool invariant = beta[k] <= 1e-12 * std::max(1.0, std::abs(alpha[k]));
      // test convergence every 4 steps (a k x k tridiagonal solve is cheap next to a product)
      if (invariant || m == k_max || m % 4 == 0) {
        const double residual = ritz(m);
        converged = invariant || residual <= tolerance * std::max(1.0, std::abs(theta));
        if (converged || m == k_max) break;
      }
      Q.col(k + 1) = w / beta[k];
    }
    x = Q.leftCols(m) * s;
    x.normalize();
  }
  if (x.sum() < 0) x = -x;
  r.spectral_radius = theta;
  r.centrality.assign(x.data(), x.data() + n);
  r.mean = x.sum() / double(n);
  return r;
}
}  // namespace detail

/// Principal eigenvector (unit L2, positive sum), its mean and λ_max, for any undirected BGL graph
/// (entries in vertex_index order).
template <class Graph>
EigenvectorCentrality eigenvector_centrality(const Graph& graph) {
  return detail::eigenvector_centrality(detail::to_network_graph(graph));
}

/// Writes the eigenvector centrality of every vertex into `centrality`.
template <class Graph, class PropertyMap>
void eigenvector_centrality(const Graph& graph, PropertyMap centrality) {
  detail::put_by_index(graph, centrality, detail::eigenvector_centrality(detail::to_network_graph(graph)).centrality);
}

}  // namespace acto
