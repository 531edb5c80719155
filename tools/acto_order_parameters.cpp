// acto_order_parameters: the order parameters of one snapshot (docs/graphs.md), as one JSON object.
//   acto_order_parameters [--cutoff 0.2] [--links links.csv] [--graphml FILE] vertices.csv
//   acto_order_parameters --edges edges.csv [--nodes N] [--graphml FILE]
//   acto_order_parameters --cytosim DIR [--frame K] [--cutoff 0.2] [--graphml FILE]
//   acto_order_parameters --cytosim DIR --all-frames [--out FILE]
//   any of them with [--threads N] [--betweenness sampled [--epsilon 0.01] [--delta 0.1]]
// vertices.csv: filament,vertex,x,y,z (µm, filaments from 0); edges.csv: u,v (0-based);
// links.csv: filament_a,filament_b, extra columns allowed. With a `time` column (the simulation's
// DIR/links.csv: time,filament_a,filament_b,kind) only the rows of the last time are used.
// --cytosim DIR: the report files of a Cytosim run (docs/cytosim.md), frame K (default the last)
// as JSON, or --all-frames as CSV with order_parameters.csv's columns (docs/recording.md).
// --threads N: the same values on any number; --betweenness sampled: an estimate within ε with
// probability 1 − δ, which adds the keys betweenness_epsilon and betweenness_delta (docs/graphs.md).
// Bad input: a message naming the flag, or the file and line, on stderr, exit status 2, nothing
// on stdout.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "acto/graph.hpp"
#include "acto/graph/order_parameter_record.hpp"
#include "acto/io/atomic_file.hpp"
#include "acto/io/csv.hpp"
#include "acto/io/cytosim_run.hpp"
#include "acto/io/graphml.hpp"
#include "acto/io/json.hpp"
#include "acto/observe/snapshot.hpp"
#include "acto/record/csv_rows.hpp"
#include "acto_app/analysis_flags.hpp"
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
  std::string cytosim, out;
  std::optional<std::int64_t> frame;
  bool all_frames = false;
  acto::OrderParameterSettings analysis;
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
  acto::app::add_text(cli, "--cytosim", o.cytosim,
                      "a Cytosim run's report files (fiber_points.txt, couple_link.txt, ...): one frame's order parameters, "
                      "links and gelation included, instead of vertices.csv")
      ->type_name("DIR");
  cli.add_option_function<std::string>(
         "--frame",
         [&o](const std::string& text) { o.frame = acto::app::parse_count("--frame", text, std::int64_t(0), max_index); },
         "with --cytosim: the frame, by Cytosim's number [default: the last]")
      ->type_name("INT");
  cli.add_flag("--all-frames", o.all_frames, "with --cytosim: every frame's order parameters as CSV, order_parameters.csv's columns");
  acto::app::add_text(cli, "--out", o.out, "with --all-frames: the CSV file to write [default: stdout]")->type_name("FILE");
  acto::app::add_count(cli, "--threads", o.analysis.threads, "threads of the all-pairs searches (the same values on any number)",
                       std::size_t{1}, acto::OrderParameterSettings::max_threads);
  acto::app::add_betweenness_flags(cli, o.analysis);
  acto::app::add_text(cli, "vertices", o.vertices, "vertices.csv (filament,vertex,x,y,z in µm)")->type_name("FILE");
}

// What no single flag can check.
void check(const Options& o) {
  if (!o.cytosim.empty()) {
    if (!o.vertices.empty() || !o.edges.empty() || !o.links.empty() || o.nodes)
      throw acto::app::usage_error("--cytosim DIR takes no vertices.csv, --edges, --links or --nodes: its files give them");
    if (o.frame && o.all_frames) throw acto::app::usage_error("--frame and --all-frames exclude each other");
    if (!o.out.empty() && !o.all_frames) throw acto::app::usage_error("--out applies to --all-frames (the JSON goes to stdout)");
    if (!o.graphml.empty() && o.all_frames) throw acto::app::usage_error("--graphml applies to one frame, not --all-frames");
    if (!o.graphml.empty()) acto::app::require_writable_file("--graphml", o.graphml);
    if (!o.out.empty()) acto::app::require_writable_file("--out", o.out);
    return;
  }
  if (o.frame || o.all_frames || !o.out.empty()) throw acto::app::usage_error("--frame, --all-frames and --out need --cytosim DIR");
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

// One frame's row: the network set of the proximity graph, polymer shape, then gelation when the
// run has link files; without them, gelation's columns are kept as undefined if `columns`.
acto::OrderParameterRecord cytosim_record(const acto::io::CytosimRunFrame& f, double cutoff, const acto::OrderParameterSettings& analysis,
                                          bool links, bool columns, acto::NetworkGraph* graph = nullptr,
                                          acto::OrderParameters* out = nullptr) {
  acto::NetworkGraph g = acto::proximity_graph(f.snapshot, cutoff);
  const acto::OrderParameters p = acto::order_parameters(g, analysis);
  const acto::PolymerShape polymer = acto::polymer_shape(f.snapshot);
  const acto::Gelation gel = acto::gelation(acto::binding_graph(f.snapshot.filaments(), acto::merge_pairs(f.links)));
  auto record = acto::order_parameter_record(p, &polymer, links || columns ? &gel : nullptr);
  if (!links)
    for (std::size_t i = acto::order_parameter_record(p, &polymer).size(); i < record.size(); ++i) record[i].second = std::nan("");
  if (graph) *graph = std::move(g);
  if (out) *out = p;
  return record;
}

// --cytosim DIR --all-frames: the recorder's time series, written once every frame is computed.
int cytosim_series(const Options& o, acto::io::CytosimRunReader& run) {
  if (!run.has_times())
    throw acto::error((std::filesystem::path(o.cytosim) / acto::io::cytosim_file::simul_time).string() +
                      ": cannot open file: --all-frames takes each frame's time from it (`report simul:time > simul_time.txt`)");
  std::string csv;
  for (acto::io::CytosimRunFrame f; run.next(f);) {
    acto::record::append_order_parameters(csv, f.time, cytosim_record(f, o.cutoff, o.analysis, run.has_links(), true));
  }
  if (o.out.empty()) std::cout << csv;
  else acto::io::write_atomically(o.out, [&](std::ostream& out) { out << csv; });
  return 0;
}

// --cytosim DIR [--frame K]: one frame as JSON, the same keys as vertices.csv with --links.
int cytosim_frame(const Options& o) {
  acto::io::CytosimRunReader run(o.cytosim);
  if (o.all_frames) return cytosim_series(o, run);
  acto::io::CytosimRunFrame f, last;
  bool found = false, any = false;
  while (!found && run.next(f)) {
    any = true;
    found = o.frame && f.frame == *o.frame;
    if (!o.frame || found) last = std::move(f);
    else if (f.frame > *o.frame) break;
  }
  if (o.frame && !found)
    throw acto::app::usage_error("--frame = " + std::to_string(*o.frame) + ": " + run.fibers_file() + " has no frame " +
                                 std::to_string(*o.frame));
  if (!any) throw acto::error(run.fibers_file() + ": no frame");
  acto::NetworkGraph graph;
  acto::OrderParameters p;
  acto::io::JsonObject json;
  for (const auto& [key, value] : cytosim_record(last, o.cutoff, o.analysis, run.has_links(), false, &graph, &p)) json.add(key, value);
  if (!o.graphml.empty()) acto::io::write_graphml(o.graphml, graph, acto::io::graphml_attributes(graph, p));
  std::cout << json.str() << '\n';
  return 0;
}

int analyse(const Options& o) {
  check(o);
  if (!o.cytosim.empty()) return cytosim_frame(o);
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
  const acto::OrderParameters p = acto::order_parameters(graph, o.analysis);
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
  cli.footer("With a time column in links.csv (the simulation's DIR/links.csv) only the rows of the last time are used.\n"
             "--cytosim DIR reads the text of Cytosim's `report` (fiber:points; couple:link, couple:anatomy, single:link,\n"
             "solid:hand for the links; simul:time for --all-frames): docs/cytosim.md.");
  Options o;
  add_flags(cli, o);
  return acto::app::run(argc, argv, cli, [&] { return analyse(o); });
}
