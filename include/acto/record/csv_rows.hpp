#pragma once
// The text of the recorder's CSV tables: rows of links.csv, of order_parameters.csv, and the rows
// a restart keeps (docs/recording.md).
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>

#include "acto/graph/order_parameter_record.hpp"
#include "acto/observe/snapshot.hpp"

namespace acto::record {

/// The rows of CSV `text` whose first field (the time) is at most `time`, the header kept; a last
/// row without its newline (a run killed while writing) is dropped too.
inline std::string rows_until(const std::string& text, double time) {
  std::size_t end = text.find('\n');
  if (end == std::string::npos) return text;
  for (std::size_t at = end + 1; at < text.size();) {
    const std::size_t next = text.find('\n', at);
    if (next == std::string::npos || std::strtod(text.c_str() + at, nullptr) > time + 1e-9) break;
    end = next;
    at = next + 1;
  }
  return text.substr(0, end + 1);
}

inline constexpr std::string_view links_header = "time,filament_a,filament_b,kind\n";

/// Appends links.csv's rows `time,a,b,kind` for `pairs` to `text`.
inline void append_links(std::string& text, double time, const FilamentPairs& pairs, std::string_view kind) {
  std::ostringstream rows;
  rows.precision(9);
  for (const auto& [a, b] : pairs) rows << time << ',' << a << ',' << b << ',' << kind << '\n';
  text += rows.str();
}

/// Appends order_parameters.csv's row for `time` to `text`, and its header first if `text` is empty;
/// an undefined value (NaN) is an empty field.
inline void append_order_parameters(std::string& text, double time, const OrderParameterRecord& row) {
  if (text.empty()) {
    text = "time";
    for (const auto& [key, value] : row) text += "," + key;
    text += "\n";
  }
  std::ostringstream line;
  line.precision(10);
  line << time;
  for (const auto& [key, value] : row) {
    line << ',';
    if (std::isfinite(value)) line << value;
  }
  text += line.str() + "\n";
}

}  // namespace acto::record
