#pragma once
// Checks of a program's output paths, made before any work so that a run never ends, after its
// last step, unable to save what it computed. Each throws acto::app::usage_error (exit 2)
// naming the flag and the path: "--out = /mnt/ro/run: cannot write a file in /mnt/ro/run (Read-only file system)".
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "acto_app/usage_error.hpp"

namespace acto::app {

namespace detail {

[[noreturn]] inline void refuse_path(std::string_view flag, const std::filesystem::path& path, const std::string& why) {
  throw usage_error(std::string(flag) + " = " + path.string() + ": " + why);
}

// Writes and removes a file of its own in `dir`: permissions alone do not tell (a read-only file
// system, root's rights, ACLs).
inline void probe_directory(std::string_view flag, const std::filesystem::path& shown, const std::filesystem::path& dir) {
  const auto probe = dir / (".acto-write-probe-" + std::to_string(::getpid()));
  {
    errno = 0;
    std::ofstream out(probe, std::ios::binary | std::ios::trunc);
    const int cause = errno;
    if (!out || !(out << 'x') || !out.flush())
      refuse_path(flag, shown,
                  "cannot write a file in " + dir.string() + (cause ? " (" + std::string(std::strerror(cause)) + ")" : ""));
  }
  std::error_code ec;
  std::filesystem::remove(probe, ec);
}

}  // namespace detail

/// Creates `dir` (and its parents) if absent and checks that files can be written in it.
inline void require_writable_directory(std::string_view flag, const std::filesystem::path& dir) {
  if (dir.empty()) detail::refuse_path(flag, dir, "expected a directory");
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    detail::refuse_path(flag, dir, "is not a directory");
  std::filesystem::create_directories(dir, ec);
  if (ec) detail::refuse_path(flag, dir, "cannot create the directory (" + ec.message() + ")");
  detail::probe_directory(flag, dir, dir);
}

/// Checks that `file` can be written later (created, or replaced through a temporary file beside
/// it): it is not a directory, and its directory exists and takes new files. Creates nothing.
inline void require_writable_file(std::string_view flag, const std::filesystem::path& file) {
  if (file.empty() || !file.has_filename()) detail::refuse_path(flag, file, "expected a file name");
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) detail::refuse_path(flag, file, "is a directory");
  const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir, ec)) detail::refuse_path(flag, file, "no directory " + dir.string());
  detail::probe_directory(flag, file, dir);
  if (std::filesystem::exists(file, ec) && !std::ofstream(file, std::ios::binary | std::ios::app))
    detail::refuse_path(flag, file, "cannot write the file");  // opened to append, nothing written
}

/// Refuses a directory that exists and holds anything, so that a new run's files never mix with
/// an earlier run's; `remedy` says how to go on (e.g. "pass --overwrite to replace its files").
inline void require_empty_directory(std::string_view flag, const std::filesystem::path& dir, std::string_view remedy) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return;
  if (!std::filesystem::is_directory(dir, ec)) detail::refuse_path(flag, dir, "is not a directory");
  if (!std::filesystem::is_empty(dir, ec) || ec)
    detail::refuse_path(flag, dir, "already holds files: " + std::string(remedy));
}

}  // namespace acto::app
