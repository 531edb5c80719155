#pragma once
// Reading CSV tables with a header line, columns looked up by name (extra columns are allowed),
// every error naming the file and the line: "<file>:<line>: <what>".
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "acto/core/error.hpp"

namespace acto::io {

/// A CSV file read row by row: comma-separated, no quoting, blank lines skipped, CRLF accepted.
class CsvReader {
 public:
  /// Opens `path` and reads its header; throws acto::error when it cannot be read or is empty.
  explicit CsvReader(std::filesystem::path path) : path_(std::move(path)), in_(path_) {
    if (!in_) throw error(path_.string() + ": cannot open file");
    if (!read_line()) throw error(where() + "missing header line");
    header_.assign(fields_.begin(), fields_.end());
    for (auto& h : header_) h = trim(h);
  }

  /// Column index of `name`; throws acto::error naming the file and the header line if absent.
  std::size_t column(std::string_view name) const {
    for (std::size_t i = 0; i < header_.size(); ++i)
      if (header_[i] == name) return i;
    throw error(path_.string() + ":1: bad header: no column '" + std::string(name) + "'");
  }
  /// Whether the header has a column `name`.
  bool has_column(std::string_view name) const {
    for (const auto& h : header_)
      if (h == name) return true;
    return false;
  }
  const std::vector<std::string>& header() const { return header_; }

  /// Advances to the next non-blank row; false at end of file. Throws when the row has fewer
  /// fields than the header.
  bool next() {
    while (read_line()) {
      if (fields_.size() == 1 && trim(fields_[0]).empty()) continue;
      if (fields_.size() < header_.size())
        throw error(where() + "expected " + std::to_string(header_.size()) + " fields, found " +
                    std::to_string(fields_.size()));
      return true;
    }
    return false;
  }
  /// Field `col` of the current row as a finite real.
  double real(std::size_t col) const {
    const std::string_view f = trim(fields_[col]);
    double x = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), x);
    if (ec != std::errc() || end != f.data() + f.size() || f.empty() || !std::isfinite(x))
      throw error(where() + "column '" + header_[col] + "': '" + std::string(f) + "' is not a finite number");
    return x;
  }
  /// Field `col` of the current row as an integer in [lo, hi].
  std::int64_t integer(std::size_t col, std::int64_t lo = INT64_MIN, std::int64_t hi = INT64_MAX) const {
    const std::string_view f = trim(fields_[col]);
    std::int64_t x = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), x);
    if (ec != std::errc() || end != f.data() + f.size() || f.empty())
      throw error(where() + "column '" + header_[col] + "': '" + std::string(f) + "' is not an integer");
    if (x < lo || x > hi)
      throw error(where() + "column '" + header_[col] + "': " + std::to_string(x) + " is out of range [" +
                  std::to_string(lo) + ", " + (hi == INT64_MAX ? std::string("inf") : std::to_string(hi)) + "]");
    return x;
  }
  /// Line number of the current row (1 = header).
  std::size_t line() const { return line_; }
  /// "<file>:<line>: ", the prefix of every message about the current row.
  std::string where() const { return path_.string() + ":" + std::to_string(line_) + ": "; }

 private:
  static std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
  }
  bool read_line() {
    if (!std::getline(in_, text_)) return false;
    ++line_;
    fields_.clear();
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = text_.find(',', start);
      fields_.push_back(std::string(text_.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return true;
  }

  std::filesystem::path path_;
  std::ifstream in_;
  std::string text_;
  std::vector<std::string> fields_, header_;
  std::size_t line_ = 0;
};

}  // namespace acto::io
