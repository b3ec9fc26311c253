// The CABO/TPE weather file reader (lang/fst/weather_file.h).
//
// The files here are written for the tests; expected values are the file's
// own numbers, with the irradiation converted from kJ to J (x 1000), as the
// FST manual defines RDD.
#include <gtest/gtest.h>

#include "lang/fst/weather_file.h"

namespace intgrl::lang::fst {
namespace {

constexpr const char* kTwoDays =
    "*-----------------------------------\n"
    "* Station: test, year 1990\n"
    "*\n"
    "   5.67  51.97     7. 0.18 0.55\n"
    "   1 1990   1   900.   4.9   8.0   0.900   0.8   0.0\n"
    "-999 1990   2      1     1     1       3     1     3\n"
    "   1 1990   2  1730   -99.   8.3   0.810   1.5   2.5\n";

struct Parsed {
  SourceManager sources;
  DiagnosticSink diags;
  std::optional<WeatherFile> file;
};

std::unique_ptr<Parsed> Read(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  std::uint32_t id = p->sources.add("NL1.990", text);
  p->file = ReadWeatherFile(*p->sources.file(id), p->diags);
  return p;
}

TEST(FstWeather, ReadsCoordinatesAndDays) {
  auto p = Read(kTwoDays);
  ASSERT_TRUE(p->file.has_value());
  EXPECT_DOUBLE_EQ(p->file->longitude, 5.67);
  EXPECT_DOUBLE_EQ(p->file->latitude, 51.97);
  EXPECT_DOUBLE_EQ(p->file->elevation, 7.0);
  EXPECT_DOUBLE_EQ(p->file->angstrom_a, 0.18);
  EXPECT_DOUBLE_EQ(p->file->angstrom_b, 0.55);
  EXPECT_EQ(p->file->year, 1990);
  ASSERT_EQ(p->file->days.size(), 2u);  // the -999 quality-flag line is skipped
  const WeatherDay* d1 = p->file->find(1);
  ASSERT_NE(d1, nullptr);
  EXPECT_DOUBLE_EQ(*d1->values[static_cast<int>(WeatherVar::Rdd)], 900000.0);  // 900 kJ -> J
  EXPECT_DOUBLE_EQ(*d1->values[static_cast<int>(WeatherVar::Tmmn)], 4.9);
  EXPECT_DOUBLE_EQ(*d1->values[static_cast<int>(WeatherVar::Tmmx)], 8.0);
  EXPECT_DOUBLE_EQ(*d1->values[static_cast<int>(WeatherVar::Vp)], 0.9);
  EXPECT_DOUBLE_EQ(*d1->values[static_cast<int>(WeatherVar::Wn)], 0.8);
  EXPECT_DOUBLE_EQ(*d1->values[static_cast<int>(WeatherVar::Rain)], 0.0);
  EXPECT_EQ(d1->line, 5u);
}

TEST(FstWeather, MinusNinetyNineIsMissingAndNumbersNeedNoPoint) {
  auto p = Read(kTwoDays);
  ASSERT_TRUE(p->file.has_value());
  const WeatherDay* d2 = p->file->find(2);
  ASSERT_NE(d2, nullptr);
  EXPECT_DOUBLE_EQ(*d2->values[static_cast<int>(WeatherVar::Rdd)], 1730000.0);  // "1730"
  EXPECT_FALSE(d2->values[static_cast<int>(WeatherVar::Tmmn)].has_value());
  EXPECT_DOUBLE_EQ(*d2->values[static_cast<int>(WeatherVar::Rain)], 2.5);
  EXPECT_EQ(p->file->find(3), nullptr);
}

TEST(FstWeather, MalformedLinesAreLocatedErrors) {
  auto p = Read("   5.67  51.97     7. 0.18 0.55\n   1 1990   1   900.   4.9   x.0   0.9   0.8   0.0\n");
  EXPECT_FALSE(p->file.has_value());
  ASSERT_EQ(p->diags.all().size(), 1u);
  const Diagnostic& d = p->diags.all()[0];
  EXPECT_EQ(d.code, DiagCode::WeatherFile);
  EXPECT_EQ(d.span.loc.line, 2u);
  EXPECT_EQ(d.span.loc.col, 30u);  // under "x.0"
  EXPECT_NE(d.message.find("TMMX"), std::string::npos);
}

TEST(FstWeather, ShortLinesAndDecreasingDaysAreErrors) {
  auto p = Read("   5.67  51.97     7.\n");
  EXPECT_FALSE(p->file.has_value());
  EXPECT_NE(p->diags.all().at(0).message.find("5 numbers"), std::string::npos);
  auto q = Read("5 52 7 0 0\n1 1990 2 1 1 1 1 1 1\n1 1990 1 1 1 1 1 1 1\n");
  EXPECT_FALSE(q->file.has_value());
  EXPECT_NE(q->diags.all().at(0).message.find("must increase"), std::string::npos);
  auto r = Read("5 52 7 0 0\n1 1990 1 1 1 1 1 1\n");
  EXPECT_FALSE(r->file.has_value());
  EXPECT_NE(r->diags.all().at(0).message.find("9 numbers"), std::string::npos);
}

TEST(FstWeather, VariableNames) {
  EXPECT_EQ(WeatherVarNamed("RDD"), WeatherVar::Rdd);
  EXPECT_EQ(WeatherVarNamed("RAIN"), WeatherVar::Rain);
  EXPECT_FALSE(WeatherVarNamed("DTR").has_value());
  EXPECT_EQ(WeatherVarName(WeatherVar::Vp), "VP");
}

}  // namespace
}  // namespace intgrl::lang::fst
