#pragma once
// The flags of an analysis's betweenness, the same on every program that computes order
// parameters (acto_order_parameters, acto_paper_scene): --betweenness exact|sampled, --epsilon E,
// --delta D, with OrderParameterSettings's ranges (docs/graphs.md, "Cost and scaling").
#include <CLI/CLI.hpp>

#include "acto/graph/order_parameters.hpp"
#include "acto_app/flags.hpp"

namespace acto::app {

/// --betweenness, --epsilon and --delta, bound to `s`.
inline void add_betweenness_flags(CLI::App& app, OrderParameterSettings& s) {
  using S = OrderParameterSettings;
  add_choice(app, "--betweenness", s.betweenness,
             "betweenness: exact (Brandes) or sampled (every vertex within --epsilon with probability 1 - --delta)",
             {{"exact", BetweennessMethod::exact}, {"sampled", BetweennessMethod::sampled}});
  add_real(app, "--epsilon", s.epsilon, "with --betweenness sampled: the error bound on normalised betweenness", S::min_epsilon,
           S::max_epsilon);
  add_real(app, "--delta", s.delta, "with --betweenness sampled: the probability of a larger error", S::min_delta, S::max_delta);
}

}  // namespace acto::app
