// Experiment behind README's "CG with each body's exact block" and "a coarse space of the
// bodies' rigid motions": on one step of the paper scene (1000 filaments, V = 6, steric, 2 µm box)
// restored from a checkpoint of acto_paper_scene, the iterations of conjugate gradients with
//   smoother 0: the mobility alone (acto's CG without preconditioner),
//            1: each body's exact dense block (I − cM_bK_bb)⁻¹M_b, assembled by products,
//            2: solids' exact blocks, fibers the mobility; 3: the reverse,
//            4: fibers P(μ⁻¹ − cK̄)⁻¹P with K̄ the per-axis block, solids exact,
//            5: fibers the KKT solve on K̄ (what integrate/body_block_preconditioner.hpp does),
// and, with use_coarse = 1, an additive coarse correction Z A_c⁻¹ Zᵀ over the bodies' rigid
// modes (fiber_modes 3: translations; 6: and rotations; solids 6), A_c assembled by one product
// per coarse unknown and factored by Eigen's SimplicialLDLT (its cost is not the point: it shows
// how many iterations the coarse space could save). Not built by CMake; research code:
//   g++ -std=c++20 -O3 -DNDEBUG -Iinclude -I/usr/include/eigen3 (one line)
//       benchmarks/experiments/body_blocks_coarse_space.cpp -o body_blocks_coarse_space
//   ./body_blocks_coarse_space CKPT [fiber_modes=3] [steps=1] [smoother=0] [use_coarse=1]
// The stopping test is acto's (‖M r‖∞ ≤ 0.05 × the smallest Brownian step).
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cstdio>
#include <string>

#include "paper_state.hpp"
using namespace experiments;
static double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

int main(int argc, char** argv) {
  const std::string ckpt = argv[1];
  const int fiber_modes = argc > 2 ? std::atoi(argv[2]) : 3;  // 3 translations, or 6 with rotations
  const int steps = argc > 3 ? std::atoi(argv[3]) : 1;
  auto scene = paper_scene<6, Steric>(ckpt);
  ImplicitEuler integrate({.dt = 0.004, .tolerance = 0.05, .solver = Solver::conjugate_gradient, .eliminate_solids = Elimination::never});
  for (int st = 0; st < steps; ++st) {
    auto& objects = scene.objects();
    const double dt = 0.004, c = dt;
    const Eigen::Index n = objects.positions().size();
    const StepSystem system = step_system(scene, dt);
    const Eigen::VectorXd &rhs = system.rhs, &pre = system.preimage;
    const double threshold = system.threshold;
    Eigen::VectorXd x;
    auto stiffness = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) { experiments::stiffness(scene, v, out); };
    auto mobility = [&](const Eigen::VectorXd& f, Eigen::VectorXd& out) { objects.apply_mobility(f, out); };
    double t0 = now();
    const KrylovResult plain = conjugate_gradient(stiffness, mobility, c, rhs, pre, x, threshold, 1000);
    const double t_plain = now() - t0;
    // Coarse basis Z: per body its modes; columns offset per body.
    const auto& bodies = objects.bodies();
    std::vector<int> modes(bodies.size());
    std::vector<Eigen::Index> offset(bodies.size() + 1, 0);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      modes[b] = bodies[b].kind == BodyRef::Kind::solid ? 6 : fiber_modes;
      offset[b + 1] = offset[b] + modes[b];
    }
    const Eigen::Index m = offset.back();
    std::vector<Vec3> centre(bodies.size(), Vec3::Zero());
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].kind == BodyRef::Kind::fiber) {
        for (std::size_t i = 0; i < bodies[b].num_points; ++i) centre[b] += objects.point(bodies[b].first_point + i);
        centre[b] /= double(bodies[b].num_points);
      }
    // y = Zᵀ r
    auto restrict_ = [&](const Eigen::VectorXd& r, Eigen::VectorXd& y) {
      y.setZero(m);
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        const double* f = r.data() + 3 * bodies[b].first_point;
        if (bodies[b].kind == BodyRef::Kind::solid) {
          y.segment<6>(offset[b]) = objects.solid_load(bodies[b].index, f);
          continue;
        }
        for (std::size_t i = 0; i < bodies[b].num_points; ++i) {
          const Vec3 fi(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
          y.segment<3>(offset[b]) += fi;
          if (fiber_modes == 6) y.segment<3>(offset[b] + 3) += (objects.point(bodies[b].first_point + i) - centre[b]).cross(fi);
        }
      }
    };
    // v = Z w
    auto prolong = [&](const Eigen::VectorXd& w, Eigen::VectorXd& v) {
      v.setZero(n);
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        double* o = v.data() + 3 * bodies[b].first_point;
        if (bodies[b].kind == BodyRef::Kind::solid) {
          objects.solid_motion(bodies[b].index, w.segment<6>(offset[b]), o);
          continue;
        }
        for (std::size_t i = 0; i < bodies[b].num_points; ++i) {
          Vec3 vi = w.segment<3>(offset[b]);
          if (fiber_modes == 6) vi += Vec3(w.segment<3>(offset[b] + 3)).cross(objects.point(bodies[b].first_point + i) - centre[b]);
          for (int d = 0; d < 3; ++d) o[3 * i + d] = vi[d];
        }
      }
    };
    t0 = now();
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::VectorXd e(m), z(n), kz(n), pz(n), col(m);
    for (Eigen::Index j = 0; j < m; ++j) {
      e.setZero();
      e[j] = 1;
      prolong(e, z);
      stiffness(z, kz);
      objects.apply_mobility_preimage(z, pz);
      restrict_(pz - c * kz, col);
      for (Eigen::Index i = 0; i < m; ++i)
        if (col[i] != 0 && std::abs(col[i]) > 1e-14 * std::abs(col[j])) trip.emplace_back(i, j, col[i]);
    }
    Eigen::SparseMatrix<double> ac(m, m);
    ac.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseMatrix<double> sym = 0.5 * (ac + Eigen::SparseMatrix<double>(ac.transpose()));
    const double t_assemble = now() - t0;
    t0 = now();
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(sym);
    const double t_factor = now() - t0;
    if (ldlt.info() != Eigen::Success) { std::printf("factor failed\n"); return 1; }
    Eigen::Index lnz = 0;
    {
      Eigen::SparseMatrix<double> L = ldlt.matrixL();
      lnz = L.nonZeros();
    }
    const int smoother = argc > 4 ? std::atoi(argv[4]) : 0;  // 0 mobility, 1 exact body blocks
    const int use_coarse = argc > 5 ? std::atoi(argv[5]) : 1;
    std::vector<Eigen::MatrixXd> block(bodies.size());
    if (smoother >= 1) {
      t0 = now();
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        const Eigen::Index first = 3 * bodies[b].first_point, d = 3 * bodies[b].num_points;
        Eigen::MatrixXd Mb(d, d), Kb(d, d);
        Eigen::VectorXd unit = Eigen::VectorXd::Zero(n), out(n);
        for (Eigen::Index j = 0; j < d; ++j) {
          unit.setZero();
          unit[first + j] = 1;
          objects.apply_mobility(unit, out);
          Mb.col(j) = out.segment(first, d);
          stiffness(unit, out);
          Kb.col(j) = out.segment(first, d);
        }
        Eigen::MatrixXd I = Eigen::MatrixXd::Identity(d, d);
        const bool solid = bodies[b].kind == BodyRef::Kind::solid;
        // Fibers: A⁻¹ ⊗ I, A = μ⁻¹ − cK̄, K̄ the mean of the per-axis sub-blocks of K_bb.
        const Eigen::Index np = d / 3;
        double mu = 0;
        Eigen::MatrixXd Ai = Eigen::MatrixXd::Zero(d, d);
        if (!solid) {
          Eigen::MatrixXd kbar = Eigen::MatrixXd::Zero(np, np);
          for (int ax = 0; ax < 3; ++ax)
            for (Eigen::Index i = 0; i < np; ++i)
              for (Eigen::Index j = 0; j < np; ++j) kbar(i, j) += Kb(3 * i + ax, 3 * j + ax) / 3;
          const auto fiber = objects.fiber(bodies[b].index);
          mu = double(fiber.num_points()) / fiber.drag();
          const Eigen::MatrixXd inv = (Eigen::MatrixXd::Identity(np, np) / mu - c * kbar).inverse();
          for (int ax = 0; ax < 3; ++ax)
            for (Eigen::Index i = 0; i < np; ++i)
              for (Eigen::Index j = 0; j < np; ++j) Ai(3 * i + ax, 3 * j + ax) = inv(i, j);
        }
        if ((smoother == 2 && !solid) || (smoother == 3 && solid)) block[b] = Mb;
        else if (smoother == 4 && !solid) {
          // P (μ⁻¹ I − c K̄)⁻¹ P, K̄ the mean of the per-axis sub-blocks, P = Mb/μ.
          const Eigen::MatrixXd P = Mb / mu;
          block[b] = P * Ai * P;
        } else if (smoother == 5 && !solid) {
          // KKT with the per-axis K̄: z = A⁻¹r − A⁻¹Jᵀ(JA⁻¹Jᵀ)⁻¹JA⁻¹r, A = μ⁻¹ − cK̄⊗I.
          Eigen::MatrixXd J = Eigen::MatrixXd::Zero(np - 1, d);
          for (Eigen::Index i = 0; i + 1 < np; ++i) {
            const Vec3 dir = (objects.point(bodies[b].first_point + i + 1) - objects.point(bodies[b].first_point + i)).normalized();
            J.block<1, 3>(i, 3 * i) = -dir.transpose();
            J.block<1, 3>(i, 3 * i + 3) = dir.transpose();
          }
          const Eigen::MatrixXd S = J * Ai * J.transpose();
          block[b] = Ai - Ai * J.transpose() * S.ldlt().solve(J * Ai);
        } else block[b] = (I - c * Mb * Kb).lu().solve(Mb);
      }
      std::printf("blocks %.2f s\n", now() - t0);
    }
    auto precondition = [&](const Eigen::VectorXd& r, Eigen::VectorXd& zz) {
      zz.resize(n);
      if (smoother >= 1) {
        for (std::size_t b = 0; b < bodies.size(); ++b) {
          const Eigen::Index first = 3 * bodies[b].first_point, d = 3 * bodies[b].num_points;
          zz.segment(first, d) = block[b] * r.segment(first, d);
        }
      } else
        mobility(r, zz);
      if (!use_coarse) return;
      Eigen::VectorXd y, w, v;
      restrict_(r, y);
      w = ldlt.solve(y);
      prolong(w, v);
      zz += v;
    };
    // residual of original system = M r̃ ... stop on ‖b − A x‖∞ = ‖M r̃‖∞ (as acto's CG).
    t0 = now();
    Eigen::VectorXd xx = Eigen::VectorXd::Zero(n), r = pre, zz, p, u, k(n), mr(n);
    precondition(r, zz);
    p = zz;
    // u = M⁺ p is needed for pᵀ A p = pᵀ M⁺ p − c pᵀ K p
    double gamma = r.dot(zz);
    int it = 0;
    double res = 0;
    for (; it < 1000;) {
      ++it;
      stiffness(p, k);
      objects.apply_mobility_preimage(p, u);
      const double curv = p.dot(u) - c * p.dot(k);
      const double alpha = gamma / curv;
      xx += alpha * p;
      r -= alpha * (u - c * k);
      mobility(r, mr);
      res = mr.lpNorm<Eigen::Infinity>();
      if (res <= threshold) break;
      precondition(r, zz);
      const double next = r.dot(zz);
      const double beta = next / gamma;
      gamma = next;
      p = zz + beta * p;
    }
    const double t_two = now() - t0;
    std::printf("step %d: n %ld, coarse %ld (Ac nnz %ld, L nnz %ld): plain CG %d it %.1f ms; two-level %d it (%.1f ms incl. preimage), "
                "assemble %.2f s, factor %.1f ms; |x - x_plain|inf %.2e (threshold %.2e)\n",
                st, long(n), long(m), long(sym.nonZeros()), long(lnz), plain.iterations, 1e3 * t_plain, it, 1e3 * t_two, t_assemble,
                1e3 * t_factor, (xx - x).lpNorm<Eigen::Infinity>(), threshold);
    std::fflush(stdout);
    integrate.step(scene);  // advance with the library's step
  }
}
