// The engine's folders depend on each other in one direction only, and the
// public headers and the command line use nothing else: every
// `#include "runtime/<folder>/..."` of a folder's files must name a folder
// below it in kLayers (or itself), the public headers (runtime/include)
// include only each other, runtime/cli only the public headers, the
// feature folders' and its own, and the Python module (python/src) only the
// public headers and its own. A new folder must be placed here, which is the point: it says
// what it may use.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/paths.h"

namespace intgrl {
namespace {

namespace fs = std::filesystem;

// Lowest first: a folder may include the folders before it. The feature
// folders after api (golden: `intgrl test`; analysis: linearize, bode, trim,
// graph) are libraries of their own on the engine, which the command line may
// use besides the public headers (sweep: `intgrl sweep` and `intgrl merge`).
const std::vector<std::string> kLayers = {"common", "methods", "compile", "eval",  "solve",   "run",
                                          "output", "plot",    "api",     "golden", "sweep", "analysis"};
const std::set<std::string> kFeatures = {"golden", "sweep", "analysis"};

std::vector<std::string> IncludesOf(const fs::path& file) {
  static const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<std::string> out;
  std::ifstream in(file);
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, include)) out.push_back(m[1]);
  }
  return out;
}

std::vector<fs::path> FilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".h" || ext == ".cpp" || ext == ".def")) files.push_back(e.path());
  }
  return files;
}

// The folder an include names ("runtime/eval/jit.h" -> "eval"), or "".
std::string RuntimeFolder(const std::string& include) {
  static const std::regex folder(R"(^runtime/([a-z_]+)/)");
  std::smatch m;
  return std::regex_search(include, m, folder) ? std::string(m[1]) : "";
}

TEST(Layering, RuntimeFoldersIncludeOnlyTheFoldersBelowThem) {
  const fs::path runtime = fs::path(test::SourceDir()) / "runtime";
  std::map<std::string, std::size_t> rank;
  for (std::size_t i = 0; i < kLayers.size(); ++i) rank[kLayers[i]] = i;
  for (const auto& entry : fs::directory_iterator(runtime)) {
    if (!entry.is_directory()) continue;
    const std::string folder = entry.path().filename().string();
    if (folder == "include" || folder == "cli") continue;
    ASSERT_TRUE(rank.count(folder)) << "runtime/" << folder << " is not placed in kLayers";
    for (const fs::path& file : FilesIn(entry.path())) {
      for (const std::string& inc : IncludesOf(file)) {
        const std::string used = RuntimeFolder(inc);
        if (used.empty() || used == folder) continue;
        ASSERT_TRUE(rank.count(used)) << file << " includes " << inc;
        EXPECT_LT(rank[used], rank[folder]) << file << " (runtime/" << folder << ") includes " << inc
                                            << ", from a folder above it";
      }
    }
  }
}

TEST(Layering, PublicHeadersIncludeOnlyEachOther) {
  const fs::path dir = fs::path(test::SourceDir()) / "runtime/include/intgrl";
  std::vector<fs::path> files = FilesIn(dir);
  ASSERT_FALSE(files.empty());
  for (const fs::path& file : files) {
    for (const std::string& inc : IncludesOf(file)) {
      EXPECT_EQ(inc.rfind("intgrl/", 0), 0u) << file << " includes " << inc;
    }
  }
}

TEST(Layering, TheCommandLineUsesOnlyThePublicInterface) {
  const fs::path dir = fs::path(test::SourceDir()) / "runtime/cli";
  for (const fs::path& file : FilesIn(dir)) {
    for (const std::string& inc : IncludesOf(file)) {
      const bool own = inc.rfind("runtime/cli/", 0) == 0;
      const bool api = inc.rfind("intgrl/", 0) == 0;
      const bool feature = kFeatures.count(RuntimeFolder(inc)) > 0;
      EXPECT_TRUE(own || api || feature) << file << " includes " << inc;
    }
  }
}

TEST(Layering, ThePythonModuleUsesOnlyThePublicInterface) {
  const fs::path dir = fs::path(test::SourceDir()) / "python/src";
  std::vector<fs::path> files = FilesIn(dir);
  ASSERT_FALSE(files.empty());
  for (const fs::path& file : files) {
    for (const std::string& inc : IncludesOf(file)) {
      const bool own = inc.find('/') == std::string::npos && fs::exists(dir / inc);
      const bool api = inc.rfind("intgrl/", 0) == 0;
      EXPECT_TRUE(own || api) << file << " includes " << inc;
    }
  }
}

}  // namespace
}  // namespace intgrl
