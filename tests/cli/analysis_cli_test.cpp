// The analysis subcommands as a user meets them: linearize, bode, trim and
// graph, their files, their mistakes (unknown names with a suggestion) and
// their exit statuses (README's table).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

std::string Listing(const std::string& name) { return SourcePath("tests/analysis/" + name); }

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("intgrl-analysis-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

TEST(AnalysisCli, LinearizeJsonHasTheIssuesKeys) {
  const std::string json = TempPath("msd.json");
  ProcessResult r = RunIntgrl("linearize " + Listing("mass_spring_damper.csmp") + " --inputs F --outputs X --json " + json);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_TRUE(Has(r.out, "eigenvalues of A")) << r.out;
  nlohmann::json j = nlohmann::json::parse(ReadFile(json));
  std::filesystem::remove(json);
  for (const char* key : {"states", "inputs", "outputs", "A", "B", "C", "D", "eigenvalues"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["states"], nlohmann::json({"V", "X"}));
  EXPECT_EQ(j["inputs"], nlohmann::json({"F"}));
  // A = [[-C/M, -K/M], [1, 0]] in (V, X): closed form, M = 2, C = 0.8, K = 8.
  EXPECT_NEAR(j["A"][0][0].get<double>(), -0.4, 1e-9);
  EXPECT_NEAR(j["A"][0][1].get<double>(), -4.0, 1e-9);
  EXPECT_NEAR(j["A"][1][0].get<double>(), 1.0, 1e-9);
  ASSERT_EQ(j["eigenvalues"].size(), 2u);
  EXPECT_NEAR(j["eigenvalues"][0][0].get<double>(), -0.2, 1e-6);
  EXPECT_NEAR(j["eigenvalues"][0][1].get<double>(), 2.0 * std::sqrt(0.99), 1e-6);
}

TEST(AnalysisCli, UnknownInputGetsASuggestionAndExit64) {
  ProcessResult r = RunIntgrl("linearize " + Listing("mass_spring_damper.csmp") + " --inputs FF --outputs XX");
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_TRUE(Has(r.err, "--inputs FF: the listing has no variable FF; did you mean F?")) << r.err;
  EXPECT_TRUE(Has(r.err, "--outputs XX: the listing has no variable XX")) << r.err;
  ProcessResult state = RunIntgrl("linearize " + Listing("mass_spring_damper.csmp") + " --inputs X");
  EXPECT_EQ(state.exit_status, 64);
  EXPECT_TRUE(Has(state.err, "X is an integrator output (a state), not a data value")) << state.err;
}

TEST(AnalysisCli, AtTimeNotOnTheOutputGridIsExplained) {
  ProcessResult r = RunIntgrl("linearize " + Listing("mass_spring_damper.csmp") + " --at 0.123456");
  EXPECT_EQ(r.exit_status, 70);
  EXPECT_TRUE(Has(r.err, "E1090")) << r.err;
  EXPECT_TRUE(Has(r.err, "--set PRDEL")) << r.err;
}

TEST(AnalysisCli, BodeCsvColumnsAndPlot) {
  const std::string csv = TempPath("bode.csv");
  const std::string dir = TempPath("bode-out");
  ProcessResult r = RunIntgrl("bode " + Listing("mass_spring_damper.csmp") +
                              " --input F --output X --from 0.01 --to 10 --points 50 --csv " + csv + " --outdir " + dir);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_TRUE(Has(r.out, "bandwidth")) << r.out;
  std::istringstream lines(ReadFile(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "FREQ_HZ,MAG_DB,PHASE_DEG");
  int rows = 0;
  while (std::getline(lines, line)) {
    double f = 0, db = 0, phase = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &f, &db, &phase), 3) << line;
    const double w = 2.0 * std::numbers::pi * f, re = 8.0 - 2.0 * w * w, im = 0.8 * w;
    EXPECT_NEAR(db, -10.0 * std::log10(re * re + im * im), 0.01);
    EXPECT_NEAR(phase, -std::atan2(im, re) * 180.0 / std::numbers::pi, 0.1);
    ++rows;
  }
  EXPECT_EQ(rows, 50);
  const std::string png = dir + "/mass_spring_damper_bode.png";
  EXPECT_TRUE(std::filesystem::exists(png)) << r.out;
  EXPECT_GT(std::filesystem::file_size(png), 10000u);
  std::filesystem::remove(csv);
  std::filesystem::remove_all(dir);
}

TEST(AnalysisCli, BodeMarginsPrinted) {
  // L = 2/(s (s+1) (s+2)): GM = 20 log10 3 = 9.54243 dB at sqrt(2)/(2 pi) = 0.225079 Hz.
  ProcessResult r = RunIntgrl("bode " + Listing("third_order_loop.csmp") + " --input U --output X1 --from 0.001 --to 10");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_TRUE(Has(r.out, "gain margin        9.54243 dB at 0.225079 Hz")) << r.out;
  EXPECT_TRUE(Has(r.out, "phase margin")) << r.out;
  EXPECT_TRUE(Has(r.out, "DC gain            none")) << r.out;
}

TEST(AnalysisCli, BodeBadRangeIsAUsageError) {
  ProcessResult r = RunIntgrl("bode " + Listing("mass_spring_damper.csmp") + " --input F --output X --from 10 --to 1");
  EXPECT_EQ(r.exit_status, 64);
  EXPECT_TRUE(Has(r.err, "must be above --from")) << r.err;
}

// An input the output does not depend on: G = 0 at every frequency, which
// is said, not drawn as an empty plot and a CSV of -inf.
TEST(AnalysisCli, BodeOfAnInputThatDoesNotReachTheOutputIsAnError) {
  const std::string path = TempPath("no_path.csmp");
  std::ofstream(path) << "TITLE NO PATH\nPARAM F=1.0, K=4.0\nX = INTGRL(1.0, V)\nV = INTGRL(0.0, -K*X)\n"
                         "TIMER FINTIM=1.0, DELT=0.01\nPRINT X\nEND\nSTOP\n";
  ProcessResult r = RunIntgrl("bode " + path + " --input F --output X --from 0.1 --to 10");
  EXPECT_EQ(r.exit_status, 65) << r.err;
  EXPECT_TRUE(Has(r.err, "X does not respond to F")) << r.err;
  std::filesystem::remove(path);
}

TEST(AnalysisCli, TrimPrintsAndWritesTheValues) {
  // X0 = F/K = 2/8 at rest.
  const std::string json = TempPath("trim.json");
  ProcessResult r = RunIntgrl("trim " + Listing("mass_spring_damper.csmp") + " --free X0 --target A=0 --set F=2 --json " + json);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(ReadFile(json));
  std::filesystem::remove(json);
  EXPECT_NEAR(j["values"][0].get<double>(), 0.25, 1e-12);
  EXPECT_EQ(j["free"][0], "X0");
  EXPECT_TRUE(Has(r.out, "converged")) << r.out;
}

TEST(AnalysisCli, TrimMistakes) {
  ProcessResult name = RunIntgrl("trim " + Listing("mass_spring_damper.csmp") + " --free X0 --target XDOT=0");
  EXPECT_EQ(name.exit_status, 64);
  EXPECT_TRUE(Has(name.err, "--target:1:1: error[E1094]: the listing has no variable XDOT")) << name.err;
  ProcessResult count = RunIntgrl("trim " + Listing("mass_spring_damper.csmp") + " --free X0,F --target A=0");
  EXPECT_EQ(count.exit_status, 64);
  EXPECT_TRUE(Has(count.err, "as many targets as free names")) << count.err;
  ProcessResult never = RunIntgrl("trim " + Listing("mass_spring_damper.csmp") + " --free X0 --target X*X+1=0 --set X0=0.5");
  EXPECT_EQ(never.exit_status, 70);
  EXPECT_TRUE(Has(never.err, "E1093")) << never.err;
}

TEST(AnalysisCli, GraphOfALoopIsDrawnAndExits65) {
  ProcessResult r = RunIntgrl("graph " + Listing("algebraic_loop.csmp") + " --json");
  EXPECT_EQ(r.exit_status, 65);
  EXPECT_TRUE(Has(r.err, "E0136")) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["algebraic_loops"].size(), 1u);
  EXPECT_EQ(j["algebraic_loops"][0]["statements"][0]["line"], 3);
}

TEST(AnalysisCli, GraphFilesWithOrWithoutGraphviz) {
  const std::string dir = TempPath("graph-out");
  ProcessResult r = RunIntgrl("graph " + SourcePath("examples/thesis/appendix_b_sine.csmp") + " --outdir " + dir);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/appendix_b_sine.dot"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/appendix_b_sine.json"));
  // Graphviz is optional: an SVG when its dot is on the PATH, a note when not.
  const bool have_dot = std::system("command -v dot >/dev/null 2>&1") == 0;
  EXPECT_EQ(std::filesystem::exists(dir + "/appendix_b_sine.svg"), have_dot) << r.err;
  if (have_dot) {
    EXPECT_TRUE(Has(ReadFile(dir + "/appendix_b_sine.svg"), "<svg")) << r.err;
  } else {
    EXPECT_TRUE(Has(r.err, "Graphviz's dot is not installed")) << r.err;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace intgrl::testing
