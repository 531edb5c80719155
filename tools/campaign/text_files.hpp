#pragma once
// Small text and file helpers of acto_campaign: numbers as the shortest text that reads back to
// the same double (so a value means bit for bit what it meant), whole-file reads, and writes that
// leave a file untouched (its time stamp too, which Snakemake reads) when its content is unchanged.
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "acto/io/atomic_file.hpp"

namespace acto::campaign {

/// The shortest text that reads back as `x` ("0.004", "1e-05"); "" for NaN or infinity (an empty
/// CSV field: undefined).
inline std::string number_text(double x) {
  if (!std::isfinite(x)) return {};
  std::array<char, 32> buf{};
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), x).ptr;
  return std::string(buf.data(), end);
}

/// The number `text` stands for (from_chars: no locale), NaN when it is not one whole number.
inline double number_value(std::string_view text) {
  double x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty() ? x : std::nan("");
}

/// Appends ",<field>" to a CSV row (one call per field: g++ 12 warns, wrongly, of an overlap in
/// "," + std::string chains under -O3).
inline void add_field(std::string& row, std::string_view field) {
  row += ',';
  row += field;
}

/// The whole file, or nothing when it cannot be read.
inline std::optional<std::string> read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return std::nullopt;
  return text;
}

/// Replaces `path` by `text` atomically (a reader never sees half of it).
inline void write_text(const std::filesystem::path& path, const std::string& text) {
  io::write_atomically(path, [&](std::ostream& out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); },
                       std::ios::out | std::ios::trunc | std::ios::binary);
}

/// Appends `text` to `path` (a log), creating it if need be.
inline void append_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out << text;
}

/// Writes `text` to `path` unless the file holds it already; true when it wrote.
inline bool write_if_different(const std::filesystem::path& path, const std::string& text) {
  if (const auto old = read_text(path); old && *old == text) return false;
  write_text(path, text);
  return true;
}

/// The last `count` non-empty lines of `text`, joined by '\n' (a progress line redrawn with '\r'
/// counts as its last redraw).
inline std::string last_lines(std::string_view text, std::size_t count) {
  std::vector<std::string_view> lines;
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    if (const auto cr = line.find_last_of('\r'); cr != std::string_view::npos) line = line.substr(cr + 1);
    if (!line.empty()) lines.push_back(line);
    at = end + 1;
  }
  std::string out;
  for (std::size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i)
    out += std::string(lines[i]) + (i + 1 < lines.size() ? "\n" : "");
  return out;
}

}  // namespace acto::campaign
