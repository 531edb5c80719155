#pragma once
// collect's per-group tables (campaign_formats.md): timeseries.csv, each order parameter's mean,
// sd and 90% band over the group's runs at every recorded time, and state.csv, the group's mean
// and sd of each run's mean over its last seconds (the state diagrams' values). A statistic is
// over the runs whose value is defined (NumPy's nanmean): an undefined value leaves its run out.
#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "acto/stats/mean_band.hpp"
#include "groups.hpp"
#include "text_files.hpp"

namespace acto::campaign {

namespace detail {

inline std::string header(const Groups& g, const std::string& middle, const std::vector<std::string>& params,
                          const std::vector<std::string>& suffixes) {
  std::string out;
  for (const auto& c : g.columns) out += summary_name(c) + ",";
  out += middle;
  for (const auto& p : params)
    for (const auto& s : suffixes) add_field(out, p + s);
  return out + "\n";
}

inline std::string fields(const MeanBand& b, bool band) {
  std::string out;
  add_field(out, number_text(b.mean));
  add_field(out, number_text(b.sd));
  if (band) {
    add_field(out, number_text(b.lo));
    add_field(out, number_text(b.hi));
  }
  return out;
}

}  // namespace detail

/// DIR/summary/timeseries.csv: per group and time, n (the runs recorded then) and every P's
/// P_mean,P_sd,P_lo,P_hi.
inline std::string timeseries_csv(const Groups& g, const std::vector<std::string>& params, const Tables& tables) {
  std::string out = detail::header(g, "time,n", params, {"_mean", "_sd", "_lo", "_hi"});
  for (const auto& group : g.groups) {
    std::set<double> times;
    for (const std::size_t task : group.done) times.insert(tables[task]->times.begin(), tables[task]->times.end());
    std::vector<std::size_t> at(group.done.size(), 0);  // each run's next row: the times ascend
    for (const double t : times) {
      std::vector<const std::vector<double>*> rows;
      for (std::size_t r = 0; r < group.done.size(); ++r) {
        const RunTable& table = *tables[group.done[r]];
        if (at[r] < table.times.size() && table.times[at[r]] == t) rows.push_back(&table.rows[at[r]++]);
      }
      out += row_start(group) + number_text(t);
      add_field(out, std::to_string(rows.size()));
      for (std::size_t p = 0; p < params.size(); ++p) {
        std::vector<double> values;
        for (const auto* row : rows)
          if (std::isfinite((*row)[p])) values.push_back((*row)[p]);
        out += detail::fields(mean_band(values), true);
      }
      out += "\n";
    }
  }
  return out;
}

/// DIR/summary/state.csv: per group, n (its done runs) and every P's P_mean,P_sd over the runs of
/// each run's mean over its rows with time > t_end − last_seconds.
inline std::string state_csv(const Groups& g, const std::vector<std::string>& params, const Tables& tables, double last_seconds) {
  std::string out = detail::header(g, "n", params, {"_mean", "_sd"});
  for (const auto& group : g.groups) {
    if (group.done.empty()) continue;
    out += row_start(group) + std::to_string(group.done.size());
    for (std::size_t p = 0; p < params.size(); ++p) {
      std::vector<double> run_means;
      for (const std::size_t task : group.done) {
        const RunTable& table = *tables[task];
        if (table.times.empty()) continue;
        const double from = table.times.back() - last_seconds;
        double sum = 0;
        std::size_t count = 0;
        for (std::size_t r = 0; r < table.times.size(); ++r)
          if (table.times[r] > from && std::isfinite(table.rows[r][p])) {
            sum += table.rows[r][p];
            ++count;
          }
        if (count) run_means.push_back(sum / double(count));
      }
      out += detail::fields(mean_band(run_means), false);
    }
    out += "\n";
  }
  return out;
}

}  // namespace acto::campaign
