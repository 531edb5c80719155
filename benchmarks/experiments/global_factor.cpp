// Experiment behind docs/performance-log.md's "a global factor, exact or lagged" (2026-12-16):
// on the paper scene (1000 filaments, V = 6, steric, 2 µm box) restored from a checkpoint of
// acto_paper_scene, the implicit step's whole symmetric system in the coordinates CG with
// eliminated solids works in (the fibers' points, each solid's rigid motion), with the fibers'
// segment constraints as a KKT system,
//     [ D − c TᵀKT   Cᵀ ] [x]   [T ᵀM⁺b]
//     [ C          −δI ] [λ] = [0     ],  D = μ⁻¹ on the fibers, Ξ on the solids, c = θτ,
// (Nocedal & Wright, Numerical Optimization, 2nd ed., §16.1; δ = 1e-12 makes it quasi-definite,
// so LDLᵀ needs no pivoting: Vanderbei, SIAM J. Optim. 5, 1995) assembled by one stiffness
// product per unknown and factored by Eigen's SimplicialLDLT (AMD order). It reports the
// factor's size and time, checks the exact solve against the library's step, then uses the
// factor of step 0 as the preconditioner of CG (projected on each later step's constraints) to
// count the iterations a factor lagged by m steps would need. Not built by CMake; research code:
//   g++ -std=c++20 -O3 -DNDEBUG -Iinclude -I/usr/include/eigen3 (one line)
//       benchmarks/experiments/global_factor.cpp -o global_factor
//   ./global_factor CKPT [lags=25]
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cstdio>
#include <string>

#include "paper_state.hpp"
using namespace experiments;
static double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// The reduced layout: fibers' point coordinates, then 6 per solid, then one multiplier per segment.
struct Layout {
  std::vector<Eigen::Index> body_first;  // per body: first reduced unknown
  Eigen::Index unknowns = 0, segments = 0;
};

int main(int argc, char** argv) {
  const std::string ckpt = argv[1];
  const int lags = argc > 2 ? std::atoi(argv[2]) : 25;
  auto scene = paper_scene<6, Steric>(ckpt);
  ImplicitEuler integrate({.dt = 0.004, .tolerance = 0.05, .solver = Solver::conjugate_gradient});
  const double dt = 0.004, c = dt;
  auto& objects = scene.objects();
  const auto& bodies = objects.bodies();
  const Eigen::Index n = objects.positions().size();
  Layout L;
  L.body_first.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (bodies[b].kind == BodyRef::Kind::fiber) {
      L.body_first[b] = L.unknowns;
      L.unknowns += 3 * static_cast<Eigen::Index>(bodies[b].num_points);
      L.segments += static_cast<Eigen::Index>(bodies[b].num_points) - 1;
    }
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (bodies[b].kind == BodyRef::Kind::solid) {
      L.body_first[b] = L.unknowns;
      L.unknowns += 6;
    }
  // T w: reduced unknowns to point motions; Tᵀ f: point forces to reduced loads.
  auto prolong = [&](const Eigen::VectorXd& w, Eigen::VectorXd& v) {
    v.setZero(n);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      double* o = v.data() + 3 * bodies[b].first_point;
      if (bodies[b].kind == BodyRef::Kind::solid) objects.solid_motion(bodies[b].index, w.segment<6>(L.body_first[b]), o);
      else for (std::size_t i = 0; i < 3 * bodies[b].num_points; ++i) o[i] = w[L.body_first[b] + Eigen::Index(i)];
    }
  };
  auto restrict_ = [&](const Eigen::VectorXd& f, Eigen::VectorXd& y) {
    y.resize(L.unknowns);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const double* in = f.data() + 3 * bodies[b].first_point;
      if (bodies[b].kind == BodyRef::Kind::solid) y.segment<6>(L.body_first[b]) = objects.solid_load(bodies[b].index, in);
      else for (std::size_t i = 0; i < 3 * bodies[b].num_points; ++i) y[L.body_first[b] + Eigen::Index(i)] = in[i];
    }
  };
  auto stiffness = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) { experiments::stiffness(scene, v, out); };
  // The reduced operator A y = D y − c TᵀK T y (the constraints apart).
  Eigen::VectorXd dvec(L.unknowns);
  auto refresh_d = [&] {
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (bodies[b].kind == BodyRef::Kind::solid) dvec.segment<6>(L.body_first[b]) = objects.solid_drag(bodies[b].index);
      else {
        const auto fiber = objects.fiber(bodies[b].index);
        dvec.segment(L.body_first[b], 3 * Eigen::Index(bodies[b].num_points)).setConstant(fiber.drag() / double(fiber.num_points()));
      }
    }
  };
  Eigen::VectorXd pv, kv, tk;
  auto apply_reduced = [&](const Eigen::VectorXd& y, Eigen::VectorXd& out) {
    prolong(y, pv);
    stiffness(pv, kv);
    restrict_(kv, tk);
    out = dvec.cwiseProduct(y) - c * tk;
  };
  // Per fiber: unit segment directions at this step (constraint rows).
  auto project = [&](Eigen::VectorXd& y) {  // Euclidean projection of the fibers' parts on C y = 0
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (bodies[b].kind != BodyRef::Kind::fiber) continue;
      const auto fiber = objects.fiber(bodies[b].index);
      const int np = fiber.num_points();
      Eigen::MatrixXd C = Eigen::MatrixXd::Zero(np - 1, 3 * np);
      for (int i = 0; i + 1 < np; ++i) {
        const Vec3 d = (fiber.point(i + 1) - fiber.point(i)).normalized();
        C.block<1, 3>(i, 3 * i) = -d.transpose();
        C.block<1, 3>(i, 3 * i + 3) = d.transpose();
      }
      auto seg = y.segment(L.body_first[b], 3 * np);
      const Eigen::VectorXd lam = (C * C.transpose()).ldlt().solve(C * seg);
      seg -= C.transpose() * lam;
    }
  };
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  for (int step = 0; step <= lags; ++step) {
    const StepSystem system = step_system(scene, dt);  // prepares the objects first
    const Eigen::VectorXd &rhs = system.rhs, &pre = system.preimage;
    const double threshold = system.threshold;
    refresh_d();
    Eigen::VectorXd g;
    restrict_(pre, g);
    if (step == 0) {
      double t0 = now();
      std::vector<Eigen::Triplet<double>> trip;
      Eigen::VectorXd e = Eigen::VectorXd::Zero(L.unknowns), col;
      for (Eigen::Index j = 0; j < L.unknowns; ++j) {
        e[j] = 1;
        apply_reduced(e, col);
        e[j] = 0;
        for (Eigen::Index i = 0; i < L.unknowns; ++i)
          if (col[i] != 0 && std::abs(col[i]) > 1e-14 * std::abs(col[j])) trip.emplace_back(i, j, col[i]);
      }
      Eigen::Index row = L.unknowns;
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        if (bodies[b].kind != BodyRef::Kind::fiber) continue;
        const auto fiber = objects.fiber(bodies[b].index);
        for (int i = 0; i + 1 < fiber.num_points(); ++i, ++row) {
          const Vec3 d = (fiber.point(i + 1) - fiber.point(i)).normalized();
          for (int k = 0; k < 3; ++k) {
            const Eigen::Index a = L.body_first[b] + 3 * i + k, bb = a + 3;
            trip.emplace_back(row, a, -d[k]);
            trip.emplace_back(a, row, -d[k]);
            trip.emplace_back(row, bb, d[k]);
            trip.emplace_back(bb, row, d[k]);
          }
          trip.emplace_back(row, row, -1e-12);
        }
      }
      const Eigen::Index total = L.unknowns + L.segments;
      Eigen::SparseMatrix<double> h(total, total);
      h.setFromTriplets(trip.begin(), trip.end());
      Eigen::SparseMatrix<double> sym = 0.5 * (h + Eigen::SparseMatrix<double>(h.transpose()));
      const double t_assemble = now() - t0;
      t0 = now();
      ldlt.analyzePattern(sym);
      const double t_analyse = now() - t0;
      t0 = now();
      ldlt.factorize(sym);
      const double t_factor = now() - t0;
      if (ldlt.info() != Eigen::Success) {
        std::printf("factor failed\n");
        return 1;
      }
      Eigen::SparseMatrix<double> lower = ldlt.matrixL();
      Eigen::VectorXd full = Eigen::VectorXd::Zero(total);
      full.head(L.unknowns) = g;
      t0 = now();
      const Eigen::VectorXd sol = ldlt.solve(full);
      const double t_solve = now() - t0;
      // Residual of the original system, b − (I − cMK) x, x the points' motion.
      Eigen::VectorXd x, r(n), k;
      prolong(sol.head(L.unknowns), x);
      stiffness(x, k);
      objects.apply_mobility_update(k, x, -c, r);
      const double residual = (rhs - r).lpNorm<Eigen::Infinity>();
      std::printf("unknowns %ld + %ld multipliers, nnz(H) %ld, nnz(L) %ld; assemble %.1f s, analyse %.1f ms, factor %.1f ms, "
                  "solve %.2f ms; exact solve's residual %.2e (threshold %.2e)\n",
                  long(L.unknowns), long(L.segments), long(sym.nonZeros()), long(lower.nonZeros()), t_assemble, 1e3 * t_analyse,
                  1e3 * t_factor, 1e3 * t_solve, residual, threshold);
      std::fflush(stdout);
    }
    // CG on the reduced system over the current constraints, preconditioned by P H₀⁻¹ P.
    const Eigen::Index total = L.unknowns + L.segments;
    Eigen::VectorXd y = Eigen::VectorXd::Zero(L.unknowns), r = g, z, p, ap;
    project(r);
    // P H₀⁻¹ P v (the fibers' parts projected on this step's constraints).
    auto pm = [&](Eigen::VectorXd v) {
      project(v);
      Eigen::VectorXd full = Eigen::VectorXd::Zero(total);
      full.head(L.unknowns) = v;
      Eigen::VectorXd o = ldlt.solve(full).head(L.unknowns);
      project(o);
      return o;
    };
    // The residual b − A x of the original system is M r: μ P r on fibers, J Ξ⁻¹ r on solids.
    auto residual_norm = [&](const Eigen::VectorXd& res) {
      Eigen::VectorXd mr = res.cwiseQuotient(dvec), pts;
      project(mr);
      prolong(mr, pts);
      return pts.lpNorm<Eigen::Infinity>();
    };
    z = pm(r);
    p = z;
    double gamma = r.dot(z);
    int it = 0;
    double res = residual_norm(r);
    const double t0 = now();
    while (res > threshold && it < 500) {
      ++it;
      apply_reduced(p, ap);
      project(ap);
      const double alpha = gamma / p.dot(ap);
      y += alpha * p;
      r -= alpha * ap;
      res = residual_norm(r);
      if (res <= threshold) break;
      z = pm(r);
      const double next = r.dot(z);
      p = z + (next / gamma) * p;
      gamma = next;
    }
    const double t_cg = now() - t0;
    const StepReport report = integrate.step(scene);
    std::printf("lag %d: CG with the step-0 factor %d iterations (%.1f ms), residual %.2e; the library's step %d iterations\n", step,
                it, 1e3 * t_cg, res, report.iterations);
    std::fflush(stdout);
  }
}
