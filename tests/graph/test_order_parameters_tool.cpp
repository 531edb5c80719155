// acto_order_parameters end to end: its JSON keys and values, its --help, its error paths
// (message naming the flag, or the file and line, exit status 2, nothing on stdout, no partial
// GraphML file), and --threads (the same bytes on any number) and --betweenness sampled (the
// keys that say so).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <utility>
#include <vector>

namespace {
namespace fs = std::filesystem;

struct Result {
  int status;
  std::string out, err;
};

fs::path scratch() {
  static const fs::path dir = [] {
    auto d = fs::temp_directory_path() / ("acto_tool_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
fs::path write(const std::string& name, const std::string& text) {
  const auto p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}
Result run(const std::string& args) {
  const auto out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
  const std::string cmd = std::string("\"") + ACTO_ORDER_PARAMETERS_EXE + "\" " + args + " >\"" + out.string() +
                          "\" 2>\"" + err.string() + "\"";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}
// Keys of a flat JSON object of numbers: every "name" followed by a colon. (No std::regex: GCC 12
// warns inside it under the sanitizers.)
std::vector<std::string> keys(const std::string& json) {
  std::vector<std::string> k;
  for (std::size_t open = json.find('"'); open != std::string::npos; open = json.find('"', open + 1)) {
    const std::size_t close = json.find('"', open + 1);
    if (close == std::string::npos) break;
    if (json.compare(close + 1, 1, ":") == 0) k.push_back(json.substr(open + 1, close - open - 1));
    open = close;
  }
  return k;
}
const std::vector<std::string> network_keys{
    "nodes", "edges", "density", "mean_degree", "average_clustering", "clique_number", "communities", "modularity",
    "assortativity", "mean_neighbor_degree", "betweenness_mean", "betweenness_max", "eigenvector_mean",
    "spectral_radius", "mean_shortest_path", "components", "largest_component"};
// The fixture snapshot, for --threads and --betweenness (docs/graphs.md, "Cost and scaling").
const std::string snapshot = "fixtures/snapshot_a_vertices.csv --links fixtures/snapshot_a_links.csv";
void check_failure(const Result& r, const std::string& message) {
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Contains(message));
}
}  // namespace

TEST_CASE("tool: edge list input gives exactly the listed keys", "[graph]") {
  const auto edges = write("fig2a.csv", "u,v\n0,1\n0,2\n1,2\n1,4\n3,4\n");
  const auto r = run("--edges " + edges.string());
  REQUIRE(r.status == 0);
  CHECK(keys(r.out) == network_keys);
  CHECK_THAT(r.out, Catch::Contains("\"nodes\": 5") && Catch::Contains("\"clique_number\": 3") &&
                        Catch::Contains("\"mean_shortest_path\": 1.7"));
  const auto more = run("--edges " + edges.string() + " --nodes 7");
  CHECK_THAT(more.out, Catch::Contains("\"nodes\": 7") && Catch::Contains("\"components\": 3"));
}

TEST_CASE("tool: vertices + simulation links.csv (last time only) and GraphML", "[graph]") {
  const auto vertices = write("v.csv",
                              "filament,vertex,x,y,z\n0,0,0,0,0\n0,1,0.1,0,0\n1,0,0,0.1,0\n1,1,0.1,0.1,0\n"
                              "2,1,1.1,1,1\n2,0,1,1,1\n");
  const auto links = write("links.csv", "time,filament_a,filament_b,kind\n1,0,2,couple\n2,0,1,couple\n");
  const auto graphml = scratch() / "g.graphml";
  const auto r = run("--cutoff 0.2 --links " + links.string() + " --graphml " + graphml.string() + " " + vertices.string());
  REQUIRE(r.status == 0);
  auto want = network_keys;
  for (const char* k : {"rg", "asphericity", "shape", "clusters", "gel_fraction", "mean_cluster", "largest_cluster",
                        "cluster_std"})
    want.push_back(k);
  CHECK(keys(r.out) == want);
  CHECK_THAT(r.out, Catch::Contains("\"edges\": 1") && Catch::Contains("\"clusters\": 1") &&
                        Catch::Contains("\"assortativity\": null") && Catch::Contains("\"cluster_std\": 0"));
  const std::string xml = slurp(graphml);
  CHECK_THAT(xml, Catch::Contains("<graphml") && Catch::Contains("attr.name=\"betweenness\"") &&
                      Catch::Contains("attr.name=\"community\"") && Catch::Contains("edgedefault=\"undirected\""));
}

TEST_CASE("tool: bad input names file and line, exit 2, no output", "[graph]") {
  const auto good = write("good.csv", "u,v\n0,1\n");
  check_failure(run("--edges " + (scratch() / "missing.csv").string()), "missing.csv: cannot open file");
  check_failure(run("--edges " + write("header.csv", "a,b\n0,1\n").string()), "header.csv:1: bad header: no column 'u'");
  check_failure(run("--edges " + write("nonnum.csv", "u,v\n0,1\n2,x\n").string()), "nonnum.csv:3: column 'v': 'x'");
  check_failure(run("--edges " + write("range.csv", "u,v\n0,1\n1,5\n").string() + " --nodes 3"),
                "range.csv:3: column 'v': 5 is out of range");
  check_failure(run("--edges " + write("neg.csv", "u,v\n-1,0\n").string()), "neg.csv:2: column 'u'");
  check_failure(run(write("vbad.csv", "filament,vertex,x,y,z\n0,0,0,0,0\n0,1,0,zz,0\n").string()),
                "vbad.csv:3: column 'y': 'zz' is not a finite number");
  check_failure(run(write("vdup.csv", "filament,vertex,x,y,z\n0,0,0,0,0\n0,0,1,0,0\n").string()), "vdup.csv:3:");
  const auto vertices = write("v2.csv", "filament,vertex,x,y,z\n0,0,0,0,0\n0,1,0.1,0,0\n");
  check_failure(run("--links " + write("lrange.csv", "filament_a,filament_b\n0,3\n").string() + " " + vertices.string()),
                "lrange.csv:2: column 'filament_b': 3 is out of range");
  check_failure(run("--cutoff -1 " + vertices.string()), "--cutoff = -1");
  check_failure(run("--edges " + good.string() + " " + vertices.string()), "either vertices.csv or --edges");
  // a failing run leaves no GraphML behind
  const auto graphml = scratch() / "never.graphml";
  check_failure(run("--graphml " + graphml.string() + " --edges " + write("late.csv", "u,v\n0,1\n1,q\n").string()),
                "late.csv:3:");
  CHECK_FALSE(fs::exists(graphml));
}

TEST_CASE("tool: --help lists every flag with its meaning and default on stdout, exit 0", "[graph]") {
  for (const char* flag : {"--help", "-h"}) {
    const auto r = run(flag);
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    CHECK_THAT(r.out, Catch::Contains("Usage: acto_order_parameters") && Catch::Contains("--cutoff REAL") &&
                          Catch::Contains("[default: 0.2]") && Catch::Contains("--links FILE") &&
                          Catch::Contains("--edges FILE") && Catch::Contains("--nodes INT") &&
                          Catch::Contains("--graphml FILE") && Catch::Contains("vertices.csv (filament,vertex,x,y,z"));
  }
}

TEST_CASE("tool: a bad flag or value is named, exit 2, nothing on stdout", "[graph]") {
  const auto vertices = write("v3.csv", "filament,vertex,x,y,z\n0,0,0,0,0\n0,1,0.1,0,0\n");
  check_failure(run("--bogus " + vertices.string()), "The following argument was not expected: --bogus");
  check_failure(run("--cutoff abc " + vertices.string()), "--cutoff = abc is not a number");
  check_failure(run("--cutoff inf " + vertices.string()), "--cutoff = inf is not finite");
  check_failure(run("--cutoff " + vertices.string()), "--cutoff");
  check_failure(run("--edges " + write("e3.csv", "u,v\n0,1\n").string() + " --nodes -1"),
                "--nodes = -1 is out of range: expected an integer in [0, 2147483647]");
  check_failure(run("--edges " + write("e4.csv", "u,v\n0,1\n").string() + " --nodes 2.5"), "--nodes = 2.5 is not an integer");
  check_failure(run(vertices.string() + " " + vertices.string()), "The following argument was not expected");
  check_failure(run("--nodes 3 " + vertices.string()), "--nodes applies to --edges input");
  check_failure(run("--links " + vertices.string() + " --edges " + vertices.string()), "--links needs vertices.csv input");
}

TEST_CASE("tool: an unwritable --graphml is refused before any work", "[graph]") {
  const auto not_a_dir = write("plain.txt", "a file, not a directory\n");
  const auto r = run("--graphml " + (not_a_dir / "g.graphml").string() + " --edges " + write("e5.csv", "u,v\n0,1\n").string());
  check_failure(r, "--graphml = " + (not_a_dir / "g.graphml").string() + ": no directory");
}

TEST_CASE("tool: numbers written with a leading '+' read as without it", "[graph]") {
  const auto plain = write("plus0.csv", "filament,vertex,x,y,z\n0,0,0,0,0\n0,1,0.1,0,0\n1,0,0,0.15,0\n1,1,0.1,0.15,0\n");
  const auto plus = write("plus1.csv", "filament,vertex,x,y,z\n+0,+0,+0,0,0\n0,1,+0.1,0,0\n1,0,0,+0.15,0\n+1,1,0.1,0.15,+0\n");
  const auto a = run("--cutoff 0.2 " + plain.string()), b = run("--cutoff +0.2 " + plus.string());
  REQUIRE(a.status == 0);
  CHECK(b.status == 0);
  CHECK(b.out == a.out);
  CHECK_THAT(a.out, Catch::Contains("\"edges\": 1"));
  check_failure(run("--cutoff ++0.2 " + plain.string()), "--cutoff = ++0.2 is not a number");
}

TEST_CASE("tool --threads: the same bytes as one thread, exact and sampled", "[graph]") {
  const auto one = run("--threads 1 " + snapshot);
  REQUIRE(one.status == 0);
  CHECK(run(snapshot).out == one.out);  // one thread is the default
  for (const char* threads : {"2", "3"}) CHECK(run(std::string("--threads ") + threads + " " + snapshot).out == one.out);
  const auto sampled = run("--betweenness sampled --epsilon 0.05 " + snapshot);
  REQUIRE(sampled.status == 0);
  CHECK(run("--betweenness sampled --epsilon 0.05 --threads 3 " + snapshot).out == sampled.out);
}

TEST_CASE("tool --betweenness sampled: betweenness_epsilon and betweenness_delta follow betweenness_max", "[graph]") {
  auto want = keys(run(snapshot).out);
  const auto at = std::find(want.begin(), want.end(), "betweenness_max");
  REQUIRE(at != want.end());
  want.insert(at + 1, {"betweenness_epsilon", "betweenness_delta"});
  const auto r = run("--betweenness sampled --epsilon 0.25 --delta 0.5 " + snapshot);  // exact in binary
  CHECK(keys(r.out) == want);
  CHECK_THAT(r.out, Catch::Contains("\"betweenness_epsilon\": 0.25") && Catch::Contains("\"betweenness_delta\": 0.5"));
}

TEST_CASE("tool --threads, --betweenness, --epsilon, --delta: bad values named, exit 2, nothing on stdout", "[graph]") {
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--threads 0", "--threads = 0 is out of range: expected an integer in [1, 1024]"},
           {"--threads 2.5", "--threads = 2.5 is not an integer"},
           {"--betweenness approximate", "--betweenness = approximate: expected exact or sampled"},
           {"--epsilon 0.9", "--epsilon = 0.9 is out of range: expected a value in [1e-04, 0.5]"},
           {"--delta 0", "--delta = 0 is out of range: expected a value in [1e-06, 0.5]"}}) {
    INFO(args);
    check_failure(run(args + " " + snapshot), message);
  }
}
