#pragma once
// Clamps<Dim>: points of fibers and solids held by an experimenter (docs/writing-an-effect.md,
// "Constraints", for the exact ones):
//  - hold: a point tied to a target position by a stiff spring, E = ½ k |x − target|², implicit
//    (a GroundLink, link/ground_link.hpp): an optical trap, or a clamp that holds to within
//    ⟨δx²⟩ = kT/k per axis and gives way by F/k under a load F;
//  - pull: a constant force F on a point, E = −F·x (a magnetic tweezer);
//  - fix: a point (a fiber's vertex, a solid's point) held exactly: the integrator removes it from
//    the solve and the rest of its body moves under that constraint, its segment lengths kept
//    (integrate/fixed_points.hpp); fix_fiber / fix_solid immobilise a whole body.
// A point is named by a ScenePoint (link/scene_point.hpp) and located once, when it is added:
// a fiber's point keeps its abscissa. Targets and forces may be changed between steps (a moving
// trap, a force ramp); they are the effect's state in a checkpoint.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/random.hpp"
#include "acto/core/vector.hpp"
#include "acto/link/ground_link.hpp"
#include "acto/link/scene_point.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/step_context.hpp"
#include "acto/object/interpolation.hpp"
#include "acto/object/objects.hpp"

namespace acto {

template <int Dim>
  requires valid_dimension<Dim>
class Clamps {
 public:
  static constexpr std::string_view name = "Clamps";
  static constexpr int dimension = Dim;
  static constexpr bool stiffness_couples_solids = false;  // each spring acts within its point's body
  static constexpr bool stiffness_joins_fibers = false;

  // ---- what is held -----------------------------------------------------------------------------
  /// Ties `point` to `target` by a spring of `stiffness` (pN/µm); returns the spring's index.
  std::size_t hold(const Objects<Dim>& objects, const ScenePoint& point, const Vec<Dim>& target, double stiffness) {
    require_positive("clamp stiffness (pN/µm)", stiffness);
    GroundLink link{locate(objects, point), {0, 0, 0}, stiffness};
    springs_.push_back(link);
    set_target(springs_.size() - 1, target);
    return springs_.size() - 1;
  }
  /// Ties `point` where it is now.
  std::size_t hold(const Objects<Dim>& objects, const ScenePoint& point, double stiffness) {
    const Interpolation at = locate(objects, point);
    return hold(objects, point, at.template position<Dim>(objects.positions()), stiffness);
  }
  /// Pulls `point` with the constant `force` (pN); returns the pull's index.
  std::size_t pull(const Objects<Dim>& objects, const ScenePoint& point, const Vec<Dim>& force) {
    pulls_.push_back({locate(objects, point), {0, 0, 0}});
    set_force(pulls_.size() - 1, force);
    return pulls_.size() - 1;
  }
  /// Holds `point` exactly where it is: a fiber's vertex (ScenePoint::minus_end, plus_end,
  /// fiber_vertex) or a solid's point.
  void fix(const Objects<Dim>& objects, const ScenePoint& point) {
    const Interpolation at = locate(objects, point);
    if (at.weight != 0)
      throw_parameter("fixed point's place between two fiber vertices (weight)", at.weight,
                      "0: only a vertex can be fixed exactly (ScenePoint::fiber_vertex); hold() ties any point");
    add_fixed(at.point);
  }
  /// Immobilises fiber `fiber` (every vertex fixed).
  void fix_fiber(const Objects<Dim>& objects, std::size_t fiber) {
    const auto p = locate(objects, ScenePoint::minus_end(fiber)).point;
    for (int i = 0; i < objects.fiber(fiber).num_points(); ++i) add_fixed(p + static_cast<std::size_t>(i));
  }
  /// Immobilises solid `solid` (every point fixed).
  void fix_solid(const Objects<Dim>& objects, std::size_t solid) {
    const auto p = locate(objects, ScenePoint::solid(solid)).point;
    for (std::size_t i = 0; i < objects.solid(solid).num_points(); ++i) add_fixed(p + i);
  }
  /// Frees every fixed point.
  void release_fixed() { fixed_.clear(); }

  // ---- targets, forces, observables -------------------------------------------------------------
  std::size_t num_springs() const { return springs_.size(); }
  std::size_t num_pulls() const { return pulls_.size(); }
  void set_target(std::size_t spring, const Vec<Dim>& target) {
    if (!target.allFinite()) throw error("Clamps: target is not finite");
    for (int d = 0; d < Dim; ++d) springs_.at(spring).ground[static_cast<std::size_t>(d)] = target[d];
  }
  Vec<Dim> target(std::size_t spring) const { return to_vec(springs_.at(spring).ground); }
  double stiffness(std::size_t spring) const { return springs_.at(spring).stiffness; }
  /// The point a spring holds, where it is now (µm).
  Vec<Dim> position(const Objects<Dim>& objects, std::size_t spring) const {
    return springs_.at(spring).at.template position<Dim>(objects.positions());
  }
  /// The force of a spring on its point, −k (x − target) (pN): minus the load it holds.
  Vec<Dim> spring_force(const Objects<Dim>& objects, std::size_t spring) const {
    return springs_.at(spring).template force<Dim>(objects.positions());
  }
  void set_force(std::size_t pull, const Vec<Dim>& force) {
    if (!force.allFinite()) throw error("Clamps: pulling force is not finite");
    for (int d = 0; d < Dim; ++d) pulls_.at(pull).force[static_cast<std::size_t>(d)] = force[d];
  }
  Vec<Dim> force(std::size_t pull) const { return to_vec(pulls_.at(pull).force); }

  // ---- effect hooks -----------------------------------------------------------------------------
  /// The points held exactly (flat indices, sorted): the integrator's constraint.
  std::span<const std::size_t> fixed_points() const { return fixed_; }
  template <int D>
  void add_force(const Objects<D>& objects, Coordinates& f) const {
    check<D>();
    for (const auto& s : springs_) s.template add_force<Dim>(objects.positions(), f);
    for (const auto& p : pulls_) {
      const double c[2] = {1 - p.at.weight, p.at.weight};
      for (int m = 0; m < (p.at.weight == 0 ? 1 : 2); ++m)
        for (int d = 0; d < Dim; ++d) f[static_cast<Eigen::Index>(Dim * (p.at.point + m) + d)] += c[m] * p.force[static_cast<std::size_t>(d)];
    }
  }
  template <int D>
  void add_stiffness(const Objects<D>&, const Coordinates& v, Coordinates& out) const {
    check<D>();
    for (const auto& s : springs_) s.template add_stiffness<Dim>(v, out);
  }
  /// g += each spring's random force of covariance kT(−K): the compensated noise's
  /// (integrate/noise_scheme.hpp), one stream per spring.
  template <int D>
  void add_thermal_force(const Objects<D>& objects, const StepContext<D>& context, Coordinates& g) const {
    check<D>();
    for (std::size_t i = 0; i < springs_.size(); ++i) {
      RandomStream random = context.thermal_random(static_cast<std::uint32_t>(i));
      springs_[i].template add_thermal_force<Dim>(objects.medium().kT, random, g);
    }
  }
  template <int D>
  void add_preconditioner(const Objects<D>&, BlockStiffness<D>& blocks) const {
    check<D>();
    for (const auto& s : springs_) s.template add_preconditioner<Dim>(blocks);
  }
  template <int D>
  double energy(const Objects<D>& objects) const {
    check<D>();
    double e = 0;
    for (const auto& s : springs_) e += s.template energy<Dim>(objects.positions());
    for (const auto& p : pulls_) e -= to_vec(p.force).dot(p.at.template position<Dim>(objects.positions()));
    return e;
  }

  // ---- checkpoint: the targets and forces (what changes); the rest is checked -------------------
  template <class Writer>
  void save(Writer& w) const {
    w.write(static_cast<std::uint64_t>(springs_.size()));
    for (const auto& s : springs_) {
      write_place(w, s.at);
      w.write(s.stiffness);
      for (int d = 0; d < Dim; ++d) w.write(s.ground[static_cast<std::size_t>(d)]);
    }
    w.write(static_cast<std::uint64_t>(pulls_.size()));
    for (const auto& p : pulls_) {
      write_place(w, p.at);
      for (int d = 0; d < Dim; ++d) w.write(p.force[static_cast<std::size_t>(d)]);
    }
    w.write(static_cast<std::uint64_t>(fixed_.size()));
    for (std::size_t p : fixed_) w.write(static_cast<std::uint64_t>(p));
  }
  template <class Reader>
  void load(Reader& r) {
    r.expect(r.template read<std::uint64_t>("clamp springs"), static_cast<std::uint64_t>(springs_.size()), "clamp springs");
    for (auto& s : springs_) {
      expect_place(r, s.at);
      r.expect(r.template read<double>("clamp stiffness"), s.stiffness, "clamp stiffness");
      for (int d = 0; d < Dim; ++d) s.ground[static_cast<std::size_t>(d)] = r.template read<double>("clamp target");
    }
    r.expect(r.template read<std::uint64_t>("clamp pulls"), static_cast<std::uint64_t>(pulls_.size()), "clamp pulls");
    for (auto& p : pulls_) {
      expect_place(r, p.at);
      for (int d = 0; d < Dim; ++d) p.force[static_cast<std::size_t>(d)] = r.template read<double>("clamp force");
    }
    r.expect(r.template read<std::uint64_t>("fixed points"), static_cast<std::uint64_t>(fixed_.size()), "fixed points");
    for (std::size_t p : fixed_) r.expect(r.template read<std::uint64_t>("fixed point"), static_cast<std::uint64_t>(p), "fixed point");
  }

 private:
  struct Pull {
    Interpolation at;
    std::array<double, 3> force;
  };
  template <int D>
  static void check() {
    static_assert(D == Dim, "Clamps<Dim> in a scene of another dimension");
  }
  static Vec<Dim> to_vec(const std::array<double, 3>& a) {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d) v[d] = a[static_cast<std::size_t>(d)];
    return v;
  }
  void add_fixed(std::size_t point) {
    const auto at = std::lower_bound(fixed_.begin(), fixed_.end(), point);
    if (at == fixed_.end() || *at != point) fixed_.insert(at, point);
  }
  template <class Writer>
  static void write_place(Writer& w, const Interpolation& at) {
    w.write(static_cast<std::uint64_t>(at.point));
    w.write(at.weight);
  }
  template <class Reader>
  static void expect_place(Reader& r, const Interpolation& at) {
    r.expect(r.template read<std::uint64_t>("clamp point"), static_cast<std::uint64_t>(at.point), "clamp point");
    r.expect(r.template read<double>("clamp weight"), at.weight, "clamp weight");
  }

  std::vector<GroundLink> springs_;
  std::vector<Pull> pulls_;
  std::vector<std::size_t> fixed_;
};

}  // namespace acto
