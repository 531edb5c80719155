// acto_paper_scene as a user runs it: 250 filaments for 2 s at V = 2 and V = 6, frames and links
// on disk, vertices inside the box, binding progressing; bad flags exit with status 2.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {
std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
// Runs acto_paper_scene with its stdout and stderr in files of its own: ctest runs the test
// cases of this file in parallel, so each names its files (`stem`).
struct Program {
  std::string stem;
  std::filesystem::path output(const char* stream) const {
    return std::filesystem::path(ACTO_WORK_DIR) / (stem + "." + stream + ".txt");
  }
  int operator()(const std::string& args) const {
    const std::string command = std::string(ACTO_PAPER_SCENE_EXE) + " " + args + " > " + output("out").string() + " 2> " +
                                output("err").string();
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string out() const { return read(output("out")); }
  std::string err() const { return read(output("err")); }
};

void check_run(int valency) {
#ifdef ACTO_SANITIZED
  const std::string time = "0.4", frame = "0.2";
  const double last = 0.4, mid = 0.2;
#else
  const std::string time = "2", frame = "1";
  const double last = 2, mid = 1;
#endif
  const auto dir = std::filesystem::path(ACTO_WORK_DIR) / ("run_v" + std::to_string(valency));
  std::filesystem::remove_all(dir);
  const Program run{"run_v" + std::to_string(valency)};
  const int status = run("--filaments 250 --motors 250 --crosslinkers 250 --multilinkers 250 --valency " +
                         std::to_string(valency) + " --time " + time + " --frame-interval " + frame + " --seed 3 --out " + dir.string());
  INFO(run.err());
  REQUIRE(status == 0);
  // Frames 0, 1, 2, each complete: 250 filaments × 6 vertices, inside the 2 µm box within the
  // confinement tolerance (one Brownian step ≈ 0.02 µm plus √(kT/k) ≈ 6.5 nm).
  for (int f = 0; f < 3; ++f) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.csv", f);
    std::ifstream in(dir / "frames" / name);
    REQUIRE(in);
    std::string line;
    std::getline(in, line);
    CHECK(line == "filament,vertex,x,y,z");
    int rows = 0;
    double worst = 0;
    while (std::getline(in, line)) {
      std::stringstream s(line);
      std::string field;
      for (int c = 0; std::getline(s, field, ','); ++c)
        if (c >= 2) worst = std::max(worst, std::abs(std::stod(field)));
      ++rows;
    }
    CHECK(rows == 1500);
    CHECK(worst < 1.0 + 0.06);
  }
  CHECK_FALSE(std::filesystem::exists(dir / "frames" / "000003.csv"));
  // links.csv: one row per linked pair and kind at each frame time; binding only grows from the
  // all-free start towards its kinetic steady state (motors and crosslinkers 96% bound).
  std::ifstream links(dir / "links.csv");
  std::string line;
  std::getline(links, line);
  CHECK(line == "time,filament_a,filament_b,kind");
  std::map<std::pair<double, std::string>, int> rows;
  while (std::getline(links, line)) {
    std::stringstream s(line);
    std::string t, a, b, kind;
    std::getline(s, t, ',');
    std::getline(s, a, ',');
    std::getline(s, b, ',');
    std::getline(s, kind, ',');
    CHECK(std::stoi(a) < std::stoi(b));
    CHECK(std::stoi(b) < 250);
    CHECK((kind == "crosslinker" || kind == "motor" || kind == "multilinker"));
    ++rows[{std::stod(t), kind}];
  }
  CHECK(rows[{0.0, "motor"}] == 0);
  CHECK(rows[{mid, "motor"}] > 0);
  CHECK(rows[{last, "motor"}] >= rows[{mid, "motor"}]);
  CHECK(rows[{last, "motor"}] <= 250);  // at most one pair per couple
  CHECK(rows[{last, "crosslinker"}] <= 250);
  CHECK(run.out().find("simulated") != std::string::npos);
}
}  // namespace

TEST_CASE("paper scene, 250 filaments, V = 2", "[example]") { check_run(2); }
TEST_CASE("paper scene, 250 filaments, V = 6", "[example]") { check_run(6); }

TEST_CASE("paper scene: a bad flag or value exits with status 2 naming it", "[example]") {
  const Program run{"bad_flags"};
  const auto err = run.output("err");
  CHECK(run("--valency 9") == 2);
  CHECK(read(err).find("--valency") != std::string::npos);
  CHECK(run("--filaments ten") == 2);
  CHECK(read(err).find("--filaments") != std::string::npos);
  CHECK(run("--steric maybe") == 2);
  CHECK(read(err).find("--steric") != std::string::npos);
  CHECK(run("--frobnicate 1") == 2);
  CHECK(read(err).find("--frobnicate") != std::string::npos);
  CHECK(run("--preconditioner fast") == 2);
  CHECK(read(err).find("--preconditioner") != std::string::npos);
  CHECK(run("--solver gmres") == 2);
  CHECK(read(err).find("--solver") != std::string::npos);
  CHECK(run("--solver cg --preconditioner schur") == 2);  // BiCGStab's preconditioner
  CHECK(read(err).find("--preconditioner") != std::string::npos);
  CHECK(run("--eliminate-solids yes") == 2);
  CHECK(read(err).find("--eliminate-solids") != std::string::npos);
  CHECK(run("--output-thread 2") == 2);
  CHECK(read(err).find("--output-thread") != std::string::npos);
  CHECK(run("--dt -1") == 2);
  CHECK(run("--time") == 2);
}

TEST_CASE("paper scene: --betweenness sampled, --epsilon, --delta reach order_parameters.csv", "[example]") {
  const Program run{"sampled"};
  const auto dir = std::filesystem::path(ACTO_WORK_DIR) / "sampled_columns_run";
  std::filesystem::remove_all(dir);
  REQUIRE(run("--filaments 50 --motors 50 --crosslinkers 50 --multilinkers 50 --time 0.008 --betweenness sampled --epsilon 0.25 "
              "--delta 0.5 --out " + dir.string()) == 0);
  const auto fields = [](const std::string& line) {
    std::vector<std::string> v;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) v.push_back(f);
    return v;
  };
  std::ifstream in(dir / "order_parameters.csv");
  std::string line;
  std::getline(in, line);
  const auto header = fields(line);
  std::getline(in, line);  // t = 0
  const auto row = fields(line);
  const auto at = std::size_t(std::find(header.begin(), header.end(), "betweenness_max") - header.begin());
  REQUIRE(at + 2 < header.size());
  CHECK(header[at + 1] == "betweenness_epsilon");
  CHECK(header[at + 2] == "betweenness_delta");
  REQUIRE(row.size() > at + 2);
  CHECK(row[at + 1] == "0.25");
  CHECK(row[at + 2] == "0.5");
}

TEST_CASE("paper scene: --help on stdout, an earlier run or an unwritable path refused before the first step", "[example]") {
  const Program run{"refuse"};
  REQUIRE(run("--help") == 0);
  CHECK(run.out().find("--filaments") != std::string::npos);
  CHECK(run.out().find("[default: 1000]") != std::string::npos);
  CHECK(run.err().empty());
  const auto dir = std::filesystem::path(ACTO_WORK_DIR) / "refuse_run";
  std::filesystem::remove_all(dir);
  const std::string size = "--filaments 20 --motors 20 --crosslinkers 20 --multilinkers 20 --frame-interval 0.04 --out " + dir.string();
  REQUIRE(run(size + " --time 0.2") == 0);
  REQUIRE(std::filesystem::exists(dir / "frames" / "000005.csv"));
  // A shorter rerun into the same directory would leave the old run's later frames beside its own.
  CHECK(run(size + " --time 0.08") == 2);
  CHECK(run.err().find("earlier run") != std::string::npos);
  CHECK(std::filesystem::exists(dir / "frames" / "000005.csv"));  // untouched
  REQUIRE(run(size + " --time 0.08 --overwrite") == 0);
  CHECK(std::filesystem::exists(dir / "frames" / "000002.csv"));
  CHECK_FALSE(std::filesystem::exists(dir / "frames" / "000003.csv"));
  // /proc takes no new files, even from root: exit 2 before any step, no checkpoint.
  CHECK(run(size + "_proc --time 0.08 --checkpoint /proc/acto_test/final.ckpt") == 2);
  CHECK(run.err().find("checkpoint = /proc/acto_test/final.ckpt") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir.string() + "_proc"));
  CHECK(run("--time 0.08 --out /proc/acto_test") == 2);
  CHECK(run.err().find("out = /proc/acto_test") != std::string::npos);
  // The progress goes to a file here: one line per update, no carriage return.
  REQUIRE(run(size + " --time 0.08 --overwrite") == 0);
  CHECK(run.err().find('\r') == std::string::npos);
}

TEST_CASE("paper scene: 2T equals T, --checkpoint, --restart, T, byte for byte, and records written", "[example][checkpoint]") {
  const std::string base = std::string(ACTO_WORK_DIR) + "/restart";
  for (const char* run : {"_a", "_b", "_c", "_d"}) std::filesystem::remove_all(base + run);
  const Program run{"restart"};
  const std::string size = "--filaments 100 --motors 100 --crosslinkers 100 --multilinkers 100 --seed 5 --record-interval 0.2 --frame-interval 0.2 ";
  REQUIRE(run(size + "--time 0.8 --checkpoint " + base + "_a.ckpt --out " + base + "_a --vtk --graphml-at 0.4") == 0);
  REQUIRE(run(size + "--time 0.4 --checkpoint " + base + "_b1.ckpt --out " + base + "_b --vtk --graphml-at 0.4") == 0);
  REQUIRE(run(size + "--time 0.4 --restart " + base + "_b1.ckpt --checkpoint " + base + "_b2.ckpt --out " + base + "_b --vtk --graphml-at 0.4") == 0);
  const std::string a = read(base + "_a.ckpt"), b = read(base + "_b2.ckpt");
  CHECK(a.size() > 1000);
  CHECK(a == b);
  CHECK(read(base + "_a/links.csv") == read(base + "_b/links.csv"));
  // order_parameters.csv: the header then one row per 0.2 s, t = 0 … 0.8, the tool's keys.
  std::ifstream in(base + "_a/order_parameters.csv");
  std::string header, line;
  std::getline(in, header);
  CHECK(header.rfind("time,nodes,edges,density,mean_degree,average_clustering,clique_number,communities,modularity,", 0) == 0);
  CHECK(header.find(",rg,asphericity,shape,clusters,gel_fraction,mean_cluster,largest_cluster,cluster_std") != std::string::npos);
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  CHECK(rows == 5);
  CHECK(std::filesystem::exists(base + "_a/vtk/000000.vtk"));
  CHECK(std::filesystem::exists(base + "_b/graphs/t_0.400.graphml"));
  CHECK(read(base + "_a/graphs/t_0.400.graphml").find("<graphml") != std::string::npos);
  // Restarting from the middle again (a run gone on past its last checkpoint): the rows after
  // the checkpoint's time are dropped, not repeated, and a row cut short at the end is dropped too.
  {
    std::ofstream cut(base + "_b/links.csv", std::ios::app | std::ios::binary);
    cut << "0.8,1";
  }
  REQUIRE(run(size + "--time 0.4 --restart " + base + "_b1.ckpt --out " + base + "_b") == 0);
  CHECK(read(base + "_a/links.csv") == read(base + "_b/links.csv"));
  CHECK(read(base + "_a/order_parameters.csv") == read(base + "_b/order_parameters.csv"));
  // The output written between the steps instead of beside them: the same files, byte for byte.
  REQUIRE(run(size + "--time 0.8 --output-thread off --out " + base + "_d --vtk --graphml-at 0.4") == 0);
  for (const char* file : {"links.csv", "order_parameters.csv", "frames/000004.csv", "vtk/000002.vtk", "graphs/t_0.400.graphml"})
    CHECK(read(base + "_a/" + file) == read(base + "_d/" + file));
  // A corrupt checkpoint: a clear error (status 2: bad input), no crash.
  {
    std::ofstream bad(base + "_bad.ckpt", std::ios::binary);
    bad << a.substr(0, a.size() / 2);
  }
  CHECK(run(size + "--time 0.4 --restart " + base + "_bad.ckpt --out " + base + "_c") == 2);
  CHECK(run.err().find("checkpoint") != std::string::npos);
  // A restart with another time step would mislabel every later time: refused, naming both.
  CHECK(run(size + "--time 0.4 --dt 0.002 --restart " + base + "_b1.ckpt --out " + base + "_b") == 2);
  CHECK(run.err().find("dt = 0.004") != std::string::npos);
  CHECK(run.err().find("dt = 0.002") != std::string::npos);
}
