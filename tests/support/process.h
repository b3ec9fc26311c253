// Runs the intgrl binary as a user would, capturing stdout and the exit status.
#pragma once

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/paths.h"

namespace intgrl::testing {

struct ProcessResult {
  int exit_status = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` is appended to the binary's path as shell words; stderr is captured
// through a temporary file. `env`, shell assignments (`A=1 B=2`), is put
// before the binary.
inline ProcessResult RunIntgrl(const std::string& args, const std::string& env = "") {
  char err_template[] = "/tmp/intgrl-test-stderr-XXXXXX";
  int fd = mkstemp(err_template);
  if (fd >= 0) close(fd);
  std::string err_path = err_template;
  std::string command = env + " " + std::string(intgrl::test::IntgrlBinary()) + " " + args + " 2>" + err_path;
  ProcessResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.out.append(buffer, n);
  int status = pclose(pipe);
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = ReadFile(err_path);
  std::remove(err_path.c_str());
  return r;
}

}  // namespace intgrl::testing
