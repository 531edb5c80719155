#pragma once
// A run's own files beside what acto_paper_scene writes (campaign_formats.md): its checkpoint, its
// log, its lock, and the markers `done` ("elapsed_s=<seconds>", written last) and `failed` (the
// error). A marker is written atomically, so that a run is done exactly when `done` exists whole.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

#include "text_files.hpp"

namespace acto::campaign {

struct RunFiles {
  std::filesystem::path dir;
  std::filesystem::path checkpoint() const { return dir / "checkpoint.ckpt"; }
  std::filesystem::path log() const { return dir / "log.txt"; }
  std::filesystem::path lock() const { return dir / "lock"; }
  std::filesystem::path done() const { return dir / "done"; }
  std::filesystem::path failed() const { return dir / "failed"; }

  bool is_done() const {
    std::error_code ec;
    return std::filesystem::exists(done(), ec);
  }
  /// The seconds the done marker records, if it is done and says so.
  std::optional<double> elapsed() const {
    const auto text = read_text(done());
    if (!text || text->rfind("elapsed_s=", 0) != 0) return std::nullopt;
    std::string value = text->substr(10);
    while (!value.empty() && (value.back() == '\n' || value.back() == '\r')) value.pop_back();
    const double x = number_value(value);
    return x == x ? std::optional<double>(x) : std::nullopt;
  }
  /// The failed marker's error, if there is one.
  std::optional<std::string> failure() const { return read_text(failed()); }

  void mark_done(double seconds) const {
    char text[64];
    std::snprintf(text, sizeof text, "elapsed_s=%.3f\n", seconds);
    write_text(done(), text);
  }
  void mark_failed(const std::string& error) const { write_text(failed(), error + "\n"); }
  void clear_failed() const {
    std::error_code ec;
    std::filesystem::remove(failed(), ec);
  }
  /// Removes the temporaries a killed run can leave (io::write_atomically's "<file>.tmp"): the
  /// run that resumes writes every file again, and a finished run holds none.
  void remove_temporaries() const {
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != std::filesystem::recursive_directory_iterator();
         it.increment(ec))
      if (it->is_regular_file(ec) && it->path().extension() == ".tmp") std::filesystem::remove(it->path(), ec);
  }
};

}  // namespace acto::campaign
