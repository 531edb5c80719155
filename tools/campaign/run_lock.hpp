#pragma once
// RunLock: flock() on RUN/lock, taken without waiting, so that two processes (two `run`s, array
// tasks of a scheduler, on one machine or on NFS) never run the same run at once. The kernel drops
// the lock with the last descriptor of its open file: a dead process holds none. The child running
// the trajectory inherits the descriptor, so the lock lasts as long as the child, not only its parent.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "acto/core/error.hpp"

namespace acto::campaign {

class RunLock {
 public:
  /// The lock of `path` (created if absent), or nothing when another process holds it.
  static std::optional<RunLock> try_lock(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw error("cannot open the lock " + path.string() + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int cause = errno;
      ::close(fd);
      if (cause == EWOULDBLOCK) return std::nullopt;
      throw error("cannot lock " + path.string() + ": " + std::strerror(cause));
    }
    return RunLock(fd);
  }
  /// Whether another process holds the lock of `path` now. The probe takes the lock for an
  /// instant when it is free: a `run` that meets it then tries again (see Runner).
  static bool held_elsewhere(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;  // no lock file: never run
    const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(fd);
    return held;
  }

  RunLock(RunLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  RunLock& operator=(RunLock&& other) noexcept {
    if (this != &other) {
      release();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock() { release(); }

  /// The descriptor holding the lock (a child that should hold it too inherits it).
  int fd() const noexcept { return fd_; }

 private:
  explicit RunLock(int fd) : fd_(fd) {}
  void release() noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  int fd_ = -1;
};

}  // namespace acto::campaign
