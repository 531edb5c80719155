#pragma once
// collect's tables across runs: correlation.csv, the Pearson correlation of every pair of order
// parameters over every (run, time) row of every done run, each pair over the rows where both are
// defined (pandas' pairwise-complete DataFrame.corr), empty where a parameter is constant; and
// pmf.csv, per group the KDE-based potential of mean force of mean neighbour degree and mean
// cluster size (acto/stats/kde.hpp, Scott's rule as scipy.stats.gaussian_kde) over all the group's
// rows, on 200 points from the sample's min to its max, −ln(density / its maximum).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "acto/stats/correlation.hpp"
#include "acto/stats/kde.hpp"
#include "groups.hpp"
#include "text_files.hpp"

namespace acto::campaign {

/// DIR/summary/correlation.csv.
inline std::string correlation_csv(const std::vector<std::string>& params, const Tables& tables) {
  std::vector<std::vector<double>> columns(params.size());
  for (const auto& table : tables)
    if (table)
      for (const auto& row : table->rows)
        for (std::size_t p = 0; p < params.size(); ++p) columns[p].push_back(row[p]);
  std::vector<std::vector<double>> r(params.size(), std::vector<double>(params.size(), std::nan("")));
  for (std::size_t i = 0; i < params.size(); ++i)
    for (std::size_t j = i; j < params.size(); ++j) {
      std::vector<double> x, y;
      for (std::size_t k = 0; k < columns[i].size(); ++k)
        if (std::isfinite(columns[i][k]) && std::isfinite(columns[j][k])) {
          x.push_back(columns[i][k]);
          y.push_back(columns[j][k]);
        }
      if (x.size() >= 2) r[i][j] = r[j][i] = pearson_correlation(x, y);  // NaN when either is constant
    }
  std::string out = "parameter";
  for (const auto& p : params) add_field(out, p);
  out += "\n";
  for (std::size_t i = 0; i < params.size(); ++i) {
    out += params[i];
    for (std::size_t j = 0; j < params.size(); ++j) add_field(out, number_text(r[i][j]));
    out += "\n";
  }
  return out;
}

/// The observables of pmf.csv.
inline const std::vector<std::string>& pmf_observables() {
  static const std::vector<std::string> names = {"mean_neighbor_degree", "mean_cluster"};
  return names;
}

/// DIR/summary/pmf.csv; a group whose sample has no spread (or under 2 values) is left out, said on stderr.
inline std::string pmf_csv(const Groups& g, const std::vector<std::string>& params, const Tables& tables, std::size_t points = 200) {
  std::string out;
  for (const auto& c : g.columns) out += summary_name(c) + ",";
  out += "observable,x,density,pmf\n";
  for (const auto& group : g.groups) {
    if (group.done.empty()) continue;
    for (const auto& name : pmf_observables()) {
      const auto column = std::find(params.begin(), params.end(), name);
      if (column == params.end()) continue;
      const auto p = static_cast<std::size_t>(column - params.begin());
      std::vector<double> sample;
      for (const std::size_t task : group.done)
        for (const auto& row : tables[task]->rows)
          if (std::isfinite(row[p])) sample.push_back(row[p]);
      const auto [lo, hi] = std::minmax_element(sample.begin(), sample.end());
      if (sample.size() < 2 || *lo == *hi) {
        std::fprintf(stderr, "collect: %s: %s has %s: no PMF\n", group_label(g, group).c_str(), name.c_str(),
                     sample.size() < 2 ? "under 2 defined values" : "one value only");
        continue;
      }
      const GaussianKde kde(sample);
      const double min = *lo, step = (*hi - *lo) / double(points - 1);
      std::vector<double> x(points), density(points);
      for (std::size_t i = 0; i < points; ++i) x[i] = double(i) * step + min;  // numpy.linspace's arithmetic
      x.back() = *hi;
      for (std::size_t i = 0; i < points; ++i) density[i] = kde(x[i]);
      const double top = *std::max_element(density.begin(), density.end());
      for (std::size_t i = 0; i < points; ++i) {
        out += row_start(group) + name;
        add_field(out, number_text(x[i]));
        add_field(out, number_text(density[i]));
        add_field(out, density[i] > 0 ? number_text(-std::log(density[i] / top)) : std::string());
        out += '\n';
      }
    }
  }
  return out;
}

}  // namespace acto::campaign
