// acto_order_parameters: the order parameters of SPEC §4 for one snapshot, as one JSON object.
//   acto_order_parameters [--cutoff 0.2] [--links links.csv] [--graphml FILE] vertices.csv
//   acto_order_parameters --edges edges.csv [--nodes N] [--graphml FILE]
// vertices.csv: filament,vertex,x,y,z (µm, filaments from 0); edges.csv: u,v (0-based);
// links.csv: filament_a,filament_b, extra columns allowed. With a `time` column (the simulation's
// DIR/links.csv: time,filament_a,filament_b,kind) only the rows of the last time are used.
// Bad input: a message naming the file and line on stderr, exit status 2, nothing on stdout.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "acto/graph.hpp"
#include "acto/graph/order_parameter_record.hpp"
#include "acto/io/csv.hpp"
#include "acto/io/graphml.hpp"
#include "acto/io/json.hpp"

namespace {

constexpr std::int64_t max_index = acto::io::max_csv_index;

const char* usage =
    "usage: acto_order_parameters [--cutoff D] [--links links.csv] [--graphml FILE] vertices.csv\n"
    "       acto_order_parameters --edges edges.csv [--nodes N] [--graphml FILE]\n";

struct Options {
  std::optional<std::string> vertices, edges, links, graphml;
  std::optional<std::int64_t> nodes;
  double cutoff = acto::default_proximity_cutoff;
};

Options parse(int argc, char** argv) {
  Options o;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw acto::error(std::string(argv[i]) + " needs a value\n" + usage);
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cutoff") {
      const std::string v = value(i);
      std::size_t used = 0;
      try {
        o.cutoff = std::stod(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size()) acto::throw_parameter("--cutoff", v, "a number > 0 (µm)");
      acto::require_positive("--cutoff", o.cutoff);
    } else if (a == "--links") {
      o.links = value(i);
    } else if (a == "--edges") {
      o.edges = value(i);
    } else if (a == "--graphml") {
      o.graphml = value(i);
    } else if (a == "--nodes") {
      const std::string v = value(i);
      std::size_t used = 0;
      long long n = -1;
      try {
        n = std::stoll(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || n < 0 || n > max_index) acto::throw_parameter("--nodes", v, "an integer in [0, 2^31)");
      o.nodes = n;
    } else if (a == "-h" || a == "--help") {
      std::cout << usage;
      std::exit(0);
    } else if (!a.empty() && a[0] == '-') {
      throw acto::error("unknown option " + a + "\n" + usage);
    } else if (!o.vertices) {
      o.vertices = a;
    } else {
      throw acto::error("more than one input file: " + *o.vertices + ", " + a + "\n" + usage);
    }
  }
  if (o.edges.has_value() == o.vertices.has_value())
    throw acto::error(std::string("give either vertices.csv or --edges edges.csv\n") + usage);
  if (o.edges && o.links) throw acto::error(std::string("--links needs vertices.csv input\n") + usage);
  if (o.vertices && o.nodes) throw acto::error(std::string("--nodes applies to --edges input\n") + usage);
  return o;
}

// Largest index + 1 over the edges, when --nodes is not given.
std::int64_t nodes_from_edges(const std::string& path) {
  acto::io::CsvReader csv(path);
  const std::size_t cu = csv.column("u"), cv = csv.column("v");
  std::int64_t n = 0;
  while (csv.next()) n = std::max({n, csv.integer(cu, 0, max_index - 1) + 1, csv.integer(cv, 0, max_index - 1) + 1});
  return n;
}

int run(int argc, char** argv) {
  const Options o = parse(argc, argv);
  acto::NetworkGraph graph;
  std::optional<acto::PolymerShape> polymer;
  std::optional<acto::Gelation> gel;
  if (o.vertices) {
    const auto snapshot = acto::io::read_vertices_csv(*o.vertices);
    graph = acto::proximity_graph(snapshot, o.cutoff);
    polymer = acto::polymer_shape(snapshot);
    if (o.links) {
      const auto links = acto::io::read_pairs_csv(*o.links, "filament_a", "filament_b", std::int64_t(snapshot.filaments()),
                                    "filaments", true);
      gel = acto::gelation(acto::binding_graph(snapshot.filaments(), links));
    }
  } else {
    const std::int64_t n = o.nodes ? *o.nodes : nodes_from_edges(*o.edges);
    graph = acto::NetworkGraph(std::size_t(n), acto::io::read_pairs_csv(*o.edges, "u", "v", n, "nodes", false));
  }
  const acto::OrderParameters p = acto::order_parameters(graph);
  // The same names and order as the run recorder's order_parameters.csv columns.
  acto::io::JsonObject json;
  for (const auto& [key, value] : acto::order_parameter_record(p, polymer ? &*polymer : nullptr, gel ? &*gel : nullptr))
    json.add(key, value);  // counts print as integers (%.17g), undefined values as null
  if (o.graphml) acto::io::write_graphml(*o.graphml, graph, acto::graphml_attributes(graph, p));
  std::cout << json.str() << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "acto_order_parameters: " << e.what() << '\n';
    return 2;
  }
}
