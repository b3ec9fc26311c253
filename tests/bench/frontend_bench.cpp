// Front-end benchmarks: parse + check + sort + compile (and optimize) of
// every thesis listing, from text already in memory, through the public
// API. Target: at most 1 ms per listing (docs/performance.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/api/interpreter.h"
#include "runtime/eval/jit.h"

namespace intgrl::bench {
namespace {

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void FrontEnd(benchmark::State& state, const std::string& name, const std::string& text) {
  for (auto _ : state) {
    Interpreter in;
    bool ok = in.LoadString(name, text);
    if (!ok) {
      state.SkipWithError("the listing has errors");
      break;
    }
    benchmark::DoNotOptimize(&in.program());
  }
}

// The same and the JIT's code generation for every phase (what --tier jit
// adds before a run; Tier::Auto adds it only to long runs).
void FrontEndAndCodegen(benchmark::State& state, const std::string& name, const std::string& text) {
  if (!runtime::JitAvailable()) {
    state.SkipWithError("this build has no JIT");
    return;
  }
  for (auto _ : state) {
    Interpreter in;
    if (!in.LoadString(name, text)) {
      state.SkipWithError("the listing has errors");
      break;
    }
    auto native = runtime::NativeCode::Compile(in.program());
    benchmark::DoNotOptimize(native.get());
  }
}

}  // namespace

void RegisterFrontEndBenchmarks() {
  std::vector<std::filesystem::path> listings;
  for (const auto& e : std::filesystem::directory_iterator(INTGRL_SOURCE_DIR "/examples/thesis")) {
    if (e.path().extension() == ".csmp") listings.push_back(e.path());
  }
  std::sort(listings.begin(), listings.end());
  for (const auto& path : listings) {
    std::string name = path.stem().string();
    std::string text = ReadFile(path);
    benchmark::RegisterBenchmark(("BM_FrontEnd/" + name).c_str(), FrontEnd, name, text)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_FrontEndJit/" + name).c_str(), FrontEndAndCodegen, name, text)
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace intgrl::bench
