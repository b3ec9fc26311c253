// A child process's cost, for the whole-process benchmarks (cache_bench,
// startup_bench): CPU time (user + system from wait4's rusage, which counts
// in microseconds where /usr/bin/time shows 10 ms steps) and wall clock.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace intgrl::bench {

struct ChildCost {
  double cpu = 0.0;
  double wall = 0.0;
};

// Runs `args` (args[0] a path) with stdout to /dev/null, after `in_child`
// (e.g. setting the environment) in the child. Exits the benchmark if the
// child fails: a timing of a failed run means nothing.
inline ChildCost RunChild(const std::vector<std::string>& args, const std::function<void()>& in_child = {}) {
  std::fflush(stdout);  // or the child would print what is buffered again
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (in_child) in_child();
    if (std::freopen("/dev/null", "w", stdout) == nullptr) _exit(127);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  ChildCost c;
  c.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  c.cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "%s exited with status %d\n", args[0].c_str(), status);
    std::exit(1);
  }
  return c;
}

}  // namespace intgrl::bench
