// `intgrl check` refuses exactly what `intgrl run` refuses: everything that
// would stop a run from starting (an unknown METHOD, RELERR naming no
// integrator, FINISH names, a timer that cannot be planned) is found when
// the listing is loaded, with the same code and location. So over every
// listing of the project, a listing that loads never has a run refused as
// an input error (exit 65), and one that does not load is refused by `run`
// with the same messages. (A CONTINUE run's timer is planned when it
// starts, from where the run before stopped: its refusals are the one
// exception, and no listing here has one.)
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "intgrl/intgrl.h"
#include "tests/support/paths.h"
#include "tests/support/process.h"

namespace intgrl {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> ProjectListings() {
  std::vector<std::string> files;
  for (const char* dir : {"examples", "tests"}) {
    for (const auto& e : fs::recursive_directory_iterator(fs::path(test::SourceDir()) / dir)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".csmp" || ext == ".dsl")) files.push_back(e.path().string());
    }
  }
  return files;
}

class NoOutput : public Observer {
  void Sample(const RunInfo&, double, const double*, bool, bool) override {}
};

RunOptions With(std::string method, std::map<std::string, double> set = {}) {
  RunOptions o;
  o.method = std::move(method);
  o.set = std::move(set);
  return o;
}

// The overrides a user adds on the command line, good and bad.
const std::vector<RunOptions> kVariants = {
    With(""), With("RK5"), With("CVODE"), With("", {{"FINTIM", 0.05}}), With("", {{"FINTIM", -1.0}}),
    With("NOSUCHMETHOD"),
};

TEST(CheckRunAgree, AListingThatLoadsNeverHasARunRefused) {
  const std::vector<std::string> files = ProjectListings();
  ASSERT_GE(files.size(), 16u);
  int loaded_count = 0;
  for (const std::string& file : files) {
    LoadResult loaded = LoadFile(file);
    if (!loaded) continue;
    ++loaded_count;
    for (const RunOptions& base : kVariants) {
      RunOptions options = base;
      options.limits.max_steps = 20000;  // what matters is whether the runs start
      const std::vector<Diagnostic> refused = loaded.model->CheckOptions(options);
      NoOutput none;
      RunOutcome outcome = loaded.model->Run(options, none);
      SCOPED_TRACE(file + " method " + options.method);
      if (HasErrors(refused)) {
        // Refused before it starts, with the messages CheckOptions gave.
        EXPECT_EQ(outcome.status, RunStatus::InputError);
        ASSERT_EQ(outcome.diagnostics.size(), refused.size());
        for (std::size_t i = 0; i < refused.size(); ++i) EXPECT_EQ(outcome.diagnostics[i].rendered, refused[i].rendered);
      } else {
        EXPECT_NE(outcome.status, RunStatus::InputError) << RenderAll(outcome.diagnostics);
      }
    }
  }
  EXPECT_GE(loaded_count, 6);  // the thesis listings at least
}

// The command line: for a listing `check` refuses, `run` exits 65 with the
// same stderr; for one it accepts, `run` does not exit 65.
TEST(CheckRunAgree, TheCommandsAgreeOnEveryListing) {
  for (const std::string& file : ProjectListings()) {
    testing::ProcessResult check = testing::RunIntgrl("check " + file);
    testing::ProcessResult run = testing::RunIntgrl("run --quiet --max-steps 20000 " + file);
    SCOPED_TRACE(file);
    if (check.exit_status != 0) {
      EXPECT_EQ(run.exit_status, check.exit_status);
      EXPECT_EQ(run.err, check.err);
    } else {
      EXPECT_NE(run.exit_status, 65) << run.err;
    }
  }
}

}  // namespace
}  // namespace intgrl
