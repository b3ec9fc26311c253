// Running Graphviz's dot on the DOT text.
#include "runtime/analysis/graph_svg.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

extern char** environ;

namespace intgrl::analysis {
namespace {

// Writes all of `text` to fd; false on a write error (dot died early).
bool WriteAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

SvgOutcome DrawSvg(const std::string& dot_text, const std::string& path, std::string& error) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) {
    error = std::string("cannot make a pipe: ") + std::strerror(errno);
    return SvgOutcome::Failed;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  std::string out_arg = "-o" + path;
  char* argv[] = {const_cast<char*>("dot"), const_cast<char*>("-Tsvg"), out_arg.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "dot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[0]);
  if (spawned != 0) {
    ::close(pipe_fds[1]);
    return SvgOutcome::NoGraphviz;
  }
  // A dot that exits early must not kill intgrl with SIGPIPE.
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  const bool written = WriteAll(pipe_fds[1], dot_text);
  ::close(pipe_fds[1]);
  ::sigaction(SIGPIPE, &previous, nullptr);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) return SvgOutcome::NoGraphviz;
  if (!written || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = fmt::format("Graphviz dot failed to write {} (exit status {})", path,
                        WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    return SvgOutcome::Failed;
  }
  return SvgOutcome::Written;
}

}  // namespace intgrl::analysis
