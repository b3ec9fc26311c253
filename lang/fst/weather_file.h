// CABO/TPE weather files, as FST's WEATHER card reads them.
//
// A file holds one station-year: `*` comment lines, then a line with the
// station's longitude, latitude, elevation and two Angstrom coefficients,
// then one line per day: station number, year, day, irradiation (kJ m-2 d-1),
// minimum and maximum temperature (C), early-morning vapour pressure (kPa),
// mean wind speed (m s-1) and precipitation (mm d-1). -99 marks a missing
// value. Lines whose station number is -999 are quality flags for the day
// after them in some files; they carry no values and are skipped.
//
// FST supplies the irradiation as RDD in J m-2 d-1: ReadWeatherFile
// converts it from the file's kJ; the other variables keep the file's units.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lang/diagnostic.h"
#include "lang/source.h"

namespace intgrl::lang::fst {

// The daily variables in the order of the file's columns 4-9.
enum class WeatherVar { Rdd, Tmmn, Tmmx, Vp, Wn, Rain };
constexpr int kWeatherVarCount = 6;

// "RDD", "TMMN", ...: the names FST gives the variables.
std::string_view WeatherVarName(WeatherVar v);
// The variable FST calls `name` (upper case), if it is one.
std::optional<WeatherVar> WeatherVarNamed(std::string_view name);

struct WeatherDay {
  int day = 0;
  // In FST's units (RDD in J m-2 d-1); nullopt where the file has -99.
  std::array<std::optional<double>, kWeatherVarCount> values;
  std::uint32_t line = 0;  // where the day stands in the file
};

struct WeatherFile {
  std::uint32_t file_id = 0;
  double longitude = 0.0;
  double latitude = 0.0;
  double elevation = 0.0;
  double angstrom_a = 0.0;
  double angstrom_b = 0.0;
  int year = 0;                  // of the first day line
  std::vector<WeatherDay> days;  // in file order

  // The day numbered `day`, or null if the file does not have it.
  const WeatherDay* find(int day) const;
};

// Reads a CABO/TPE file. Malformed lines are errors at their line and
// column (E1100); a day given twice or out of order too. Returns nullopt if
// any error was reported.
std::optional<WeatherFile> ReadWeatherFile(const SourceFile& file, DiagnosticSink& diags);

}  // namespace intgrl::lang::fst
