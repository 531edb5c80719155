#pragma once
// `collect`: the summaries of DIR/summary (campaign_formats.md) from the order_parameters.csv of
// the done runs only (a run in progress or failed would bias a group towards its early times), on
// a partial campaign too; stderr says how many runs each group has of how many planned.
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "acto/core/error.hpp"
#include "correlation_pmf.hpp"
#include "groups.hpp"
#include "plan.hpp"
#include "run_files.hpp"
#include "run_table.hpp"
#include "summary_tables.hpp"
#include "text_files.hpp"

namespace acto::campaign {

/// DIR/summary/groups.csv: per group, its done and planned runs.
inline std::string groups_csv(const Groups& g) {
  std::string out;
  for (const auto& c : g.columns) out += summary_name(c) + ",";
  out += "runs_done,runs_planned\n";
  for (const auto& group : g.groups) {
    out += row_start(group) + std::to_string(group.done.size());
    add_field(out, std::to_string(group.tasks.size()));
    out += '\n';
  }
  return out;
}

/// Writes DIR/summary/*.csv; 1 (nothing written) when no run is done yet.
inline int collect(const std::filesystem::path& dir, const Plan& plan, double last_seconds) {
  const Groups g = group_runs(plan, [&](std::size_t task) { return RunFiles{dir / plan.runs[task].dir}.is_done(); });
  Tables tables(plan.runs.size());
  std::vector<std::string> params;
  std::size_t done = 0;
  for (const auto& group : g.groups)
    for (const std::size_t task : group.done) {
      const auto path = dir / plan.runs[task].dir / "order_parameters.csv";
      if (!std::filesystem::exists(path)) throw error(plan.runs[task].dir + " is done but has no order_parameters.csv");
      tables[task] = read_run_table(path);
      if (done++ == 0) params = tables[task]->columns;
      else if (tables[task]->columns != params)
        throw error(path.string() + ": its columns differ from those of the first done run's order_parameters.csv");
    }
  for (const auto& group : g.groups)
    std::fprintf(stderr, "collect: %s: %zu of %zu runs\n", group_label(g, group).c_str(), group.done.size(), group.tasks.size());
  if (done == 0) {
    std::fprintf(stderr, "collect: no run is done yet: nothing to collect\n");
    return 1;
  }
  const auto out = dir / "summary";
  std::filesystem::create_directories(out);
  write_text(out / "groups.csv", groups_csv(g));
  write_text(out / "timeseries.csv", timeseries_csv(g, params, tables));
  write_text(out / "state.csv", state_csv(g, params, tables, last_seconds));
  write_text(out / "correlation.csv", correlation_csv(params, tables));
  write_text(out / "pmf.csv", pmf_csv(g, params, tables));
  std::fprintf(stderr, "collect: %zu of %zu runs done; summaries in %s\n", done, plan.runs.size(), out.string().c_str());
  return 0;
}

}  // namespace acto::campaign
