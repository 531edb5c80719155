// acto_campaign plan: the runs of a campaign file in task order, planning again changes nothing,
// another campaign into the same directory and bad campaign files are refused (exit 2, naming the key).
#include <catch2/catch.hpp>

#include <string>
#include <utility>
#include <vector>

#include "campaign_support.hpp"

namespace plan_test {

using namespace campaign_test;

TEST_CASE("campaign plan: the grid's product then the points, each with every seed, again no change, another campaign refused",
          "[campaign]") {
  const auto dir = work_dir("plan");
  const Campaign campaign{dir, "plan"};
  const std::string text = R"({
    "description": "two motor contents by two valencies, and one point",
    "base": {"filaments": 40, "box": 1.25, "time": 2, "dt": 0.004, "steric": false},
    "grid": {"valency": [2, 5], "motors": [0, 1e1]},
    "points": [{"valency": 3, "crosslinkers": 7}],
    "seeds": [3, 7],
    "record": {"record-interval": 0.5, "graphml-at": [1], "vtk": true}
  })";
  write(dir / "c.json", text);
  const auto out = dir / "C";
  REQUIRE(campaign("plan " + (dir / "c.json").string() + " --out " + out.string()) == 0);
  // motors before valency (sorted), valency fastest; the seed fastest of all; 1e1 read as 10.
  CHECK(read(out / "runs.csv") ==
        "task,dir,box,crosslinkers,dt,filaments,motors,seed,steric,time,valency\n"
        "0,runs/000000,1.25,,0.004,40,0,3,off,2,2\n"
        "1,runs/000001,1.25,,0.004,40,0,7,off,2,2\n"
        "2,runs/000002,1.25,,0.004,40,0,3,off,2,5\n"
        "3,runs/000003,1.25,,0.004,40,0,7,off,2,5\n"
        "4,runs/000004,1.25,,0.004,40,10,3,off,2,2\n"
        "5,runs/000005,1.25,,0.004,40,10,7,off,2,2\n"
        "6,runs/000006,1.25,,0.004,40,10,3,off,2,5\n"
        "7,runs/000007,1.25,,0.004,40,10,7,off,2,5\n"
        "8,runs/000008,1.25,7,0.004,40,,3,off,2,3\n"
        "9,runs/000009,1.25,7,0.004,40,,7,off,2,3\n");
  CHECK(read(out / "campaign.json") == text);
  for (int r = 0; r < 10; ++r) CHECK(fs::is_directory(out / "runs" / ("00000" + std::to_string(r))));
  CHECK(campaign.out().find("planned 10 runs") != std::string::npos);

  // Again: the same files, not even rewritten (Snakemake reads the time stamps).
  const auto before = stamped_files(out);
  REQUIRE(campaign("plan " + (dir / "c.json").string() + " --out " + out.string()) == 0);
  CHECK(campaign.out().find("already planned") != std::string::npos);
  CHECK(stamped_files(out) == before);

  // Another campaign (one character more) into the same directory: refused, nothing changed.
  write(dir / "other.json", text + " ");
  CHECK(campaign("plan " + (dir / "other.json").string() + " --out " + out.string()) == 2);
  CHECK(campaign.err().find("holds another campaign") != std::string::npos);
  CHECK(stamped_files(out) == before);
}

TEST_CASE("campaign plan: a bad campaign file exits 2 naming the key, and writes nothing", "[campaign]") {
  const auto dir = work_dir("plan_bad");
  const Campaign campaign{dir, "bad"};
  const std::string good_base = R"("base": {"filaments": 20, "time": 1})";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"bsae": {}, "grid": {"valency": [2]}, "seeds": 1})", "bsae: unknown key"},
      {R"({"base": {"filament": 20, "time": 1}, "grid": {"valency": [2]}, "seeds": 1})", "base.filament: unknown flag"},
      {"{" + good_base + R"(, "grid": {"valency": [2]}, "seeds": 1, "record": {"frame_interval": 1}})", "record.frame_interval: unknown setting"},
      {"{" + good_base + R"(, "grid": {"valency": [2, 9]}, "seeds": 1})", "grid.valency[1] = 9 is out of range: expected an integer in [2, 7]"},
      {"{" + good_base + R"(, "grid": {"valency": [2, 2]}, "seeds": 1})", "grid.valency[1] = 2: expected a value not given before"},
      {"{" + good_base + R"(, "grid": {"valency": [2.5]}, "seeds": 1})", "grid.valency[0] = 2.5 is not an integer"},
      {R"({"base": {"box": -1, "time": 1}, "grid": {"valency": [2]}, "seeds": 1})", "base.box = -1 is out of range"},
      {R"({"base": {"filaments": "ten", "time": 1}, "grid": {"valency": [2]}, "seeds": 1})", "base.filaments = \"ten\""},
      {R"({"base": {"steric": "maybe", "time": 1}, "grid": {"valency": [2]}, "seeds": 1})", "base.steric = \"maybe\""},
      {R"({"base": {"solver": "gmres", "time": 1}, "grid": {"valency": [2]}, "seeds": 1})", "base.solver = \"gmres\": expected cg or bicgstab"},
      {"{" + good_base + R"(, "grid": {}, "seeds": 1})", "grid: empty"},
      {"{" + good_base + R"(, "seeds": 1})", "grid: empty"},
      {"{" + good_base + R"(, "grid": {"valency": []}, "seeds": 1})", "grid.valency = []: expected a non-empty list"},
      {"{" + good_base + R"(, "grid": {"valency": [2]}, "seeds": 0})", "seeds = 0 is out of range"},
      {"{" + good_base + R"(, "grid": {"valency": [2]}, "seeds": [1, 1]})", "seeds[1] = 1: expected a seed not given before"},
      {"{" + good_base + R"(, "grid": {"valency": [2]}})", "seeds: missing"},
      {R"({"base": {"filaments": 20}, "grid": {"valency": [2]}, "seeds": 1})", "time: missing"},
      {R"({"base": {"time": 1, "dt": 2}, "grid": {"valency": [2]}, "seeds": 1})", "dt = 2 (grid point valency=2): expected at most time = 1"},
      {"{" + good_base + R"(, "grid": {"valency": [2]}, "points": [{"valency": 2}], "seeds": 1})", "points[0]: the same flags"},
      {R"({"base": {"seed": 4, "time": 1}, "grid": {"valency": [2]}, "seeds": 1})", "base.seed: the seeds come from"},
      {"{" + good_base + R"(, "grid": {"valency": [2]}, "seeds": 1, "record": {"vtk": "yes"}})", "record.vtk = \"yes\": expected true or false"},
      {"{" + good_base + R"(, "grid": {"valency": [2]}, "seeds": 1, "record": {"graphml-at": [-1]}})", "record.graphml-at[0] = -1"},
      // The analysis's betweenness, with acto_paper_scene's ranges (acto_app/analysis_flags.hpp).
      {"{" + good_base + R"(, "grid": {"valency": [2]}, "seeds": 1, "record": {"betweenness": "approximate"}})",
       "record.betweenness = \"approximate\": expected exact or sampled"},
      {"{" + good_base + R"(, "grid": {"valency": [2]}, "seeds": 1, "record": {"epsilon": 0.9}})",
       "record.epsilon = 0.9 is out of range: expected a value in [1e-04, 0.5]"},
      {"{" + good_base + R"(, "grid": {"valency": [2]}, "seeds": 1, "record": {"delta": 0}})",
       "record.delta = 0 is out of range: expected a value in [1e-06, 0.5]"},
      {"{" + good_base + R"(, "grid": {"valency": [2]}, "seeds": 1, "record": {"epsilon": "small"}})",
       "record.epsilon = \"small\": expected a number (a value in [1e-04, 0.5])"},
      {"{" + good_base + R"(, "points": [{"valency": 1}], "seeds": 1})", "points[0].valency = 1 is out of range"},
      {R"({"base": {"time": 1}, "grid": {"valency": [2]}, "seeds": 1,})", "not a JSON file"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& [json, message] = cases[i];
    INFO("case " << i << ": " << json);
    write(dir / "bad.json", json);
    const auto out = dir / ("out" + std::to_string(i));
    CHECK(campaign("plan " + (dir / "bad.json").string() + " --out " + out.string()) == 2);
    INFO(campaign.err());
    CHECK(campaign.err().find(message) != std::string::npos);
    CHECK(campaign.err().find("bad.json: ") != std::string::npos);  // the file is named too
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("campaign run, status, collect: a directory not planned, a task out of range or --task with --jobs exit 2", "[campaign]") {
  const auto dir = work_dir("not_planned");
  const Campaign campaign{dir, "np"};
  for (const char* command : {"run", "status", "collect"}) {
    CHECK(campaign(std::string(command) + " " + dir.string()) == 2);
    CHECK(campaign.err().find("no campaign.json") != std::string::npos);
  }
  write(dir / "c.json", R"({"base": {"filaments": 20, "time": 0.1}, "grid": {"valency": [2, 3]}, "seeds": 1})");
  REQUIRE(campaign("plan " + (dir / "c.json").string() + " --out " + (dir / "C").string()) == 0);
  CHECK(campaign("run " + (dir / "C").string() + " --task 2") == 2);
  CHECK(campaign.err().find("--task = 2 is out of range: expected an integer in [0, 1]") != std::string::npos);
  CHECK(campaign("run " + (dir / "C").string(), "SLURM_ARRAY_TASK_ID=5") == 2);
  CHECK(campaign.err().find("SLURM_ARRAY_TASK_ID = 5 is out of range") != std::string::npos);
  CHECK(campaign("run " + (dir / "C").string() + " --task 0 --jobs 2") == 2);
  CHECK(campaign.err().find("--task with --jobs") != std::string::npos);
  CHECK(campaign("run " + (dir / "C").string() + " --program " + (dir / "nothing").string()) == 2);
  CHECK(campaign.err().find("--program") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "C" / "runs" / "000000" / "log.txt"));  // nothing ran
}

}  // namespace plan_test
