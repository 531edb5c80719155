#pragma once
// Tammes problem: V points on the unit sphere placed to maximise the smallest pairwise distance
// (P. M. L. Tammes, Rec. Trav. Bot. Néerl. 27, 1, 1930). The anchors of a multilinker sit there.
//
// V = 1…6 use the known optima (antipodal pair, equilateral triangle on a great circle,
// tetrahedron, triangular bipyramid, octahedron) and V = 12 the icosahedron. Other V are found
// numerically: minimise the Riesz energy Σ (d_min / d_ij)^p on the sphere by projected gradient
// descent, for exponents p doubling from 12 to 1536 (as p → ∞ its minimiser tends to the
// max–min configuration), from several deterministic starts (Fibonacci spiral, then random),
// keeping the best smallest distance. Reaches the published optima (e.g. V = 7: 77.87°,
// V = 8: 74.86°, V = 9: 70.53°, V = 10: 66.15°, V = 11: 63.43°) to about 0.01°.
// In 2D the optimum is the regular polygon.
#include <algorithm>
#include <cmath>
#include <utility>
#include <functional>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/random.hpp"
#include "acto/core/units.hpp"
#include "acto/core/vector.hpp"

namespace acto {

/// Smallest pairwise distance of a point set (∞ for fewer than two points).
template <int Dim>
double min_pairwise_distance(const std::vector<Vec<Dim>>& points) {
  double best = INFINITY;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) best = std::min(best, (points[i] - points[j]).norm());
  return best;
}

namespace detail {

// One descent of the Riesz energy at exponent p; points stay unit vectors.
inline void riesz_descent(std::vector<Vec3>& x, double p, int iterations) {
  const std::size_t n = x.size();
  std::vector<Vec3> g(n);
  double step = 0.05;
  auto energy = [&](const std::vector<Vec3>& y, double scale) {
    double e = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) e += std::pow(scale / (y[i] - y[j]).norm(), p);
    return e;
  };
  for (int it = 0; it < iterations; ++it) {
    // Normalise by the current smallest distance so that (d_min/d)^p never overflows.
    const double scale = min_pairwise_distance<3>(x);
    const double e0 = energy(x, scale);
    for (auto& v : g) v.setZero();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const Vec3 r = x[i] - x[j];
        const double d = r.norm();
        const Vec3 push = (p * std::pow(scale / d, p) / (d * d)) * r;  // −∂E/∂xᵢ
        g[i] += push;
        g[j] -= push;
      }
    double gmax = 0;
    for (std::size_t i = 0; i < n; ++i) {
      g[i] -= g[i].dot(x[i]) * x[i];  // tangent part only
      gmax = std::max(gmax, g[i].norm());
    }
    if (!(gmax > 0)) return;
    // Backtracking on the step (an angle, at most `step` for the point pushed hardest).
    std::vector<Vec3> y(n);
    for (int tries = 0; tries < 30; ++tries) {
      for (std::size_t i = 0; i < n; ++i) y[i] = (x[i] + (step / gmax) * g[i]).normalized();
      if (energy(y, scale) < e0) break;
      step *= 0.5;
    }
    if (!(energy(y, scale) < e0)) return;  // converged to rounding
    x.swap(y);
    step = std::min(0.2, step * 1.5);
    if (step < 1e-14) return;
  }
}

// Euclidean projection onto the probability simplex (sort-based).
inline void project_simplex(std::vector<double>& w) {
  std::vector<double> u(w);
  std::sort(u.begin(), u.end(), std::greater<>());
  double sum = 0, theta = 0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    sum += u[k];
    const double t = (sum - 1) / static_cast<double>(k + 1);
    if (u[k] - t > 0) theta = t;
  }
  for (auto& v : w) v = std::max(0.0, v - theta);
}

// Max–min refinement (a steepest-ascent method for a max of minima): the pairs within `band` of
// the smallest distance are active; the ascent direction is the smallest-norm convex
// combination of their distance gradients (tangent to the sphere), which raises every active
// distance; a move is kept only if the smallest distance grows. The band shrinks when no
// ascent is left, so the result is a local max–min configuration to rounding.
inline void maxmin_refine(std::vector<Vec3>& x, int iterations) {
  const std::size_t n = x.size();
  struct Pair { std::size_t i, j; Vec3 gi, gj; };
  std::vector<Pair> active;
  std::vector<Vec3> dir(n), y(n);
  double d = min_pairwise_distance<3>(x), band = 1e-2 * d, step = 1e-2;
  for (int it = 0; it < iterations && band > 1e-14; ++it) {
    active.clear();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const Vec3 r = x[i] - x[j];
        const double dij = r.norm();
        if (dij <= d + band) {
          const Vec3 u = r / dij;
          active.push_back({i, j, u - u.dot(x[i]) * x[i], -u + u.dot(x[j]) * x[j]});
        }
      }
    const std::size_t m = active.size();
    std::vector<double> gram(m * m), w(m, 1.0 / static_cast<double>(m)), grad(m);
    double trace = 0;
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = 0; b < m; ++b) {
        double v = 0;
        const Pair &p = active[a], &q = active[b];
        if (p.i == q.i) v += p.gi.dot(q.gi);
        if (p.i == q.j) v += p.gi.dot(q.gj);
        if (p.j == q.i) v += p.gj.dot(q.gi);
        if (p.j == q.j) v += p.gj.dot(q.gj);
        gram[a * m + b] = v;
        if (a == b) trace += v;
      }
    // min wᵀ G w over the simplex by projected gradient (step 1/trace ≤ 1/λmax).
    for (int k = 0; k < 400; ++k) {
      for (std::size_t a = 0; a < m; ++a) {
        grad[a] = 0;
        for (std::size_t b = 0; b < m; ++b) grad[a] += gram[a * m + b] * w[b];
      }
      for (std::size_t a = 0; a < m; ++a) w[a] -= grad[a] / trace;
      project_simplex(w);
    }
    for (auto& v : dir) v.setZero();
    for (std::size_t a = 0; a < m; ++a) {
      dir[active[a].i] += w[a] * active[a].gi;
      dir[active[a].j] += w[a] * active[a].gj;
    }
    double norm = 0;
    for (const auto& v : dir) norm = std::max(norm, v.norm());
    bool moved = false;
    if (norm > 1e-13) {
      for (double t = step; t > 1e-16; t *= 0.5) {
        for (std::size_t i = 0; i < n; ++i) y[i] = (x[i] + (t / norm) * dir[i]).normalized();
        const double e = min_pairwise_distance<3>(y);
        if (e > d) {
          x.swap(y);
          d = e;
          step = std::min(0.05, 2 * t);
          moved = true;
          break;
        }
      }
    }
    if (!moved) band *= 0.25;
  }
}

inline std::vector<Vec3> tammes_numerical(int v) {
  // Cheap Riesz descents from 24 starts; the 4 best are refined to max–min.
  std::vector<std::pair<double, std::vector<Vec3>>> candidates;
  RandomStream random(0x7a33e5, 0, 0, static_cast<std::uint32_t>(v));
  for (int start = 0; start < 24; ++start) {
    std::vector<Vec3> x(static_cast<std::size_t>(v));
    for (int i = 0; i < v; ++i) {
      if (start == 0) {  // Fibonacci spiral: a good, deterministic first guess
        const double z = 1 - (2 * i + 1.0) / v, r = std::sqrt(std::max(0.0, 1 - z * z));
        const double a = i * units::pi * (3 - std::sqrt(5.0));
        x[static_cast<std::size_t>(i)] = Vec3(r * std::cos(a), r * std::sin(a), z);
      } else {
        const Vec3 g(random.gaussian(), random.gaussian(), random.gaussian());
        x[static_cast<std::size_t>(i)] = g.normalized();
      }
    }
    for (double p = 12; p <= 768; p *= 4) riesz_descent(x, p, 600);
    candidates.emplace_back(min_pairwise_distance<3>(x), std::move(x));
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Vec3> best;
  double best_distance = -1;
  for (std::size_t k = 0; k < 4; ++k) {
    auto& x = candidates[k].second;
    maxmin_refine(x, 3000);
    const double d = min_pairwise_distance<3>(x);
    if (d > best_distance + 1e-12) {
      best_distance = d;
      best = x;
    }
  }
  return best;
}

}  // namespace detail

/// V unit vectors that (best known) maximise their smallest pairwise distance, V ≥ 1 (Dim 3:
/// Tammes optima; Dim 2: the regular polygon). Deterministic; the numerical cases cost a few
/// milliseconds, so callers should compute them once per valency.
template <int Dim>
std::vector<Vec<Dim>> tammes_points(int v) {
  if (v < 1 || v > 64) throw_parameter("multilinker valency (anchors)", v, "[1, 64]");
  std::vector<Vec<Dim>> out;
  if constexpr (Dim == 2) {
    for (int i = 0; i < v; ++i) {
      const double a = 2 * units::pi * i / v;
      out.emplace_back(std::cos(a), std::sin(a));
    }
    return out;
  } else {
    const double s3 = std::sqrt(3.0) / 2, t = 1 / std::sqrt(3.0);
    switch (v) {
      case 1: return {Vec3(0, 0, 1)};
      case 2: return {Vec3(0, 0, 1), Vec3(0, 0, -1)};
      case 3: return {Vec3(1, 0, 0), Vec3(-0.5, s3, 0), Vec3(-0.5, -s3, 0)};
      case 4: return {Vec3(t, t, t), Vec3(t, -t, -t), Vec3(-t, t, -t), Vec3(-t, -t, t)};
      case 5: return {Vec3(0, 0, 1), Vec3(0, 0, -1), Vec3(1, 0, 0), Vec3(-0.5, s3, 0), Vec3(-0.5, -s3, 0)};
      case 6: return {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
      case 12: {
        // Icosahedron: cyclic permutations of (0, ±1, ±φ), normalised.
        const double phi = (1 + std::sqrt(5.0)) / 2;
        for (int a : {-1, 1})
          for (int b : {-1, 1}) {
            out.push_back(Vec3(0, a, b * phi).normalized());
            out.push_back(Vec3(a, b * phi, 0).normalized());
            out.push_back(Vec3(b * phi, 0, a).normalized());
          }
        return out;
      }
      default: return detail::tammes_numerical(v);
    }
  }
}

}  // namespace acto
