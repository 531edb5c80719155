#pragma once
// GraftedSingles<Dim, Hand>: singles grafted to fixed points of space (docs/model.md): each a hand
// on a Hookean link of rest length 0 to its anchor, which never moves (a coverslip, a bead held
// still, a cell's cortex). A carpet of motors is the motility (gliding) assay: anchors from
// space/grafting.hpp (carpet_points, surface_points) or any list of points.
//
// Mechanics: every bound single is a GroundLink (link/ground_link.hpp) from its hand's
// interpolated position to its anchor, implicit in the solve: its force, its Jacobian −k c cᵀ on
// the hand's two flanking points, and the same terms in the fiber's preconditioner block. It
// joins no two bodies, so every solve path stays open.
//
// Kinetics, after each mechanical step, from the link forces at the new positions, as the
// multilinkers' singles (effect/multilinkers.hpp) and the couples do: each single draws from its
// own random stream (index = single), so the outcome does not depend on the visiting order, and
// makes at most one transition per step. A bound hand spends its Exp(1) counter at koff(|f|) τ and
// detaches below 0, else acts (a motor walks by its force–velocity law, hand/motor.hpp, f its
// link's force on it); a free hand tests the segments within its range of its anchor by
// Cytosim's rule (hand/binding.hpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/random.hpp"
#include "acto/core/vector.hpp"
#include "acto/hand/binding.hpp"
#include "acto/hand/hand.hpp"
#include "acto/link/grafted_single.hpp"
#include "acto/link/ground_link.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/step_context.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// What a user sets for a population of grafted singles (beyond its hand and anchors).
struct GraftedSinglesParameters {
  double stiffness = 100;  ///< link stiffness k (pN/µm)

  void validate() const { require_positive("GraftedSingles stiffness (pN/µm)", stiffness); }
};

/// One grafted single as a user reads it (GraftedSingles::view).
template <int Dim>
struct GraftedSingleView {
  Vec<Dim> anchor = Vec<Dim>::Zero();  ///< where it is grafted (µm)
  bool bound = false;
  std::uint32_t fiber = HandState::no_fiber;  ///< the fiber its hand holds, while bound
  double abscissa = 0;                        ///< where on it (µm from the minus end)
  double lifetime = 0;                        ///< how long it has been bound (s; 0 when free)
  Vec<Dim> hand = Vec<Dim>::Zero();           ///< its hand's position (µm; the anchor when free)
  Vec<Dim> force = Vec<Dim>::Zero();          ///< its link's force on the hand, −k (hand − anchor) (pN)
};

template <int Dim, class HandT = Hand<Motor>>
  requires valid_dimension<Dim> && is_hand<HandT>
class GraftedSingles {
 public:
  static constexpr std::string_view name = "GraftedSingles";
  static constexpr int dimension = Dim;
  static constexpr bool stiffness_couples_solids = false;  // each link acts within its hand's fiber
  static constexpr bool stiffness_joins_fibers = false;
  using hand_type = HandT;

  /// A single at every anchor (µm), all free.
  GraftedSingles(const std::vector<Vec<Dim>>& anchors, HandT hand, GraftedSinglesParameters parameters = {})
      : p_(parameters), hand_(hand) {
    p_.validate();
    hand_.validate("GraftedSingles hand");
    if (!(anchors.size() < std::numeric_limits<std::uint32_t>::max()))
      throw_parameter("GraftedSingles count", anchors.size(), "< 2^32 - 1");
    singles_.resize(anchors.size());
    for (std::size_t i = 0; i < anchors.size(); ++i) {
      if (!anchors[i].allFinite()) throw_parameter("GraftedSingles anchor index (not finite)", i, "finite anchors");
      for (int d = 0; d < Dim; ++d) singles_[i].anchor[static_cast<std::size_t>(d)] = anchors[i][d];
    }
  }

  // ---- observables ------------------------------------------------------------------------------
  const GraftedSinglesParameters& parameters() const { return p_; }
  const HandT& hand() const { return hand_; }
  std::size_t size() const { return singles_.size(); }
  const std::vector<GraftedSingleState>& states() const { return singles_; }
  Vec<Dim> anchor(std::size_t i) const { return to_vec(singles_.at(i).anchor); }
  std::size_t num_bound() const {
    std::size_t n = 0;
    for (const auto& s : singles_) n += s.bound() ? 1 : 0;
    return n;
  }
  /// The simulated time of the last kinetics (s): lifetimes are counted to it.
  double time() const { return now_; }
  /// Single i as a user reads it: anchor, hand, lifetime so far, force.
  GraftedSingleView<Dim> view(const Objects<Dim>& objects, std::size_t i) const {
    const GraftedSingleState& s = singles_.at(i);
    GraftedSingleView<Dim> v;
    v.anchor = v.hand = to_vec(s.anchor);
    if (!s.bound()) return v;
    v.bound = true;
    v.fiber = s.hand.fiber;
    v.abscissa = s.hand.abscissa;
    v.lifetime = now_ - s.bound_at;
    v.hand = s.hand.at.template position<Dim>(objects.positions());
    v.force = s.link(p_.stiffness).template force<Dim>(objects.positions());
    return v;
  }
  /// Every bound single's view, in order.
  std::vector<GraftedSingleView<Dim>> bound_views(const Objects<Dim>& objects) const {
    std::vector<GraftedSingleView<Dim>> out;
    for (std::size_t i = 0; i < singles_.size(); ++i)
      if (singles_[i].bound()) out.push_back(view(objects, i));
    return out;
  }
  /// The sum of the links' forces on the fibers (pN): what the singles push the fibers with.
  Vec<Dim> total_force(const Objects<Dim>& objects) const {
    Vec<Dim> f = Vec<Dim>::Zero();
    for (const auto& s : singles_)
      if (s.bound()) f += s.link(p_.stiffness).template force<Dim>(objects.positions());
    return f;
  }

  // ---- direct placement (tests, restarts) ---------------------------------------------------------
  /// Binds single i to `fiber` at `abscissa` with this unbinding counter, bound since now.
  void attach(const Objects<Dim>& objects, std::size_t i, std::size_t fiber, double abscissa, double counter) {
    if (i >= singles_.size()) throw_parameter("grafted single index", i, "< " + std::to_string(singles_.size()));
    if (fiber >= objects.num_fibers()) throw_parameter("fiber index", fiber, "< " + std::to_string(objects.num_fibers()));
    require_non_negative("unbinding counter", counter);
    bind(objects, singles_[i], static_cast<std::uint32_t>(fiber), abscissa, counter, now_);
  }
  void detach(std::size_t i) { singles_.at(i).hand = HandState{}; }

  // ---- checkpoint: the clock, every single's hand and when it bound (its anchor checked) ----------
  template <class Writer>
  void save(Writer& w) const {
    w.write(now_);
    w.write(static_cast<std::uint64_t>(singles_.size()));
    for (const auto& s : singles_) {
      for (int d = 0; d < Dim; ++d) w.write(s.anchor[static_cast<std::size_t>(d)]);
      w.write(s.hand.fiber);
      w.write(s.hand.abscissa);
      w.write(s.hand.counter);
      w.write(static_cast<std::uint64_t>(s.hand.at.point));
      w.write(s.hand.at.weight);
      w.write(s.bound_at);
    }
  }
  template <class Reader>
  void load(Reader& r) {
    now_ = r.template read<double>("grafted singles' time");
    r.expect(r.template read<std::uint64_t>("grafted singles"), static_cast<std::uint64_t>(singles_.size()), "grafted singles");
    for (auto& s : singles_) {
      for (int d = 0; d < Dim; ++d)
        r.expect(r.template read<double>("grafted anchor"), s.anchor[static_cast<std::size_t>(d)], "grafted anchor");
      s.hand.fiber = r.template read<std::uint32_t>("hand fiber");
      s.hand.abscissa = r.template read<double>("hand abscissa");
      s.hand.counter = r.template read<double>("hand counter");
      s.hand.at.point = static_cast<std::size_t>(r.template read<std::uint64_t>("hand point"));
      s.hand.at.weight = r.template read<double>("hand weight");
      s.bound_at = r.template read<double>("bound since");
    }
  }

  // ---- effect hooks -------------------------------------------------------------------------------
  double binding_reach() const { return hand_.binding_range; }

  template <int D>
  void prepare(Objects<D>&, const StepContext<D>&) {
    check<D>();
    links_.clear();
    for (const auto& s : singles_)
      if (s.bound()) links_.push_back(s.link(p_.stiffness));
  }
  template <int D>
  void add_force(const Objects<D>& objects, Coordinates& f) const {
    check<D>();
    // From the states (not the prepared list), so it is right at any time.
    for (const auto& s : singles_)
      if (s.bound()) s.link(p_.stiffness).template add_force<Dim>(objects.positions(), f);
  }
  template <int D>
  void add_stiffness(const Objects<D>&, const Coordinates& v, Coordinates& out) const {
    check<D>();
    for (const auto& l : links_) l.template add_stiffness<Dim>(v, out);
  }
  /// g += each bound single's random force of covariance kT(−K): the compensated noise's
  /// (integrate/noise_scheme.hpp), one stream per link in the prepared order.
  template <int D>
  void add_thermal_force(const Objects<D>& objects, const StepContext<D>& context, Coordinates& g) const {
    check<D>();
    for (std::size_t i = 0; i < links_.size(); ++i) {
      RandomStream random = context.thermal_random(static_cast<std::uint32_t>(i));
      links_[i].template add_thermal_force<Dim>(objects.medium().kT, random, g);
    }
  }
  template <int D>
  void add_preconditioner(const Objects<D>&, BlockStiffness<D>& blocks) const {
    check<D>();
    for (const auto& l : links_) l.template add_preconditioner<Dim>(blocks);
  }
  template <int D>
  double energy(const Objects<D>& objects) const {
    check<D>();
    double e = 0;
    for (const auto& s : singles_)
      if (s.bound()) e += s.link(p_.stiffness).template energy<Dim>(objects.positions());
    return e;
  }

  template <int D>
  void after_step(Objects<D>& objects, const StepContext<D>& context) {
    check<D>();
    const double dt = context.dt;
    now_ = context.time + dt;
    const double probability = binding_probability(hand_.binding_rate, dt);
    const SegmentGrid<Dim>* grid = nullptr;
    for (std::size_t i = 0; i < singles_.size(); ++i) {
      GraftedSingleState& s = singles_[i];
      RandomStream random = context.random(static_cast<std::uint32_t>(i));
      if (s.bound()) {
        const Vec<Dim> force = s.link(p_.stiffness).template force<Dim>(objects.positions());
        hold_on(hand_, s.hand, objects.fiber(s.hand.fiber), force, dt);
      } else if (hand_.binding_rate > 0 && objects.num_fibers() > 0) {
        if (!grid) grid = &context.segment_grid();
        if (const auto site = attempt_binding(objects, *grid, to_vec(s.anchor), hand_.binding_range, probability, random, scratch_))
          bind(objects, s, site->fiber, site->abscissa, draw_unbinding_counter(random), now_);
      }
    }
  }

 private:
  template <int D>
  static void check() {
    static_assert(D == Dim, "GraftedSingles<Dim> in a scene of another dimension");
  }
  static Vec<Dim> to_vec(const std::array<double, 3>& a) {
    Vec<Dim> v;
    for (int d = 0; d < Dim; ++d) v[d] = a[static_cast<std::size_t>(d)];
    return v;
  }
  static void bind(const Objects<Dim>& objects, GraftedSingleState& s, std::uint32_t fiber, double abscissa, double counter,
                   double now) {
    bind_hand(objects, s.hand, fiber, abscissa, counter);
    s.bound_at = now;
  }

  GraftedSinglesParameters p_;
  HandT hand_;
  double now_ = 0;
  std::vector<GraftedSingleState> singles_;
  // Per-step work (not state): the prepared links, scratch for the binding search.
  std::vector<GroundLink> links_;
  std::vector<BindingCandidate> scratch_;
};

}  // namespace acto
