#pragma once
// Couples<HandA, HandB>: a population of couples, two hands joined by a Hookean link
// (docs/model.md): α-actinin crosslinkers (two binders), myosin minifilaments (two motors).
// Over 400 lines for a reason: one population's mechanics, kinetics (binding, walking, fast
// diffusion) and checkpoint share its state arrays; split, each part would reach into the others.
//
// Mechanics: every doubly bound couple is a LinkSpring between its hands' interpolated
// positions, implicit in the solve (force, Jacobian–vector product, and the per-body blocks of
// the preconditioner: each hand's self term −k w wᵀ on its own fiber, and the cross terms when
// both hands hold the same fiber).
//
// Kinetics, after each mechanical step, from the link forces at the new positions; each couple
// draws from its own random stream (index = couple id), so the outcome never depends on the
// visiting order, and each hand makes at most one transition per step:
//  - a bound hand spends its Exp(1) counter at koff(|f|) τ and detaches when it drops below 0;
//    if still bound it acts (a motor walks, binding.hpp / motor.hpp);
//  - the free hand of a singly bound couple searches from the bound hand's position, excluding
//    sites on the same fiber closer than min_loop to the bound hand;
//  - a free couple without fast diffusion diffuses (coefficient D) in its space (a Box's walls
//    reflect it; a step that would leave another space is refused: space/space.hpp) and tests
//    one of its two hands, chosen at random, from its position;
//  - with fast diffusion (Cytosim's `fast_diffusion`, the paper's setting) free couples are a
//    reservoir, counted only. A free couple would be uniform in its space, of volume V (area in
//    2D); its tested hand (one of two: factor 1/2) is within range r of some fiber with
//    probability σ L_tot / V (σ = π r² in
//    3D, 2r in 2D: the capture cross-section; L_tot the total fiber length) and then binds with
//    p = 1 − exp(−kon τ). So attachments of each hand type form a Poisson process along the
//    fibers of density N_free σ p / (2V), i.e. mean spacing 2V / (N_free π r² p) (docs/model.md); the
//    chosen couples bind there, at uniformly drawn fiber positions. This treats binding as
//    reaction-limited (√(2Dτ) ≈ 0.28 µm per step for D = 10 µm²/s, far above r) and ignores
//    overlapping capture cylinders and capture volume outside the space. A couple whose hands
//    both detach returns to the reservoir (it may bind again from the next step on).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/parallel.hpp"
#include "acto/core/random.hpp"
#include "acto/core/units.hpp"
#include "acto/core/vector.hpp"
#include "acto/hand/binding.hpp"
#include "acto/hand/hand.hpp"
#include "acto/hand/motor.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/fiber_couplings.hpp"
#include "acto/model/step_context.hpp"
#include "acto/model/thermal_force.hpp"
#include "acto/link/couple.hpp"
#include "acto/model/link_spring.hpp"
#include "acto/object/objects.hpp"
#include "acto/space/any_space.hpp"
#include "acto/space/box.hpp"
#include "acto/space/space.hpp"

namespace acto {

/// What a user sets for a population of couples (beyond its two hands).
struct CouplesParameters {
  double stiffness = 250;      ///< link stiffness k (pN/µm)
  double rest_length = 0;      ///< link rest length L0 (µm)
  double diffusion = 10;       ///< D of a free couple (µm²/s); used only without fast diffusion
  bool fast_diffusion = true;  ///< free couples form a reservoir (Cytosim's fast_diffusion)
  double min_loop = 1;         ///< no two hands on one fiber closer than this (µm)

  void validate(std::string_view who) const {
    const std::string w(who);
    require_positive(w + " stiffness (pN/µm)", stiffness);
    require_non_negative(w + " rest_length (µm)", rest_length);
    require_non_negative(w + " diffusion (µm²/s)", diffusion);
    require_non_negative(w + " min_loop (µm)", min_loop);
  }
};

/// SpaceT: the space the free couples live in. AnySpace (the default) takes a space of either
/// dimension at run time (a mismatch with the scene's is an acto::error at its first use); a
/// Space type (Sphere<3>, Box<2>, a user's) makes a scene of another dimension a compile error.
template <class HandA, class HandB = HandA, class SpaceT = AnySpace>
  requires is_hand<HandA> && is_hand<HandB> && (std::is_same_v<SpaceT, AnySpace> || Space<SpaceT>)
class Couples {
 public:
  static constexpr std::string_view name = "Couples";
  static constexpr bool stiffness_couples_solids = false;  // its stiffness keeps within bodies or fibers
  using hand_a_type = HandA;
  using hand_b_type = HandB;
  using space_type = SpaceT;

  /// `count` couples, all free, in `space` (its volume sets the fast-diffusion rate; without fast
  /// diffusion free couples are placed uniformly in it at the first step and stay inside).
  Couples(std::size_t count, SpaceT space, CouplesParameters parameters = {}, HandA hand_a = {}, HandB hand_b = {})
      : p_(parameters), a_(hand_a), b_(hand_b), space_(std::move(space)), volume_(space_.volume()) {
    p_.validate("Couples");
    a_.validate("Couples hand A");
    b_.validate("Couples hand B");
    if (!(count < std::numeric_limits<std::uint32_t>::max()))
      throw_parameter("Couples count", count, "< 2^32 - 1");
    couples_.resize(count);
  }

  // ---- checkpoint -------------------------------------------------------------------------------
  /// Every couple's state: both hands (fiber, abscissa, unbinding counter) and free position.
  template <class Writer>
  void save(Writer& w) const {
    w.write(static_cast<std::uint64_t>(couples_.size()));
    for (const auto& c : couples_) {
      for (const auto& h : c.hands) {
        w.write(h.fiber);
        w.write(h.abscissa);
        w.write(h.counter);
        w.write(static_cast<std::uint64_t>(h.at.point));
        w.write(h.at.weight);
      }
      for (double p : c.position) w.write(p);
    }
  }
  template <class Reader>
  void load(Reader& r) {
    r.expect(r.template read<std::uint64_t>("couple count"), static_cast<std::uint64_t>(couples_.size()), "couple count");
    for (auto& c : couples_) {
      for (auto& h : c.hands) {
        h.fiber = r.template read<std::uint32_t>("hand fiber");
        h.abscissa = r.template read<double>("hand abscissa");
        h.counter = r.template read<double>("hand counter");
        h.at.point = static_cast<std::size_t>(r.template read<std::uint64_t>("hand point"));
        h.at.weight = r.template read<double>("hand weight");
      }
      for (double& p : c.position) p = r.template read<double>("couple position");
    }
  }

  // ---- parameters and observables -----------------------------------------------------------
  const CouplesParameters& parameters() const { return p_; }
  const HandA& hand_a() const { return a_; }
  const HandB& hand_b() const { return b_; }
  /// The space its free couples live in, and its volume (µm³; µm² in 2D).
  const SpaceT& space() const { return space_; }
  double volume() const { return volume_; }
  std::size_t size() const { return couples_.size(); }
  /// Every couple's state: each hand's (fiber, abscissa), counters, free positions.
  const std::vector<CoupleState>& states() const { return couples_; }
  const CoupleState& state(std::size_t couple) const { return couples_.at(couple); }
  /// Couples free, singly bound, doubly bound (and bridging two fibers).
  CoupleCounts counts() const { return count_couples(couples_); }
  /// Filament pairs linked right now: (a, b), a < b, sorted, unique.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> linked_pairs() const { return acto::linked_pairs(couples_); }
  /// What a recorder calls its links (links.csv's `kind`): a couple with a walking hand is a motor.
  static constexpr std::string_view link_kind =
      std::is_same_v<typename HandA::activity_type, Motor> || std::is_same_v<typename HandB::activity_type, Motor> ? "motor"
                                                                                                                : "crosslinker";
  /// Number of bound hands of kind `hand` (0 = A, 1 = B).
  std::size_t num_bound_hands(int hand) const {
    check_hand(hand);
    std::size_t n = 0;
    for (const auto& c : couples_) n += c.hands[static_cast<std::size_t>(hand)].bound() ? 1 : 0;
    return n;
  }
  /// Force of its link on hand A of a doubly bound couple (pN); zero otherwise.
  template <int Dim>
  Vec<Dim> force_on_hand_a(const Objects<Dim>& objects, std::size_t couple) const {
    const CoupleState& c = couples_.at(couple);
    if (!c.doubly_bound()) return Vec<Dim>::Zero();
    return c.link(p_.stiffness, p_.rest_length).template force_on_a<Dim>(objects.positions());
  }

  // ---- direct placement (tests, restarts) -----------------------------------------------------
  /// Binds `hand` (0 = A, 1 = B) of `couple` to `fiber` at `abscissa` with the given unbinding
  /// counter. Checks the indices, the abscissa and min_loop.
  template <int Dim>
  void attach(const Objects<Dim>& objects, std::size_t couple, int hand, std::size_t fiber, double abscissa,
              double counter) {
    check_dimension<Dim>();
    check_hand(hand);
    if (couple >= couples_.size()) throw_parameter("couple index", couple, "< " + std::to_string(couples_.size()));
    if (fiber >= objects.num_fibers()) throw_parameter("fiber index", fiber, "< " + std::to_string(objects.num_fibers()));
    require_non_negative("unbinding counter", counter);
    const auto f = objects.fiber(fiber);
    f.interpolate(abscissa);  // throws if outside [0, L]
    const HandState& other = couples_[couple].hands[static_cast<std::size_t>(1 - hand)];
    if (!allowed(other, static_cast<std::uint32_t>(fiber), abscissa))
      throw_parameter("distance between the hands of a couple on one fiber (µm)", std::abs(abscissa - other.abscissa),
                      ">= min_loop " + detail::to_text(p_.min_loop));
    bind(objects, couples_[couple], hand, static_cast<std::uint32_t>(fiber), abscissa, counter);
  }
  /// As above, with a counter drawn from Exp(1).
  template <int Dim>
  void attach(const Objects<Dim>& objects, std::size_t couple, int hand, std::size_t fiber, double abscissa,
              RandomStream& random) {
    attach(objects, couple, hand, fiber, abscissa, draw_unbinding_counter(random));
  }
  /// Frees `hand` of `couple`.
  void detach(std::size_t couple, int hand) {
    check_hand(hand);
    couples_.at(couple).hands[static_cast<std::size_t>(hand)] = HandState{};
  }
  /// Replaces every couple's state (a restart): same count; each bound hand is re-attached
  /// through attach(), so indices, abscissas and min_loop are checked and caches rebuilt.
  template <int Dim>
  void set_states(const Objects<Dim>& objects, const std::vector<CoupleState>& states) {
    check_dimension<Dim>();
    if (states.size() != couples_.size()) throw_parameter("number of couple states", states.size(), std::to_string(couples_.size()));
    for (auto& c : couples_) c = CoupleState{};
    for (std::size_t i = 0; i < states.size(); ++i) {
      couples_[i].position = states[i].position;
      for (int h = 0; h < 2; ++h) {
        const HandState& s = states[i].hands[static_cast<std::size_t>(h)];
        if (s.bound()) attach(objects, i, h, s.fiber, s.abscissa, s.counter);
      }
    }
  }
  /// Sets the position of a couple (used while it is free, without fast diffusion).
  template <int Dim>
  void place(std::size_t couple, const Vec<Dim>& position) {
    check_dimension<Dim>();
    if (!position.allFinite()) throw error("Couples: couple position is not finite");
    for (int d = 0; d < Dim; ++d) couples_.at(couple).position[static_cast<std::size_t>(d)] = position[d];
  }

  // ---- effect hooks -----------------------------------------------------------------------------
  /// The farthest any hand searches: sizes the scene's segment grid.
  double binding_reach() const { return std::max(a_.binding_range, b_.binding_range); }

  template <int Dim>
  void prepare(Objects<Dim>& objects, const StepContext<Dim>&) {
    check_dimension<Dim>();
    links_.clear();
    tangents_.clear();
    for (const auto& c : couples_) {
      if (!c.doubly_bound()) continue;
      links_.push_back(c.link(p_.stiffness, p_.rest_length));
      if (p_.rest_length > 0) {
        tangents_.resize(tangents_.size() + Dim * Dim);
        links_.back().template tangent<Dim>(objects.positions(), tangents_.data() + tangents_.size() - Dim * Dim);
      }
    }
  }
  template <int Dim>
  void add_force(const Objects<Dim>& objects, Coordinates& f) const {
    // From the states themselves (not the prepared list), so it is right at any time.
    for (const auto& c : couples_)
      if (c.doubly_bound()) c.link(p_.stiffness, p_.rest_length).template add_force<Dim>(objects.positions(), f);
  }
  template <int Dim>
  void add_stiffness(const Objects<Dim>&, const Coordinates& v, Coordinates& out) const {
    if (p_.rest_length == 0) {
      for (const auto& l : links_) l.template add_stiffness<Dim>(v, out);
    } else {
      for (std::size_t i = 0; i < links_.size(); ++i) links_[i].template add_stiffness<Dim>(tangents_.data() + Dim * Dim * i, v, out);
    }
  }
  template <int Dim>
  void add_preconditioner(const Objects<Dim>&, BlockStiffness<Dim>& blocks) const {
    if (p_.rest_length == 0) {
      for (const auto& l : links_) l.template add_preconditioner<Dim>(blocks);
    } else {
      for (std::size_t i = 0; i < links_.size(); ++i) links_[i].template add_preconditioner<Dim>(tangents_.data() + Dim * Dim * i, blocks);
    }
  }
  /// g += each doubly bound link's random force of covariance kT(−K): the compensated noise's
  /// (integrate/noise_scheme.hpp), one stream per link in the prepared order.
  template <int Dim>
  void add_thermal_force(const Objects<Dim>& objects, const StepContext<Dim>& context, Coordinates& g) const {
    for (std::size_t i = 0; i < links_.size(); ++i) {
      RandomStream random = context.thermal_random(static_cast<std::uint32_t>(i));
      links_[i].template add_thermal_force<Dim>(objects.positions(), objects.medium().kT, random, g);
    }
  }
  /// Each link between two fibers, by its mean stiffness (the tangent's trace / Dim).
  template <int Dim>
  void add_fiber_couplings(const Objects<Dim>&, FiberCouplings<Dim>& couplings) const {
    for (std::size_t i = 0; i < links_.size(); ++i) {
      double k = p_.stiffness;
      if (p_.rest_length > 0) k = Eigen::Map<const Eigen::Matrix<double, Dim, Dim>>(tangents_.data() + Dim * Dim * i).trace() / Dim;
      couplings.add_link(links_[i], k);
    }
  }
  template <int Dim>
  double energy(const Objects<Dim>& objects) const {
    double e = 0;
    for (const auto& c : couples_)
      if (c.doubly_bound()) e += c.link(p_.stiffness, p_.rest_length).template energy<Dim>(objects.positions());
    return e;
  }

  template <int Dim>
  void after_step(Objects<Dim>& objects, const StepContext<Dim>& context) {
    check_dimension<Dim>();
    // The reservoir is the couples free at the start of the kinetics: one transition per step.
    pool_.clear();
    if (p_.fast_diffusion)
      for (std::size_t i = 0; i < couples_.size(); ++i)
        if (couples_[i].free()) pool_.push_back(static_cast<std::uint32_t>(i));

    // Couples on the threads of the enclosing with_threads: each changes its own state, from its
    // own stream; the grid, if any couple may search it, is built before, once.
    const SegmentGrid<Dim>* grid = may_search() ? &context.segment_grid() : nullptr;
    parallel_chunks(couples_.size(), couples_per_task, [&](std::size_t begin, std::size_t end) {
      std::vector<BindingCandidate> scratch;
      for (std::size_t i = begin; i < end; ++i) kinetics(objects, context, grid, i, scratch);
    });
    if (p_.fast_diffusion) bind_from_reservoir(objects, context);
  }

 private:
  static constexpr std::size_t couples_per_task = 256;
  // Whether a hand may look for a site this step (else the grid is not built).
  bool may_search() const {
    for (const auto& c : couples_) {
      const int bound = c.num_bound();
      if (bound == 1 || (bound == 0 && !p_.fast_diffusion)) return true;
    }
    return false;
  }
  // One couple after the step: its bound hands act or let go, a free hand may bind.
  template <int Dim>
  void kinetics(const Objects<Dim>& objects, const StepContext<Dim>& context, const SegmentGrid<Dim>* grid, std::size_t i,
                std::vector<BindingCandidate>& scratch) {
    const double dt = context.dt;
    CoupleState& c = couples_[i];
    const int bound = c.num_bound();
    if (bound == 0 && p_.fast_diffusion) return;
    RandomStream random = context.random(static_cast<std::uint32_t>(i));
    if (bound == 0) {
      const Vec<Dim> q = diffuse<Dim>(c, random, dt);
      const int hand = static_cast<int>(random.below(2));
      try_bind(objects, *grid, c, hand, q, random, dt, scratch);
      return;
    }
    const Vec<Dim> fa = bound == 2 ? c.link(p_.stiffness, p_.rest_length).template force_on_a<Dim>(objects.positions())
                                   : Vec<Dim>::Zero();
    const int searching = bound == 1 ? (c.hands[0].bound() ? 1 : 0) : -1;
    for (int h = 0; h < 2; ++h) {
      if (!c.hands[static_cast<std::size_t>(h)].bound()) continue;
      with_hand(h, [&](const auto& hand) { act(objects, c, h, hand, h == 0 ? fa : Vec<Dim>(-fa), dt); });
    }
    if (searching >= 0) {
      const HandState& holder = c.hands[static_cast<std::size_t>(1 - searching)];
      if (holder.bound())
        try_bind(objects, *grid, c, searching, holder.at.template position<Dim>(objects.positions()), random, dt, scratch);
    }
  }
  static void check_hand(int hand) {
    if (hand != 0 && hand != 1) throw_parameter("hand index", hand, "0 (hand A) or 1 (hand B)");
  }
  template <int Dim>
  void check_dimension() const {
    if constexpr (std::is_same_v<SpaceT, AnySpace>) {
      if (Dim != space_.dimension())
        throw error("Couples built in a space of dimension " + std::to_string(space_.dimension()) +
                    " used in a scene of dimension " + std::to_string(Dim));
    } else {
      static_assert(Dim == SpaceT::dimension, "Couples: its space's dimension is not the scene's");
    }
  }
  template <class F>
  void with_hand(int hand, F&& f) const {
    if (hand == 0) f(a_);
    else f(b_);
  }
  bool allowed(const HandState& other, std::uint32_t fiber, double abscissa) const {
    return !(other.bound() && other.fiber == fiber && std::abs(abscissa - other.abscissa) < p_.min_loop);
  }
  template <int Dim>
  void bind(const Objects<Dim>& objects, CoupleState& c, int hand, std::uint32_t fiber, double abscissa, double counter) {
    HandState& s = c.hands[static_cast<std::size_t>(hand)];
    s.fiber = fiber;
    s.abscissa = abscissa;
    s.counter = counter;
    s.at = objects.fiber(fiber).interpolate(abscissa);
  }
  // Frees a hand; the last hand to leave hands its position to the couple (no fast diffusion).
  template <int Dim>
  void unbind(const Objects<Dim>& objects, CoupleState& c, int hand) {
    HandState& s = c.hands[static_cast<std::size_t>(hand)];
    if (!c.hands[static_cast<std::size_t>(1 - hand)].bound()) {
      const Vec<Dim> q = s.at.template position<Dim>(objects.positions());
      for (int d = 0; d < Dim; ++d) c.position[static_cast<std::size_t>(d)] = q[d];
    }
    s = HandState{};
  }
  template <int Dim, class H>
  void act(const Objects<Dim>& objects, CoupleState& c, int h, const H& hand, const Vec<Dim>& force, double dt) {
    HandState& s = c.hands[static_cast<std::size_t>(h)];
    if (spend_unbinding_counter(s.counter, hand.unbinding.rate_at(force.norm()), dt)) return unbind(objects, c, h);
    const auto fiber = objects.fiber(s.fiber);
    if (!hand.activity.act(fiber, s.abscissa, force, dt)) {
      s.at = fiber.interpolate(s.abscissa);  // the last position is where the couple is left
      return unbind(objects, c, h);
    }
    s.at = fiber.interpolate(s.abscissa);
  }
  template <int Dim>
  void try_bind(const Objects<Dim>& objects, const SegmentGrid<Dim>& grid, CoupleState& c, int h, const Vec<Dim>& from,
                RandomStream& random, double dt, std::vector<BindingCandidate>& scratch) {
    with_hand(h, [&](const auto& hand) {
      if (hand.binding_rate == 0) return;
      const HandState& other = c.hands[static_cast<std::size_t>(1 - h)];
      const auto site = attempt_binding(objects, grid, from, hand.binding_range,
                                        binding_probability(hand.binding_rate, dt), random, scratch,
                                        [&](std::uint32_t f, double s) { return allowed(other, f, s); });
      if (site) bind(objects, c, h, site->fiber, site->abscissa, draw_unbinding_counter(random));
    });
  }
  // Brownian step of a free couple in its space (space/space.hpp: diffusion_step); places it
  // first, uniformly, if it has no position.
  template <int Dim>
  Vec<Dim> diffuse(CoupleState& c, RandomStream& random, double dt) {
    Vec<Dim> q;
    if (std::isnan(c.position[0])) {
      if constexpr (std::is_same_v<SpaceT, AnySpace>) q = space_.template random_point<Dim>(random);
      else q = space_.random_point(random);
    } else {
      const double sigma = std::sqrt(2 * p_.diffusion * dt);
      Vec<Dim> from, to;
      for (int d = 0; d < Dim; ++d) {
        from[d] = c.position[static_cast<std::size_t>(d)];
        to[d] = from[d] + sigma * random.gaussian();
      }
      if constexpr (std::is_same_v<SpaceT, AnySpace>) q = space_.template step<Dim>(from, to);
      else q = diffusion_step(space_, from, to);
    }
    for (int d = 0; d < Dim; ++d) c.position[static_cast<std::size_t>(d)] = q[d];
    return q;
  }
  template <int Dim>
  void bind_from_reservoir(const Objects<Dim>& objects, const StepContext<Dim>& context) {
    if (pool_.empty() || objects.num_fibers() == 0) return;
    RandomStream random = context.random(std::numeric_limits<std::uint32_t>::max());
    cumulative_.resize(objects.num_fibers());
    double total = 0;
    for (std::size_t f = 0; f < objects.num_fibers(); ++f) cumulative_[f] = (total += objects.fiber(f).length());
    const double free_couples = static_cast<double>(pool_.size());
    for (int h = 0; h < 2; ++h) {
      with_hand(h, [&](const auto& hand) {
        const double r = hand.binding_range;
        const double cross_section = Dim == 3 ? units::pi * r * r : 2 * r;
        const double mean = total * free_couples * cross_section * binding_probability(hand.binding_rate, context.dt) /
                            (2 * volume_);
        const auto sites = std::min<std::uint64_t>(random.poisson(mean), pool_.size());
        for (std::uint64_t k = 0; k < sites; ++k) {
          const double u = random.uniform() * total;
          const auto f = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin());
          const std::size_t fiber = std::min(f, objects.num_fibers() - 1);
          const double start = fiber == 0 ? 0.0 : cumulative_[fiber - 1];
          const double abscissa = std::clamp(u - start, 0.0, objects.fiber(fiber).length());
          const std::size_t j = random.below(static_cast<std::uint32_t>(pool_.size()));
          const std::uint32_t id = pool_[j];
          pool_[j] = pool_.back();
          pool_.pop_back();
          bind(objects, couples_[id], h, static_cast<std::uint32_t>(fiber), abscissa, draw_unbinding_counter(random));
        }
      });
    }
  }

  CouplesParameters p_;
  HandA a_;
  HandB b_;
  SpaceT space_;
  double volume_;  // the space's, kept: read at every step by the reservoir's binding
  std::vector<CoupleState> couples_;
  // Per-step work (not state): the prepared links and their tangents, scratch for the kinetics.
  std::vector<LinkSpring> links_;
  std::vector<double> tangents_;
  std::vector<std::uint32_t> pool_;
  std::vector<double> cumulative_;
};

/// Couples whose type names their space: CouplesIn<Sphere<3>, Hand<Binder>> in a 3D scene only.
template <class SpaceT, class HandA, class HandB = HandA>
using CouplesIn = Couples<HandA, HandB, SpaceT>;

/// The seed paper's two couple populations: α-actinin-like crosslinkers and myosin-like motors.
using Crosslinkers = Couples<Hand<Binder>>;
using Motors = Couples<Hand<Motor>>;

}  // namespace acto
