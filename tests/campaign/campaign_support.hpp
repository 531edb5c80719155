#pragma once
// What the campaign tests share: acto_campaign run as a user runs it (a shell command, its stdout
// and stderr in files named after the test), a campaign file written from text, and a run
// directory's files read whole, for byte-for-byte comparisons.
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace campaign_test {

namespace fs = std::filesystem;

inline std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// A directory of the test's own under the build tree, emptied.
inline fs::path work_dir(const std::string& name) {
  const fs::path dir = fs::path(ACTO_WORK_DIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// acto_campaign (or any command, with `program`) run with `args`; stdout and stderr kept.
struct Campaign {
  fs::path dir;  // where the outputs go: <dir>/<stem>.out.txt, .err.txt
  std::string stem = "campaign";
  fs::path output(const char* stream) const { return dir / (stem + "." + stream + ".txt"); }
  int operator()(const std::string& args, const std::string& env = "") const {
    const std::string command = env + " " + std::string(ACTO_CAMPAIGN_EXE) + " " + args + " > " + output("out").string() + " 2> " +
                                output("err").string();
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string out() const { return read(output("out")); }
  std::string err() const { return read(output("err")); }
};

/// Every file under `dir` (path relative to it -> content), but those acto_campaign writes about
/// a run rather than the run's own output (its log, lock and done marker: times, pids).
inline std::map<std::string, std::string> run_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (name == "log.txt" || name == "lock" || name == "done") continue;
    files[fs::relative(e.path(), dir).string()] = read(e.path());
  }
  return files;
}

/// Every file under `dir` with its time stamp and content: "untouched" compares these.
inline std::map<std::string, std::pair<fs::file_time_type, std::string>> stamped_files(const fs::path& dir) {
  std::map<std::string, std::pair<fs::file_time_type, std::string>> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = {e.last_write_time(), read(e.path())};
  return files;
}

/// The time (s) in a checkpoint's header (bytes 32-39, little-endian double).
inline double checkpoint_time(const fs::path& path) {
  const std::string bytes = read(path);
  if (bytes.size() < 48) return -1;
  std::uint64_t u = 0;
  for (int i = 7; i >= 0; --i) u = (u << 8) | static_cast<unsigned char>(bytes[32 + static_cast<std::size_t>(i)]);
  double t;
  static_assert(sizeof t == sizeof u);
  std::memcpy(&t, &u, 8);
  return t;
}

}  // namespace campaign_test
