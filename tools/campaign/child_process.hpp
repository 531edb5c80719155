#pragma once
// The trajectory's process: fork and exec of acto_paper_scene with its stdout and stderr in the
// run's log. The child asks the kernel to kill it when acto_campaign dies (PR_SET_PDEATHSIG), so a
// campaign killed or cancelled by its scheduler leaves no trajectory running on without its
// parent, and the run resumes later from its checkpoint. The child keeps one inherited descriptor
// open across exec: its run's lock.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "acto/core/error.hpp"

namespace acto::campaign {

/// Starts argv[0] with `argv`, stdin from /dev/null, stdout and stderr to `output_fd`, and
/// `kept_fd` inherited; returns its pid. acto_campaign forks from its only thread.
inline pid_t spawn_child(const std::vector<std::string>& argv, int output_fd, int kept_fd) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw error(std::string("cannot start a run (fork): ") + std::strerror(errno));
  if (pid > 0) return pid;
  // The child of a one-thread parent: any call is safe here.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // the parent died before the request took effect
  const int in = ::open("/dev/null", O_RDONLY);
  if (in >= 0) ::dup2(in, 0);
  ::dup2(output_fd, 1);
  ::dup2(output_fd, 2);
  ::fcntl(kept_fd, F_SETFD, 0);  // clear close-on-exec: the lock lives as long as the child
  ::execv(args[0], args.data());
  const char message[] = "acto_campaign: cannot execute the program: ";
  [[maybe_unused]] auto w = ::write(2, message, sizeof message - 1);
  const char* why = std::strerror(errno);
  w = ::write(2, why, std::strlen(why));
  w = ::write(2, "\n", 1);
  ::_exit(127);
}

/// How a child ended, from waitpid's status.
struct ChildExit {
  bool signalled = false;
  int code = 0;  ///< the exit status, or the signal
  bool success() const { return !signalled && code == 0; }
  std::string describe() const {
    if (!signalled) return "exit status " + std::to_string(code);
    const char* name = ::strsignal(code);
    return "killed by signal " + std::to_string(code) + (name ? std::string(" (") + name + ")" : std::string());
  }
};

inline ChildExit child_exit(int status) {
  if (WIFSIGNALED(status)) return {true, WTERMSIG(status)};
  return {false, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

}  // namespace acto::campaign
