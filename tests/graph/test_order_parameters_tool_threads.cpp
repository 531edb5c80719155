// acto_order_parameters --threads and --betweenness (docs/graphs.md, "Cost and scaling"): the
// same bytes on any number of threads; a sampled estimate adds the keys that say so; bad values
// are named, exit 2.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

namespace graph_order_parameters_tool_threads {  // each file its own namespace: a folder's files compile as one unit

namespace {
namespace fs = std::filesystem;

struct Result {
  int status;
  std::string out, err;
};
Result run(const std::string& args) {
  const auto dir = fs::temp_directory_path() / ("acto_tool_threads_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string("\"") + ACTO_ORDER_PARAMETERS_EXE + "\" " + args + " >\"" + out.string() + "\" 2>\"" +
                          err.string() + "\"";
  const int raw = std::system(cmd.c_str());
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}
// The keys of a flat JSON object, in order.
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
const std::string snapshot = "fixtures/snapshot_a_vertices.csv --links fixtures/snapshot_a_links.csv";
}  // namespace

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
           {"--threads 0", "--threads = 0 is out of range"},
           {"--threads 2.5", "--threads = 2.5 is not an integer"},
           {"--betweenness approximate", "--betweenness = approximate: expected exact or sampled"},
           {"--epsilon 0.9", "--epsilon = 0.9 is out of range"},
           {"--delta 0", "--delta = 0 is out of range"}}) {
    const auto r = run(args + " " + snapshot);
    INFO(args);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(message));
  }
}

}  // namespace graph_order_parameters_tool_threads
