#pragma once
// SolverState: what the integrator learns over steps and a restart must not forget. Scene holds
// it and checkpoints carry it, so that a run restarted anywhere continues bit for bit.
#include <array>
#include <cstdint>

namespace acto {

/// The automatic choice of conjugate gradients between eliminating the solids and iterating
/// over every body (IntegratorParameters::eliminate_solids): each period opens with trial steps
/// of both paths; their mean iterations, weighed by the cost of one iteration, decide the rest.
struct EliminationTrials {
  enum Path : std::uint8_t { eliminated = 0, every_body = 1 };
  bool eliminate = true;                    ///< the choice for the period's remaining steps
  std::array<std::uint32_t, 2> steps{};     ///< trial steps solved, by Path
  std::array<std::uint64_t, 2> iterations{};///< their Krylov iterations, by Path

  void clear() {
    steps = {};
    iterations = {};
  }
  friend bool operator==(const EliminationTrials&, const EliminationTrials&) = default;
};

struct SolverState {
  EliminationTrials elimination{};
  friend bool operator==(const SolverState&, const SolverState&) = default;
};

}  // namespace acto
