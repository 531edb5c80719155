// acto_draw_graph: a drawing of one snapshot's proximity graph, as the paper's Fig. 4 (SVG).
//   acto_draw_graph [--cutoff 0.2] [--svg graph.svg] [--layout layout.csv] [--edge-list edges.csv]
//                   [--seed 1] [--iterations 200] [--betweenness-max B] [--title TEXT] vertices.csv
// vertices.csv: filament,vertex,x,y,z (µm), a run's frames/NNNNNN.csv. Nodes are filaments, placed
// by Boost.Graph's Fruchterman–Reingold force-directed layout from a seeded random start; a node's
// colour is its betweenness (NetworkX's normalisation; darker is higher), its area its degree.
// layout.csv: node,x,y,degree,betweenness (x, y in [0, 1], y downwards as in the SVG), and
// edges.csv: u,v (0-based), let scripts/plot_campaign.py redraw the same picture with matplotlib.
// Bad input: a message naming the flag or the file, exit status 2 (acto_app/program.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/fruchterman_reingold.hpp>
#include <boost/graph/random_layout.hpp>
#include <boost/graph/topology.hpp>
#include <boost/property_map/property_map.hpp>
#include <boost/random/linear_congruential.hpp>

#include "acto/graph.hpp"
#include "acto/io/atomic_file.hpp"
#include "acto/io/csv.hpp"
#include "acto_app/flags.hpp"
#include "acto_app/output.hpp"
#include "acto_app/program.hpp"

namespace {

struct Options {
  std::string vertices, svg, layout, edge_list, title;
  double cutoff = acto::default_proximity_cutoff;
  std::uint64_t seed = 1;
  std::size_t iterations = 200;
  double betweenness_max = 0;  // 0: the snapshot's own largest betweenness
};

void add_flags(CLI::App& cli, Options& o) {
  using namespace acto::app;
  add_positive(cli, "--cutoff", o.cutoff, "proximity cutoff between segment centres (µm)");
  add_text(cli, "--svg", o.svg, "the drawing, as SVG")->type_name("FILE");
  add_text(cli, "--layout", o.layout, "the layout as CSV: node,x,y,degree,betweenness (x, y in [0, 1])")->type_name("FILE");
  add_text(cli, "--edge-list", o.edge_list, "the graph's edges as CSV: u,v (0-based)")->type_name("FILE");
  add_count(cli, "--seed", o.seed, "seed of the layout's random start", std::uint64_t{0}, std::uint64_t{4'294'967'295});
  add_count(cli, "--iterations", o.iterations, "Fruchterman-Reingold cooling steps", std::size_t{1}, std::size_t{100'000});
  add_real(cli, "--betweenness-max", o.betweenness_max,
           "betweenness at the darkest colour, the same for panels drawn side by side (0: this snapshot's largest)", 0.0, 1.0);
  add_text(cli, "--title", o.title, "a title above the drawing");
  add_text(cli, "vertices", o.vertices, "vertices.csv (filament,vertex,x,y,z in µm)")->type_name("FILE")->required();
}

void check(const Options& o) {
  if (o.svg.empty() && o.layout.empty() && o.edge_list.empty())
    throw acto::app::usage_error("nothing to write: give --svg, --layout or --edge-list");
  if (!o.svg.empty()) acto::app::require_writable_file("--svg", o.svg);
  if (!o.layout.empty()) acto::app::require_writable_file("--layout", o.layout);
  if (!o.edge_list.empty()) acto::app::require_writable_file("--edge-list", o.edge_list);
}

struct Point2 {
  double x = 0, y = 0;
};

// Positions scaled into [0, 1]² with one scale for both axes (the layout's proportions kept),
// the narrower axis centred; a lone node at the centre.
template <class Point>
std::vector<Point2> to_unit_square(const std::vector<Point>& position) {
  Point2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (const auto& p : position) {
    lo = {std::min(lo.x, p[0]), std::min(lo.y, p[1])};
    hi = {std::max(hi.x, p[0]), std::max(hi.y, p[1])};
  }
  const double span = std::max({hi.x - lo.x, hi.y - lo.y, 1e-300});
  const Point2 pad{(span - (hi.x - lo.x)) / 2, (span - (hi.y - lo.y)) / 2};
  std::vector<Point2> unit(position.size());
  for (std::size_t v = 0; v < position.size(); ++v)
    unit[v] = position.size() == 1 ? Point2{0.5, 0.5}
                                   : Point2{(position[v][0] - lo.x + pad.x) / span, (position[v][1] - lo.y + pad.y) / span};
  return unit;
}

// The graph the layout runs on: the proximity graph plus a hidden hub joined to every node.
// Boost's Fruchterman–Reingold has no gravity: without one, pieces that no edge holds drift to
// the layout's bounds and stick there, far from the rest; a spring to the hub (which settles at
// the nodes' centre) keeps them near it. The hub is not drawn.
using LayoutGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;

// Attraction d²/k (Fruchterman–Reingold's), divided by √(deg u · deg v) so that a dense cluster
// spreads over an area its nodes can be seen in instead of collapsing to a point; the hub's
// springs pull linearly, `gravity` per unit length.
struct Attraction {
  const std::vector<double>* degree;
  std::size_t hub;
  double gravity;
  template <class Graph, class T>
  T operator()(typename boost::graph_traits<Graph>::edge_descriptor e, T k, T d, const Graph& g) const {
    const std::size_t u = source(e, g), v = target(e, g);
    if (u == hub || v == hub) return T(gravity) * d;
    return d * d / k / std::sqrt((*degree)[u] * (*degree)[v]);
  }
};

// Repulsion k²/d between drawn nodes only: the hub pushes nothing away.
struct Repulsion {
  std::size_t hub;
  template <class Graph, class T>
  T operator()(std::size_t u, std::size_t v, T k, T d, const Graph&) const {
    return u == hub || v == hub ? T(0) : k * k / d;
  }
};

// Fruchterman–Reingold on a square from a random start drawn from `seed`; positions scaled to
// [0, 1] (a lone node at the centre). The start and the jitter of coincident nodes both come
// from the topology's generator, so a seed gives one layout.
std::vector<Point2> force_directed_layout(const acto::NetworkGraph& graph, std::uint64_t seed, std::size_t iterations) {
  const std::size_t n = graph.vertex_count(), hub = n;
  LayoutGraph g(n + 1);
  std::vector<double> degree(n + 1, 1.0);
  for (auto [eb, ee] = acto::edges(graph); eb != ee; ++eb) boost::add_edge((*eb).source, (*eb).target, g);
  for (std::size_t v = 0; v < n; ++v) {
    boost::add_edge(v, hub, g);
    degree[v] = double(std::max<std::size_t>(graph.degree_of(v), 1));
  }
  // Boost's grid of force pairs is one cell at this size: every node repels every other, so a
  // node outside the others is pushed out by all n of them (n k²/R at a distance R) and the
  // hub's pull must grow with n to hold it: it balances at R = k √(n / gravity) ≈ 4.5 k.
  const double gravity = 0.05 * double(n);
  using Topology = boost::square_topology<boost::minstd_rand>;
  boost::minstd_rand generator(static_cast<std::uint32_t>(seed % 2147483646u) + 1u);  // minstd's state: [1, 2^31 - 2]
  // The side grows as √n so that the ideal edge length, √(area / n), is the same for any graph.
  const Topology topology(generator, 10.0 * std::sqrt(double(n + 1)));
  std::vector<Topology::point_type> position(n + 1);
  const auto map = boost::make_iterator_property_map(position.begin(), get(boost::vertex_index, g));
  boost::random_graph_layout(g, map, topology);
  boost::fruchterman_reingold_force_directed_layout(
      g, map, topology,
      boost::attractive_force(Attraction{&degree, hub, gravity})
          .repulsive_force(Repulsion{hub})
          .cooling(boost::linear_cooling<double>(iterations, topology.extent()[0] / 10.0)));
  position.pop_back();  // the hub
  return to_unit_square(position);
}

// A light-to-dark purple ramp (the paper colours betweenness "in a scaled purple"), s in [0, 1].
std::string purple(double s) {
  struct Rgb {
    double r, g, b;
  };
  constexpr Rgb stops[] = {{239, 237, 245}, {158, 154, 200}, {84, 39, 143}, {45, 0, 90}};
  s = std::clamp(s, 0.0, 1.0) * 3.0;
  const auto i = std::min<std::size_t>(std::size_t(s), 2);
  const double f = s - double(i);
  const Rgb& a = stops[i];
  const Rgb& b = stops[i + 1];
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", int(std::lround(a.r + f * (b.r - a.r))), int(std::lround(a.g + f * (b.g - a.g))),
                int(std::lround(a.b + f * (b.b - a.b))));
  return text;
}

struct Drawing {
  const acto::NetworkGraph& graph;
  const acto::OrderParameters& p;
  const std::vector<Point2>& at;
  double betweenness_max;  // at the darkest colour
  std::string title;
  double cutoff;
};

constexpr double canvas = 800, margin = 24, legend = 70;  // px: the square, its margin, the strip below

Point2 on_canvas(const Point2& u) { return {margin + u.x * (canvas - 2 * margin), margin + u.y * (canvas - 2 * margin)}; }

// Edges as one path: a <line> each would make a dense graph's file several times larger.
void write_edges(std::ostream& out, const Drawing& d) {
  const double edges = double(d.graph.edge_count());
  const double opacity = std::clamp(1500.0 / std::max(edges, 1.0), 0.02, 0.6);
  char buf[96];
  std::snprintf(buf, sizeof buf, "<path fill=\"none\" stroke=\"#6b6b6b\" stroke-width=\"0.5\" stroke-opacity=\"%.3f\" d=\"", opacity);
  out << buf;
  auto [eb, ee] = acto::edges(d.graph);
  for (; eb != ee; ++eb) {
    const Point2 a = on_canvas(d.at[(*eb).source]), b = on_canvas(d.at[(*eb).target]);
    std::snprintf(buf, sizeof buf, "M%.2f %.2fL%.2f %.2f", a.x, a.y, b.x, b.y);
    out << buf;
  }
  out << "\"/>\n";
}

// One <circle> per filament, the most central drawn last (on top); area ∝ degree.
void write_nodes(std::ostream& out, const Drawing& d) {
  const std::size_t n = d.graph.vertex_count();
  std::size_t max_degree = 1;
  for (std::size_t v = 0; v < n; ++v) max_degree = std::max(max_degree, d.graph.degree_of(v));
  std::vector<std::size_t> order(n);
  for (std::size_t v = 0; v < n; ++v) order[v] = v;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d.p.betweenness[a] < d.p.betweenness[b]; });
  const double r_min = 1.5, r_max = std::clamp(180.0 / std::sqrt(double(n)), 3.0, 12.0);
  char buf[256];
  for (const std::size_t v : order) {
    const Point2 c = on_canvas(d.at[v]);
    const std::size_t k = d.graph.degree_of(v);
    const double r = r_min + (r_max - r_min) * std::sqrt(double(k) / double(max_degree));
    std::snprintf(buf, sizeof buf,
                  "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"%s\" stroke=\"#202020\" stroke-width=\"0.3\">"
                  "<title>filament %zu: degree %zu, betweenness %.4g</title></circle>\n",
                  c.x, c.y, r, purple(d.p.betweenness[v] / d.betweenness_max).c_str(), v, k, d.p.betweenness[v]);
    out << buf;
  }
}

// The colour bar and the graph's numbers, below the square (text and rectangles only: the
// drawing's circles are its nodes, one each).
void write_legend(std::ostream& out, const Drawing& d) {
  const double y = canvas + 8;
  out << "<defs><linearGradient id=\"betweenness\">";
  for (int i = 0; i <= 6; ++i) out << "<stop offset=\"" << i / 6.0 << "\" stop-color=\"" << purple(i / 6.0) << "\"/>";
  out << "</linearGradient></defs>\n";
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "<text x=\"%.0f\" y=\"%.0f\" font-size=\"13\">betweenness (normalised)</text>\n"
                "<rect x=\"%.0f\" y=\"%.0f\" width=\"240\" height=\"14\" fill=\"url(#betweenness)\" stroke=\"#202020\" stroke-width=\"0.5\"/>\n"
                "<text x=\"%.0f\" y=\"%.0f\" font-size=\"13\">0</text>"
                "<text x=\"%.0f\" y=\"%.0f\" font-size=\"13\" text-anchor=\"end\">%.3g</text>\n",
                margin, y + 10, margin, y + 16, margin, y + 46, margin + 240, y + 46, d.betweenness_max);
  out << buf;
  std::snprintf(buf, sizeof buf,
                "<text x=\"%.0f\" y=\"%.0f\" font-size=\"13\">%zu filaments, %zu edges (cutoff %.3g µm)</text>\n"
                "<text x=\"%.0f\" y=\"%.0f\" font-size=\"13\">density %.3g, mean degree %.1f, mean shortest path %.2f</text>\n"
                "<text x=\"%.0f\" y=\"%.0f\" font-size=\"13\">node area ∝ degree</text>\n",
                margin + 280, y + 10, d.p.nodes, d.p.edges, d.cutoff, margin + 280, y + 28, d.p.density, d.p.mean_degree,
                d.p.mean_shortest_path, margin + 280, y + 46);
  out << buf;
}

// XML's five special characters, for the title.
std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

void write_svg(std::ostream& out, const Drawing& d) {
  const double top = d.title.empty() ? 0 : 28, height = canvas + legend + top;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 %.0f %.0f %.0f\" "
                "font-family=\"DejaVu Sans, Arial, sans-serif\">\n",
                canvas, height, -top, canvas, height);
  out << buf;
  std::snprintf(buf, sizeof buf, "<rect x=\"0\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", -top, canvas, height);
  out << buf;
  if (!d.title.empty()) out << "<text x=\"" << canvas / 2 << "\" y=\"-6\" font-size=\"17\" text-anchor=\"middle\">" << escaped(d.title) << "</text>\n";
  write_edges(out, d);
  write_nodes(out, d);
  write_legend(out, d);
  out << "</svg>\n";
}

void write_layout(std::ostream& out, const Drawing& d) {
  out << "node,x,y,degree,betweenness\n";
  char buf[128];
  for (std::size_t v = 0; v < d.at.size(); ++v) {
    std::snprintf(buf, sizeof buf, "%zu,%.6f,%.6f,%zu,%.9g\n", v, d.at[v].x, d.at[v].y, d.graph.degree_of(v), d.p.betweenness[v]);
    out << buf;
  }
}

void write_edge_list(std::ostream& out, const acto::NetworkGraph& g) {
  out << "u,v\n";
  auto [eb, ee] = acto::edges(g);
  for (; eb != ee; ++eb) out << (*eb).source << ',' << (*eb).target << '\n';
}

int draw(const Options& o) {
  check(o);
  const auto snapshot = acto::io::read_vertices_csv(o.vertices);
  if (snapshot.filaments() == 0) throw acto::app::usage_error("vertices = " + o.vertices + ": holds no filament");
  const acto::NetworkGraph graph = acto::proximity_graph(snapshot, o.cutoff);
  const acto::OrderParameters p = acto::order_parameters(graph);
  const std::vector<Point2> at = force_directed_layout(graph, o.seed, o.iterations);
  const double b_max = o.betweenness_max > 0 ? o.betweenness_max : p.betweenness_max > 0 ? p.betweenness_max : 1.0;
  const Drawing d{graph, p, at, b_max, o.title, o.cutoff};
  if (!o.svg.empty()) acto::io::write_atomically(o.svg, [&](std::ostream& out) { write_svg(out, d); });
  if (!o.layout.empty()) acto::io::write_atomically(o.layout, [&](std::ostream& out) { write_layout(out, d); });
  if (!o.edge_list.empty()) acto::io::write_atomically(o.edge_list, [&](std::ostream& out) { write_edge_list(out, graph); });
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"A drawing of one snapshot's proximity graph (filaments closer than --cutoff), as the paper's Fig. 4:\n"
               "a force-directed layout (Boost.Graph's Fruchterman-Reingold), nodes coloured by betweenness and sized by degree.",
               "acto_draw_graph"};
  cli.footer("PNG: scripts/plot_campaign.py draws it from --layout and --edge-list (docs/campaigns.md).");
  Options o;
  add_flags(cli, o);
  return acto::app::run(argc, argv, cli, [&] { return draw(o); });
}
