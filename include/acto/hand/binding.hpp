#pragma once
// The binding and unbinding rules of a hand, as Cytosim applies them (docs/model.md), shared by
// couples and singles.
//
// Binding: a free hand at p with range r gathers every fiber segment whose orthogonal
// projection of p falls on it at distance ≤ r ("candidates"), nearest first; each is tested
// with p_bind = 1 − exp(−kon τ) and the first success binds at the projection (drawn with the
// same law by marking segments, attempt_binding(), so that few are tested). With k
// candidates the per-step probability is 1 − (1 − p_bind)^k. The binding region of a fiber is
// thus a chain of open cylinders: a point beyond an end is not captured, and a vertex belongs
// to the segment that starts there (the last vertex to the last segment), so a straight fiber
// counts each point once.
//
// Unbinding: a bound hand holds a counter drawn from Exp(1), decreased by koff(f) τ each step;
// it detaches when the counter drops below zero. Over steps of constant rate this is the exact
// exponential law, sampled without a draw per step.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "acto/core/random.hpp"
#include "acto/core/vector.hpp"
#include "acto/hand/hand.hpp"
#include "acto/object/interpolation.hpp"
#include "acto/object/objects.hpp"
#include "acto/space/segment_grid.hpp"

namespace acto {

/// A segment within reach of a free hand, and where the hand would bind on it.
struct BindingCandidate {
  std::uint32_t fiber = 0;
  std::uint32_t segment = 0;
  double abscissa = 0;   ///< µm from the minus end: the orthogonal projection
  double distance2 = 0;  ///< squared distance to it (µm²)

  friend bool operator==(const BindingCandidate&, const BindingCandidate&) = default;
};

/// Where a binding attempt succeeded.
struct BindingSite {
  std::uint32_t fiber = 0;
  double abscissa = 0;
};

/// Per-step binding probability of one candidate, 1 − exp(−kon τ).
inline double binding_probability(double binding_rate, double dt) { return -std::expm1(-binding_rate * dt); }

/// A fresh unbinding counter, Exp(1).
inline double draw_unbinding_counter(RandomStream& random) { return random.exponential(); }

/// Spends one step of the counter at rate koff (1/s); true when the hand detaches.
inline bool spend_unbinding_counter(double& counter, double rate, double dt) {
  counter -= rate * dt;
  return counter < 0;
}

/// Binds `h` to `fiber` at `abscissa` with this unbinding counter; acto::error, and `h` as it was,
/// if the abscissa is outside the fiber.
template <int Dim>
void bind_hand(const Objects<Dim>& objects, HandState& h, std::uint32_t fiber, double abscissa, double counter) {
  const Interpolation at = objects.fiber(fiber).interpolate(abscissa);  // throws if outside [0, L]
  h.fiber = fiber;
  h.abscissa = abscissa;
  h.counter = counter;
  h.at = at;
}

/// A bound hand after a step under `force` (pN, Dim values): it lets go when its unbinding counter
/// runs out or its activity leaves the fiber (h freed, false); else its attachment follows.
template <class H, class FiberView, class Force>
bool hold_on(const H& hand, HandState& h, const FiberView& fiber, const Force& force, double dt) {
  if (spend_unbinding_counter(h.counter, hand.unbinding.rate_at(force.norm()), dt) || !hand.activity.act(fiber, h.abscissa, force, dt)) {
    h = HandState{};
    return false;
  }
  h.at = fiber.interpolate(h.abscissa);
  return true;
}

/// Accepts every site (no exclusion).
struct AcceptAnySite {
  bool operator()(std::uint32_t, double) const { return true; }
};

namespace detail {
// The candidate test for one segment (see the file comment); appends it if in range.
template <int Dim, class Accept>
void test_segment(const Fiber<Dim>& fiber, std::uint32_t f, std::uint32_t s, const Vec<Dim>& p, double range2,
                  Accept& accept, std::vector<BindingCandidate>& out) {
  const int segment = static_cast<int>(s);
  const Vec<Dim> a = fiber.point(segment);
  const Vec<Dim> ab = fiber.point(segment + 1) - a;
  const double len2 = ab.squaredNorm();
  const double u = (p - a).dot(ab) / len2;
  const bool last = segment + 1 == fiber.num_segments();
  if (!(u >= 0 && (u < 1 || (last && u <= 1)))) return;
  const double d2 = (a + u * ab - p).squaredNorm();
  if (!(d2 <= range2)) return;
  const double abscissa = std::min((segment + u) * fiber.segment_length(), fiber.length());
  if (!accept(f, abscissa)) return;
  out.push_back({f, s, abscissa, d2});
}
inline void sort_candidates(std::vector<BindingCandidate>& out) {
  // Nearest first; ties broken by (fiber, segment) so the order never depends on the grid.
  std::sort(out.begin(), out.end(), [](const BindingCandidate& x, const BindingCandidate& y) {
    if (x.distance2 != y.distance2) return x.distance2 < y.distance2;
    if (x.fiber != y.fiber) return x.fiber < y.fiber;
    return x.segment < y.segment;
  });
}
}  // namespace detail

/// Throws unless the grid was built for queries within `range`.
template <int Dim>
void check_binding_range(const SegmentGrid<Dim>& grid, double range) {
  if (range > grid.reach())
    throw_parameter("binding range (µm)", range, "<= the segment grid's reach " + detail::to_text(grid.reach()));
}

namespace detail {
// Tests the segments the grid lists near p (its reach must be ≥ range) into `out`, nearest first,
// skipping gap() of them before each test: none for every candidate, Geometric ones for marks.
template <int Dim, class Gap, class Accept>
void test_near(const Objects<Dim>& objects, const SegmentGrid<Dim>& grid, const Vec<Dim>& p, double range, Gap&& gap,
               Accept& accept, std::vector<BindingCandidate>& out) {
  check_binding_range(grid, range);
  out.clear();
  const double range2 = range * range;
  double next = gap();  // the next segment tested, from the start of the run
  grid.for_each_near(p, [&](std::span<const SegmentRef> run) {
    const double size = static_cast<double>(run.size());
    for (; next < size; next += 1 + gap()) {
      const SegmentRef& ref = run[static_cast<std::size_t>(next)];
      test_segment(objects.fiber(ref.fiber), ref.fiber, ref.segment, p, range2, accept, out);
    }
    next -= size;
  });
  sort_candidates(out);
}
}  // namespace detail

/// The candidates of a hand at p with range r, nearest first, through the segment grid (whose
/// reach must be ≥ r). accept(fiber, abscissa) may exclude sites (e.g. a couple's min_loop).
template <int Dim, class Accept = AcceptAnySite>
void binding_candidates(const Objects<Dim>& objects, const SegmentGrid<Dim>& grid, const Vec<Dim>& p, double range,
                        std::vector<BindingCandidate>& out, Accept accept = {}) {
  detail::test_near(objects, grid, p, range, [] { return 0.0; }, accept, out);
}

/// The same candidates by scanning every segment: the reference the grid is tested against.
template <int Dim, class Accept = AcceptAnySite>
void binding_candidates_brute_force(const Objects<Dim>& objects, const Vec<Dim>& p, double range,
                                    std::vector<BindingCandidate>& out, Accept accept = {}) {
  out.clear();
  const double range2 = range * range;
  for (std::size_t f = 0; f < objects.num_fibers(); ++f) {
    const auto fiber = objects.fiber(f);
    for (int s = 0; s < fiber.num_segments(); ++s)
      detail::test_segment(fiber, static_cast<std::uint32_t>(f), static_cast<std::uint32_t>(s), p, range2, accept, out);
  }
  detail::sort_candidates(out);
}

/// Where the first success falls in a sequence of independent trials of success `probability`:
/// the number of failures before it, Geometric(p), P(k) = (1 − p)^k p (inversion of its
/// distribution function: Devroye, Non-Uniform Random Variate Generation, 1986, §X.2).
inline double first_success(double probability, RandomStream& random) {
  if (!(probability < 1)) return 0;
  return std::floor(std::log(random.uniform_open0()) / std::log1p(-probability));
}

/// One binding attempt of a free hand at p (range r, per-candidate probability): Cytosim's rule,
/// each candidate nearest first succeeds with `probability` and the first success binds. The
/// same law, drawn otherwise: every segment the grid lists near p is marked with that
/// probability, independently (the gaps between marks are Geometric(p): first_success), and the
/// nearest marked candidate binds. Only the ~p × count marked segments are tested, not all: at
/// the paper's kon τ = 0.02, 3 of the ~160 segments near a hand inside a contracted network.
/// `scratch` holds the marked candidates (reused to avoid allocation).
template <int Dim, class Accept = AcceptAnySite>
std::optional<BindingSite> attempt_binding(const Objects<Dim>& objects, const SegmentGrid<Dim>& grid, const Vec<Dim>& p,
                                           double range, double probability, RandomStream& random,
                                           std::vector<BindingCandidate>& scratch, Accept accept = {}) {
  detail::test_near(objects, grid, p, range, [&] { return first_success(probability, random); }, accept, scratch);
  if (scratch.empty()) return std::nullopt;
  return BindingSite{scratch.front().fiber, scratch.front().abscissa};
}

}  // namespace acto
