// The library's recorder on a user's scene: the files and rows it writes, the same bytes with and
// without its output thread, a killed run resumed from its periodic checkpoint ending byte for
// byte as an uninterrupted one, the analysis's threads and sampled betweenness, and the errors
// that must come before the first step.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <acto/core/parallel.hpp>
#include <acto/integrate/implicit_euler.hpp>
#include <acto/io/checkpoint.hpp>
#include <acto/record/recorder.hpp>
#include <acto/scenes/paper.hpp>

namespace unit_recorder {

using namespace acto;
using Catch::Matchers::Contains;

namespace {
std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }
std::filesystem::path fresh(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("acto_test_recorder_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}
RecorderSettings settings_for(const std::filesystem::path& dir) {
  RecorderSettings s;
  s.out = dir;
  s.frame_interval = 0.1;
  s.record_interval = 0.2;
  s.graphml_at = {0.2};
  s.vtk = true;
  return s;
}
const PaperParameters scene_parameters{.filaments = 150, .motors = 150, .crosslinkers = 150, .multilinkers = 150, .valency = 2, .box = 1.0, .seed = 4};
using Small = PaperScene<2, Steric>;

// Steps `scene` for `time` seconds under a recorder of `s`; `stop_early` leaves out finish(), as
// a killed run would.
void record_run(Small& scene, ImplicitEuler& integrate, const RecorderSettings& s, double time, bool stop_early = false) {
  Recorder<3> record(s);
  record.start(scene, integrate);
  for (std::uint64_t i = 0; i < steps_in(time, integrate.parameters().dt); ++i) {
    integrate.step(scene);
    record.after_step(scene, integrate);
  }
  if (!stop_early) record.finish(scene, integrate);
}
}  // namespace

TEST_CASE("the recorder writes frames, links, order parameters, VTK and GraphML on schedule", "[unit][record]") {
  const auto dir = fresh("files");
  auto scene = make_paper_scene<2, Steric>(scene_parameters);
  ImplicitEuler integrate({.dt = 0.004});
  record_run(scene, integrate, settings_for(dir), 0.4);
  for (const char* frame : {"000000", "000001", "000002", "000003", "000004"}) {
    const std::string text = read(dir / "frames" / (std::string(frame) + ".csv"));
    CHECK(text.rfind("filament,vertex,x,y,z\n", 0) == 0);
    CHECK(lines(text) == 1 + 150 * 6);  // 150 filaments of 6 points
    CHECK(std::filesystem::exists(dir / "vtk" / (std::string(frame) + ".vtk")));
  }
  CHECK_FALSE(std::filesystem::exists(dir / "frames" / "000005.csv"));
  const std::string records = read(dir / "order_parameters.csv");
  CHECK(records.rfind("time,nodes,edges,", 0) == 0);
  CHECK(lines(records) == 1 + 3);  // t = 0, 0.2, 0.4
  // links.csv's rows at the last frame are the scene's linked pairs then, kind by kind.
  const std::string links = read(dir / "links.csv");
  CHECK(links.rfind("time,filament_a,filament_b,kind\n", 0) == 0);
  std::map<std::string, std::size_t> last;
  std::istringstream rows(links.substr(links.find('\n') + 1));
  for (std::string row; std::getline(rows, row);)
    if (row.rfind("0.4,", 0) == 0) ++last[row.substr(row.rfind(',') + 1)];
  CHECK(last["crosslinker"] == scene.effect<Crosslinkers>().linked_pairs().size());
  CHECK(last["motor"] == scene.effect<Motors>().linked_pairs().size());
  CHECK(last["multilinker"] == scene.effect<Multilinkers<2>>().linked_pairs().size());
  CHECK(last["crosslinker"] + last["motor"] + last["multilinker"] > 0);
  CHECK(read(dir / "graphs" / "t_0.200.graphml").find("<graphml") != std::string::npos);
}

TEST_CASE("the recorder's output thread changes no byte", "[unit][record]") {
  const auto a = fresh("thread_on"), b = fresh("thread_off");
  auto s = settings_for(a);
  for (bool thread : {true, false}) {
    s.out = thread ? a : b;
    s.output_thread = thread;
    auto scene = make_paper_scene<2, Steric>(scene_parameters);
    ImplicitEuler integrate({.dt = 0.004});
    record_run(scene, integrate, s, 0.2);
  }
  for (const char* file : {"links.csv", "order_parameters.csv", "frames/000002.csv", "vtk/000001.vtk", "graphs/t_0.200.graphml"})
    CHECK(read(a / file) == read(b / file));
}

TEST_CASE("a killed run resumed from its periodic checkpoint ends as an uninterrupted one", "[unit][record][checkpoint]") {
  const auto straight = fresh("straight"), killed = fresh("killed");
  auto s = settings_for(straight);
  s.checkpoint = straight / "final.ckpt";
  {
    auto scene = make_paper_scene<2, Steric>(scene_parameters);
    ImplicitEuler integrate({.dt = 0.004});
    record_run(scene, integrate, s, 0.4);
  }
  s.out = killed;
  s.checkpoint = killed / "final.ckpt";
  s.checkpoint_interval = 0.2;
  {
    auto scene = make_paper_scene<2, Steric>(scene_parameters);
    ImplicitEuler integrate({.dt = 0.004});
    record_run(scene, integrate, s, 0.3, /*stop_early*/ true);  // killed at 0.3 s: its checkpoint is of 0.2 s
  }
  auto scene = make_paper_scene<2, Steric>(scene_parameters);
  ImplicitEuler integrate({.dt = 0.004});
  load_checkpoint(scene, integrate, s.checkpoint);
  CHECK(scene.step_count() == 50);
  s.restart = true;
  record_run(scene, integrate, s, 0.2);
  CHECK(read(straight / "final.ckpt") == read(killed / "final.ckpt"));
  CHECK(read(straight / "links.csv") == read(killed / "links.csv"));
  CHECK(read(straight / "order_parameters.csv") == read(killed / "order_parameters.csv"));
}

TEST_CASE("the recorder refuses to mix runs and finds unwritable paths before the first step", "[unit][record]") {
  const auto dir = fresh("refuse");
  auto scene = make_paper_scene<2, Steric>(scene_parameters);
  ImplicitEuler integrate({.dt = 0.004});
  record_run(scene, integrate, settings_for(dir), 0.4);
  auto again = make_paper_scene<2, Steric>(scene_parameters);
  ImplicitEuler integrate_again({.dt = 0.004});
  auto s = settings_for(dir);
  CHECK_THROWS_WITH(Recorder<3>(s).start(again, integrate_again), Contains("out = ") && Contains("earlier run"));
  // --overwrite replaces the earlier run: a shorter one leaves none of its later frames.
  s.overwrite = true;
  record_run(again, integrate_again, s, 0.2);
  CHECK(std::filesystem::exists(dir / "frames" / "000002.csv"));
  CHECK_FALSE(std::filesystem::exists(dir / "frames" / "000003.csv"));
  CHECK(lines(read(dir / "order_parameters.csv")) == 1 + 2);
  // /proc refuses new files even to root.
  auto bad = settings_for(fresh("unused"));
  bad.checkpoint = "/proc/acto_no_such_dir/final.ckpt";
  CHECK_THROWS_WITH(Recorder<3>(bad).start(again, integrate_again), Contains("checkpoint = /proc/acto_no_such_dir/final.ckpt"));
  bad = settings_for("/proc/acto_run");
  CHECK_THROWS_WITH(Recorder<3>(bad).start(again, integrate_again), Contains("out = /proc/acto_run"));
  bad = settings_for(fresh("unused"));
  bad.frame_interval = 0;
  CHECK_THROWS_WITH(Recorder<3>(bad), Contains("frame_interval") && Contains("0"));
}

TEST_CASE("the recorder's analysis: threads change no byte, sampled betweenness adds its columns", "[unit][record]") {
  const acto::AllowThreads allow(3);  // 3 threads even on a 2-core machine
  const auto one = fresh("analysis_1"), three = fresh("analysis_3"), sampled = fresh("analysis_sampled");
  auto s = settings_for(one);
  const auto run = [&](const RecorderSettings& settings) {
    auto scene = make_paper_scene<2, Steric>(scene_parameters);
    ImplicitEuler integrate({.dt = 0.004});
    record_run(scene, integrate, settings, 0.4);
  };
  run(s);
  s.out = three;
  s.analysis.threads = 3;
  run(s);
  CHECK(read(one / "order_parameters.csv") == read(three / "order_parameters.csv"));
  CHECK(read(one / "graphs" / "t_0.200.graphml") == read(three / "graphs" / "t_0.200.graphml"));
  s.out = sampled;
  s.analysis.betweenness = BetweennessMethod::sampled;
  s.analysis.epsilon = 0.25;  // exact in binary, and in the text
  s.analysis.delta = 0.5;
  run(s);
  // The same table with betweenness_epsilon and betweenness_delta after betweenness_max.
  const auto table = [](const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream lines_in(text);
    for (std::string line; std::getline(lines_in, line);) {
      rows.emplace_back();
      std::istringstream fields(line);
      for (std::string field; std::getline(fields, field, ',');) rows.back().push_back(field);
    }
    return rows;
  };
  const auto exact_rows = table(read(one / "order_parameters.csv")), sampled_rows = table(read(sampled / "order_parameters.csv"));
  REQUIRE(sampled_rows.size() == exact_rows.size());
  const auto& header = exact_rows[0];
  const auto at = std::size_t(std::find(header.begin(), header.end(), "betweenness_max") - header.begin()) + 1;
  REQUIRE(at < header.size());
  for (std::size_t r = 0; r < exact_rows.size(); ++r) {
    auto want = exact_rows[r];
    want.insert(want.begin() + std::ptrdiff_t(at), {r ? "0.25" : "betweenness_epsilon", r ? "0.5" : "betweenness_delta"});
    auto got = sampled_rows[r];
    REQUIRE(got.size() == want.size());
    got[at - 1] = want[at - 1];  // betweenness_max: the estimate; every other column exact
    CHECK(got == want);
  }
  // A restart continues its run's table: it keeps the betweenness it was recorded with.
  auto restart = settings_for(one);
  restart.restart = true;
  restart.analysis.betweenness = BetweennessMethod::sampled;
  auto scene = make_paper_scene<2, Steric>(scene_parameters);
  ImplicitEuler integrate({.dt = 0.004});
  CHECK_THROWS_WITH(Recorder<3>(restart).start(scene, integrate),
                    Contains("analysis.betweenness = sampled: the run in " + one.string() + " recorded exact betweenness"));
  restart.out = sampled;
  restart.analysis.betweenness = BetweennessMethod::exact;
  CHECK_THROWS_WITH(Recorder<3>(restart).start(scene, integrate), Contains("recorded sampled betweenness"));
  auto bad = settings_for(fresh("unused"));
  bad.analysis.epsilon = 0;
  CHECK_THROWS_WITH(Recorder<3>(bad), "analysis.epsilon = 0 is out of range: expected [0.0001, 0.5]");
  bad.analysis.epsilon = 0.01;
  bad.analysis.threads = 0;
  CHECK_THROWS_WITH(Recorder<3>(bad), "analysis.threads = 0 is out of range: expected [1, 1024]");
}

}  // namespace unit_recorder
