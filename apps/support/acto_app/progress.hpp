#pragma once
// acto::app::Progress: a program's progress line on stderr. On a terminal each update redraws the
// line in place ('\r'); written to a file or a pipe, each update is a line of its own, so a log
// holds no '\r' and reads line by line.
#include <unistd.h>

#include <cstdarg>
#include <cstdio>
#include <string>

namespace acto::app {

class Progress {
 public:
  /// Progress on `stream` (stderr by default), redrawn in place when it is a terminal.
  explicit Progress(std::FILE* stream = stderr) : stream_(stream), terminal_(::isatty(::fileno(stream)) == 1) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Ends the line, so that whatever follows (a summary, an error) starts on a line of its own.
  ~Progress() { finish(); }

  /// Replaces the progress line with the printf-formatted text (one line, no '\n').
  [[gnu::format(printf, 2, 3)]] void update(const char* format, ...) {
    char text[512];
    std::va_list args;
    va_start(args, format);
    std::vsnprintf(text, sizeof text, format, args);
    va_end(args);
    const std::string line(text);
    if (terminal_) {
      // Blanks over the end of a longer previous line.
      const std::size_t pad = width_ > line.size() ? width_ - line.size() : 0;
      std::fprintf(stream_, "\r%s%*s", line.c_str(), static_cast<int>(pad), "");
      width_ = line.size();
      drawn_ = true;
    } else {
      std::fprintf(stream_, "%s\n", line.c_str());
    }
    std::fflush(stream_);
  }
  /// Ends a line redrawn in place (nothing to do otherwise); further updates start a new one.
  void finish() noexcept {
    if (drawn_) std::fputc('\n', stream_);
    std::fflush(stream_);
    drawn_ = false;
    width_ = 0;
  }
  bool terminal() const noexcept { return terminal_; }

 private:
  std::FILE* stream_;
  bool terminal_;
  bool drawn_ = false;
  std::size_t width_ = 0;
};

}  // namespace acto::app
