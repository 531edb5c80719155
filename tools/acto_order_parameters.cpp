// acto_order_parameters: the order parameters of one snapshot (docs/graphs.md), as one JSON object.
//   acto_order_parameters [--cutoff 0.2] [--links links.csv] [--graphml FILE] vertices.csv
//   acto_order_parameters --edges edges.csv [--nodes N] [--graphml FILE]
// vertices.csv: filament,vertex,x,y,z (µm, filaments from 0); edges.csv: u,v (0-based);
// links.csv: filament_a,filament_b, extra columns allowed. With a `time` column (the simulation's
// DIR/links.csv: time,filament_a,filament_b,kind) only the rows of the last time are used.
// Bad input: a message naming the flag, or the file and line, on stderr, exit status 2, nothing
// on stdout.
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <optional>
#include <string>

#include "acto/graph.hpp"
#include "acto/graph/order_parameter_record.hpp"
#include "acto/io/csv.hpp"
#include "acto/io/graphml.hpp"
#include "acto/io/json.hpp"
#include "acto_app/flags.hpp"
#include "acto_app/output.hpp"
#include "acto_app/program.hpp"

namespace {

constexpr std::int64_t max_index = acto::io::max_csv_index;

// The flags' values; an empty name: not given.
struct Options {
  std::string vertices, edges, links, graphml;
  std::optional<std::int64_t> nodes;
  double cutoff = acto::default_proximity_cutoff;
};

void add_flags(CLI::App& cli, Options& o) {
  acto::app::add_positive(cli, "--cutoff", o.cutoff, "proximity cutoff between filaments (µm), with vertices.csv");
  acto::app::add_text(cli, "--links", o.links, "links.csv (filament_a,filament_b): adds the gelation columns")
      ->type_name("FILE");
  acto::app::add_text(cli, "--edges", o.edges, "edges.csv (u,v, 0-based): a graph given as edges, instead of vertices.csv")
      ->type_name("FILE");
  cli.add_option_function<std::string>(
         "--nodes",
         [&o](const std::string& text) { o.nodes = acto::app::parse_count("--nodes", text, std::int64_t(0), max_index); },
         "number of nodes, with --edges [default: largest index + 1]")
      ->type_name("INT");
  acto::app::add_text(cli, "--graphml", o.graphml, "also write the graph, with per-vertex metrics, as GraphML")->type_name("FILE");
  acto::app::add_text(cli, "vertices", o.vertices, "vertices.csv (filament,vertex,x,y,z in µm)")->type_name("FILE");
}

// What no single flag can check.
void check(const Options& o) {
  if (o.edges.empty() == o.vertices.empty()) throw acto::app::usage_error("give either vertices.csv or --edges edges.csv");
  if (!o.edges.empty() && !o.links.empty()) throw acto::app::usage_error("--links needs vertices.csv input");
  if (!o.vertices.empty() && o.nodes) throw acto::app::usage_error("--nodes applies to --edges input");
  if (!o.graphml.empty()) acto::app::require_writable_file("--graphml", o.graphml);
}

// Largest index + 1 over the edges, when --nodes is not given.
std::int64_t nodes_from_edges(const std::string& path) {
  acto::io::CsvReader csv(path);
  const std::size_t cu = csv.column("u"), cv = csv.column("v");
  std::int64_t n = 0;
  while (csv.next()) n = std::max({n, csv.integer(cu, 0, max_index - 1) + 1, csv.integer(cv, 0, max_index - 1) + 1});
  return n;
}

int analyse(const Options& o) {
  check(o);
  acto::NetworkGraph graph;
  std::optional<acto::PolymerShape> polymer;
  std::optional<acto::Gelation> gel;
  if (!o.vertices.empty()) {
    const auto snapshot = acto::io::read_vertices_csv(o.vertices);
    graph = acto::proximity_graph(snapshot, o.cutoff);
    polymer = acto::polymer_shape(snapshot);
    if (!o.links.empty()) {
      const auto links = acto::io::read_pairs_csv(o.links, "filament_a", "filament_b", std::int64_t(snapshot.filaments()),
                                    "filaments", true);
      gel = acto::gelation(acto::binding_graph(snapshot.filaments(), links));
    }
  } else {
    const std::int64_t n = o.nodes ? *o.nodes : nodes_from_edges(o.edges);
    graph = acto::NetworkGraph(std::size_t(n), acto::io::read_pairs_csv(o.edges, "u", "v", n, "nodes", false));
  }
  const acto::OrderParameters p = acto::order_parameters(graph);
  // The same names and order as the run recorder's order_parameters.csv columns.
  acto::io::JsonObject json;
  for (const auto& [key, value] : acto::order_parameter_record(p, polymer ? &*polymer : nullptr, gel ? &*gel : nullptr))
    json.add(key, value);  // counts print as integers (%.17g), undefined values as null
  if (!o.graphml.empty()) acto::io::write_graphml(o.graphml, graph, acto::io::graphml_attributes(graph, p));
  std::cout << json.str() << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"The order parameters of one snapshot, as one JSON object: of the proximity graph of vertices.csv\n"
               "(filaments closer than --cutoff), or of the graph listed by --edges.",
               "acto_order_parameters"};
  cli.footer("With a time column in links.csv (the simulation's DIR/links.csv) only the rows of the last time are used.");
  Options o;
  add_flags(cli, o);
  return acto::app::run(argc, argv, cli, [&] { return analyse(o); });
}
