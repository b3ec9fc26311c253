// Start-up cost of the intgrl process (docs/performance.md, "Start-up"):
// `intgrl --help` and a short run without plots (Appendix B to FINTIM =
// 0.01, interpreted), CPU time of the child (user + system from wait4's
// rusage, which counts in microseconds where /usr/bin/time shows 10 ms
// steps), median and minimum of REPS.
//
//   startup_bench INTGRL SOURCE_DIR [REPS]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

double ChildCpu(const std::vector<std::string>& args) {
  std::fflush(stdout);  // or the child would print what is buffered again
  const pid_t pid = fork();
  if (pid == 0) {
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
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "startup_bench: %s exited with status %d\n", args[0].c_str(), status);
    std::exit(1);
  }
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
}

void Report(const char* what, const std::vector<std::string>& args, int reps) {
  std::vector<double> cpu;
  for (int r = 0; r < reps; ++r) cpu.push_back(ChildCpu(args));
  std::sort(cpu.begin(), cpu.end());
  std::printf("%-44s median %6.2f ms, min %6.2f ms CPU (%d runs)\n", what, cpu[cpu.size() / 2] * 1e3,
              cpu.front() * 1e3, reps);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: startup_bench INTGRL SOURCE_DIR [REPS]\n");
    return 64;
  }
  const std::string intgrl = argv[1];
  const std::string listing = std::string(argv[2]) + "/examples/thesis/appendix_b_sine.csmp";
  const int reps = argc > 3 ? std::max(1, std::atoi(argv[3])) : 40;
  Report("intgrl --help", {intgrl, "--help"}, reps);
  Report("intgrl run appendix_b_sine FINTIM=0.01 interp",
         {intgrl, "run", listing, "--tier", "interp", "--quiet", "--set", "FINTIM=0.01"}, reps);
  return 0;
}
