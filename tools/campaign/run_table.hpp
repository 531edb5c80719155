#pragma once
// A run's order_parameters.csv as numbers: the time column, then every order parameter in the
// file's column order; an empty field (undefined, e.g. the assortativity of a graph without
// edges) is NaN.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/io/csv.hpp"
#include "text_files.hpp"

namespace acto::campaign {

struct RunTable {
  std::vector<std::string> columns;        ///< the order parameters (time excluded)
  std::vector<double> times;               ///< s, one per row
  std::vector<std::vector<double>> rows;   ///< rows[r][c]: parameter c at times[r]; NaN: undefined
};

inline RunTable read_run_table(const std::filesystem::path& path) {
  io::CsvReader csv(path);
  RunTable t;
  if (csv.header().empty() || csv.header()[0] != "time") throw error(path.string() + ":1: bad header: expected 'time' first");
  t.columns.assign(csv.header().begin() + 1, csv.header().end());
  while (csv.next()) {
    const double time = csv.real(0);
    if (!t.times.empty() && !(time > t.times.back())) throw error(csv.where() + "time " + number_text(time) + " after " + number_text(t.times.back()));
    t.times.push_back(time);
    std::vector<double> row(t.columns.size());
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string field = csv.text(c + 1);
      row[c] = field.empty() ? std::nan("") : number_value(field);
      if (!field.empty() && !std::isfinite(row[c]))
        throw error(csv.where() + "column '" + t.columns[c] + "': '" + field + "' is not a number");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace acto::campaign
