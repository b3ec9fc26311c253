// The four FST reference listings of ../shared/fst-reference run as
// written from their folders (skipped when the folder is absent).
//
// LINGRA: every value of the four verbatim excerpts of FST 3.00's own
// res.dat (runs 0 and 1; 1989 cells) is compared with intgrl's RES.DAT
// table. intgrl computes in double, FST in single precision, so the
// printed five digits agree exactly in most cells; the tolerance is the
// largest difference measured (NEWBIO, a sum of +-244 kg/ha that cancels to
// 0.069 on day 11, single-precision rounding ~1e-5) with a margin.
// RC-P is checked against hand-worked values (its steady unfertilised pool);
// SUCROS1 and the maize model against the same models written by hand in C++
// (tests/reference/sucros1_reference.h, maize_reference.h), at every row.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "lang/fst/fst_front_end.h"
#include "runtime/output/res_dat_writer.h"
#include "maize_reference.h"
#include "sucros1_reference.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

namespace fs = std::filesystem;

fs::path Reference() { return fs::path(intgrl::test::SourceDir()) / ".." / "shared" / "fst-reference"; }

std::vector<std::string> SplitTabs(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, '\t')) out.push_back(f);
  return out;
}

bool IsDash(const std::string& s) { return s.find_first_not_of(' ') != std::string::npos && s[s.find_first_not_of(' ')] == '-' && s.find_first_not_of(" -") == std::string::npos; }

// Rows of a RES.DAT text: rows[set][time][column] = printed cell. A row
// with fewer than three values (the first, "initially known" row) is left out.
using Rows = std::vector<std::map<double, std::map<std::string, std::string>>>;

Rows ParseResDat(std::istream& in, int first_set, std::vector<std::string> header = {}) {
  Rows rows(first_set + 1);
  std::string line;
  while (std::getline(in, line)) {
    if (line.starts_with("* Output from rerun set")) rows.emplace_back();
    if (line.starts_with("TIME\t")) header = SplitTabs(line);
    if (line.find('\t') == std::string::npos || line.starts_with("TIME")) continue;
    std::vector<std::string> f = SplitTabs(line);
    int values = 0;
    for (std::size_t i = 1; i < f.size(); ++i) values += IsDash(f[i]) ? 0 : 1;
    if (values < 3) continue;
    auto& row = rows.back()[std::stod(f[0])];
    for (std::size_t i = 1; i < f.size() && i < header.size(); ++i) row[header[i]] = f[i];
  }
  return rows;
}

std::string RunToResDat(const fs::path& listing, int& ipform) {
  Interpreter in;
  if (!in.LoadFile(listing.string())) {
    ADD_FAILURE() << in.RenderDiagnostics();
    return "";
  }
  std::ostringstream out;
  runtime::ResDatWriter res(out, in.fst()->ipform, lang::fst::InitiallyKnown(in.listing(), *in.fst()));
  EXPECT_EQ(in.Run(res), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  ipform = in.fst()->ipform;
  return out.str();
}

TEST(FstReference, LingraReproducesFstsResDat) {
  const fs::path dir = Reference() / "lingra-grass";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  int ipform = 0;
  std::istringstream ours_text(RunToResDat(dir / "LINGRATW-new-JRC.fst", ipform));
  EXPECT_EQ(ipform, 5);
  Rows ours = ParseResDat(ours_text, 0);
  ASSERT_EQ(ours.size(), 2u);  // run 0 and rerun set 1
  EXPECT_EQ(ours[0].size(), 365u);
  EXPECT_EQ(ours[1].size(), 365u);
  std::vector<std::string> header;
  {
    std::ifstream first(dir / "res_dat_excerpt_run0_days1-28.dat");
    std::string line;
    while (std::getline(first, line) && !line.starts_with("TIME\t")) {}
    header = SplitTabs(line);
  }
  int cells = 0, exact = 0;
  double worst = 0.0;
  for (const char* name : {"res_dat_excerpt_run0_days1-28.dat", "res_dat_excerpt_run0_days133-140.dat",
                           "res_dat_excerpt_run0_end_run1_start.dat", "res_dat_excerpt_run1_days358-365.dat"}) {
    std::ifstream in(dir / name);
    ASSERT_TRUE(in) << name;
    const int first_set = std::string(name).find("run1_days") != std::string::npos ? 1 : 0;
    Rows fst = ParseResDat(in, first_set, header);
    for (std::size_t set = 0; set < fst.size(); ++set) {
      for (const auto& [time, row] : fst[set]) {
        ASSERT_TRUE(ours.at(set).contains(time)) << name << " set " << set << " TIME " << time;
        for (const auto& [column, cell] : row) {
          if (IsDash(cell)) continue;
          const std::string& mine = ours[set].at(time).at(column);
          ++cells;
          if (mine == cell) ++exact;
          const double a = std::stod(cell), b = std::stod(mine);
          const double rel = a != 0.0 ? std::fabs(b - a) / std::fabs(a) : std::fabs(b);
          worst = std::max(worst, rel);
          EXPECT_LE(rel, 5e-4) << name << " set " << set << " TIME " << time << " " << column << ": FST " << cell
                               << ", intgrl " << mine;
        }
      }
    }
  }
  EXPECT_EQ(cells, 1989);
  // Measured: 1957 of 1989 cells print the same five digits; the largest
  // relative difference is 2.6e-4 (NEWBIO, day 11, run 0).
  EXPECT_GE(exact, 1950);
  RecordProperty("exact_cells", exact);
  RecordProperty("worst_relative", std::to_string(worst));
}

TEST(FstReference, LingraFirstRowsAsFstPrintsThem) {
  const fs::path dir = Reference() / "lingra-grass";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  int ipform = 0;
  std::string ours = RunToResDat(dir / "LINGRATW-new-JRC.fst", ipform);
  std::ifstream in(dir / "res_dat_excerpt_run0_days1-28.dat");
  std::string fst((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The header block, the column line and the "initially known" row at
  // STTIME, byte for byte (the first 10 lines of FST's file).
  std::size_t end = 0;
  for (int k = 0; k < 10; ++k) end = fst.find('\n', end) + 1;
  EXPECT_EQ(ours.substr(0, end), fst.substr(0, end));
}

TEST(FstReference, RcpRunsThreeRunsWithHandCheckedValues) {
  const fs::path dir = Reference() / "rc-p-phosphorus";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  Interpreter in;
  ASSERT_TRUE(in.LoadFile((dir / "RC-P.FST").string())) << in.RenderDiagnostics();
  runtime::SeriesRecorder r;
  ASSERT_EQ(in.Run(r), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  ASSERT_EQ(r.runs().size(), 3u);
  const runtime::Series& s = r.runs()[0];
  // LPI = MINP/FRL1 = 3/0.21; SPI = LPI*TC2/TC1 + MINP*TC2 = LPI*6 + 90. The
  // unfertilised pools are then steady (DLPU = SPU/30 - LPU/5 - 0.21 LPU = 0),
  // UPTLPU = 3 every year and TOTRC's RECPU adds it once a year: 3 (t+1).
  const double lpi = 3.0 / 0.21;
  EXPECT_NEAR(s.values("LPU").back(), lpi, 1e-9);
  EXPECT_NEAR(s.values("SPU").back(), lpi * 6.0 + 90.0, 1e-9);
  EXPECT_EQ(s.times.size(), 13u);  // TIME 0 .. 12, PRDEL 1
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    EXPECT_NEAR(s.values("RECPU")[k], 3.0 * (s.times[k] + 1.0), 1e-9) << s.times[k];
  }
  // Year 0, fertilised: LPF = LPI, FERT = 35: UPTLPF = 3; year 1:
  // LPF = LPI + DLPF = LPI + (-LPI/5 + SPI/30 - 3 + 0.8*35) = LPI + 28.
  EXPECT_NEAR(s.values("LPF")[1], lpi + 28.0, 1e-9);
  // Run 2 (TC2 = 20): SPI = LPI*4 + 60; run 3 (MINP = 0.5, TC2 = 30).
  EXPECT_NEAR(r.runs()[1].values("SPU").front(), lpi * 4.0 + 60.0, 1e-9);
  const double lpi3 = 0.5 / 0.21;
  EXPECT_NEAR(r.runs()[2].values("LPU").front(), lpi3, 1e-9);
  EXPECT_NEAR(r.runs()[2].values("RECPU")[4], 0.5 * 5.0, 1e-9);  // UPTLPU = FRL1*LPI = 0.5
}

// Every recorded row of intgrl's run against the hand-written model at the
// same TIME, every PRINT variable: both compute in double with the listing's
// written order of operations and the same libm, so they agree to rounding
// (measured: all 759 SUCROS1 and 2655 maize values bit for bit). The check
// found that a subprogram's own PI (ASTRO's PI = 3.141592654) was read as the
// model's predefined PI, a difference of 1e-10 in DAYL.
void ExpectRowsMatch(const runtime::Series& s, const std::vector<reference::CropRow>& expected,
                     double rtol) {
  std::map<double, const reference::CropRow*> by_time;
  for (const reference::CropRow& row : expected) by_time[row.time] = &row;
  ASSERT_FALSE(s.times.empty());
  EXPECT_DOUBLE_EQ(s.times.back(), expected.back().time) << "the run ends where the reference does";
  int compared = 0;
  for (std::size_t k = 0; k < s.times.size(); ++k) {
    auto it = by_time.find(s.times[k]);
    ASSERT_NE(it, by_time.end()) << "intgrl recorded TIME " << s.times[k] << ", the reference has no such point";
    for (const auto& [name, want] : it->second->values) {
      const int j = s.column(name);
      ASSERT_GE(j, 0) << name << " is not recorded";
      const double got = s.rows[k][static_cast<std::size_t>(j)];
      EXPECT_NEAR(got, want, rtol * std::max(1.0, std::fabs(want))) << name << " at TIME " << s.times[k];
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}

TEST(FstReference, SucrosAgreesWithAHandWrittenSucros) {
  const fs::path dir = Reference() / "sucros1-springwheat";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  Interpreter in;
  ASSERT_TRUE(in.LoadFile((dir / "s97-1.fst").string())) << in.RenderDiagnostics();
  runtime::SeriesRecorder r;
  ASSERT_EQ(in.Run(r), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  const std::vector<reference::CropRow> expected =
      reference::RunSucros1(reference::ReadCaboWeather((dir / "NLD1.990").string()));
  const runtime::Series& s = r.runs().at(0);
  // FINISH DVS > 2. ends the run at the first step point past DVS 2 (day 240),
  // which the hand-written model finds on its own.
  EXPECT_GT(s.values("DVS").back(), 2.0);
  EXPECT_LT(s.values("DVS")[s.times.size() - 2], 2.0);
  EXPECT_DOUBLE_EQ(s.times.front(), 80.0);
  ExpectRowsMatch(s, expected, 1e-12);
  // The carbon balance check of the model itself stays below its FINISH
  // limit all season (CHKDIF > 0.001 would have stopped the run).
  for (double v : s.values("CHKDIF")) EXPECT_LT(std::fabs(v), 1e-3);
}

TEST(FstReference, MaizeAgreesWithAHandWrittenMaize) {
  const fs::path dir = Reference() / "waterstress-maize-tz";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  Interpreter m;
  ASSERT_TRUE(m.LoadFile((dir / "MaizePurestand_Water-Stress.fst").string())) << m.RenderDiagnostics();
  runtime::SeriesRecorder r;
  ASSERT_EQ(m.Run(r), runtime::RunStatus::Ok) << m.RenderDiagnostics();
  const runtime::Series& s = r.runs().at(0);
  EXPECT_DOUBLE_EQ(s.times.back(), 177.0);
  ExpectRowsMatch(s, reference::RunMaize(reference::ReadCaboWeather((dir / "TZ2.019").string())), 1e-12);
  // BALANCE is the model's own water-balance check: zero to rounding.
  for (double v : s.values("BALANCE")) EXPECT_NEAR(v, 0.0, 1e-9);
}

}  // namespace
}  // namespace intgrl::testing
