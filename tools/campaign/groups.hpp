#pragma once
// The groups of a campaign: runs that differ in their seed alone are one condition; collect's
// statistics run over each group's done runs. Groups come in the order of their first run.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "plan.hpp"
#include "run_table.hpp"
#include "text_files.hpp"

namespace acto::campaign {

struct Group {
  std::vector<std::string> key;    ///< the group parameters' values ("" = acto_paper_scene's default)
  std::vector<std::size_t> tasks;  ///< every planned run
  std::vector<std::size_t> done;   ///< the done ones, in task order
};

struct Groups {
  std::vector<std::string> columns;  ///< every parameter but the seed, sorted
  std::vector<Group> groups;
};

/// A group parameter's name in the summaries: the flag's, but the run's length `time` is
/// `run_time` there, beside timeseries.csv's own `time` column (the time of each row).
inline std::string summary_name(const std::string& flag) { return flag == "time" ? "run_time" : flag; }

/// The groups of `plan`; `is_done(task)` tells the done runs.
template <class IsDone>
Groups group_runs(const Plan& plan, IsDone&& is_done) {
  Groups g;
  for (const auto& c : plan.columns)
    if (c != "seed") g.columns.push_back(c);
  std::map<std::vector<std::string>, std::size_t> index;
  for (const auto& run : plan.runs) {
    std::vector<std::string> key;
    for (const auto& c : g.columns) {
      const auto v = run.params.find(c);
      key.push_back(v == run.params.end() ? std::string() : v->second);
    }
    const auto [it, fresh] = index.try_emplace(key, g.groups.size());
    if (fresh) g.groups.push_back({key, {}, {}});
    g.groups[it->second].tasks.push_back(run.task);
    if (is_done(run.task)) g.groups[it->second].done.push_back(run.task);
  }
  return g;
}

/// "a,b,c,": the group's key as the first fields of a summary row, ready for the next.
inline std::string row_start(const Group& group) {
  std::string out;
  for (const auto& value : group.key) {
    out += value;
    out += ',';
  }
  return out;
}

/// "valency=2 motors=10": the parameters that tell the groups apart (all of them when one group).
inline std::string group_label(const Groups& g, const Group& group) {
  std::string out;
  for (std::size_t c = 0; c < g.columns.size(); ++c) {
    bool varies = false;
    for (const auto& other : g.groups) varies = varies || other.key[c] != group.key[c];
    if (varies || g.groups.size() == 1)
      out += (out.empty() ? "" : " ") + g.columns[c] + "=" + (group.key[c].empty() ? "(default)" : group.key[c]);
  }
  return out.empty() ? "every run" : out;
}

/// The done runs' tables, by task (empty for the others).
using Tables = std::vector<std::optional<RunTable>>;

}  // namespace acto::campaign
