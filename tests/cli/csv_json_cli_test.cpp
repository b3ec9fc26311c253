// --csv, --json and --vars on the command line: a run that fails part-way
// still writes its JSON (status runtime-error, the error) and the CSV rows
// before the failure; an unknown --vars name is a usage error.
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/process.h"

namespace intgrl::testing {
namespace {

// Y' = Y*Y from Y(0) = 1 blows up at t = 1.
constexpr const char* kBlowUp =
    "Y = INTGRL(1.0, Y*Y)\nMETHOD RK5\nTIMER FINTIM=2.0, DELT=0.01, PRDEL=0.1\nPRINT Y\nEND\n";

TEST(CsvJson, CommandLineWritesJsonAndVarsEvenWhenTheRunFails) {
  char name[] = "/tmp/intgrl-json-test-XXXXXX";
  int fd = mkstemp(name);
  ASSERT_GE(fd, 0);
  close(fd);
  std::string listing = std::string(name) + ".csmp", csv = std::string(name) + ".csv",
              json = std::string(name) + ".json";
  std::ofstream(listing) << kBlowUp;
  ProcessResult r = RunIntgrl("run " + listing + " --quiet --csv " + csv + " --json " + json + " --vars Y");
  EXPECT_EQ(r.exit_status, 70) << r.err;
  nlohmann::json doc = nlohmann::json::parse(ReadFile(json));
  EXPECT_EQ(doc["status"], "runtime-error");
  ASSERT_EQ(doc["errors"].size(), 1u);
  EXPECT_NE(doc["errors"][0].get<std::string>().find("became"), std::string::npos);
  EXPECT_EQ(ReadFile(csv).substr(0, 7), "TIME,Y\n");
  ProcessResult bad = RunIntgrl("run " + listing + " --quiet --csv " + csv + " --vars Y,NOPE");
  EXPECT_EQ(bad.exit_status, 64);
  EXPECT_NE(bad.err.find("NOPE"), std::string::npos);
  for (const std::string& f : {std::string(name), listing, csv, json}) std::remove(f.c_str());
}

}  // namespace
}  // namespace intgrl::testing
