#pragma once
// Multilinkers<V, Hand>: a population of multilinkers (CaMKII-like, docs/model.md): each a rigid
// sphere MultilinkerSolid<V> carrying V grafted singles, one per anchor (stiffness 200 pN/µm,
// hand kon 5 /s, range 6 nm, koff 0.1 /s in the paper). A multilinker bound to k different
// filaments links all k of them (bound_filaments, linked_pairs: the gelation analysis).
//
// Mechanics: every bound single is a LinkSpring (rest length 0) between its anchor and its
// hand, implicit in the solve. Its preconditioner terms are the anchor's self term −k I on the
// solid's block and the hand's −k w wᵀ on its fiber's block; with τμk ≈ 14 for a 0.0565 pN·s/µm
// sphere this is what keeps BiCGStab's iteration count low.
//
// Kinetics, after each mechanical step, from the link forces at the new positions; each
// multilinker draws from its own random stream (index = multilinker), its anchors in order, so
// the outcome does not depend on the visiting order. Each hand makes at most one transition
// per step: a bound hand spends its Exp(1) counter at koff(|f|) τ and detaches below 0 (else it
// acts: a binder stays put); a free hand tests the segments within its range from its anchor
// by Cytosim's rule (hand/binding.hpp). Hands of one multilinker may bind the same fiber
// (Cytosim's singles know nothing of each other).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "acto/core/error.hpp"
#include "acto/core/parallel.hpp"
#include "acto/core/random.hpp"
#include "acto/core/units.hpp"
#include "acto/core/vector.hpp"
#include "acto/hand/binding.hpp"
#include "acto/hand/hand.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/solid_couplings.hpp"
#include "acto/model/step_context.hpp"
#include "acto/model/link_spring.hpp"
#include "acto/link/single.hpp"
#include "acto/object/anchor_placement.hpp"
#include "acto/object/multilinker_solid.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// What a user sets for a population of multilinkers (beyond its hand).
struct MultilinkersParameters {
  double stiffness = 200;                                   ///< single link stiffness (pN/µm)
  double radius = MultilinkerSolid<1>::default_radius;      ///< sphere radius (µm)

  void validate() const {
    require_positive("Multilinkers stiffness (pN/µm)", stiffness);
    require_positive("Multilinkers radius (µm)", radius);
  }
};

/// Multilinkers in each state.
struct MultilinkerCounts {
  std::size_t multilinkers = 0;
  std::size_t free_hands = 0;
  std::size_t bound_hands = 0;
  /// by_filaments[k]: multilinkers bound to exactly k distinct filaments (k = 0…V).
  std::vector<std::size_t> by_filaments;
};

template <int V, class HandT = Hand<Binder>>
  requires is_hand<HandT>
class Multilinkers {
 public:
  static constexpr std::string_view name = "Multilinkers";
  static constexpr bool stiffness_joins_fibers = false;  // its springs join an anchor to a fiber
  static constexpr int valency = V;
  using hand_type = HandT;
  using solid_type = MultilinkerSolid<V>;

  explicit Multilinkers(MultilinkersParameters parameters = {}, HandT hand = paper_multilinker_hand())
      : p_(parameters), hand_(hand) {
    p_.validate();
    hand_.validate("Multilinkers hand");
  }

  // ---- population -----------------------------------------------------------------------------
  /// Adds one multilinker at `centre` with anchors turned by `rotation`; returns its index.
  template <int Dim>
  std::size_t add(Objects<Dim>& objects, const std::type_identity_t<Vec<Dim>>& centre,
                  const std::type_identity_t<Eigen::Matrix<double, Dim, Dim>>& rotation =
                      Eigen::Matrix<double, Dim, Dim>::Identity()) {
    check_dimension(Dim);
    return record(solid_type::add(objects, centre, rotation, p_.radius));
  }
  /// Adds one multilinker with anchor a along rotation · directions[a] (V unit vectors).
  template <int Dim>
  std::size_t add_with_anchors(Objects<Dim>& objects, const std::type_identity_t<Vec<Dim>>& centre,
                               const std::vector<Vec<Dim>>& directions,
                               const std::type_identity_t<Eigen::Matrix<double, Dim, Dim>>& rotation =
                                   Eigen::Matrix<double, Dim, Dim>::Identity()) {
    check_dimension(Dim);
    return record(solid_type::add_with_anchors(objects, centre, directions, rotation, p_.radius));
  }
  /// Adds `count` multilinkers, centres uniform in `shape` (at least one radius inside), uniformly
  /// random orientations, Tammes anchors, all hands free. Same seed, same placement. Returns the
  /// first index.
  template <int Dim, class Shape>
  std::size_t place(Objects<Dim>& objects, std::size_t count, const Shape& shape, std::uint64_t seed) {
    return place(objects, count, shape, seed, AnchorPlacement::tammes);
  }
  /// The same with the anchors as `anchors` says. Random anchors are V independent uniform
  /// directions per multilinker; the centres and orientations are those of Tammes anchors for the
  /// same seed (the anchors draw from a stream of their own).
  template <int Dim, class Shape>
  std::size_t place(Objects<Dim>& objects, std::size_t count, const Shape& shape, std::uint64_t seed, AnchorPlacement anchors) {
    if (anchors != AnchorPlacement::tammes && anchors != AnchorPlacement::random)
      throw_parameter("multilinker anchor placement", static_cast<int>(anchors), "tammes or random");
    const std::size_t first = solids_.size();
    // setup channel, index 'ML': apart from place_fibers' stream (index 0).
    RandomStream random(seed, 0, channel::setup, 0x4d4cu);
    for (std::size_t i = 0; i < count; ++i) {
      const Vec<Dim> centre = shape.random_point(random, p_.radius);
      const auto rotation = random_rotation<Dim>(random);
      if (anchors == AnchorPlacement::tammes) add(objects, centre, rotation);
      else add_with_anchors(objects, centre, random_anchors<Dim>(seed, solids_.size()), rotation);
    }
    return first;
  }
  /// Multilinker m's random anchor directions for `seed`: V uniform unit vectors (normalised
  /// Gaussians), from the setup stream (seed, m, 'MA'), which no other draw uses.
  template <int Dim>
  static std::vector<Vec<Dim>> random_anchors(std::uint64_t seed, std::size_t m) {
    RandomStream random(seed, static_cast<std::uint64_t>(m), channel::setup, 0x4d41u);
    std::vector<Vec<Dim>> directions(static_cast<std::size_t>(V));
    for (auto& u : directions) {
      do {
        for (int d = 0; d < Dim; ++d) u[d] = random.gaussian();
      } while (!(u.norm() > 1e-6));
      u.normalize();
    }
    return directions;
  }

  // ---- checkpoint -------------------------------------------------------------------------------
  /// Every single's hand state (the solids are points of the scene, saved with the positions).
  template <class Writer>
  void save(Writer& w) const {
    w.write(static_cast<std::uint64_t>(singles_.size()));
    for (const auto& s : singles_) {
      w.write(static_cast<std::uint64_t>(s.anchor));
      w.write(s.hand.fiber);
      w.write(s.hand.abscissa);
      w.write(s.hand.counter);
      w.write(static_cast<std::uint64_t>(s.hand.at.point));
      w.write(s.hand.at.weight);
    }
  }
  template <class Reader>
  void load(Reader& r) {
    r.expect(r.template read<std::uint64_t>("multilinker singles"), static_cast<std::uint64_t>(singles_.size()), "multilinker singles");
    for (auto& s : singles_) {
      r.expect(r.template read<std::uint64_t>("single anchor"), static_cast<std::uint64_t>(s.anchor), "single anchor");
      s.hand.fiber = r.template read<std::uint32_t>("hand fiber");
      s.hand.abscissa = r.template read<double>("hand abscissa");
      s.hand.counter = r.template read<double>("hand counter");
      s.hand.at.point = static_cast<std::size_t>(r.template read<std::uint64_t>("hand point"));
      s.hand.at.weight = r.template read<double>("hand weight");
    }
  }

  // ---- observables ------------------------------------------------------------------------------
  const MultilinkersParameters& parameters() const { return p_; }
  const HandT& hand() const { return hand_; }
  std::size_t size() const { return solids_.size(); }
  const solid_type& solid(std::size_t m) const { return solids_.at(m); }
  /// What a recorder calls its links (links.csv's `kind`).
  static constexpr std::string_view link_kind = "multilinker";
  /// Every multilinker's centre, in order (the recorder's VTK vertices).
  template <int Dim>
  std::vector<Vec<Dim>> centres(const Objects<Dim>& objects) const {
    std::vector<Vec<Dim>> out;
    out.reserve(size());
    for (const auto& s : solids_) out.push_back(objects.point(s.centre_point()));
    return out;
  }
  /// The V singles of every multilinker, multilinker after multilinker.
  const std::vector<SingleState>& singles() const { return singles_; }
  const SingleState& single(std::size_t m, int anchor) const { return singles_.at(index(m, anchor)); }
  std::size_t num_bound_hands() const {
    std::size_t n = 0;
    for (const auto& s : singles_) n += s.bound() ? 1 : 0;
    return n;
  }
  std::size_t num_free_hands() const { return singles_.size() - num_bound_hands(); }
  MultilinkerCounts counts() const {
    MultilinkerCounts c;
    c.multilinkers = size();
    c.bound_hands = num_bound_hands();
    c.free_hands = singles_.size() - c.bound_hands;
    c.by_filaments.assign(V + 1, 0);
    std::vector<std::uint32_t> scratch;
    for (std::size_t m = 0; m < size(); ++m) ++c.by_filaments[distinct_filaments(m, scratch).size()];
    return c;
  }
  /// The distinct filaments multilinker m is bound to, sorted (at most V).
  std::vector<std::uint32_t> bound_filaments(std::size_t m) const {
    std::vector<std::uint32_t> out;
    distinct_filaments(m, out);
    return out;
  }
  /// For every multilinker, the distinct filaments it is bound to.
  std::vector<std::vector<std::uint32_t>> bound_filaments() const {
    std::vector<std::vector<std::uint32_t>> out(size());
    for (std::size_t m = 0; m < size(); ++m) distinct_filaments(m, out[m]);
    return out;
  }
  /// Filament pairs linked right now: a multilinker bound to k filaments links all k(k−1)/2
  /// pairs. (a, b) with a < b, sorted, unique over the population.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> linked_pairs() const {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<std::uint32_t> f;
    for (std::size_t m = 0; m < size(); ++m) {
      distinct_filaments(m, f);
      for (std::size_t i = 0; i < f.size(); ++i)
        for (std::size_t j = i + 1; j < f.size(); ++j) pairs.emplace_back(f[i], f[j]);
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
  }
  /// Force of its link on the hand of a bound single (pN); zero when free.
  template <int Dim>
  Vec<Dim> force_on_hand(const Objects<Dim>& objects, std::size_t m, int anchor) const {
    const SingleState& s = single(m, anchor);
    if (!s.bound()) return Vec<Dim>::Zero();
    return -s.link(p_.stiffness).template force_on_a<Dim>(objects.positions());
  }

  // ---- direct placement (tests, restarts) ---------------------------------------------------------
  /// Binds the hand on `anchor` of multilinker `m` to `fiber` at `abscissa` with this counter.
  template <int Dim>
  void attach(const Objects<Dim>& objects, std::size_t m, int anchor, std::size_t fiber, double abscissa, double counter) {
    check_dimension(Dim);
    if (m >= size()) throw_parameter("multilinker index", m, "< " + std::to_string(size()));
    if (anchor < 0 || anchor >= V) throw_parameter("multilinker anchor", anchor, "[0, " + std::to_string(V - 1) + "]");
    if (fiber >= objects.num_fibers()) throw_parameter("fiber index", fiber, "< " + std::to_string(objects.num_fibers()));
    require_non_negative("unbinding counter", counter);
    bind_hand(objects, singles_[index(m, anchor)].hand, static_cast<std::uint32_t>(fiber), abscissa, counter);
  }
  /// Frees the hand on `anchor` of multilinker `m`.
  void detach(std::size_t m, int anchor) { singles_.at(index(m, anchor)).hand = HandState{}; }

  // ---- effect hooks ------------------------------------------------------------------------------
  double binding_reach() const { return hand_.binding_range; }

  template <int Dim>
  void prepare(Objects<Dim>&, const StepContext<Dim>&) {
    check_dimension(Dim);
    links_.clear();
    for (const auto& s : singles_)
      if (s.bound()) links_.push_back(s.link(p_.stiffness));
  }
  template <int Dim>
  void add_force(const Objects<Dim>& objects, Coordinates& f) const {
    // From the states (not the prepared list), so it is right at any time.
    for (const auto& s : singles_)
      if (s.bound()) s.link(p_.stiffness).template add_force<Dim>(objects.positions(), f);
  }
  template <int Dim>
  void add_stiffness(const Objects<Dim>&, const Coordinates& v, Coordinates& out) const {
    for (const auto& l : links_) l.template add_stiffness<Dim>(v, out);
  }
  /// g += each bound hand's random force of covariance kT(−K): the compensated noise's
  /// (integrate/noise_scheme.hpp), one stream per link in the prepared order.
  template <int Dim>
  void add_thermal_force(const Objects<Dim>& objects, const StepContext<Dim>& context, Coordinates& g) const {
    for (std::size_t i = 0; i < links_.size(); ++i) {
      RandomStream random = context.thermal_random(static_cast<std::uint32_t>(i));
      links_[i].template add_thermal_force<Dim>(objects.positions(), objects.medium().kT, random, g);
    }
  }
  /// Its whole stiffness: each bound hand's spring, end a its anchor, end b its fiber.
  std::span<const LinkSpring> anchored_links() const { return links_; }
  /// The fibers' part of K v for v zero on the fibers (the eliminated solids' motion): each
  /// hand's pull on its fiber, without the anchors' half (one pass of the eliminated CG's two).
  template <int Dim>
  void add_stiffness_on_fibers(const Objects<Dim>&, const Coordinates& v, Coordinates& out) const {
    for (const auto& l : links_) l.template add_stiffness_onto_b<Dim>(v, out);  // a: anchor, b: fiber
  }
  template <int Dim>
  void add_preconditioner(const Objects<Dim>&, BlockStiffness<Dim>& blocks) const {
    for (const auto& l : links_) l.template add_preconditioner<Dim>(blocks);
  }
  /// Its links join an anchor to a fiber, never two solids: no term.
  template <int Dim>
  void add_solid_couplings(const Objects<Dim>&, SolidCouplings<Dim>&) const {}
  template <int Dim>
  double energy(const Objects<Dim>& objects) const {
    double e = 0;
    for (const auto& s : singles_)
      if (s.bound()) e += s.link(p_.stiffness).template energy<Dim>(objects.positions());
    return e;
  }

  template <int Dim>
  void after_step(Objects<Dim>& objects, const StepContext<Dim>& context) {
    check_dimension(Dim);
    // Multilinkers on the threads of the enclosing with_threads: each changes its own hands, from
    // its own stream; the grid is built before, once.
    const SegmentGrid<Dim>* grid = hand_.binding_rate > 0 && objects.num_fibers() > 0 && size() > 0 ? &context.segment_grid() : nullptr;
    parallel_chunks(size(), multilinkers_per_task, [&](std::size_t begin, std::size_t end) {
      std::vector<BindingCandidate> scratch;
      for (std::size_t m = begin; m < end; ++m) kinetics(objects, context, grid, m, scratch);
    });
  }

 private:
  static constexpr std::size_t multilinkers_per_task = 128;
  // One multilinker's hands after the step: unbinding, the hand's activity, binding.
  template <int Dim>
  void kinetics(const Objects<Dim>& objects, const StepContext<Dim>& context, const SegmentGrid<Dim>* grid, std::size_t m,
                std::vector<BindingCandidate>& scratch) {
    const double dt = context.dt;
    const double probability = binding_probability(hand_.binding_rate, dt);
    RandomStream random = context.random(static_cast<std::uint32_t>(m));
    for (int a = 0; a < V; ++a) {
      SingleState& s = singles_[index(m, a)];
      if (s.bound()) {
        const Vec<Dim> force = -s.link(p_.stiffness).template force_on_a<Dim>(objects.positions());
        hold_on(hand_, s.hand, objects.fiber(s.hand.fiber), force, dt);
      } else if (grid) {
        if (const auto site = attempt_binding(objects, *grid, Vec<Dim>(objects.point(s.anchor)), hand_.binding_range, probability,
                                              random, scratch))
          bind_hand(objects, s.hand, site->fiber, site->abscissa, draw_unbinding_counter(random));
      }
    }
  }
  std::size_t record(const solid_type& m) {
    solids_.push_back(m);
    for (int a = 0; a < V; ++a) singles_.push_back(SingleState{m.anchor_point(a), HandState{}});
    return solids_.size() - 1;
  }
  std::size_t index(std::size_t m, int anchor) const {
    if (m >= size() || anchor < 0 || anchor >= V)
      throw_parameter("multilinker / anchor", std::to_string(m) + "/" + std::to_string(anchor),
                      "an existing multilinker and an anchor in [0, V)");
    return m * V + static_cast<std::size_t>(anchor);
  }
  void check_dimension(int dim) {
    if (dimension_ == 0) dimension_ = dim;
    if (dim != dimension_)
      throw error("Multilinkers used in scenes of dimensions " + std::to_string(dimension_) + " and " + std::to_string(dim));
  }
  const std::vector<std::uint32_t>& distinct_filaments(std::size_t m, std::vector<std::uint32_t>& out) const {
    out.clear();
    for (int a = 0; a < V; ++a) {
      const auto& h = singles_[m * V + static_cast<std::size_t>(a)].hand;
      if (h.bound()) out.push_back(h.fiber);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  // Uniform random rotation: a normalised 4D Gaussian is a uniform unit quaternion
  // (K. Shoemake, "Uniform random rotations", Graphics Gems III, 1992).
  template <int Dim>
  static Eigen::Matrix<double, Dim, Dim> random_rotation(RandomStream& random) {
    if constexpr (Dim == 2) {
      return Eigen::Rotation2Dd(2 * units::pi * random.uniform()).toRotationMatrix();
    } else {
      Eigen::Quaterniond q;
      do {
        q.coeffs() << random.gaussian(), random.gaussian(), random.gaussian(), random.gaussian();
      } while (!(q.norm() > 1e-6));
      return q.normalized().toRotationMatrix();
    }
  }

  MultilinkersParameters p_;
  HandT hand_;
  int dimension_ = 0;
  std::vector<solid_type> solids_;
  std::vector<SingleState> singles_;
  std::vector<LinkSpring> links_;
};

}  // namespace acto
