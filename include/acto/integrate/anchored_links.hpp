#pragma once
// AnchoredLinks<Dim>: springs from solids to fibers in the solids' rigid coordinates, for the
// product of the eliminated solve (integrate/eliminated_solve.hpp).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acto/core/error.hpp"
#include "acto/core/parallel.hpp"
#include "acto/core/vector.hpp"
#include "acto/model/link_spring.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// Isotropic springs from a solid's point (end a) to a fiber (end b), the effects' anchored_links
/// (model/effect.hpp), applied in the solids' rigid coordinates: the eliminated product's
/// Jᵀ K_sy v in one pass over the springs (take_loads), then K_yy v + K_ys J w in another
/// (add_product), without passing over the solids' points, which the loads Jᵀ and motions J
/// would read and write whole. The first pass keeps each spring's force k x_b(v), so that the
/// second spreads k (x_b(v) − J w) on end b once; moments and motions go by cross products, not
/// through a Jacobian matrix built per spring (both measured cheaper: docs/performance.md).
template <int Dim>
class AnchoredLinks {
 public:
  static constexpr int R = Objects<Dim>::rigid_dofs;
  void clear() {
    springs_.clear();
    body_.clear();
    indexed_ = false;
  }
  void add(const Objects<Dim>& objects, std::span<const LinkSpring> links) {
    for (const LinkSpring& l : links) {
      const BodyRef& body = objects.bodies()[objects.body_index_of(l.a.point)];
      if (body.kind != BodyRef::Kind::solid || l.a.weight != 0 || l.rest_length != 0)
        throw error("anchored_links: the spring from " + objects.describe_point(l.a.point) +
                    " must start on a solid's point (weight 0) and have rest length 0 (it has " + detail::to_text(l.rest_length) + " µm)");
      springs_.push_back({static_cast<std::uint32_t>(l.b.point), static_cast<std::uint32_t>(body.index), 1 - l.b.weight,
                          l.b.weight, l.stiffness, objects.solid_arm(body.index, l.a.point - body.first_point)});
      body_.push_back(static_cast<std::uint32_t>(objects.body_index_of(l.b.point)));
    }
    forces_.resize(Dim * springs_.size());
    indexed_ = false;
  }
  /// loads += Jᵀ K_sy v for these springs, v zero on the solids (loads: R per solid); keeps
  /// each spring's force for add_product. A run of springs on one solid sums its load first.
  /// Runs go to the threads of the enclosing with_threads when no solid has two.
  void take_loads(const Eigen::VectorXd& v, Eigen::VectorXd& loads) {
    if (!indexed_) index(current_threads() > 1);
    const std::size_t runs = run_start_.size() - 1;
    if (!grouped_ || !runs_apart_) return take_loads(v, loads, 0, runs);
    parallel_chunks(runs, 64, [&](std::size_t begin, std::size_t end) { take_loads(v, loads, begin, end); });
  }
  /// out's fibers' entries += K_yy v + K_ys J w: the spring's force on end b, −k (x_b(v) − J w),
  /// with v the last take_loads' and w the solids' rigid motions. By groups of fibers on the
  /// threads, each group's springs in their order: every point sums its terms in spring order.
  void add_product(const Eigen::VectorXd& w, Eigen::VectorXd& out) const {
    if (!indexed_) return;  // no take_loads since the springs were set: nothing to spread
    if (!grouped_ || current_threads() == 1) {  // in spring order, as the groups sum each point: the same bits
      for (std::size_t i = 0; i < springs_.size(); ++i) add_product(i, w, out.data());
      return;
    }
    parallel_chunks(group_start_.size() - 1, 1, [&](std::size_t begin, std::size_t end) {
      for (std::size_t e = group_start_[begin]; e < group_start_[end]; ++e) add_product(by_group_[e], w, out.data());
    });
  }

 private:
  // The springs' runs by solid (run_start_); for threads (`split`), whether no solid has two
  // (runs_apart_) and the springs by group of fibers_per_group consecutive bodies of their end b,
  // in order: one thread goes without them.
  void index(bool split) {
    run_start_.assign(1, 0);
    for (std::size_t i = 1; i <= springs_.size(); ++i)
      if (i == springs_.size() || springs_[i].solid != springs_[i - 1].solid) run_start_.push_back(i);
    indexed_ = true;
    grouped_ = split;
    if (!split) return;
    std::vector<std::uint32_t> solids(run_start_.size() - 1);
    for (std::size_t r = 0; r + 1 < run_start_.size(); ++r) solids[r] = springs_[run_start_[r]].solid;
    std::sort(solids.begin(), solids.end());
    runs_apart_ = std::adjacent_find(solids.begin(), solids.end()) == solids.end();
    std::uint32_t groups = 0;
    for (const std::uint32_t b : body_) groups = std::max(groups, b / fibers_per_group + 1);
    group_start_.assign(groups + 1, 0);
    for (const std::uint32_t b : body_) ++group_start_[b / fibers_per_group + 1];
    for (std::size_t g = 0; g < groups; ++g) group_start_[g + 1] += group_start_[g];
    by_group_.resize(springs_.size());
    std::vector<std::size_t> cursor(group_start_.begin(), group_start_.end() - 1);
    for (std::size_t i = 0; i < springs_.size(); ++i) by_group_[cursor[body_[i] / fibers_per_group]++] = static_cast<std::uint32_t>(i);
  }
  // take_loads over runs [first, last).
  void take_loads(const Eigen::VectorXd& v, Eigen::VectorXd& loads, std::size_t first, std::size_t last) {
    // Two passes: the springs' forces f = k x_b(v), then each solid's load from them. In one
    // pass, the compiler packed each f through the stack for the load's sums, and the packing
    // stalled on store forwarding.
    const double* x = v.data();
    const std::size_t begin = run_start_[first], end = run_start_[last];
    double* f = forces_.data() + Dim * begin;
    for (std::size_t i = begin; i < end; ++i, f += Dim) {
      const Spring& s = springs_[i];
      const double w0 = s.w0, w1 = s.w1, stiffness = s.stiffness;  // read once: see add_product
      const double* b = x + Dim * s.point;
      if (w1 == 0)
        for (int k = 0; k < Dim; ++k) f[k] = stiffness * b[k];
      else
        for (int k = 0; k < Dim; ++k) f[k] = stiffness * (w0 * b[k] + w1 * b[Dim + k]);
    }
    for (std::size_t r = first; r < last; ++r) {
      Vec<Dim> force = Vec<Dim>::Zero();
      Eigen::Matrix<double, Objects<Dim>::rotations, 1> torque;
      torque.setZero();
      for (std::size_t i = run_start_[r]; i < run_start_[r + 1]; ++i) {
        const Eigen::Map<const Vec<Dim>> fi(forces_.data() + Dim * i);
        torque += Objects<Dim>::moment(springs_[i].arm, Vec<Dim>(fi));
        force += fi;
      }
      auto q = loads.template segment<R>(static_cast<Eigen::Index>(R * springs_[run_start_[r]].solid));
      q.template head<Dim>() += force;
      q.template tail<Objects<Dim>::rotations>() += torque;
    }
  }
  // Spring i's term of add_product into o.
  void add_product(std::size_t i, const Eigen::VectorXd& w, double* o) const {
    const Spring& s = springs_[i];
    const auto ws = w.template segment<R>(static_cast<Eigen::Index>(R * s.solid));
    const Vec<Dim> motion = ws.template head<Dim>() + Objects<Dim>::cross(ws.template tail<Objects<Dim>::rotations>(), s.arm);
    // The fields are read into locals first: stores through o could alias the spring's
    // doubles, and the compiler would read them again after each store.
    const double w0 = s.w0, w1 = s.w1, stiffness = s.stiffness;
    const double* f = forces_.data() + Dim * i;
    double g[Dim];
    for (int k = 0; k < Dim; ++k) g[k] = f[k] - stiffness * motion[k];
    double* p = o + Dim * s.point;  // o −= g on end b's points (1 − w, w), as LinkSpring's add_spread
    for (int k = 0; k < Dim; ++k) p[k] -= w0 * g[k];
    if (w1 == 0) return;
    for (int k = 0; k < Dim; ++k) p[Dim + k] -= w1 * g[k];
  }

  static constexpr std::uint32_t fibers_per_group = 32;
  // A spring packed for the two passes of each iteration (smaller than the LinkSpring with its
  // solid and arm): end b's first point and weights, the solid, its anchor's arm.
  struct Spring {
    std::uint32_t point;
    std::uint32_t solid;
    double w0, w1;  // 1 − w and w of end b
    double stiffness;
    Vec<Dim> arm;  // of end a, at the step's start
  };
  std::vector<Spring> springs_;
  std::vector<double> forces_;  // per spring, Dim each: k x_b(v) of the last take_loads
  std::vector<std::uint32_t> body_;  // per spring: end b's body
  bool indexed_ = false;             // run_start_ is that of springs_
  bool grouped_ = false;             // and runs_apart_ to by_group_ too
  bool runs_apart_ = true;
  std::vector<std::size_t> run_start_, group_start_;
  std::vector<std::uint32_t> by_group_;
};

}  // namespace acto
