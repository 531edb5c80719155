#pragma once
// EliminatedSolve<Dim>: conjugate gradients on the Schur complement of the solids
// (integrate/solid_elimination.hpp): the solids' block factored exactly, CG on the fibers'
// coordinates packed, preconditioned by the fibers' blocks (and optionally their translations as
// a coarse space), then the solids' exact motion. Also factor_translations, the coarse space for
// a scene, which the body blocks' path shares. The method: docs/numerics.md.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include <Eigen/Core>

#include "acto/core/parallel.hpp"
#include "acto/integrate/anchored_links.hpp"
#include "acto/integrate/bicgstab.hpp"
#include "acto/integrate/body_block_preconditioner.hpp"
#include "acto/integrate/conjugate_gradient.hpp"
#include "acto/integrate/fiber_translations.hpp"
#include "acto/integrate/scene_blocks.hpp"
#include "acto/integrate/solid_elimination.hpp"
#include "acto/integrate/step_assembly.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/effect.hpp"
#include "acto/model/fiber_couplings.hpp"
#include "acto/model/solid_couplings.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// The fibers' translations as coarse space (fiber_translations.hpp) for the scene's effects,
/// from `blocks` before the fibers' blocks are factored, c = θτ; false when an effect whose
/// stiffness may join two fibers does not report how (add_fiber_couplings), or E is not
/// positive definite.
template <class Scene, int Dim, class FirstCoordinate>
bool factor_translations(const Scene& scene, BlockStiffness<Dim>& blocks, FiberCouplings<Dim>& couplings,
                         FiberTranslations<Dim>& translations, double c, FirstCoordinate&& first) {
  const auto& objects = scene.objects();
  couplings.reset(objects);
  bool known = true;
  scene.for_each_effect([&](const auto& e, std::uint32_t) {
    using E = std::decay_t<decltype(e)>;
    if constexpr (has_fiber_couplings<E, Dim>) e.add_fiber_couplings(objects, couplings);
    else if constexpr (has_stiffness<E, Dim> && joins_fibers<E>()) known = known && stiffness_on_solids_only(e);
  });
  return known && translations.factor(objects, blocks, couplings, c, first);
}

template <int Dim>
class EliminatedSolve {
 public:
  static constexpr int R = Objects<Dim>::rigid_dofs;

  /// Every solid's block A_ss = Ξ − θτ JᵀKJ factored (c = θτ), then the fibers' blocks on the
  /// reduced system, and with `coarse` the fibers' translations; false when the solids cannot be
  /// eliminated (none, an effect that does not say what its stiffness couples, A_ss not
  /// positive definite). `blocks`: scratch for the bodies' blocks.
  template <class Scene>
  bool prepare(const Scene& scene, BlockStiffness<Dim>& blocks, double c, bool coarse) {
    const auto& objects = scene.objects();
    coarse_ = false;
    if (objects.num_solids() == 0 || !solid_couplings_known(scene)) return false;
    elimination_.lay_out(objects);
    // The solids' factor is the longest serial part of the preparation: its ordering and layout
    // (from the terms between solids alone) run on this thread while the bodies' blocks are
    // accumulated on another, then its values while the fibers' blocks are factored there. Each
    // half reads what the other does not write.
    parallel_invoke([&] { elimination_.analyze(objects, couplings_, c); },
                    [&] {
                      blocks.reset(objects, [&](const BodyRef& body) { return body.kind == BodyRef::Kind::solid ? BlockForm::rigid : BlockForm::per_axis; });
                      accumulate_preconditioner_blocks(scene, blocks);
                    });
    const auto first = [&](std::size_t body) { return elimination_.reduced_first(body); };
    bool solids = false;
    parallel_invoke([&] { solids = elimination_.factor(objects, blocks, c); },
                    [&] {
                      if (coarse) coarse_ = factor_translations(scene, blocks, fiber_couplings_, translations_, c, first);
                      // The fibers' blocks precondition the reduced system (without them if one is not definite).
                      fiber_blocks_ = fiber_preconditioner_.factor_fibers(objects, blocks, c, first);
                    });
    coarse_ = solids && coarse_ && fiber_blocks_;
    fiber_blocks_ = solids && fiber_blocks_;
    return solids;
  }
  /// Whether the last solve had the fibers' blocks, and their translations as coarse space.
  bool fiber_blocks() const { return fiber_blocks_; }
  bool coarse() const { return coarse_; }
  /// The solids' factor's fill (SolidElimination::fill), which sets the path's cost.
  double fill() const { return elimination_.fill(); }

  /// Solves the prepared step for dx given preimage = M⁺ rhs (c = θτ): the reduced right-hand
  /// side, the iteration, then the solids' exact motion. Unconverged but finite with the fibers'
  /// blocks (a tolerance at the rounding floor of rᵀBr), it solves again with the mobility alone.
  template <class Scene>
  KrylovResult solve(const Scene& scene, const Eigen::VectorXd& preimage, double c, double threshold, int max_iterations,
                     ConjugateGradientWorkspace& work, Eigen::VectorXd& dx) {
    const auto& objects = scene.objects();
    const Eigen::Index n = objects.positions().size();
    reduce(scene, preimage, c);
    const bool rigid = gather_anchored(scene);
    // On the rigid path the effects that remain join no solid to a fiber and see zero on the
    // solids, so they leave work_'s solids' entries at zero: only the fibers' are cleared there.
    if (rigid) work_.setZero(n);
    auto schur = [&](const Eigen::VectorXd& p, Eigen::VectorXd& out) { schur_product(scene, rigid, c, p, out); };
    auto mobility = [&](const Eigen::VectorXd& f, Eigen::VectorXd& out) { elimination_.apply_mobility(objects, f, out); };
    KrylovResult result;
    int spent = 0;
    if (fiber_blocks_) {
      result = conjugate_gradient(work, schur, mobility, c, reduced_rhs_, reduced_preimage_, reduced_x_, threshold, max_iterations,
                                  [&](const Eigen::VectorXd& r, Eigen::VectorXd& z, Eigen::VectorXd& u) {
                                    fiber_preconditioner_.apply(objects, r, z, u, coarse_ ? translations_.translations(r) : nullptr);
                                  });
      if (!result.converged && !result.breakdown && std::isfinite(result.residual)) {
        fiber_blocks_ = coarse_ = false;
        spent = result.iterations;
      }
    }
    if (!fiber_blocks_) {
      result = conjugate_gradient(work, schur, mobility, c, reduced_rhs_, reduced_preimage_, reduced_x_, threshold, max_iterations);
      result.iterations += spent;
    }
    if (result.converged) expand(scene, preimage, c, dx);
    return result;
  }

 private:
  // Whether every effect's stiffness says what it couples: the solids' own blocks whole
  // (add_preconditioner), and the terms between solids (add_solid_couplings), gathered.
  template <class Scene>
  bool solid_couplings_known(const Scene& scene) {
    const auto& objects = scene.objects();
    couplings_.reset(objects);
    bool known = true;
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      using E = std::decay_t<decltype(e)>;
      if constexpr (has_stiffness<E, Dim>) {
        if constexpr (!has_preconditioner<E, Dim>) known = false;
        else if constexpr (couples_solids<E>()) {
          if constexpr (has_solid_couplings<E, Dim>) e.add_solid_couplings(objects, couplings_);
          else known = false;
        }
      }
    });
    return known;
  }
  // out += K_c v, K_c the effects whose stiffness may couple a solid to another body.
  template <class Scene>
  static void add_coupling(const Scene& scene, const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      using E = std::decay_t<decltype(e)>;
      if constexpr (has_stiffness<E, Dim> && couples_solids<E>()) e.add_stiffness(scene.objects(), v, out);
    });
  }
  // out's fibers' entries += K_yc v, v zero on the fibers: the same effects, through their
  // cheaper product onto the fibers where they have one.
  template <class Scene>
  static void add_coupling_to_fibers(const Scene& scene, const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      using E = std::decay_t<decltype(e)>;
      if constexpr (has_stiffness_on_fibers<E, Dim> && couples_solids<E>()) e.add_stiffness_on_fibers(scene.objects(), v, out);
      else if constexpr (has_stiffness<E, Dim> && couples_solids<E>()) e.add_stiffness(scene.objects(), v, out);
    });
  }
  // The reduced right-hand side: g = (M⁺b)_y + c K_ys J A_ss⁻¹ h, and M_y g. fibers_only_ and
  // solids_only_ hold vectors on the point layout that are zero on the solids or on the fibers:
  // the fibers' part of an iterate, the solids' response to it.
  template <class Scene>
  void reduce(const Scene& scene, const Eigen::VectorXd& preimage, double c) {
    const auto& objects = scene.objects();
    const Eigen::Index n = objects.positions().size();
    fibers_only_.setZero(n);
    solids_only_.setZero(n);
    elimination_.solve_solids(objects, &preimage, nullptr, c, solids_only_);
    work_.setZero(n);
    add_coupling_to_fibers(scene, solids_only_, work_);
    work_ = preimage + c * work_;
    elimination_.gather(work_, reduced_preimage_);
    elimination_.apply_mobility(objects, reduced_preimage_, reduced_rhs_);
  }
  // When every effect that joins solids to fibers gives its springs (anchored_links), the
  // solids' loads and motions are taken in rigid coordinates, spring by spring, without a pass
  // over the solids' points (AnchoredLinks): true then, the springs gathered.
  template <class Scene>
  bool gather_anchored(const Scene& scene) {
    anchored_.clear();
    bool rigid = true;
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      using E = std::decay_t<decltype(e)>;
      if constexpr (has_anchored_links<E>) anchored_.add(scene.objects(), e.anchored_links());
      else if constexpr (has_stiffness<E, Dim>) rigid = rigid && !couples_solids_to_fibers(e);
    });
    return rigid;
  }
  // out = S p = M_y⁺p − c K_eff p, K_eff p = K_yy p + K_ys J y with y = c A_ss⁻¹ Jᵀ K_sy p: one
  // full product on the fibers' part (its solids' entries are K_sy p), one of the coupling
  // effects on the solids' response. On the rigid path the effects whose terms are on solids
  // alone (the paper's steric spheres) would add only zeros: skipped.
  template <class Scene>
  void schur_product(const Scene& scene, bool rigid, double c, const Eigen::VectorXd& p, Eigen::VectorXd& out) {
    const auto& objects = scene.objects();
    elimination_.scatter(p, fibers_only_);
    if (rigid) {
      loads_.setZero(static_cast<Eigen::Index>(R * objects.num_solids()));
      anchored_.take_loads(fibers_only_, loads_);
      loads_ *= c;
      // The solids' response (the factor's solve, serial, on this thread: the factor's blocks
      // are in its cache) and the fibers' own terms on another: they write apart, into motions_
      // and into work_.
      parallel_invoke([&] { elimination_.solve_rigid(loads_, motions_); },
                      [&] {
                        elimination_.clear_fibers(work_);
                        scene.for_each_effect([&](const auto& e, std::uint32_t) {
                          using E = std::decay_t<decltype(e)>;
                          if constexpr (has_stiffness<E, Dim> && !has_anchored_links<E>)
                            if (!stiffness_on_solids_only(e)) e.add_stiffness(objects, fibers_only_, work_);
                        });
                      });
      anchored_.add_product(motions_, work_);
    } else {
      StepAssembly::stiffness(scene, fibers_only_, work_);
      elimination_.solve_solids(objects, nullptr, &work_, c, solids_only_);
      add_coupling_to_fibers(scene, solids_only_, work_);
    }
    elimination_.gather(work_, out);
  }
  // dx from the reduced answer: the fibers' part, then the solids' exact motion
  // w = A_ss⁻¹ (h − A_sy y).
  template <class Scene>
  void expand(const Scene& scene, const Eigen::VectorXd& preimage, double c, Eigen::VectorXd& dx) {
    const Eigen::Index n = scene.objects().positions().size();
    dx.setZero(n);
    elimination_.scatter(reduced_x_, dx);
    work_.setZero(n);
    add_coupling(scene, dx, work_);  // K_sy x: only the solids' entries are read
    elimination_.solve_solids(scene.objects(), &preimage, &work_, c, dx);
  }

  SolidCouplings<Dim> couplings_;
  SolidElimination<Dim> elimination_;
  BodyBlockPreconditioner<Dim> fiber_preconditioner_;  // the fibers' blocks, on the reduced layout
  FiberCouplings<Dim> fiber_couplings_;
  FiberTranslations<Dim> translations_;                // the coarse space, on the reduced layout
  AnchoredLinks<Dim> anchored_;                        // the product's springs to solids
  bool fiber_blocks_ = false;
  bool coarse_ = false;
  Eigen::VectorXd work_, fibers_only_, solids_only_, reduced_preimage_, reduced_rhs_, reduced_x_;
  Eigen::VectorXd loads_, motions_;  // the solids' rigid loads and motions in the product
};

}  // namespace acto
