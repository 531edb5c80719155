#pragma once
// The plan: a campaign's runs in task order (the grid's product, keys sorted by name and the last
// key fastest, then the points; each with every seed, the seed fastest), DIR/runs.csv that lists
// them, and the planned directory. Planning is a pure function of campaign.json's bytes, so `run`,
// `status` and `collect` plan again from DIR/campaign.json and check that runs.csv agrees.
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "acto_app/output.hpp"
#include "acto_app/usage_error.hpp"
#include "campaign_file.hpp"
#include "text_files.hpp"

namespace acto::campaign {

struct PlannedRun {
  std::size_t task = 0;
  std::string dir;    ///< relative to the campaign's directory: runs/NNNNNN
  FlagValues params;  ///< every flag the run sets, its seed included
};

struct Plan {
  std::vector<std::string> columns;  ///< every parameter set by any run, sorted by name ("seed" among them)
  std::vector<PlannedRun> runs;
  std::vector<std::string> record_args;
  bool periodic_checkpoints = false;
};

namespace detail {

// A run's flags must give its length (a resumed run is told the time left), and dt <= time.
inline void check_run_flags(const FlagValues& p, const std::string& where) {
  const auto time = p.find("time");
  if (time == p.end())
    throw app::usage_error("time: missing for " + where + ": expected it in base, in grid or in every point (each run's length)");
  if (const auto dt = p.find("dt"); dt != p.end() && number_value(dt->second) > number_value(time->second))
    throw app::usage_error("dt = " + dt->second + " (" + where + "): expected at most time = " + time->second);
}

inline void add_with_seeds(Plan& plan, const FlagValues& flags, const std::vector<std::uint64_t>& seeds) {
  for (const std::uint64_t seed : seeds) {
    PlannedRun run;
    run.task = plan.runs.size();
    char dir[32];
    std::snprintf(dir, sizeof dir, "runs/%06zu", run.task);
    run.dir = dir;
    run.params = flags;
    run.params["seed"] = std::to_string(seed);
    plan.runs.push_back(std::move(run));
  }
}

}  // namespace detail

/// The runs of campaign `c`; app::usage_error for a run without its time, or a point repeating a run.
inline Plan make_plan(const Campaign& c) {
  Plan plan;
  plan.record_args = c.record_args;
  plan.periodic_checkpoints = c.periodic_checkpoints;
  std::set<FlagValues> seen;
  if (!c.grid.empty()) {
    std::vector<std::size_t> at(c.grid.size(), 0);  // an odometer over the grid, the last key fastest
    for (bool more = true; more;) {
      FlagValues flags = c.base;
      std::string where = "grid point";
      for (std::size_t k = 0; k < c.grid.size(); ++k) {
        flags[c.grid[k].first] = c.grid[k].second[at[k]];
        where += " " + c.grid[k].first + "=" + c.grid[k].second[at[k]];
      }
      detail::check_run_flags(flags, where);
      seen.insert(flags);
      detail::add_with_seeds(plan, flags, c.seeds);
      more = false;
      for (std::size_t k = c.grid.size(); k-- > 0;) {
        if (++at[k] < c.grid[k].second.size()) {
          more = true;
          break;
        }
        at[k] = 0;
      }
    }
  }
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    FlagValues flags = c.base;
    for (const auto& [flag, value] : c.points[i]) flags[flag] = value;
    const std::string where = "points[" + std::to_string(i) + "]";
    detail::check_run_flags(flags, where);
    if (!seen.insert(flags).second) throw app::usage_error(where + ": the same flags as an earlier grid point or point (its runs would repeat)");
    detail::add_with_seeds(plan, flags, c.seeds);
  }
  std::set<std::string> names;
  for (const auto& run : plan.runs)
    for (const auto& [flag, value] : run.params) names.insert(flag);
  plan.columns.assign(names.begin(), names.end());
  return plan;
}

/// The plan of the campaign file `text`; app::usage_error "<source>: <key> ..." when refused.
inline Plan plan_campaign(const std::string& text, const std::string& source) {
  const Campaign c = parse_campaign(text, source);
  try {
    return make_plan(c);
  } catch (const app::usage_error& e) {
    throw app::usage_error(source + ": " + e.what());
  }
}

/// DIR/runs.csv: task,dir,<columns>; a flag a run leaves to acto_paper_scene's default is empty.
inline std::string runs_csv(const Plan& plan) {
  std::string text = "task,dir";
  for (const auto& c : plan.columns) add_field(text, c);
  text += "\n";
  for (const auto& run : plan.runs) {
    text += std::to_string(run.task);
    add_field(text, run.dir);
    for (const auto& c : plan.columns) {
      const auto v = run.params.find(c);
      add_field(text, v == run.params.end() ? std::string() : v->second);
    }
    text += "\n";
  }
  return text;
}

/// Plans `campaign_bytes` (the file's content) into `dir`: campaign.json first (so that an
/// interrupted plan is completed by planning again), the run directories, then runs.csv; files
/// already holding their content are not touched. True when `dir` was already planned so.
inline bool write_plan(const std::filesystem::path& dir, const std::string& campaign_bytes, const Plan& plan) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto old = read_text(dir / "campaign.json");
  if (old && *old != campaign_bytes)
    throw app::usage_error("--out = " + dir.string() + " holds another campaign (its campaign.json differs): plan this one into a new directory");
  if (!old && (fs::exists(dir / "runs.csv", ec) || fs::exists(dir / "runs", ec)))
    throw app::usage_error("--out = " + dir.string() + " holds runs but no campaign.json: plan into a new directory");
  const std::string table = runs_csv(plan);
  if (const auto old_table = read_text(dir / "runs.csv"); old && old_table && *old_table != table)
    throw app::usage_error(dir.string() + "/runs.csv differs from the plan of its campaign.json (edited, or planned by another version)");
  if (!old) app::require_writable_directory("--out", dir);  // once planned, its own writes say if it fails
  bool unchanged = !write_if_different(dir / "campaign.json", campaign_bytes);
  for (const auto& run : plan.runs) unchanged = !fs::create_directories(dir / run.dir) && unchanged;
  unchanged = !write_if_different(dir / "runs.csv", table) && unchanged;
  return unchanged;
}

/// The plan of the campaign planned in `dir`, checked against its runs.csv.
inline Plan load_plan(const std::filesystem::path& dir) {
  const auto bytes = read_text(dir / "campaign.json");
  if (!bytes)
    throw app::usage_error(dir.string() + ": no campaign.json: not a planned campaign (acto_campaign plan CAMPAIGN.json --out " +
                           dir.string() + ")");
  Plan plan = plan_campaign(*bytes, (dir / "campaign.json").string());
  const auto table = read_text(dir / "runs.csv");
  if (!table) throw app::usage_error(dir.string() + ": no runs.csv: its planning was interrupted; plan it again");
  if (*table != runs_csv(plan))
    throw app::usage_error(dir.string() + "/runs.csv differs from the plan of its campaign.json (edited, or planned by another version)");
  return plan;
}

}  // namespace acto::campaign
