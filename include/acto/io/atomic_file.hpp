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

/// Appends text to `path` atomically: copies the old content and the new lines to a temporary,
/// then renames. Costs a copy per call; for files appended once per frame this is negligible.
inline void append_atomically(const std::filesystem::path& path, const std::string& text) {
  std::string old;
  if (std::filesystem::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    old.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  write_atomically(path, [&](std::ostream& out) { out << old << text; });
}

}  // namespace acto::io
