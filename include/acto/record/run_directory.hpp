#pragma once
// The run directory's life: refusing to mix two runs' output, replacing an earlier run on request,
// and finding an unwritable path before the first step instead of after the whole run.
#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "acto/core/error.hpp"

namespace acto::record {

/// What a Recorder writes into its directory: a directory holding any of them holds a run.
inline constexpr std::array<const char*, 5> run_entries = {"frames", "vtk", "graphs", "links.csv", "order_parameters.csv"};

/// Whether `dir` holds the output of a run.
inline bool holds_run(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const char* entry : run_entries)
    if (std::filesystem::exists(dir / entry, ec)) return true;
  return false;
}

/// Creates `dir` (and parents) and checks that a file can be written there: what is wrong, or
/// nothing.
inline std::string directory_problem(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create the directory " + dir.string() + " (" + ec.message() + ")";
  const auto probe = dir / ".acto-write-test";
  {
    std::ofstream out(probe);
    if (!(out << "probe")) return "the directory " + dir.string() + " is not writable";
  }
  std::filesystem::remove(probe, ec);
  return {};
}

/// Throws acto::error naming `what` (the setting or flag) unless `dir` can be created and written.
inline void require_writable_directory(const std::filesystem::path& dir, const std::string& what) {
  if (const auto problem = directory_problem(dir); !problem.empty()) throw error(what + " = " + dir.string() + ": " + problem);
}

/// Checks that the file `path` can be written (its directory created if need be), before any work.
inline void require_writable_file(const std::filesystem::path& path, const std::string& what) {
  if (path.empty() || path.filename().empty()) throw error(what + " = '" + path.string() + "': expected a file path");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw error(what + " = " + path.string() + ": is a directory, expected a file");
  const auto parent = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  if (const auto problem = directory_problem(parent); !problem.empty()) throw error(what + " = " + path.string() + ": " + problem);
}

/// Makes `dir` ready for a run: a new run refuses a directory that holds one unless `overwrite`,
/// which removes that run's entries first; a restart continues the run there.
inline void prepare_run_directory(const std::filesystem::path& dir, bool overwrite, bool restart) {
  if (!restart && holds_run(dir)) {
    if (!overwrite)
      throw error("out = " + dir.string() +
                  " holds an earlier run's output: expected a new or empty directory (overwrite replaces that output; "
                  "a restart continues it)");
    std::error_code ec;
    for (const char* entry : run_entries) {
      std::filesystem::remove_all(dir / entry, ec);
      if (ec) throw error("out = " + dir.string() + ": cannot remove the earlier " + entry + " (" + ec.message() + ")");
    }
  }
  require_writable_directory(dir, "out");
}

}  // namespace acto::record
