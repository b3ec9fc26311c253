// The JIT's code cache, whole process (docs/performance.md, "The code
// cache"): `intgrl run LISTING --tier jit --quiet` with an empty cache (it
// compiles and stores), then again (it loads), each REPS times with a fresh
// cache directory, and with --no-cache. CPU time (user + system of the
// child, from wait4's rusage) and wall clock, medians.
//
//   cache_bench INTGRL SOURCE_DIR [REPS] [EXTRA ARGS...]
//
// e.g. cache_bench build/intgrl . 9 --set FINTIM=100
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/bench/child_cost.h"

namespace {

namespace fs = std::filesystem;

using intgrl::bench::ChildCost;

// Runs `args` with XDG_CACHE_HOME = `cache_home`.
ChildCost RunOnce(const std::vector<std::string>& args, const fs::path& cache_home) {
  return intgrl::bench::RunChild(args, [&] {
    ::setenv("XDG_CACHE_HOME", cache_home.c_str(), 1);
    ::unsetenv("INTGRL_NO_CACHE");
  });
}

double Median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: cache_bench INTGRL SOURCE_DIR [REPS] [EXTRA ARGS...]\n");
    return 64;
  }
  const std::string intgrl = fs::absolute(argv[1]).string();
  const std::string listing = (fs::path(argv[2]) / "examples/thesis/appendix_b_sine.csmp").string();
  const int reps = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  std::vector<std::string> args = {intgrl, "run", listing, "--tier", "jit", "--quiet"};
  for (int i = 4; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<std::string> no_cache = args;
  no_cache.emplace_back("--no-cache");

  const fs::path root = fs::temp_directory_path() / ("intgrl-cache-bench-" + std::to_string(getpid()));
  std::vector<double> cold_cpu, cold_wall, warm_cpu, warm_wall, off_cpu, off_wall;
  for (int r = 0; r < reps; ++r) {
    const fs::path home = root / std::to_string(r);
    fs::create_directories(home);
    const ChildCost cold = RunOnce(args, home);
    const ChildCost warm = RunOnce(args, home);
    const ChildCost off = RunOnce(no_cache, home);
    cold_cpu.push_back(cold.cpu);
    cold_wall.push_back(cold.wall);
    warm_cpu.push_back(warm.cpu);
    warm_wall.push_back(warm.wall);
    off_cpu.push_back(off.cpu);
    off_wall.push_back(off.wall);
  }
  fs::remove_all(root);

  std::printf("intgrl run appendix_b_sine.csmp --tier jit --quiet");
  for (std::size_t i = 6; i < args.size(); ++i) std::printf(" %s", args[i].c_str());
  std::printf(", medians of %d\n", reps);
  std::printf("%-32s %10s %10s\n", "", "CPU ms", "wall ms");
  std::printf("%-32s %10.1f %10.1f\n", "first run (empty cache)", Median(cold_cpu) * 1e3, Median(cold_wall) * 1e3);
  std::printf("%-32s %10.1f %10.1f\n", "second run (cache hit)", Median(warm_cpu) * 1e3, Median(warm_wall) * 1e3);
  std::printf("%-32s %10.1f %10.1f\n", "--no-cache", Median(off_cpu) * 1e3, Median(off_wall) * 1e3);
  std::printf("second / first: CPU %.2fx, wall %.2fx\n", Median(warm_cpu) / Median(cold_cpu),
              Median(warm_wall) / Median(cold_wall));
  return 0;
}
