#pragma once
// Atomic output: write to a temporary beside the target, then rename over it, so a reader (or
// a crash) never sees a half-written file.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "acto/core/error.hpp"

namespace acto::io {

/// Calls write(stream) on a temporary file beside `path`, then renames it to `path`.
/// On any failure the temporary is removed, `path` is untouched, and acto::error is thrown.
inline void write_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write,
                             std::ios::openmode mode = std::ios::out | std::ios::trunc) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, mode);
    if (!out) throw error("cannot open " + tmp.string() + " for writing");
    try {
      write(out);
    } catch (...) {
      out.close();
      std::filesystem::remove(tmp);
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp);
      throw error("write to " + tmp.string() + " failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

/// Appends text to `path` atomically: the old content copied to a temporary by the file system
/// (std::filesystem::copy_file: sendfile on Linux, no pass through user memory), the new text
/// appended, then renamed. Still a copy per call, but a long run's links.csv grows to hundreds
/// of megabytes, and rewriting it from memory every frame cost several times as much.
inline void append_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::error_code ec;
  if (std::filesystem::exists(path)) std::filesystem::copy_file(path, tmp, std::filesystem::copy_options::overwrite_existing, ec);
  else std::filesystem::remove(tmp, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw error("cannot copy " + path.string() + " to " + tmp.string() + ": " + ec.message());
  }
  {
    std::ofstream out(tmp, std::ios::out | std::ios::app | std::ios::binary);
    if (!out) throw error("cannot open " + tmp.string() + " for writing");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp);
      throw error("write to " + tmp.string() + " failed");
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw error("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

}  // namespace acto::io
