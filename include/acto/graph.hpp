#pragma once
// acto's graph module: proximity and binding graphs of filament snapshots, network-theory,
// gelation and polymer order parameters (docs/graphs.md), all on Boost.Graph concepts.
#include "acto/graph/assortativity.hpp"
#include "acto/graph/betweenness_centrality.hpp"
#include "acto/graph/binding_graph.hpp"
#include "acto/graph/clique.hpp"
#include "acto/graph/clustering.hpp"
#include "acto/graph/cnm_modularity.hpp"
#include "acto/graph/components.hpp"
#include "acto/graph/degree.hpp"
#include "acto/graph/eigenvector_centrality.hpp"
#include "acto/graph/filament_snapshot.hpp"
#include "acto/graph/gelation.hpp"
#include "acto/graph/network_graph.hpp"
#include "acto/graph/order_parameters.hpp"
#include "acto/graph/polymer.hpp"
#include "acto/graph/proximity_graph.hpp"
#include "acto/graph/shortest_paths.hpp"
