#pragma once
// Objects<Dim>: the flat storage of every point of a scene, the fibers and solids that own them,
// and the two operations the integrator needs from bodies: the mobility–projection v = μ P f
// (Nedelec & Foethke, New J. Phys. 9, 427, 2007, Eq. 4–6) and the exact restoration of the
// constraints after a step. Over 400 lines for a reason: those operations' per-body kernels
// (fibers' projections and Newton restoration, solids' rigid fits) share its private layout.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "acto/core/error.hpp"
#include "acto/core/parallel.hpp"
#include "acto/core/random.hpp"
#include "acto/core/units.hpp"
#include "acto/core/vector.hpp"
#include "acto/object/body_ref.hpp"
#include "acto/object/fiber.hpp"
#include "acto/object/medium.hpp"
#include "acto/object/solid.hpp"
#include "acto/object/solid_gram.hpp"

namespace acto {

namespace detail {
// How a body's mobility writes its result: v = μPf, or out = v + a μPf (one pass fewer).
struct AssignStore {
  void operator()(double* out, std::ptrdiff_t k, double value) const { out[k] = value; }
};
struct UpdateStore {
  const double* base;
  double a;
  void operator()(double* out, std::ptrdiff_t k, double value) const { out[k] = base[k] + a * value; }
};
}  // namespace detail

template <int Dim>
  requires valid_dimension<Dim>
class Objects {
 public:
  explicit Objects(Medium medium = {}) : medium_(medium) { medium_.validate(); }

  const Medium& medium() const { return medium_; }

  // ---- construction -------------------------------------------------------------------------
  /// Adds a straight fiber from `minus_end` along `direction`; returns its index.
  std::size_t add_fiber(const FiberParameters& p, const Vec<Dim>& minus_end, const Vec<Dim>& direction) {
    p.validate();
    check_point("fiber minus end", minus_end);
    const double norm = direction.norm();
    if (!(std::isfinite(norm) && norm > 0)) throw_parameter("fiber direction norm", norm, "a finite value > 0");
    const int n = p.segments();
    std::vector<Vec<Dim>> points(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) points[static_cast<std::size_t>(i)] = minus_end + (p.length * i / n / norm) * direction;
    return add_fiber(p, points);
  }
  /// Adds a fiber through the given points (as many as p.segments() + 1); segment lengths are
  /// then made exact (length / n) by the same restoration that follows every step.
  std::size_t add_fiber(const FiberParameters& p, const std::vector<Vec<Dim>>& points) {
    p.validate();
    const int n = p.segments();
    if (points.size() != static_cast<std::size_t>(n) + 1)
      throw_parameter("number of fiber points", points.size(), std::to_string(n + 1) + " (length / segmentation + 1)");
    for (const auto& q : points) check_point("fiber point", q);
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
      if (!((points[i + 1] - points[i]).norm() > 0)) throw_parameter("fiber segment length (µm)", 0.0, "> 0 (coincident points)");
    detail::FiberRecord r;
    r.parameters = p;
    r.first_point = num_points();
    r.segments = n;
    r.segment_length = p.length / n;
    r.bending_stiffness = p.rigidity / (r.segment_length * r.segment_length * r.segment_length);
    r.drag = fiber_drag(p.length, p.radius, medium_.viscosity);
    r.direction.assign(static_cast<std::size_t>(Dim * n), 0.0);
    r.tri_inverse.assign(static_cast<std::size_t>(n), 0.0);
    r.tri_lower.assign(static_cast<std::size_t>(n), 0.0);
    r.multipliers.assign(static_cast<std::size_t>(n), 0.0);
    append_points(points, /*confined=*/true);
    fibers_.push_back(std::move(r));
    bodies_.push_back({BodyRef::Kind::fiber, fibers_.size() - 1, fibers_.back().first_point, points.size()});
    restore_fiber(fibers_.back(), 0);
    return fibers_.size() - 1;
  }
  /// Adds a rigid solid of the given points; points with radius > 0 carry drag and are
  /// confined, points of radius 0 are massless anchors. Returns its index.
  std::size_t add_solid(const std::vector<Vec<Dim>>& points, const std::vector<double>& radii) {
    if (points.empty() || points.size() != radii.size())
      throw_parameter("solid points / radii", std::to_string(points.size()) + "/" + std::to_string(radii.size()),
                      "as many radii as points, at least one");
    double total = 0;
    for (double r : radii) {
      require_non_negative("solid point radius (µm)", r);
      total += r;
    }
    if (!(total > 0)) throw_parameter("sum of solid point radii (µm)", total, "> 0 (a solid needs drag)");
    for (const auto& q : points) check_point("solid point", q);
    detail::SolidRecord<Dim> s;
    s.first_point = num_points();
    s.radius = radii;
    s.drag_translation = 6 * units::pi * medium_.viscosity * total;
    const std::size_t first = num_points();
    for (std::size_t i = 0; i < points.size(); ++i) append_points({points[i]}, radii[i] > 0);
    // Where the centroid is the drag centre to rounding (equal radii; massless anchors summing to
    // zero about the centre, as Tammes anchors of valency 2–6 do), pivoting on it, summed
    // unweighted, keeps the trajectories such solids have always had, bit for bit. Any other
    // solid pivots on its drag centre.
    s.centroid_pivot = (centroid(s) - drag_centre(s)).isZero(centre_arm);
    const Vec<Dim> pivot = s.centroid_pivot ? centroid(s) : drag_centre(s);
    for (const auto& q : points) s.shape.push_back(q - pivot);
    solids_.push_back(std::move(s));
    bodies_.push_back({BodyRef::Kind::solid, solids_.size() - 1, first, points.size()});
    solids_.back().first_arm = arms_.size();
    arms_.resize(arms_.size() + points.size());
    grams_.emplace_back();
    prepare_solid(solids_.size() - 1);
    return solids_.size() - 1;
  }

  // ---- access -------------------------------------------------------------------------------
  std::size_t num_points() const { return confined_.size(); }
  std::size_t num_fibers() const { return fibers_.size(); }
  std::size_t num_solids() const { return solids_.size(); }
  const std::vector<BodyRef>& bodies() const { return bodies_; }
  Fiber<Dim> fiber(std::size_t i) const { return Fiber<Dim>(fibers_.at(i), x_.data()); }
  Solid<Dim> solid(std::size_t i) const { return Solid<Dim>(solids_.at(i), x_.data()); }
  /// All coordinates, point after point.
  const Coordinates& positions() const { return x_; }
  /// Mutable coordinates: whoever moves points must call restore_constraints() afterwards.
  Coordinates& positions() { return x_; }
  ConstPointMap<Dim> point(std::size_t i) const { return ConstPointMap<Dim>(x_.data() + Dim * i); }
  /// Whether confinement acts on point i (fiber vertices, solid points with a radius).
  bool confined(std::size_t i) const { return confined_[i] != 0; }
  /// The body that owns point i.
  const BodyRef& body_of(std::size_t point) const { return bodies_[point_body_[point]]; }
  std::size_t body_index_of(std::size_t point) const { return point_body_[point]; }
  /// "fiber 3" or "solid 12": names the owner of a point in error messages.
  std::string describe_point(std::size_t point) const {
    const BodyRef& b = body_of(point);
    return std::string(b.kind == BodyRef::Kind::fiber ? "fiber " : "solid ") + std::to_string(b.index) +
           " (point " + std::to_string(point - b.first_point) + ")";
  }

  // ---- mechanics ----------------------------------------------------------------------------
  /// Refreshes the per-step caches at the current positions (segment directions, JJᵀ factors,
  /// solid centres and rotational drag). Called once per step before any projection.
  void prepare() {
    for_each(fibers_.size(), [&](std::size_t i) { prepare_fiber(fibers_[i]); });
    for_each(solids_.size(), [&](std::size_t i) { prepare_solid(i); });
  }
  /// v = μ P f for every body (v may not alias f).
  void apply_mobility(const Coordinates& f, Coordinates& v) const {
    for_each(bodies_.size(), [&](std::size_t b) {
      const std::size_t first = Dim * bodies_[b].first_point;
      apply_body_mobility(b, f.data() + first, v.data() + first);
    });
  }
  /// out = v + a μ P f in one pass (v may alias out, f may not): the implicit operator's update.
  void apply_mobility_update(const Coordinates& f, const Coordinates& v, double a, Coordinates& out) const {
    for_each(bodies_.size(), [&](std::size_t b) {
      const std::size_t first = Dim * bodies_[b].first_point;
      apply_body_mobility(b, f.data() + first, out.data() + first, detail::UpdateStore{v.data() + first, a});
    });
  }
  /// v = μ P f for one body; f and v point at the body's first coordinate (Store: how v is
  /// written, see detail::UpdateStore).
  template <class Store = detail::AssignStore>
  void apply_body_mobility(std::size_t body, const double* f, double* v, Store store = {}) const {
    const BodyRef& b = bodies_[body];
    if (b.kind == BodyRef::Kind::fiber) project_fiber(fibers_[b.index], f, v, store);
    else move_solid(solids_[b.index], f, v, store);
  }
  /// A solid's rigid coordinates: translation then rotation (Dim + 1 in 2D, 6 in 3D).
  static constexpr int rotations = rotation_dofs<Dim>;
  static constexpr int rigid_dofs = rigid_body_dofs<Dim>;
  using RigidVector = Eigen::Matrix<double, rigid_dofs, 1>;
  using RigidJacobian = Eigen::Matrix<double, Dim, rigid_dofs>;
  /// Point i of a solid less its centre, at the last prepare(): the arm of its rigid motions.
  const Vec<Dim>& solid_arm(std::size_t solid, std::size_t i) const { return arms_[solids_[solid].first_arm + i]; }
  /// Arms shorter than this on every axis (µm) are rounding, a point at its solid's centre (a
  /// multilinker's sphere: ~10⁻¹⁸ µm): the solids' factor and blocks take them as zero.
  static constexpr double centre_arm = 1e-12;
  /// All of a solid's arms (solid_arm of each of its points), in point order.
  std::span<const Vec<Dim>> solid_arms(std::size_t solid) const {
    return {arms_.data() + solids_[solid].first_arm, solids_[solid].num_points()};
  }
  /// ω × r: the rotation ω's motion at arm r.
  static Vec<Dim> cross(const Eigen::Matrix<double, rotations, 1>& w, const Vec<Dim>& r) {
    if constexpr (Dim == 3) return w.cross(r);
    else return Vec<Dim>(-w[0] * r[1], w[0] * r[0]);
  }
  /// r × f: the torque of force f at arm r.
  static Eigen::Matrix<double, rotations, 1> moment(const Vec<Dim>& r, const Vec<Dim>& f) {
    if constexpr (Dim == 3) return r.cross(f);
    else return Eigen::Matrix<double, 1, 1>(r[0] * f[1] - r[1] * f[0]);
  }
  using ArmJacobian = Eigen::Matrix<double, Dim, rotations>;
  /// The rotation part A of a point's rigid Jacobian [I  A] at arm r (ω × r = A ω): [r]×ᵀ in 3D,
  /// the column (−r_y, r_x) in 2D.
  static ArmJacobian arm_jacobian(const Vec<Dim>& r) {
    ArmJacobian a;
    if constexpr (Dim == 3) a << 0, r[2], -r[1], -r[2], 0, r[0], r[1], -r[0], 0;
    else a << -r[1], r[0];
    return a;
  }
  /// Jᵢ = ∂vᵢ/∂(v, ω) of point i of a solid at this step's arms: vᵢ = v + ω × (xᵢ − c).
  RigidJacobian solid_jacobian(std::size_t solid, std::size_t i) const {
    RigidJacobian j;
    j.template leftCols<Dim>().setIdentity();
    j.template rightCols<rotations>() = arm_jacobian(solid_arm(solid, i));
    return j;
  }
  using RigidSquare = Eigen::Matrix<double, rigid_dofs, rigid_dofs>;
  /// Solves (JᵀJ) y = q for one solid at this step's arms (object/solid_gram.hpp).
  using GramSolver = SolidGram<Dim>;
  /// A solid's GramSolver at the last prepare(): the preimage and both solid preconditioners use
  /// it, so it is built once per step, not once per use.
  const GramSolver& gram(std::size_t solid) const { return grams_[solid]; }
  /// A force f whose mobility is v (μPf = v) for a v the bodies can take: a fiber motion along
  /// its constraints, a solid's rigid motion. f = M⁺v: P v/μ on a fiber, J (JᵀJ)⁺ Ξ (JᵀJ)⁺ Jᵀ v
  /// on a solid. The conjugate-gradient solve starts from it.
  void apply_mobility_preimage(const Coordinates& v, Coordinates& f) const {
    f.resize(v.size());
    for_each(bodies_.size(), [&](std::size_t body) {
      const BodyRef& b = bodies_[body];
      const std::size_t first = Dim * b.first_point;
      if (b.kind == BodyRef::Kind::fiber) {
        const auto& fiber = fibers_[b.index];
        const double mu = static_cast<double>(fiber.segments + 1) / fiber.drag;
        project_fiber(fiber, v.data() + first, f.data() + first);
        f.segment(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(Dim * b.num_points)) /= mu * mu;
      } else {
        const auto& s = solids_[b.index];
        const GramSolver& gram = grams_[b.index];
        RigidVector w = gram.solve(load(s, v.data() + first));
        w.array() *= solid_drag(b.index).array();
        rigid_motion(s, gram.solve(w), f.data() + first);
      }
    });
  }
  /// Jᵀ f over a solid's points (f points at its first coordinate): force and torque about c.
  RigidVector solid_load(std::size_t solid, const double* f) const { return load(solids_[solid], f); }
  /// Ξ's diagonal in a solid's rigid coordinates: its translational drag, then its rotational.
  RigidVector solid_drag(std::size_t solid) const {
    RigidVector drag;
    drag.template head<Dim>().setConstant(solids_[solid].drag_translation);
    drag.template tail<rotations>().setConstant(solids_[solid].drag_rotation);
    return drag;
  }
  /// v = J w over a solid's points (v points at its first coordinate).
  void solid_motion(std::size_t solid, const RigidVector& w, double* v) const { rigid_motion(solids_[solid], w, v); }
  /// Smallest per-step Brownian displacement √(2 kT μ dt) over all bodies: the scale of the
  /// solver's tolerance (docs/numerics.md).
  double min_brownian_displacement(double dt) const {
    double mobility = 0;
    bool any = false;
    auto take = [&](double m) { mobility = any ? std::min(mobility, m) : m; any = true; };
    for (const auto& f : fibers_) take((f.segments + 1) / f.drag);
    for (const auto& s : solids_) take(1 / s.drag_translation);
    return any ? std::sqrt(2 * medium_.kT * mobility * dt) : 0.0;
  }
  /// Adds the Brownian displacement of one step to dx (fluctuation–dissipation,
  /// docs/numerics.md): for a fiber μP of a Gaussian force √(2kTξᵥ/dt) per coordinate, times dt;
  /// for a solid a random rigid motion with ⟨dv²⟩ = 2kT dt/ξₜ per axis and ⟨dθ²⟩ = 2kT dt/ξᵣ per
  /// rotation axis.
  void add_brownian_displacement(double dt, std::uint64_t seed, std::uint64_t step, Coordinates& dx) const {
    for_each_chunk(bodies_.size(), [&](std::size_t begin, std::size_t end) {
      std::vector<double> force, motion;  // a chunk's scratch
      for (std::size_t b = begin; b < end; ++b) add_brownian_displacement(b, dt, seed, step, force, motion, dx);
    });
  }
  /// Restores exact segment lengths (Newton iterations along the segments) and exact solid
  /// shapes (best-fit rotation about the drag centre). Throws acto::error naming the body if it
  /// cannot.
  /// With `hold` (one weight per point, pN·s/µm, finite and ≥ 0: θτ × the stiffness of the
  /// springs anchored there), each solid turns instead by exactly the step's |ω|, translated so
  /// that its points keep, on average weighted by drag + hold, where the step put them
  /// (integrate/solid_motion.hpp, SolidMotion::held). The step's ω is read against the solids'
  /// arms of the last prepare(): a held restoration belongs once to each step, between its
  /// prepare() and the next (a second one would read the turn it made as a smaller ω, and turn
  /// again).
  void restore_constraints(std::uint64_t step, std::span<const double> hold = {}) {
    if (!hold.empty() && hold.size() != num_points())
      throw_parameter("solid hold weights", hold.size(), "one per point (" + std::to_string(num_points()) + ")");
    for (std::size_t i = 0; i < hold.size(); ++i)
      if (!(hold[i] >= 0) || !std::isfinite(hold[i]))
        throw_parameter("solid hold weight of " + describe_point(i) + " (pN·s/µm)", hold[i], "finite and >= 0");
    for_each(fibers_.size(), [&](std::size_t i) { restore_fiber(fibers_[i], step); });
    for_each_chunk(solids_.size(), [&](std::size_t begin, std::size_t end) {
      std::vector<Vec<Dim>> now;  // a chunk's scratch
      std::vector<double> moved;
      for (std::size_t i = begin; i < end; ++i) {
        if (!hold.empty()) turn_held_solid(i, hold, moved);
        restore_solid(solids_[i], now);  // after a held turn: rounding only
      }
    });
  }
  /// Largest relative segment length error |ℓᵢ − ℓ| / ℓ over all fibers.
  double max_segment_error() const {
    double worst = 0;
    for (const auto& f : fibers_)
      for (int i = 0; i < f.segments; ++i) {
        const double len = (point(f.first_point + i + 1) - point(f.first_point + i)).norm();
        worst = std::max(worst, std::abs(len - f.segment_length) / f.segment_length);
      }
    return worst;
  }
  /// Largest deviation of a solid's pairwise distances from its reference shape (µm).
  double max_shape_error() const {
    double worst = 0;
    for (const auto& s : solids_)
      for (std::size_t i = 0; i < s.num_points(); ++i)
        for (std::size_t j = i + 1; j < s.num_points(); ++j) {
          const double now = (point(s.first_point + i) - point(s.first_point + j)).norm();
          worst = std::max(worst, std::abs(now - (s.shape[i] - s.shape[j]).norm()));
        }
    return worst;
  }

 private:
  // fn(i) for i in [0, count), on the threads of the enclosing with_threads (core/parallel.hpp):
  // each i touches only its own body's entries, so the values never depend on the threads.
  static constexpr std::size_t bodies_per_task = 32;
  template <class Fn>
  static void for_each(std::size_t count, Fn&& fn) {
    parallel_chunks(count, bodies_per_task, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) fn(i);
    });
  }
  template <class Fn>
  static void for_each_chunk(std::size_t count, Fn&& fn) {
    parallel_chunks(count, bodies_per_task, fn);
  }
  // One body's Brownian displacement into dx, from its own stream (force, motion: scratch).
  void add_brownian_displacement(std::size_t b, double dt, std::uint64_t seed, std::uint64_t step, std::vector<double>& force,
                                 std::vector<double>& motion, Coordinates& dx) const {
    const BodyRef& body = bodies_[b];
    RandomStream random(seed, step, channel::noise, static_cast<std::uint32_t>(b));
    const std::size_t n = Dim * body.num_points;
    if (body.kind == BodyRef::Kind::fiber) {
      const auto& f = fibers_[body.index];
      const double sigma = std::sqrt(2 * medium_.kT * (f.drag / static_cast<double>(body.num_points)) / dt);
      force.resize(n);
      motion.resize(n);
      for (auto& value : force) value = sigma * random.gaussian();
      project_fiber(f, force.data(), motion.data());
      for (std::size_t k = 0; k < n; ++k) dx[Dim * body.first_point + k] += dt * motion[k];
      return;
    }
    const auto& s = solids_[body.index];
    Vec<Dim> dv;
    for (int d = 0; d < Dim; ++d) dv[d] = std::sqrt(2 * medium_.kT * dt / s.drag_translation) * random.gaussian();
    const double sr = std::sqrt(2 * medium_.kT * dt / s.drag_rotation);
    Eigen::Matrix<double, rotations, 1> dtheta;
    for (int d = 0; d < dtheta.size(); ++d) dtheta[d] = sr * random.gaussian();
    for (std::size_t i = 0; i < body.num_points; ++i) {
      const Vec<Dim> r = point(body.first_point + i) - s.centre;
      dx.template segment<Dim>(Dim * (body.first_point + i)) += dv + cross(dtheta, r);
    }
  }
  static void check_point(const char* what, const Vec<Dim>& q) {
    if (!q.allFinite()) throw error(std::string(what) + " is not finite");
  }
  void append_points(const std::vector<Vec<Dim>>& points, bool confined) {
    const auto old = x_.size();
    x_.conservativeResize(old + Dim * static_cast<Eigen::Index>(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i) x_.template segment<Dim>(old + Dim * static_cast<Eigen::Index>(i)) = points[i];
    confined_.insert(confined_.end(), points.size(), confined ? 1 : 0);
    point_body_.insert(point_body_.end(), points.size(), bodies_.size());
  }

  void prepare_fiber(detail::FiberRecord& f) const {
    const int n = f.segments;
    for (int i = 0; i < n; ++i) {
      const Vec<Dim> d = point(f.first_point + i + 1) - point(f.first_point + i);
      Eigen::Map<Vec<Dim>>(f.direction.data() + Dim * i) = d / d.norm();
    }
    factor_tridiagonal(f);
  }
  // LDLᵀ of JJᵀ: diagonal 2, off-diagonal −tᵢ·tᵢ₊₁ (always positive definite: pivots ≥ 1).
  static void factor_tridiagonal(detail::FiberRecord& f) {
    const int n = f.segments;
    double pivot = 2;
    f.tri_inverse[0] = 0.5;
    for (int i = 0; i + 1 < n; ++i) {
      const double b = -Eigen::Map<const Vec<Dim>>(f.direction.data() + Dim * i)
                            .dot(Eigen::Map<const Vec<Dim>>(f.direction.data() + Dim * (i + 1)));
      f.tri_lower[i] = b * f.tri_inverse[i];  // b / pivot, without a division of its own
      pivot = 2 - f.tri_lower[i] * b;
      f.tri_inverse[i + 1] = 1 / pivot;
    }
  }
  // Solves (JJᵀ) λ = r in place (r given in lambda).
  static void solve_tridiagonal(const detail::FiberRecord& f, double* lambda) {
    const int n = f.segments;
    for (int i = 1; i < n; ++i) lambda[i] -= f.tri_lower[i - 1] * lambda[i - 1];
    lambda[n - 1] *= f.tri_inverse[n - 1];
    for (int i = n - 2; i >= 0; --i) lambda[i] = lambda[i] * f.tri_inverse[i] - f.tri_lower[i] * lambda[i + 1];
  }
  // v = μ (f − Jᵀ (JJᵀ)⁻¹ J f), μ = points / ξ. The hottest loop of a step: the tension
  // right-hand side and the forward elimination share one pass, and v is written once.
  template <class Store = detail::AssignStore>
  void project_fiber(const detail::FiberRecord& f, const double* force, double* v, Store store = {}) const {
    const int n = f.segments;
    const double* t = f.direction.data();
    double* lambda = const_cast<double*>(f.multipliers.data());  // scratch, not logical state
    double previous = 0;
    for (int i = 0; i < n; ++i) {
      double s = 0;
      for (int d = 0; d < Dim; ++d) s += t[Dim * i + d] * (force[Dim * (i + 1) + d] - force[Dim * i + d]);
      if (i > 0) s -= f.tri_lower[i - 1] * previous;
      lambda[i] = previous = s;
    }
    const double mu = (n + 1) / f.drag;
    double next = lambda[n - 1] * f.tri_inverse[n - 1];
    lambda[n - 1] = mu * next;
    for (int i = n - 2; i >= 0; --i) {
      next = lambda[i] * f.tri_inverse[i] - f.tri_lower[i] * next;
      lambda[i] = mu * next;
    }
    // −(Jᵀλ): segment i adds λᵢtᵢ to its first point and takes it from its second.
    for (int d = 0; d < Dim; ++d) store(v, d, mu * force[d] + lambda[0] * t[d]);
    for (int j = 1; j < n; ++j)
      for (int d = 0; d < Dim; ++d)
        store(v, Dim * j + d, mu * force[Dim * j + d] + lambda[j] * t[Dim * j + d] - lambda[j - 1] * t[Dim * (j - 1) + d]);
    for (int d = 0; d < Dim; ++d) store(v, Dim * n + d, mu * force[Dim * n + d] - lambda[n - 1] * t[Dim * (n - 1) + d]);
  }
  void restore_fiber(detail::FiberRecord& f, std::uint64_t step) {
    const int n = f.segments;
    const double tolerance = 1e-13 * f.segment_length;
    for (int iteration = 0; iteration < 30; ++iteration) {
      double worst = 0;
      for (int i = 0; i < n; ++i) {
        const Vec<Dim> d = point(f.first_point + i + 1) - point(f.first_point + i);
        const double len = d.norm();
        if (!(len > 0) || !std::isfinite(len))
          throw error("step " + std::to_string(step) + ": fiber segment of zero or non-finite length at " +
                      describe_point(f.first_point + i));
        Eigen::Map<Vec<Dim>>(f.direction.data() + Dim * i) = d * (1 / len);  // one division, not Dim
        f.multipliers[i] = len - f.segment_length;
        worst = std::max(worst, std::abs(len - f.segment_length));
      }
      if (worst <= tolerance) return;
      factor_tridiagonal(f);
      solve_tridiagonal(f, f.multipliers.data());
      for (int j = 0; j <= n; ++j) {
        Vec<Dim> shift = Vec<Dim>::Zero();
        // x ← x − Jᵀλ with (JJᵀ)λ = g: J δx = −g to first order.
        if (j > 0) shift -= f.multipliers[j - 1] * Eigen::Map<const Vec<Dim>>(f.direction.data() + Dim * (j - 1));
        if (j < n) shift += f.multipliers[j] * Eigen::Map<const Vec<Dim>>(f.direction.data() + Dim * j);
        x_.template segment<Dim>(Dim * (f.first_point + j)) += shift;
      }
    }
    if (max_fiber_error(f) > 1e-10)
      throw error("step " + std::to_string(step) + ": segment lengths of " + describe_point(f.first_point) +
                  " could not be restored (relative error " + detail::to_text(max_fiber_error(f)) + ")");
  }
  double max_fiber_error(const detail::FiberRecord& f) const {
    double worst = 0;
    for (int i = 0; i < f.segments; ++i)
      worst = std::max(worst, std::abs((point(f.first_point + i + 1) - point(f.first_point + i)).norm() - f.segment_length) / f.segment_length);
    return worst;
  }

  // Σ Rᵢ xᵢ / Σ Rᵢ: the point about which a solid's translation and rotation decouple (the
  // force of a rotation ω about it, Σ 6πηRᵢ ω × (xᵢ − c), vanishes), Solid::centre().
  Vec<Dim> drag_centre(const detail::SolidRecord<Dim>& s) const {
    Vec<Dim> c = Vec<Dim>::Zero();
    double w = 0;
    for (std::size_t i = 0; i < s.num_points(); ++i) {
      c += s.radius[i] * point(s.first_point + i);
      w += s.radius[i];
    }
    return c / w;
  }
  Vec<Dim> centroid(const detail::SolidRecord<Dim>& s) const {
    Vec<Dim> g = Vec<Dim>::Zero();
    for (std::size_t i = 0; i < s.num_points(); ++i) g += point(s.first_point + i);
    return g / static_cast<double>(s.num_points());
  }
  void prepare_solid(std::size_t index) {
    detail::SolidRecord<Dim>& s = solids_[index];
    s.centre = drag_centre(s);
    Vec<Dim>* arm = arms_.data() + s.first_arm;
    for (std::size_t i = 0; i < s.num_points(); ++i) arm[i] = point(s.first_point + i) - s.centre;
    // Rotational drag about c: each bead's own rotation plus its translation around c.
    double rot = 0;
    for (std::size_t i = 0; i < s.num_points(); ++i) {
      const double r = s.radius[i];
      rot += 8 * units::pi * medium_.viscosity * r * r * r + 6 * units::pi * medium_.viscosity * r * arm[i].squaredNorm();
    }
    s.drag_rotation = rot;
    grams_[index] = GramSolver(solid_arms(index));
  }
  // Rigid motion from the total force and torque: v = F/ξₜ, ω = T/ξᵣ, vᵢ = v + ω × (xᵢ − c).
  template <class Store = detail::AssignStore>
  void move_solid(const detail::SolidRecord<Dim>& s, const double* force, double* v, Store store = {}) const {
    RigidVector w = load(s, force);
    w.template head<Dim>() /= s.drag_translation;
    w.template tail<rotations>() /= s.drag_rotation;
    rigid_motion(s, w, v, store);
  }
  // Jᵀf = (Σ fᵢ, Σ (xᵢ − c) × fᵢ): the total force and torque about c.
  RigidVector load(const detail::SolidRecord<Dim>& s, const double* force) const {
    Vec<Dim> total = Vec<Dim>::Zero();
    Eigen::Matrix<double, rotations, 1> torque = decltype(torque)::Zero();
    const Vec<Dim>* arm = arms_.data() + s.first_arm;
    for (std::size_t i = 0; i < s.num_points(); ++i) {
      const Eigen::Map<const Vec<Dim>> fi(force + Dim * i);
      const Vec<Dim>& r = arm[i];
      total += fi;
      torque += moment(r, fi);
    }
    RigidVector w;
    w << total, torque;
    return w;
  }
  // vᵢ = J w = w_t + w_r × (xᵢ − c).
  template <class Store = detail::AssignStore>
  void rigid_motion(const detail::SolidRecord<Dim>& s, const RigidVector& w, double* v, Store store = {}) const {
    const Vec<Dim> vt = w.template head<Dim>();
    const Eigen::Matrix<double, rotations, 1> omega = w.template tail<rotations>();
    const Vec<Dim>* arm = arms_.data() + s.first_arm;
    for (std::size_t i = 0; i < s.num_points(); ++i) {
      const Vec<Dim> vi = vt + cross(omega, arm[i]);
      for (int d = 0; d < Dim; ++d) store(v, static_cast<std::ptrdiff_t>(Dim * i + d), vi[d]);
    }
  }
  // A step moves point i by v + ω × (xᵢ − c), linear in the arms about the drag centre c (mobility
  // and noise alike), so Σ Rᵢ xᵢ / Σ Rᵢ moves by exactly v (Σ Rᵢ (xᵢ − c) = 0): holding that
  // point and fitting the rotation about it keeps the step's translation v, of mobility
  // 1/(6πηΣR), and its rotation (to first order, as any fit point would). Refitting about the
  // centroid g ≠ c moved c by (I + [ω]× − R)(g − c) ≈ −½[ω]×²(g − c) besides: on average
  // 2 D_r dt (g − c) a step in 3D, a drift whatever dt.
  void restore_solid(detail::SolidRecord<Dim>& s, std::vector<Vec<Dim>>& now) {
    now.resize(s.num_points());
    const Vec<Dim> pivot = s.centroid_pivot ? centroid(s) : drag_centre(s);
    for (std::size_t i = 0; i < s.num_points(); ++i) now[i] = point(s.first_point + i) - pivot;
    const auto rotation = detail::best_rotation<Dim>(s.shape, now);
    for (std::size_t i = 0; i < s.num_points(); ++i)
      x_.template segment<Dim>(Dim * (s.first_point + i)) = pivot + rotation * s.shape[i];
  }

  // SolidMotion::held for solid `index`, its points moved by the step's d = v + ω × a from the
  // arms a of the last prepare(): (v, ω) recovered by JᵀJ, the points put at c + t + R(ω) a,
  // R(ω) the exact turn (Rodrigues), t the drag + hold weighted mean of d + a − R(ω) a.
  void turn_held_solid(std::size_t index, std::span<const double> hold, std::vector<double>& d) {
    const detail::SolidRecord<Dim>& s = solids_[index];
    const Vec<Dim>* arm = arms_.data() + s.first_arm;
    const std::size_t n = s.num_points();
    d.resize(Dim * n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec<Dim> di = point(s.first_point + i) - s.centre - arm[i];
      for (int k = 0; k < Dim; ++k) d[Dim * i + k] = di[k];
    }
    const RigidVector w = grams_[index].solve(load(s, d.data()));
    const Eigen::Matrix<double, Dim, Dim> turn = exact_turn(w.template tail<rotations>());
    Vec<Dim> t = Vec<Dim>::Zero();
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double weight = 6 * units::pi * medium_.viscosity * s.radius[i] + hold[s.first_point + i];
      t += weight * (Eigen::Map<const Vec<Dim>>(d.data() + Dim * i) + arm[i] - turn * arm[i]);
      total += weight;
    }
    if (!(total > 0)) return;  // no drag, nothing held: the best fit alone
    t /= total;
    for (std::size_t i = 0; i < n; ++i) x_.template segment<Dim>(Dim * (s.first_point + i)) = s.centre + t + turn * arm[i];
  }
  // The rotation by |ω| about ω (3D, Rodrigues' formula) or by ω (2D).
  static Eigen::Matrix<double, Dim, Dim> exact_turn(const Eigen::Matrix<double, rotations, 1>& omega) {
    if constexpr (Dim == 2) {
      return Eigen::Rotation2Dd(omega[0]).toRotationMatrix();
    } else {
      const double angle = omega.norm();
      if (!(angle > 0)) return Eigen::Matrix3d::Identity();
      return Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
    }
  }

  Medium medium_;
  Coordinates x_;
  std::vector<std::uint8_t> confined_;
  std::vector<std::size_t> point_body_;
  std::vector<BodyRef> bodies_;
  std::vector<detail::FiberRecord> fibers_;
  std::vector<detail::SolidRecord<Dim>> solids_;
  // Each solid's points less its centre at the last prepare(), solid after solid (SolidRecord::
  // first_arm): flat, so that the solids' loads and motions read them in order.
  std::vector<Vec<Dim>> arms_;
  std::vector<GramSolver> grams_;  // one per solid, at arms_
};

}  // namespace acto
