#pragma once
// Steric: piecewise-linear excluded volume (docs/model.md; the seed paper's SI Eq. 2). Two
// elements at closest distance d with contact distance d0 = Rᵢ + Rⱼ interact through a spring of
// rest length d0: stiffness k_push for d < d0, k_pull for d0 ≤ d < d0 + range, nothing beyond:
//     f = k (d0 − d) n on the first element (n from the second to the first), E = ½ k (d − d0)².
// Elements: spheres (every solid point with a radius: the multilinker centres, the paper's only
// steric objects) and, as an option, fiber segments of radius `fiber_radius`, by closest
// approach (sphere–segment, segment–segment: covers vertex–segment). The closest points are held
// fixed in the linearisation; at a minimiser the envelope theorem makes f = −∇E exact anyway.
// A point where two consecutive segments meet is owned by the one that starts there, so a
// contact at a shared vertex is counted once.
// Degenerate geometry (coincident centres, crossing or coincident segments: n undefined) takes
// a deterministic direction (perpendicular to both segments, or to the first, or x̂), so the
// force is finite: k_push·d0.
// Linearisation: ∂f/∂δ = −k [n nᵀ + max(0, 1 − d0/d)(I − n nᵀ)]; the transverse term, which
// would destabilise the implicit step when compressed, is dropped there (as for link springs).
// Candidates come from a hashed cell list (core/cell_list.hpp) rebuilt each step in O(n); its
// pair order is the order the contacts' forces are summed in.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "acto/core/cell_list.hpp"
#include "acto/core/error.hpp"
#include "acto/core/parallel.hpp"
#include "acto/core/vector.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/fiber_couplings.hpp"
#include "acto/model/solid_couplings.hpp"
#include "acto/model/step_context.hpp"
#include "acto/model/thermal_force.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// What a user sets for steric repulsion.
struct StericParameters {
  double push_stiffness = 500;   ///< k₊ (pN/µm), when closer than contact
  double pull_stiffness = 100;   ///< k₋ (pN/µm), within `range` beyond contact
  double range = 0;              ///< attraction range beyond contact (µm); 0 = repulsion only
  bool spheres = true;           ///< solid points with a radius are steric spheres
  bool fibers = false;           ///< fiber segments are steric (the paper: phantom filaments)
  double fiber_radius = 0.0125;  ///< steric radius of a fiber segment (µm)

  void validate() const {
    require_positive("steric push_stiffness (pN/µm)", push_stiffness);
    require_non_negative("steric pull_stiffness (pN/µm)", pull_stiffness);
    require_non_negative("steric range (µm)", range);
    require_positive("steric fiber_radius (µm)", fiber_radius);
  }
};

/// One steric contact, linearised: δ = Σ c_m x_m over up to four points (c = 0: unused).
template <int Dim>
struct StericContact {
  std::array<std::size_t, 4> point{};
  std::array<double, 4> c{};
  Vec<Dim> force = Vec<Dim>::Zero();                          ///< on the first element (pN)
  Vec<Dim> direction = Vec<Dim>::Zero();                      ///< n, kept for degenerate geometry
  double contact = 0;                                         ///< d0 (µm)
  double stiffness = 0;                                       ///< k₊ or k₋ (pN/µm)
  Eigen::Matrix<double, Dim, Dim> jacobian = Eigen::Matrix<double, Dim, Dim>::Zero();  ///< ∂force/∂δ
  double energy = 0;
};

class Steric {
 public:
  static constexpr std::string_view name = "Steric";

  Steric() : Steric(StericParameters{}) {}
  explicit Steric(StericParameters parameters) : p_(parameters) { p_.validate(); }
  const StericParameters& parameters() const { return p_; }

  template <int Dim>
  void prepare(Objects<Dim>& objects, const StepContext<Dim>&) {
    find_contacts(objects, own_contacts<Dim>());
  }
  /// Forces of the contacts found by prepare(), at the current positions with the closest-point
  /// fractions held (exact at the prepared positions, consistent with the stiffness nearby).
  template <int Dim>
  void add_force(const Objects<Dim>& objects, Coordinates& f) const {
    for (const auto& k : contacts<Dim>()) {
      Vec<Dim> delta = Vec<Dim>::Zero();
      for (std::size_t m = 0; m < 4; ++m)
        if (k.c[m] != 0) delta += k.c[m] * Vec<Dim>(objects.point(k.point[m]));
      const double d = delta.norm();
      const Vec<Dim> force = k.stiffness * (k.contact - d) * (d > 1e-9 * k.contact ? Vec<Dim>(delta / d) : k.direction);
      for (std::size_t m = 0; m < 4; ++m)
        if (k.c[m] != 0) f.template segment<Dim>(static_cast<Eigen::Index>(Dim * k.point[m])) += k.c[m] * force;
    }
  }
  template <int Dim>
  void add_stiffness(const Objects<Dim>&, const Coordinates& v, Coordinates& out) const {
    for (const auto& k : contacts<Dim>()) {
      Vec<Dim> dv = Vec<Dim>::Zero();
      for (std::size_t m = 0; m < 4; ++m)
        if (k.c[m] != 0) dv += k.c[m] * v.template segment<Dim>(static_cast<Eigen::Index>(Dim * k.point[m]));
      const Vec<Dim> df = k.jacobian * dv;
      for (std::size_t m = 0; m < 4; ++m)
        if (k.c[m] != 0) out.template segment<Dim>(static_cast<Eigen::Index>(Dim * k.point[m])) += k.c[m] * df;
    }
  }
  /// g += each contact's random force of covariance kT(−K) = kT c cᵀ ⊗ (−J): c_m √kT (−J)^½ η,
  /// the compensated noise's (integrate/noise_scheme.hpp), one stream per contact in its order.
  template <int Dim>
  void add_thermal_force(const Objects<Dim>& objects, const StepContext<Dim>& context, Coordinates& g) const {
    const double kT = objects.medium().kT;
    const auto& found = contacts<Dim>();
    for (std::size_t i = 0; i < found.size(); ++i) {
      const auto& k = found[i];
      RandomStream random = context.thermal_random(static_cast<std::uint32_t>(i));
      const Vec<Dim> force = stiffness_root<Dim>(Eigen::Matrix<double, Dim, Dim>(-kT * k.jacobian)) * gaussian_vector<Dim>(random);
      for (std::size_t m = 0; m < 4; ++m)
        if (k.c[m] != 0) g.template segment<Dim>(static_cast<Eigen::Index>(Dim * k.point[m])) += k.c[m] * force;
    }
  }
  /// The fibers' part of K v for v zero on the fibers: nothing between spheres alone (the
  /// paper's phantom filaments); with steric fibers, the whole product (a superset).
  template <int Dim>
  void add_stiffness_on_fibers(const Objects<Dim>& objects, const Coordinates& v, Coordinates& out) const {
    if (p_.fibers) add_stiffness(objects, v, out);
  }
  template <int Dim>
  void add_preconditioner(const Objects<Dim>&, BlockStiffness<Dim>& blocks) const {
    for (const auto& k : contacts<Dim>())
      for (std::size_t m = 0; m < 4; ++m)
        for (std::size_t n = 0; n < 4; ++n)
          if (k.c[m] != 0 && k.c[n] != 0) blocks.add(k.point[m], k.point[n], (k.c[m] * k.c[n]) * k.jacobian);
  }
  /// Without steric fibers its contacts join spheres (solid points) alone.
  bool stiffness_on_solids_only() const { return !p_.fibers; }
  /// The contacts' terms between two different solids (SolidCouplings keeps only those).
  template <int Dim>
  void add_solid_couplings(const Objects<Dim>&, SolidCouplings<Dim>& couplings) const {
    for (const auto& k : contacts<Dim>())
      for (std::size_t m = 0; m < 4; ++m)
        for (std::size_t n = 0; n < 4; ++n)
          if (k.c[m] != 0 && k.c[n] != 0 && m != n) couplings.add(k.point[m], k.point[n], (k.c[m] * k.c[n]) * k.jacobian);
  }
  /// With steric fibers, the contacts' terms between two fibers, by the mean of the Jacobian's trace.
  template <int Dim>
  void add_fiber_couplings(const Objects<Dim>&, FiberCouplings<Dim>& couplings) const {
    if (!p_.fibers) return;
    for (const auto& k : contacts<Dim>())
      for (std::size_t m = 0; m < 4; ++m)
        for (std::size_t n = 0; n < 4; ++n)
          if (k.c[m] != 0 && k.c[n] != 0 && m != n) couplings.add(k.point[m], k.point[n], k.c[m] * k.c[n] * k.jacobian.trace() / Dim);
  }
  /// Energy at the current positions (contacts searched afresh).
  template <int Dim>
  double energy(const Objects<Dim>& objects) const {
    std::vector<StericContact<Dim>> found;
    Scratch<Dim> scratch;
    find_contacts(objects, found, scratch);
    double e = 0;
    for (const auto& k : found) e += k.energy;
    return e;
  }
  /// Contacts found at the last prepare().
  template <int Dim>
  const std::vector<StericContact<Dim>>& contacts() const {
    if constexpr (Dim == 2) return contacts2_;
    else return contacts3_;
  }
  /// The candidate pairs (element indices) from the grid, and by scanning every pair: the
  /// reference the grid is tested against. Elements: spheres first, then segments.
  template <int Dim>
  std::vector<std::pair<std::size_t, std::size_t>> candidate_pairs(const Objects<Dim>& objects, bool brute_force) const {
    Scratch<Dim> s;
    collect(objects, s);
    std::vector<std::pair<std::size_t, std::size_t>> out;
    auto keep = [&](std::size_t i, std::size_t j) {
      if (within_bound(s, i, j)) out.emplace_back(i, j);
    };
    if (brute_force) {
      for (std::size_t i = 0; i < s.centre.size(); ++i)
        for (std::size_t j = i + 1; j < s.centre.size(); ++j) keep(i, j);
    } else if (!s.centre.empty()) {
      CellList<Dim> grid;
      grid.rebuild(s.centre, s.cutoff);
      grid.for_each_pair(keep);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  // Steric elements of one step: a sphere (second point = first, c₂ = 0) or a segment.
  template <int Dim>
  struct Scratch {
    std::vector<Vec<Dim>> centre;
    std::vector<std::array<std::size_t, 2>> points;
    std::vector<double> radius, half_length;
    std::vector<std::size_t> body;
    std::vector<std::uint8_t> last_segment;  // owns its end vertex
    double cutoff = 0;  // largest centre distance at which two elements can touch
    CellList<Dim> grid;
    std::vector<std::vector<StericContact<Dim>>> found;  // by part of the search on threads
  };
  static constexpr std::size_t elements_per_search = 256;  // a part of the search on threads
  template <int Dim>
  std::vector<StericContact<Dim>>& own_contacts() {
    if constexpr (Dim == 2) return contacts2_;
    else return contacts3_;
  }
  template <int Dim>
  Scratch<Dim>& scratch() {
    if constexpr (Dim == 2) return scratch2_;
    else return scratch3_;
  }
  template <int Dim>
  void find_contacts(const Objects<Dim>& objects, std::vector<StericContact<Dim>>& out) {
    find_contacts(objects, out, scratch<Dim>());
  }
  template <int Dim>
  void find_contacts(const Objects<Dim>& objects, std::vector<StericContact<Dim>>& out, Scratch<Dim>& s) const {
    out.clear();
    collect(objects, s);
    if (s.centre.size() < 2) return;
    s.grid.rebuild(s.centre, s.cutoff);
    auto search = [&](std::size_t begin, std::size_t end, std::vector<StericContact<Dim>>& found) {
      s.grid.for_each_pair_in(begin, end, [&](std::size_t i, std::size_t j) {
        if (s.body[i] == s.body[j] || !within_bound(s, i, j)) return;
        evaluate(objects, s, i, j, found);
      });
    };
    const std::size_t n = s.grid.size(), parts = (n + elements_per_search - 1) / elements_per_search;
    if (current_threads() == 1 || parts < 2) {
      search(0, n, out);
      return;
    }
    // On threads: the grid's order in fixed parts, each part's contacts apart, joined in order:
    // the same contacts in the same order as one search.
    s.found.resize(parts);
    parallel_chunks(parts, 1, [&](std::size_t first, std::size_t last) {
      for (std::size_t part = first; part < last; ++part) {
        s.found[part].clear();
        search(part * elements_per_search, (part + 1) * elements_per_search, s.found[part]);
      }
    });
    for (std::size_t part = 0; part < parts; ++part) out.insert(out.end(), s.found[part].begin(), s.found[part].end());
  }
  template <int Dim>
  void collect(const Objects<Dim>& objects, Scratch<Dim>& s) const {
    s.centre.clear();
    s.points.clear();
    s.radius.clear();
    s.half_length.clear();
    s.body.clear();
    s.last_segment.clear();
    double reach = 0, radius = 0;
    if (p_.spheres)
      for (std::size_t b = 0; b < objects.bodies().size(); ++b) {
        const BodyRef& body = objects.bodies()[b];
        if (body.kind != BodyRef::Kind::solid) continue;
        const auto solid = objects.solid(body.index);
        for (std::size_t i = 0; i < solid.num_points(); ++i) {
          if (!(solid.radius(i) > 0)) continue;
          const std::size_t q = solid.first_point() + i;
          s.centre.push_back(objects.point(q));
          s.points.push_back({q, q});
          s.radius.push_back(solid.radius(i));
          s.half_length.push_back(0);
          s.body.push_back(b);
          s.last_segment.push_back(1);
          radius = std::max(radius, solid.radius(i));
        }
      }
    if (p_.fibers)
      for (std::size_t f = 0; f < objects.num_fibers(); ++f) {
        const auto fiber = objects.fiber(f);
        const std::size_t b = objects.body_index_of(fiber.first_point());
        for (int i = 0; i < fiber.num_segments(); ++i) {
          const std::size_t q = fiber.first_point() + static_cast<std::size_t>(i);
          s.centre.push_back(0.5 * (fiber.point(i) + fiber.point(i + 1)));
          s.points.push_back({q, q + 1});
          s.radius.push_back(p_.fiber_radius);
          s.half_length.push_back(0.5 * fiber.segment_length());
          s.body.push_back(b);
          s.last_segment.push_back(i + 1 == fiber.num_segments() ? 1 : 0);
          reach = std::max(reach, fiber.segment_length());
          radius = std::max(radius, p_.fiber_radius);
        }
      }
    // Two elements interact only if their centres are within h₁ + h₂ + R₁ + R₂ + range.
    s.cutoff = reach + 2 * radius + p_.range;
  }
  template <int Dim>
  bool within_bound(const Scratch<Dim>& s, std::size_t i, std::size_t j) const {
    const double bound = s.half_length[i] + s.half_length[j] + s.radius[i] + s.radius[j] + p_.range;
    return (s.centre[i] - s.centre[j]).squaredNorm() <= bound * bound;
  }

  // Closest points of segments [a0,a1], [b0,b1]: fractions (s, t), deterministic when parallel
  // (the middle of the overlap).
  template <int Dim>
  static std::pair<double, double> closest_segments(const Vec<Dim>& a0, const Vec<Dim>& a1, const Vec<Dim>& b0,
                                                    const Vec<Dim>& b1) {
    const Vec<Dim> d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), b = d1.dot(d2), c = d1.dot(r), f = d2.dot(r);
    const double denom = a * e - b * b;
    double s;
    if (denom > 1e-12 * a * e) {
      s = std::clamp((b * f - c * e) / denom, 0.0, 1.0);
    } else {
      const double u0 = -c / a, u1 = (b - c) / a;  // b0 and b1 projected on a's line
      const double lo = std::max(0.0, std::min(u0, u1)), hi = std::min(1.0, std::max(u0, u1));
      s = lo <= hi ? 0.5 * (lo + hi) : (std::max(u0, u1) < 0 ? 0.0 : 1.0);
    }
    const double t = std::clamp((b * s + f) / e, 0.0, 1.0);
    s = std::clamp((b * t - c) / a, 0.0, 1.0);
    return {s, t};
  }
  // A unit vector perpendicular to u (any u ≠ 0), chosen deterministically.
  template <int Dim>
  static Vec<Dim> perpendicular(const Vec<Dim>& u) {
    if constexpr (Dim == 2) {
      return Vec<Dim>(-u[1], u[0]).normalized();
    } else {
      Eigen::Index axis;
      u.cwiseAbs().minCoeff(&axis);
      return u.cross(Vec<Dim>::Unit(axis)).normalized();
    }
  }
  template <int Dim>
  void evaluate(const Objects<Dim>& objects, const Scratch<Dim>& sc, std::size_t i, std::size_t j,
                std::vector<StericContact<Dim>>& out) const {
    const bool seg_i = sc.half_length[i] > 0, seg_j = sc.half_length[j] > 0;
    const Vec<Dim> a0 = objects.point(sc.points[i][0]), a1 = objects.point(sc.points[i][1]);
    const Vec<Dim> b0 = objects.point(sc.points[j][0]), b1 = objects.point(sc.points[j][1]);
    double s = 0, t = 0;
    if (seg_i && seg_j) {
      std::tie(s, t) = closest_segments<Dim>(a0, a1, b0, b1);
    } else if (seg_i) {
      s = std::clamp((b0 - a0).dot(a1 - a0) / (a1 - a0).squaredNorm(), 0.0, 1.0);
    } else if (seg_j) {
      t = std::clamp((a0 - b0).dot(b1 - b0) / (b1 - b0).squaredNorm(), 0.0, 1.0);
    }
    // A shared vertex belongs to the segment starting there.
    if ((s == 1 && !sc.last_segment[i]) || (t == 1 && !sc.last_segment[j])) return;
    const Vec<Dim> delta = (a0 + s * (a1 - a0)) - (b0 + t * (b1 - b0));
    const double d0 = sc.radius[i] + sc.radius[j];
    const double d = delta.norm();
    if (!(d < d0 + p_.range) || (d >= d0 && p_.pull_stiffness == 0)) return;
    Vec<Dim> n;
    const Vec<Dim> ua = a1 - a0, ub = b1 - b0;
    if (d > 1e-9 * d0) {
      n = delta / d;
    } else if (seg_i && seg_j && cross_norm<Dim>(ua, ub) > 1e-6 * ua.norm() * ub.norm()) {
      n = cross_direction<Dim>(ua, ub);
    } else if (seg_i) {
      n = perpendicular<Dim>(ua);
    } else if (seg_j) {
      n = perpendicular<Dim>(ub);
    } else {
      n = Vec<Dim>::Unit(0);
    }
    const double k = d < d0 ? p_.push_stiffness : p_.pull_stiffness;
    StericContact<Dim> contact;
    contact.point = {sc.points[i][0], sc.points[i][1], sc.points[j][0], sc.points[j][1]};
    contact.c = {seg_i ? 1 - s : 1.0, seg_i ? s : 0.0, seg_j ? -(1 - t) : -1.0, seg_j ? -t : 0.0};
    contact.force = k * (d0 - d) * n;
    contact.direction = n;
    contact.contact = d0;
    contact.stiffness = k;
    const auto nn = (n * n.transpose()).eval();
    const double transverse = d > d0 ? 1 - d0 / d : 0.0;
    contact.jacobian = -k * (nn + transverse * (Eigen::Matrix<double, Dim, Dim>::Identity() - nn));
    contact.energy = 0.5 * k * (d - d0) * (d - d0);
    out.push_back(contact);
  }
  template <int Dim>
  static double cross_norm(const Vec<Dim>& u, const Vec<Dim>& v) {
    if constexpr (Dim == 3) return u.cross(v).norm();
    else return std::abs(u[0] * v[1] - u[1] * v[0]);
  }
  // Crossing segments: along u × v in 3D; in 2D crossing lines cannot be separated in the plane
  // by a common normal, so the normal of the first is used.
  template <int Dim>
  static Vec<Dim> cross_direction(const Vec<Dim>& u, const Vec<Dim>& v) {
    if constexpr (Dim == 3) return u.cross(v).normalized();
    else return perpendicular<Dim>(u);
  }

  StericParameters p_;
  std::vector<StericContact<2>> contacts2_;
  std::vector<StericContact<3>> contacts3_;
  Scratch<2> scratch2_;
  Scratch<3> scratch3_;
};

}  // namespace acto
