#pragma once
// BodyBlockPreconditioner<Dim>: block Jacobi for the conjugate-gradient step (Saad, Iterative
// Methods, 2nd ed., §10.1): on each body the exact inverse of its own block of the symmetric
// system (M⁺ − cK) x = M⁺b (integrate/conjugate_gradient.hpp), c = θτ, over the motions the body
// can take, every term that joins it to another body left out.
//   fiber: motions along its segment constraints J z = 0 (J the unit segment directions at x₀,
//     as in the mobility's projection P), K ≈ K̄ ⊗ I (BlockForm::per_axis). The block's inverse on
//     those motions is the constrained (KKT) solve
//         z = A⁻¹r − A⁻¹Jᵀ (J A⁻¹ Jᵀ)⁻¹ J A⁻¹ r,   A = μ⁻¹ − cK̄ (n × n, per axis),
//     (Nocedal & Wright, Numerical Optimization, 2nd ed., §16.1), O(n²) per fiber and axis.
//   solid: its rigid motions z = J w, w = (Ξ − c JᵀK J)⁻¹ Jᵀ r (BlockForm::rigid).
// It also gives u = M⁺z, which CG carries to form pᵀ(M⁺ − cK)p without applying M⁺: z/μ on a
// fiber (z satisfies its constraints), J (JᵀJ)⁻¹ Ξ w on a solid (Objects::apply_mobility_preimage).
// The constrained solve matters: without it (A⁻¹ alone, projected) CG needs about twice the
// iterations on the paper scene. The fibers' blocks alone (factor_fibers) precondition the
// system left when the solids are eliminated (integrate/eliminated_solve.hpp).
#include <atomic>
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "acto/core/cpu_dispatch.hpp"
#include "acto/core/parallel.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/integrate/small_inverse.hpp"
#include "acto/object/objects.hpp"

namespace acto {

template <int Dim>
class BodyBlockPreconditioner {
 public:
  static constexpr int R = Objects<Dim>::rigid_dofs;

  /// Factors every body's block from `blocks` (per_axis for fibers, rigid for solids, as the
  /// effects' add_preconditioner filled them); false when one is not positive definite (a
  /// stiffness that is not negative semi-definite): then the caller does without.
  bool factor(const Objects<Dim>& objects, BlockStiffness<Dim>& blocks, double c) {
    return factor(objects, blocks, c, [&](std::size_t b) { return Dim * objects.bodies()[b].first_point; }, true);
  }
  /// The fibers' blocks alone, for vectors that hold only the fibers' coordinates, body b's
  /// starting at first_coordinate(b) (the solids eliminated: integrate/solid_elimination.hpp).
  template <class FirstCoordinate>
  bool factor_fibers(const Objects<Dim>& objects, BlockStiffness<Dim>& blocks, double c, FirstCoordinate&& first_coordinate) {
    return factor(objects, blocks, c, first_coordinate, false);
  }

  /// z = B r and u = M⁺z, B the blocks' inverses (r, z, u on the layout the blocks were factored
  /// for: every point, or the fibers' alone). With `shift` (Dim values per body, read on the
  /// fibers'), each fiber's z also moves by its translation there, in the same pass: z = B r + t
  /// (a coarse correction, integrate/fiber_translations.hpp; a translation keeps the constraints,
  /// so u = M⁺z still).
  void apply(const Objects<Dim>& objects, const Eigen::VectorXd& r, Eigen::VectorXd& z, Eigen::VectorXd& u,
             const double* shift = nullptr) const {
    z.resize(r.size());
    u.resize(r.size());
    // Bodies and groups on the threads of the enclosing with_threads: each writes its own entries.
    const auto& bodies = objects.bodies();
    parallel_chunks(bodies.size(), 64, [&](std::size_t begin, std::size_t end) {
      for (std::size_t b = begin; b < end; ++b) apply_body(objects, b, r, z, u, shift);
    });
    parallel_chunks(groups_.size(), 16, [&](std::size_t begin, std::size_t end) {
      if (shift) detail::with_avx2([&] { apply_groups<true>(begin, end, r.data(), z.data(), u.data(), shift); });
      else detail::with_avx2([&] { apply_groups<false>(begin, end, r.data(), z.data(), u.data(), shift); });
    });
  }

 private:
  template <class FirstCoordinate>
  bool factor(const Objects<Dim>& objects, BlockStiffness<Dim>& blocks, double c, FirstCoordinate&& first_coordinate,
              bool with_solids) {
    const auto& bodies = objects.bodies();
    with_solids_ = with_solids;
    entries_.assign(bodies.size(), Entry{});
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (bodies[b].kind == BodyRef::Kind::solid && !with_solids) continue;
      entries_[b].first = first_coordinate(b);
      entries_[b].points = bodies[b].num_points;
    }
    form_groups(bodies);
    // values_ holds the bodies outside groups, each at its offset; a grouped fiber's go to its lane.
    std::size_t size = 0;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      Entry& e = entries_[b];
      e.offset = size;
      if (bodies[b].kind == BodyRef::Kind::fiber) size += e.in_group ? 0 : fiber_values(e.points);
      else if (with_solids) size += 2 * R * R;
    }
    values_.resize(size);
    // Bodies on the threads of the enclosing with_threads: each writes its own values.
    std::atomic<bool> factored{true};
    parallel_chunks(bodies.size(), 32, [&](std::size_t begin, std::size_t end) {
      std::vector<double> scratch;  // a grouped fiber's values on their way to its lane
      for (std::size_t b = begin; b < end; ++b)
        if (!factor_body(objects, blocks, b, c, scratch)) factored = false;
    });
    return factored;
  }
  // One body's block factored into values_ (or its group's lane): false if it is not definite.
  bool factor_body(const Objects<Dim>& objects, BlockStiffness<Dim>& blocks, std::size_t b, double c, std::vector<double>& scratch) {
    const BodyRef& body = objects.bodies()[b];
    Entry& e = entries_[b];
    const auto k = blocks.block(b);
    if (body.kind == BodyRef::Kind::solid) {
      if (!with_solids_) return true;
      return blocks.form(b) == BlockForm::rigid && factor_solid(objects, body.index, k, c, values_.data() + e.offset);
    }
    if (blocks.form(b) != BlockForm::per_axis) return false;
    if (!e.in_group) return factor_fiber(objects, body, k, c, e, values_.data() + e.offset);
    scratch.resize(fiber_values(e.points));
    if (!factor_fiber(objects, body, k, c, e, scratch.data())) return false;
    to_lanes(e, scratch.data());
    return true;
  }
  struct Entry {
    std::size_t first = 0, points = 0, offset = 0;  // first coordinate, point count, in values_
    double mobility = 0;                             // a fiber's μ per point
    bool in_group = false;                           // factored into a group's lanes (below)
    std::size_t group = 0, lane = 0;
  };
  // Groups of `lanes` fibers with the same fixed point count whose coordinates follow each other
  // (consecutive bodies: every fiber of the paper scene): their blocks are stored interleaved,
  // entry by entry, and applied together, each lane doing one fiber's arithmetic in the same
  // order as apply_fiber (the same values bit for bit), so that the kernel runs in SIMD lanes.
  static constexpr std::size_t lanes = 4;
  struct Group {
    std::size_t first = 0, points = 0, offset = 0;  // lane 0's first coordinate, points per fiber, in lane_values_
    std::size_t body = 0;                           // lane 0's body (lane w's is body + w)
  };
  static constexpr std::size_t fiber_values(std::size_t n) { return n * n + (n - 1) * (n - 1) + Dim * (n - 1); }
  void form_groups(const std::vector<BodyRef>& bodies) {
    groups_.clear();
    std::size_t size = 0;
    auto joins = [&](std::size_t b, std::size_t w) {
      const Entry &e = entries_[b], &lead = entries_[b - w];
      return bodies[b].kind == BodyRef::Kind::fiber && e.points == lead.points && e.first == lead.first + w * Dim * lead.points;
    };
    for (std::size_t b = 0; b + lanes <= bodies.size();) {
      std::size_t w = 0;
      if (bodies[b].kind == BodyRef::Kind::fiber && entries_[b].points >= 2 && entries_[b].points <= 8)
        while (w < lanes && joins(b + w, w)) ++w;
      if (w < lanes) {
        ++b;
        continue;
      }
      groups_.push_back({entries_[b].first, entries_[b].points, size, b});
      for (w = 0; w < lanes; ++w) {
        Entry& e = entries_[b + w];
        e.in_group = true;
        e.group = groups_.size() - 1;
        e.lane = w;
      }
      size += lanes * (fiber_values(entries_[b].points) + 1);  // the values, then each lane's drag
      b += lanes;
    }
    lane_values_.resize(size);
  }
  // A grouped fiber's values, factored into `values`, moved into its lane.
  void to_lanes(const Entry& e, const double* values) {
    const Group& g = groups_[e.group];
    const std::size_t count = fiber_values(e.points);
    double* out = lane_values_.data() + g.offset + e.lane;
    for (std::size_t i = 0; i < count; ++i) out[i * lanes] = values[i];
    out[count * lanes] = 1 / e.mobility;
  }
  // values_ per fiber: A⁻¹ (n², row-major), (J A⁻¹ Jᵀ)⁻¹ ((n−1)²), the unit segment directions
  // (Dim (n−1)); per solid: C = (Ξ − cJᵀKJ)⁻¹ and (JᵀJ)⁻¹ Ξ C (R² each, row-major).
  bool factor_fiber(const Objects<Dim>& objects, const BodyRef& body, const Eigen::Map<Eigen::MatrixXd>& kbar, double c,
                    Entry& e, double* values) {
    switch (body.num_points) {
      case 2: return factor_fiber<2>(objects, body, kbar, c, e, values);
      case 3: return factor_fiber<3>(objects, body, kbar, c, e, values);
      case 4: return factor_fiber<4>(objects, body, kbar, c, e, values);
      case 5: return factor_fiber<5>(objects, body, kbar, c, e, values);
      case 6: return factor_fiber<6>(objects, body, kbar, c, e, values);
      case 7: return factor_fiber<7>(objects, body, kbar, c, e, values);
      case 8: return factor_fiber<8>(objects, body, kbar, c, e, values);
      default: return factor_fiber<0>(objects, body, kbar, c, e, values);
    }
  }
  // Fixed sizes for the common fibers, as in apply_fiber: no allocation, unrolled kernels
  // (Gauss–Jordan in place of dynamic-size LLTs, several times cheaper).
  template <int Fixed>
  bool factor_fiber(const Objects<Dim>& objects, const BodyRef& body, const Eigen::Map<Eigen::MatrixXd>& kbar, double c,
                    Entry& e, double* values) {
    const auto fiber = objects.fiber(body.index);
    const std::size_t n = body.num_points, s = n - 1;
    e.mobility = static_cast<double>(n) / fiber.drag();
    double* inverse = values;
    double* schur = inverse + n * n;
    double* d = schur + s * s;
    // A = μ⁻¹ − cK̄ (symmetric, so K̄'s column-major storage reads as row-major), inverted.
    for (std::size_t i = 0; i < n * n; ++i) inverse[i] = -c * kbar.data()[i];
    for (std::size_t i = 0; i < n; ++i) inverse[i * n + i] += 1 / e.mobility;
    if (!invert_positive_definite_in_place<Fixed>(inverse, static_cast<int>(n))) return false;
    for (std::size_t i = 0; i < s; ++i) {
      const Vec<Dim> step = objects.point(body.first_point + i + 1) - objects.point(body.first_point + i);
      Eigen::Map<Vec<Dim>>(d + Dim * i) = step / step.norm();
    }
    // (J A⁻¹ Jᵀ)_ji = (d_j·d_i)(A⁻¹_{j+1,i+1} − A⁻¹_{j+1,i} − A⁻¹_{j,i+1} + A⁻¹_{j,i}).
    for (std::size_t j = 0; j < s; ++j)
      for (std::size_t i = 0; i < s; ++i) {
        double dot = 0;
        for (int k = 0; k < Dim; ++k) dot += d[Dim * j + k] * d[Dim * i + k];
        schur[j * s + i] = dot * (inverse[(j + 1) * n + i + 1] - inverse[(j + 1) * n + i] - inverse[j * n + i + 1] + inverse[j * n + i]);
      }
    return invert_positive_definite_in_place<Fixed ? Fixed - 1 : 0>(schur, static_cast<int>(s));
  }
  bool factor_solid(const Objects<Dim>& objects, std::size_t solid, const Eigen::Map<Eigen::MatrixXd>& jkj, double c, double* values) {
    using Square = Eigen::Matrix<double, R, R, Eigen::RowMajor>;
    const auto drag = objects.solid_drag(solid);
    Eigen::Map<Square> inverse(values), preimage(values + R * R);
    inverse = -c * jkj;  // symmetric: either storage order
    inverse.diagonal() += drag;
    if (!invert_positive_definite_in_place<R>(inverse.data())) return false;
    // (JᵀJ)⁻¹ Ξ C column by column, a collinear solid's motionless rotation made to count as the
    // preimage has it (Objects::GramSolver).
    const auto& gram = objects.gram(solid);
    for (int k = 0; k < R; ++k) preimage.col(k) = gram.solve(drag.cwiseProduct(inverse.col(k)));
    return true;
  }
  // y = (A⁻¹ ⊗ I) r; λ = (J A⁻¹ Jᵀ)⁻¹ J y; z = y − (A⁻¹ ⊗ I) Jᵀλ; u = z/μ. Fixed sizes for
  // the common fibers (the paper's have 6 points): the loops unroll.
  // shift: the fiber's translation added to z, or none.
  void apply_fiber(const Entry& e, const double* r, double* z, double* u, const double* shift) const {
    switch (e.points) {
      case 2: return apply_fiber<2>(e, r, z, u, shift);
      case 3: return apply_fiber<3>(e, r, z, u, shift);
      case 4: return apply_fiber<4>(e, r, z, u, shift);
      case 5: return apply_fiber<5>(e, r, z, u, shift);
      case 6: return apply_fiber<6>(e, r, z, u, shift);
      case 7: return apply_fiber<7>(e, r, z, u, shift);
      case 8: return apply_fiber<8>(e, r, z, u, shift);
      default: return apply_fiber<0>(e, r, z, u, shift);
    }
  }
  template <std::size_t Fixed>
  void apply_fiber(const Entry& e, const double* r, double* z, double* u, const double* shift) const {
    const std::size_t n = Fixed ? Fixed : e.points, s = n - 1;
    const double* inverse = values_.data() + e.offset;
    const double* schur_inverse = inverse + n * n;
    const double* d = schur_inverse + s * s;
    constexpr std::size_t stack = Fixed ? Fixed : 1;
    double y_fixed[Dim * stack], t_fixed[stack], lambda_fixed[stack];
    thread_local std::vector<double> scratch;  // long fibers' work, one per thread (bodies run in parallel)
    if constexpr (!Fixed) scratch.resize(Dim * n + 2 * s);
    double* y = Fixed ? y_fixed : scratch.data();
    double* t = Fixed ? t_fixed : y + Dim * n;
    double* lambda = Fixed ? lambda_fixed : t + s;
    // out = ±(A⁻¹ ⊗ I) in (+ out when accumulating).
    auto per_axis = [&](const double* in, double* out, bool subtract) {
      for (std::size_t i = 0; i < n; ++i) {
        double sum[Dim] = {};
        for (std::size_t j = 0; j < n; ++j)
          for (int k = 0; k < Dim; ++k) sum[k] += inverse[i * n + j] * in[Dim * j + k];
        for (int k = 0; k < Dim; ++k) out[Dim * i + k] = subtract ? out[Dim * i + k] - sum[k] : sum[k];
      }
    };
    per_axis(r, y, false);
    for (std::size_t j = 0; j < s; ++j) {
      double sum = 0;
      for (int k = 0; k < Dim; ++k) sum += d[Dim * j + k] * (y[Dim * (j + 1) + k] - y[Dim * j + k]);
      t[j] = sum;
    }
    for (std::size_t i = 0; i < s; ++i) {
      double sum = 0;
      for (std::size_t j = 0; j < s; ++j) sum += schur_inverse[i * s + j] * t[j];
      lambda[i] = sum;
    }
    // Jᵀλ into u as scratch (point i: λ_{i−1} d_{i−1} − λ_i d_i, each point written once, no
    // zeroing pass first), then z = y − A⁻¹Jᵀλ.
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < Dim; ++k)
        u[Dim * i + k] = (i > 0 ? lambda[i - 1] * d[Dim * (i - 1) + k] : 0.0) - (i < s ? lambda[i] * d[Dim * i + k] : 0.0);
    for (std::size_t i = 0; i < Dim * n; ++i) z[i] = y[i];
    per_axis(u, z, true);
    if (shift)
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < Dim; ++k) z[Dim * i + k] += shift[k];
    const double drag = 1 / e.mobility;
    for (std::size_t i = 0; i < Dim * n; ++i) u[i] = z[i] * drag;
  }

  // apply() on one body that is not in a group.
  void apply_body(const Objects<Dim>& objects, std::size_t b, const Eigen::VectorXd& r, Eigen::VectorXd& z, Eigen::VectorXd& u,
                  const double* shift) const {
    const auto& bodies = objects.bodies();
    const Entry& e = entries_[b];
    const double* in = r.data() + e.first;
    if (bodies[b].kind == BodyRef::Kind::fiber) {
      if (!e.in_group) apply_fiber(e, in, z.data() + e.first, u.data() + e.first, shift ? shift + Dim * b : nullptr);
      return;
    }
    if (!with_solids_) return;
    using Square = Eigen::Map<const Eigen::Matrix<double, R, R, Eigen::RowMajor>>;
    const auto q = objects.solid_load(bodies[b].index, in);
    objects.solid_motion(bodies[b].index, Square(values_.data() + e.offset) * q, z.data() + e.first);
    objects.solid_motion(bodies[b].index, Square(values_.data() + e.offset + R * R) * q, u.data() + e.first);
  }
  template <bool Shifted>
  void apply_groups(std::size_t begin, std::size_t end, const double* r, double* z, double* u, const double* shift) const {
    for (std::size_t i = begin; i < end; ++i) {
      const Group& g = groups_[i];
      switch (g.points) {
        case 2: apply_group<2, Shifted>(g, r, z, u, shift); break;
        case 3: apply_group<3, Shifted>(g, r, z, u, shift); break;
        case 4: apply_group<4, Shifted>(g, r, z, u, shift); break;
        case 5: apply_group<5, Shifted>(g, r, z, u, shift); break;
        case 6: apply_group<6, Shifted>(g, r, z, u, shift); break;
        case 7: apply_group<7, Shifted>(g, r, z, u, shift); break;
        default: apply_group<8, Shifted>(g, r, z, u, shift); break;
      }
    }
  }
  // apply_fiber on `lanes` fibers at once, every operation over the lanes innermost: the
  // compiler's vectors are the lanes.
  template <std::size_t n, bool Shifted>
  void apply_group(const Group& g, const double* r, double* z, double* u, [[maybe_unused]] const double* shift) const {
    constexpr std::size_t s = n - 1, m = Dim * n, W = lanes;
    const double* inverse = lane_values_.data() + g.offset;
    const double* schur_inverse = inverse + n * n * W;
    const double* d = schur_inverse + s * s * W;
    const double* drag = d + Dim * s * W;
    double in[m][W], y[m][W], t[s][W], lambda[s][W], q[m][W];
    for (std::size_t w = 0; w < W; ++w)
      for (std::size_t i = 0; i < m; ++i) in[i][w] = r[g.first + w * m + i];
    // out = ±(A⁻¹ ⊗ I) v (+ out when accumulating), per lane.
    auto per_axis = [&](const double (*v)[W], double (*out)[W], bool subtract) {
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < Dim; ++k) {
          double sum[W] = {};
          for (std::size_t j = 0; j < n; ++j)
            for (std::size_t w = 0; w < W; ++w) sum[w] += inverse[(i * n + j) * W + w] * v[Dim * j + k][w];
          for (std::size_t w = 0; w < W; ++w) out[Dim * i + k][w] = subtract ? out[Dim * i + k][w] - sum[w] : sum[w];
        }
    };
    per_axis(in, y, false);
    for (std::size_t j = 0; j < s; ++j) {
      double sum[W] = {};
      for (int k = 0; k < Dim; ++k)
        for (std::size_t w = 0; w < W; ++w) sum[w] += d[(Dim * j + k) * W + w] * (y[Dim * (j + 1) + k][w] - y[Dim * j + k][w]);
      for (std::size_t w = 0; w < W; ++w) t[j][w] = sum[w];
    }
    for (std::size_t i = 0; i < s; ++i) {
      double sum[W] = {};
      for (std::size_t j = 0; j < s; ++j)
        for (std::size_t w = 0; w < W; ++w) sum[w] += schur_inverse[(i * s + j) * W + w] * t[j][w];
      for (std::size_t w = 0; w < W; ++w) lambda[i][w] = sum[w];
    }
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < Dim; ++k)
        for (std::size_t w = 0; w < W; ++w)
          q[Dim * i + k][w] = (i > 0 ? lambda[i - 1][w] * d[(Dim * (i - 1) + k) * W + w] : 0.0) -
                              (i < s ? lambda[i][w] * d[(Dim * i + k) * W + w] : 0.0);
    per_axis(q, y, true);
    if constexpr (Shifted) {  // each lane's translation, gathered once, then added over the lanes
      double t[Dim][W];
      for (std::size_t w = 0; w < W; ++w)
        for (int k = 0; k < Dim; ++k) t[k][w] = shift[Dim * (g.body + w) + k];
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < Dim; ++k)
          for (std::size_t w = 0; w < W; ++w) y[Dim * i + k][w] += t[k][w];
    }
    for (std::size_t w = 0; w < W; ++w)
      for (std::size_t i = 0; i < m; ++i) {
        z[g.first + w * m + i] = y[i][w];
        u[g.first + w * m + i] = y[i][w] * drag[w];
      }
  }

  std::vector<Entry> entries_;
  std::vector<Group> groups_;
  std::vector<double> lane_values_;
  bool with_solids_ = true;
  std::vector<double> values_;
};

}  // namespace acto
