// The optional modules (runtime/common/module_loader.h): the intgrl
// executable maps PLplot only when it draws a plot and LLVM only when it
// compiles, and says which module it could not load, with the paths it
// tried, instead of crashing.
//
// What the process loaded is read from the dynamic loader's own account
// (LD_DEBUG=files, glibc: a "file=NAME" line for every object it maps,
// needed at start or opened with dlopen), not from anything intgrl says.
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "tests/support/paths.h"
#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

// The objects the loader mapped, from LD_DEBUG=files output on stderr.
std::vector<std::string> LoadedFiles(const std::string& err) {
  std::vector<std::string> files;
  std::istringstream in(err);
  std::string line;
  while (std::getline(in, line)) {
    std::size_t at = line.find("file=");
    if (at == std::string::npos) continue;
    std::size_t end = line.find_first_of(" [;", at);
    files.push_back(line.substr(at + 5, end == std::string::npos ? std::string::npos : end - at - 5));
  }
  return files;
}

bool LoadedAny(const std::vector<std::string>& files, const std::string& part) {
  for (const std::string& f : files) {
    if (f.find(part) != std::string::npos) return true;
  }
  return false;
}

std::string Listing() { return SourcePath("examples/thesis/appendix_b_sine.csmp"); }

TEST(Modules, HelpMapsNeitherPlplotNorTheJit) {
  ProcessResult r = RunIntgrl("--help", "LD_DEBUG=files");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  std::vector<std::string> files = LoadedFiles(r.err);
  ASSERT_TRUE(LoadedAny(files, "libc.so")) << "no LD_DEBUG=files output:\n" << r.err;
  EXPECT_FALSE(LoadedAny(files, "plplot")) << r.err;
  EXPECT_FALSE(LoadedAny(files, "intgrl_plot")) << r.err;
  EXPECT_FALSE(LoadedAny(files, "intgrl_jit")) << r.err;
}

TEST(Modules, AShortRunWithoutPlotsMapsNeither) {
  ProcessResult r = RunIntgrl("run " + Listing() + " --quiet --set FINTIM=0.01", "LD_DEBUG=files");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  std::vector<std::string> files = LoadedFiles(r.err);
  ASSERT_TRUE(LoadedAny(files, "libc.so")) << r.err;
  EXPECT_FALSE(LoadedAny(files, "plplot")) << r.err;
  EXPECT_FALSE(LoadedAny(files, "intgrl_plot")) << r.err;
  // The default tier compiles only runs of 300,000 evaluations or more.
  EXPECT_FALSE(LoadedAny(files, "intgrl_jit")) << r.err;
}

TEST(Modules, ACompilingRunLoadsTheJitModule) {
  const std::string args = "run " + Listing() + " --set FINTIM=0.05 --no-cache";
  ProcessResult jit = RunIntgrl(args + " --tier jit --stats", "LD_DEBUG=files");
  ASSERT_EQ(jit.exit_status, 0) << jit.err;
  EXPECT_TRUE(LoadedAny(LoadedFiles(jit.err), "intgrl_jit.so")) << jit.err;
  EXPECT_NE(jit.err.find("JIT: 3 of 6 phases native"), std::string::npos) << jit.err;
  // Native code gives the interpreter's bits (docs/performance.md).
  ProcessResult interp = RunIntgrl(args + " --tier interp");
  ASSERT_EQ(interp.exit_status, 0) << interp.err;
  EXPECT_EQ(jit.out, interp.out);
}

class TempDir {
 public:
  TempDir() {
    char name[] = "/tmp/intgrl-modules-XXXXXX";
    path_ = mkdtemp(name) ? name : "/tmp";
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(Modules, APlotLoadsThePlotModuleAndPlplot) {
  TempDir dir;
  ProcessResult r = RunIntgrl("plot " + Listing() + " TH --set FINTIM=0.1 --outdir " + dir.path(), "LD_DEBUG=files");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  std::vector<std::string> files = LoadedFiles(r.err);
  EXPECT_TRUE(LoadedAny(files, "intgrl_plot.so")) << r.err;
  EXPECT_TRUE(LoadedAny(files, "libplplot")) << r.err;
  EXPECT_EQ(ReadFile(dir.file("appendix_b_sine_PLOT.png")).compare(0, 4, "\x89PNG"), 0);
}

TEST(Modules, AMissingPlotModuleIsAClearErrorNamingThePathTried) {
  TempDir dir;
  TempDir empty;
  ProcessResult r = RunIntgrl("plot " + Listing() + " TH --set FINTIM=0.1 --outdir " + dir.path(),
                              "INTGRL_MODULE_DIR=" + empty.path());
  EXPECT_EQ(r.exit_status, 74);  // as for a plot file that cannot be written
  EXPECT_NE(r.err.find("cannot load the module intgrl_plot.so"), std::string::npos) << r.err;
  // dlerror()'s answer for the one directory searched.
  EXPECT_NE(r.err.find(empty.file("intgrl_plot.so") + ": cannot open shared object file"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("AddressSanitizer"), std::string::npos) << r.err;
}

TEST(Modules, TierJitWithoutTheJitModuleIsAnError) {
  TempDir empty;
  ProcessResult r = RunIntgrl("run " + Listing() + " --set FINTIM=0.05 --tier jit", "INTGRL_MODULE_DIR=" + empty.path());
  EXPECT_EQ(r.exit_status, 69) << r.err;
  EXPECT_EQ(r.out, "");  // nothing was run
  EXPECT_NE(r.err.find("--tier jit: the JIT cannot be used: cannot load the module intgrl_jit.so"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(empty.file("intgrl_jit.so") + ": cannot open shared object file"), std::string::npos) << r.err;
}

// Appendix B to FINTIM = 6 plans more than 300,000 evaluations (RK5, DELT
// 1e-4: 60,000 steps of 6), so the default tier starts a compile, finds no
// JIT, and interprets, saying so once.
TEST(Modules, TierAutoWithoutTheJitModuleInterpretsAndSaysSoOnce) {
  TempDir empty;
  const std::string args = "run " + Listing() + " --set FINTIM=6 --no-cache";
  ProcessResult r = RunIntgrl(args + " --stats", "INTGRL_MODULE_DIR=" + empty.path());
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string line = "JIT: interpreted: every phase: cannot load the module intgrl_jit.so";
  std::size_t at = r.err.find(line);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(line, at + 1), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("phases native"), std::string::npos) << r.err;
  ProcessResult interp = RunIntgrl(args + " --tier interp");
  EXPECT_EQ(r.out, interp.out);
}

}  // namespace
}  // namespace intgrl::testing
