#pragma once
// The binding graph (paper appendix A.2, gelation): one vertex per filament, an edge for every pair
// of filaments joined by a bound ABP (couple or multilinker). A multilinker bound to k filaments
// joins all k: pass one pair per pair of its filaments, or any spanning set of pairs — the
// gelation order parameters depend only on connectivity.
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

#include "acto/graph/network_graph.hpp"

namespace acto {

/// Binding graph of `filaments` filaments from (filament_a, filament_b) link pairs.
/// Throws acto::error when an index is >= filaments.
inline NetworkGraph binding_graph(std::size_t filaments, std::span<const std::pair<std::uint32_t, std::uint32_t>> links) {
  return NetworkGraph(filaments, links);
}

}  // namespace acto
