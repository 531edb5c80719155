#pragma once
// LinkSpring: a Hookean spring between two interpolated points (docs/model.md), the link of a
// couple and of a single (a solid anchor is an Interpolation of weight 0).
//
// With d = x_b − x_a, E = ½ k (|d| − L0)² and the force on a is f_a = k (|d| − L0) d/|d| (on b,
// −f_a), spread on the flanking points by the interpolation weights. Linearised for the
// implicit solve, ∂f_a/∂d = G with G = k I for L0 = 0 (isotropic) and, for L0 > 0,
// G = k [n nᵀ + (1 − L0/|d|)(I − n nᵀ)], n = d/|d| (the exact Jacobian when stretched). When
// compressed (|d| < L0) the transverse term would be negative and destabilise the step, so it
// is dropped (G = k n nᵀ): the force stays exact, only the implicit correction is approximate.
// Writing d = Σ c_m x_m over the (up to) four flanking points, c = (−(1−w_a), −w_a, 1−w_b, w_b),
// the force on point m is f_m = −c_m f_a and ∂f_m/∂x_n = −c_m c_n G.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "acto/core/random.hpp"
#include "acto/core/vector.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/thermal_force.hpp"
#include "acto/object/interpolation.hpp"

namespace acto {

struct LinkSpring {
  Interpolation a{};        ///< first end
  Interpolation b{};        ///< second end
  double stiffness = 0;     ///< k (pN/µm)
  double rest_length = 0;   ///< L0 (µm), ≥ 0

  /// d = x_b − x_a (µm).
  template <int Dim, class Derived>
  Vec<Dim> extension(const Eigen::MatrixBase<Derived>& x) const {
    Vec<Dim> d;
    extension<Dim>(x.derived().data(), d.data());
    return d;
  }
  /// Force the spring exerts on end a (pN); end b feels the opposite.
  template <int Dim, class Derived>
  Vec<Dim> force_on_a(const Eigen::MatrixBase<Derived>& x) const {
    const Vec<Dim> d = extension<Dim>(x);
    if (rest_length == 0) return stiffness * d;
    const double len = d.norm();
    if (!(len > 0)) return Vec<Dim>::Zero();  // direction undefined: no preferred push
    return (stiffness * (len - rest_length) / len) * d;
  }
  /// Elastic energy (pN·µm).
  template <int Dim, class Derived>
  double energy(const Eigen::MatrixBase<Derived>& x) const {
    const Vec<Dim> d = extension<Dim>(x);
    const double stretch = rest_length == 0 ? d.norm() : d.norm() - rest_length;
    return 0.5 * stiffness * stretch * stretch;
  }
  /// f += forces on the flanking points.
  template <int Dim>
  void add_force(const Coordinates& x, Coordinates& f) const {
    spread<Dim>(force_on_a<Dim>(x), f);
  }
  /// G = ∂f_a/∂d at x, column-major Dim×Dim into g (only needed when rest_length > 0).
  template <int Dim>
  void tangent(const Coordinates& x, double* g) const {
    Eigen::Map<Eigen::Matrix<double, Dim, Dim>> m(g);
    if (rest_length == 0) {
      m = stiffness * Eigen::Matrix<double, Dim, Dim>::Identity();
      return;
    }
    const Vec<Dim> d = extension<Dim>(x);
    const double len = d.norm();
    if (!(len > 0)) {
      m.setZero();
      return;
    }
    const Vec<Dim> n = d / len;
    const double transverse = std::max(0.0, 1 - rest_length / len);
    m = stiffness * (n * n.transpose() + transverse * (Eigen::Matrix<double, Dim, Dim>::Identity() - n * n.transpose()));
  }
  /// out += (∂f/∂x) v, isotropic (rest_length = 0: G = k I). The inner loop of every Krylov
  /// iteration (thousands of links): on raw coordinates, because the generic Eigen path was not
  /// inlined there.
  template <int Dim>
  void add_stiffness(const Coordinates& v, Coordinates& out) const {
    double fa[Dim];
    extension<Dim>(v.data(), fa);
    for (int k = 0; k < Dim; ++k) fa[k] *= stiffness;
    add_spread<Dim>(a, -1, fa, out.data());
    add_spread<Dim>(b, 1, fa, out.data());
  }
  /// The same product on end b's points alone, for v zero there (isotropic): how a motion of
  /// end a alone (a solid's anchor, eliminated) pulls on end b (a hand's fiber). The same
  /// arithmetic as add_stiffness, less end a's half.
  template <int Dim>
  void add_stiffness_onto_b(const Coordinates& v, Coordinates& out) const {
    double motion[Dim];
    a.position<Dim>(v.data(), motion);
    add_pull_onto_b<Dim>(motion, out.data());
  }
  /// The same, given end a's motion itself (Dim values; a solid's rigid motion at its anchor).
  template <int Dim>
  void add_pull_onto_b(const double* motion_a, double* out) const {
    double fa[Dim];
    for (int k = 0; k < Dim; ++k) fa[k] = stiffness * (0.0 - motion_a[k]);
    add_spread<Dim>(b, 1, fa, out);
  }
  /// out += (∂f/∂x) v with the tangent G from tangent().
  template <int Dim>
  void add_stiffness(const double* g, const Coordinates& v, Coordinates& out) const {
    spread<Dim>(Eigen::Map<const Eigen::Matrix<double, Dim, Dim>>(g) * extension<Dim>(v), out);
  }
  /// g += its random force of covariance kT(−K) = kT c cᵀ ⊗ G, the compensated noise's
  /// (model/thermal_force.hpp): −c_m √kT G^½ η on the flanking points, η from `random` (Dim
  /// draws), G the tangent at x as tangent() gives it (k I for L0 = 0).
  template <int Dim>
  void add_thermal_force(const Coordinates& x, double kT, RandomStream& random, Coordinates& g) const {
    const Vec<Dim> eta = gaussian_vector<Dim>(random);
    Vec<Dim> fa = Vec<Dim>::Zero();
    if (rest_length == 0) {
      fa = std::sqrt(kT * stiffness) * eta;
    } else {
      const Vec<Dim> d = extension<Dim>(x);
      const double len = d.norm();
      if (len > 0) fa = spring_root_times<Dim>(Vec<Dim>(d / len), 1 - rest_length / len, kT * stiffness, eta);
    }
    spread<Dim>(fa, g);
  }
  /// K(m, n) += −c_m c_n k I into the blocks, for the pairs within one body (the blocks hold no others).
  template <int Dim>
  void add_preconditioner(BlockStiffness<Dim>& blocks) const {
    const std::size_t body_a = blocks.body_of(a.point), body_b = blocks.body_of(b.point);
    if (body_a == body_b) {
      for_each_term(body_a, body_b, [&](std::size_t body, std::size_t i, std::size_t j, double cc) {
        blocks.add_isotropic_in(body, i, j, -cc * stiffness);
      });
      return;
    }
    // Two bodies (most links): each end's 2 × 2 terms alone, −c_m c_n k as for_each_term gives them.
    const auto c = coefficients();
    const double ca[2] = {c[0].c, c[1].c}, cb[2] = {c[2].c, c[3].c};
    blocks.add_isotropic_outer(body_a, a.point, ca, 2, -stiffness);
    blocks.add_isotropic_outer(body_b, b.point, cb, 2, -stiffness);
  }
  /// K(m, n) += −c_m c_n G.
  template <int Dim>
  void add_preconditioner(const double* g, BlockStiffness<Dim>& blocks) const {
    const Eigen::Map<const Eigen::Matrix<double, Dim, Dim>> m(g);
    for_each_term(blocks.body_of(a.point), blocks.body_of(b.point),
                  [&](std::size_t body, std::size_t i, std::size_t j, double cc) { blocks.add_in(body, i, j, (-cc) * m); });
  }

 private:
  struct Term {
    std::size_t point;
    double c;
  };
  // d = Σ c_m x_m; a zero coefficient marks a point that must not be touched (it may not exist).
  std::array<Term, 4> coefficients() const {
    return {Term{a.point, -(1 - a.weight)}, Term{a.point + 1, -a.weight}, Term{b.point, 1 - b.weight},
            Term{b.point + 1, b.weight}};
  }
  // term(body, i, j, c_i c_j) for every pair of flanking points on one body, ends a and b on
  // body_a and body_b: an end's two points always are, the two ends only when the bodies are
  // one (BlockStiffness would drop the pairs across bodies, after looking both up).
  template <class Term2>
  void for_each_term(std::size_t body_a, std::size_t body_b, Term2&& term) const {
    const std::size_t body[2] = {body_a, body_b};
    const bool joined = body_a == body_b;
    const auto ends = coefficients();
    for (std::size_t m = 0; m < ends.size(); ++m)
      for (std::size_t n = 0; n < ends.size(); ++n)
        if (ends[m].c != 0 && ends[n].c != 0 && (joined || (m < 2) == (n < 2)))
          term(body[m / 2], ends[m].point, ends[n].point, ends[m].c * ends[n].c);
  }
  // o −= sign · c · fa on the points flanking `end` (c = 1 − w, w), as spread() does.
  template <int Dim>
  static void add_spread(const Interpolation& end, double sign, const double* fa, double* o) {
    double* p = o + Dim * end.point;
    const double c0 = sign * (1 - end.weight);
    for (int k = 0; k < Dim; ++k) p[k] -= c0 * fa[k];
    if (end.weight == 0) return;
    const double c1 = sign * end.weight;
    for (int k = 0; k < Dim; ++k) p[Dim + k] -= c1 * fa[k];
  }
  // d = x_b − x_a on raw coordinates (the one implementation of the extension).
  template <int Dim>
  void extension(const double* x, double* d) const {
    double pa[Dim];
    a.position<Dim>(x, pa);
    b.position<Dim>(x, d);
    for (int k = 0; k < Dim; ++k) d[k] -= pa[k];
  }
  // Adds fa on end a and −fa on end b, spread on the flanking points: f_m = −c_m fa.
  template <int Dim>
  void spread(const Vec<Dim>& fa, Coordinates& f) const {
    add_spread<Dim>(a, -1, fa.data(), f.data());
    add_spread<Dim>(b, 1, fa.data(), f.data());
  }
};

}  // namespace acto
