// CSV and JSON round trips: every value read back (strtod) equals the value
// the run computed, bit for bit; --vars chooses the columns; a run that fails
// part-way leaves files that are valid and hold every row before the failure.
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "runtime/output/output.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

const char* kPdSine = "examples/thesis/appendix_a_pd_sine.csmp";

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string field;
  while (std::getline(s, field, ',')) out.push_back(field);
  return out;
}

double Strtod(const std::string& text) {
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "not a number: " << text;
  return v;
}

// Runs `file` with a CSV writer, a JSON writer and a recorder side by side.
struct Outputs {
  runtime::Series series;
  std::string csv;
  std::string json;
  runtime::RunStatus status = runtime::RunStatus::Ok;
};

Outputs RunWithWriters(Interpreter& in, std::vector<runtime::OutputVariable> columns = {}) {
  Outputs out;
  std::ostringstream csv, json;
  runtime::CsvWriter csv_writer(csv, false, columns);
  runtime::JsonWriter json_writer(in.parameters(), columns);
  runtime::SeriesRecorder recorder;
  runtime::ObserverList all;
  all.Add(&csv_writer);
  all.Add(&json_writer);
  all.Add(&recorder);
  runtime::RunStats stats;
  out.status = in.Run(all, &stats);
  json_writer.Write(json, runtime::JsonSummary{"test", out.status == runtime::RunStatus::Ok ? "ok" : "failed",
                                               stats.runs, stats.steps, stats.evaluations, {}});
  out.series = recorder.runs().empty() ? runtime::Series{} : recorder.runs().front();
  out.csv = csv.str();
  out.json = json.str();
  return out;
}

TEST(CsvJson, CsvReadsBackBitForBit) {
  Options options;
  options.overrides = {{"MU", 0.1}};
  Interpreter in(options);
  ASSERT_TRUE(in.LoadFile(SourcePath(kPdSine))) << in.RenderDiagnostics();
  Outputs out = RunWithWriters(in);
  ASSERT_EQ(out.status, runtime::RunStatus::Ok);
  std::stringstream lines(out.csv);
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> header = Split(line);
  ASSERT_EQ(header.front(), "TIME");
  ASSERT_EQ(header.size(), out.series.names.size() + 1);
  std::size_t k = 0;
  while (std::getline(lines, line)) {
    std::vector<std::string> f = Split(line);
    ASSERT_EQ(f.size(), header.size()) << line;
    ASSERT_LT(k, out.series.times.size());
    EXPECT_EQ(Strtod(f[0]), out.series.times[k]);
    for (std::size_t j = 1; j < f.size(); ++j) {
      ASSERT_EQ(Strtod(f[j]), out.series.rows[k][out.series.column(header[j])]) << header[j] << " row " << k;
    }
    ++k;
  }
  EXPECT_EQ(k, out.series.times.size());
  EXPECT_EQ(k, 1001u);  // the SAVE grid, every 0.001 s
}

TEST(CsvJson, JsonReadsBackBitForBitWithItsMetadata) {
  Options options;
  options.overrides = {{"MU", 0.1}};
  Interpreter in(options);
  ASSERT_TRUE(in.LoadFile(SourcePath(kPdSine))) << in.RenderDiagnostics();
  Outputs out = RunWithWriters(in);
  nlohmann::json doc = nlohmann::json::parse(out.json);  // numbers go through strtod
  EXPECT_EQ(doc["status"], "ok");
  EXPECT_EQ(doc["statistics"]["runs"], 1);
  EXPECT_EQ(doc["statistics"]["steps"], 1000);
  ASSERT_EQ(doc["runs"].size(), 1u);
  const nlohmann::json& run = doc["runs"][0];
  EXPECT_EQ(run["run"], 1);
  EXPECT_EQ(run["title"], "GIMBAL DYNAMICS");
  EXPECT_EQ(run["method"], "RK5");
  EXPECT_EQ(run["timer"]["DELT"].get<double>(), 0.001);
  EXPECT_EQ(run["timer"]["FINTIM"].get<double>(), 1.0);
  EXPECT_EQ(run["parameters"]["MU"].get<double>(), 0.1);  // the --set value is the one in force
  EXPECT_EQ(run["parameters"]["K1"].get<double>(), 15.0);
  const nlohmann::json& series = run["series"];
  ASSERT_EQ(series["TIME"].size(), out.series.times.size());
  for (std::size_t k = 0; k < out.series.times.size(); ++k) {
    ASSERT_EQ(series["TIME"][k].get<double>(), out.series.times[k]);
    for (std::size_t j = 0; j < out.series.names.size(); ++j) {
      ASSERT_EQ(series[out.series.names[j]][k].get<double>(), out.series.rows[k][j]) << out.series.names[j];
    }
    ASSERT_EQ(run["print_point"][k].get<bool>(), static_cast<bool>(out.series.print_points[k]));
  }
}

TEST(CsvJson, VarsChooseTheColumns) {
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(SourcePath(kPdSine))) << in.RenderDiagnostics();
  std::vector<runtime::OutputVariable> columns = {{"TH", in.program().find("TH")},
                                                  {"K2", in.program().find("K2")}};
  Outputs out = RunWithWriters(in, columns);
  EXPECT_EQ(out.csv.substr(0, out.csv.find('\n')), "TIME,TH,K2");
  nlohmann::json doc = nlohmann::json::parse(out.json);
  EXPECT_EQ(doc["runs"][0]["variables"], (nlohmann::json{"TH", "K2"}));
  EXPECT_EQ(doc["runs"][0]["series"]["K2"][0].get<double>(), std::sqrt(8 * 0.0037 * 15.0));
}

// Y' = Y*Y from Y(0) = 1 blows up at t = 1.
constexpr const char* kBlowUp =
    "Y = INTGRL(1.0, Y*Y)\nMETHOD RK5\nTIMER FINTIM=2.0, DELT=0.01, PRDEL=0.1\nPRINT Y\nEND\n";

TEST(CsvJson, ARunThatFailsPartWayLeavesValidFiles) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("blowup.csmp", kBlowUp));
  Outputs out = RunWithWriters(in);
  ASSERT_EQ(out.status, runtime::RunStatus::RuntimeError);
  ASSERT_FALSE(out.series.times.empty());
  // Every row before the failure, each complete.
  std::stringstream lines(out.csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "TIME,Y");
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    ASSERT_EQ(Split(line).size(), 2u) << line;
    EXPECT_EQ(Strtod(Split(line)[1]), out.series.rows[rows][0]);
    ++rows;
  }
  EXPECT_EQ(rows, out.series.times.size());
  EXPECT_EQ(out.csv.back(), '\n');
  nlohmann::json doc = nlohmann::json::parse(out.json);
  EXPECT_EQ(doc["status"], "failed");
  EXPECT_EQ(doc["runs"][0]["samples"], rows);
  EXPECT_LT(doc["runs"][0]["series"]["TIME"].back().get<double>(), 2.0);  // FINTIM is never reached
}

}  // namespace
}  // namespace intgrl::testing

namespace intgrl::testing {
namespace {

// The CSV writer holds whole rows and writes them at a run's end (or once a
// second), not one write per row: three samples taken at once leave the
// file with its header only until EndRun, then with every row.
TEST(CsvBuffering, RowsAreHeldUntilTheRunEnds) {
  std::ostringstream out;
  runtime::CsvWriter csv(out, false);
  runtime::RunHeader run;
  run.system_names[0] = "TIME";
  run.all = {runtime::OutputVariable{"X", 0}};
  const double slots[1] = {0.5};
  csv.BeginRun(run);
  for (double t : {0.0, 0.1, 0.2}) csv.Sample(run, t, slots, true, true);
  EXPECT_EQ(out.str(), "TIME,X\n");
  csv.EndRun(run);
  EXPECT_EQ(out.str(), "TIME,X\n0,0.5\n0.1,0.5\n0.2,0.5\n");
}

}  // namespace
}  // namespace intgrl::testing
