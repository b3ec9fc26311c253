// cabo_weather.h: a minimal reader of CABO/TPE weather files, written for
// the hand-written crop model references (sucros1_reference.h,
// maize_reference.h). It does not use intgrl's reader (lang/fst/weather_file.h),
// so that a mistake there cannot hide in both sides of a comparison. The
// format: '*' comment lines, one coordinate line (longitude, latitude,
// elevation, Angstrom A, B), then one line per day: station, year, day,
// irradiation (kJ m-2 d-1), minimum and maximum temperature (degrees C),
// vapour pressure (kPa), wind speed (m s-1), rain (mm d-1). Lines of station
// -999 are quality flags and are skipped. Only the C++ standard library is used.

#ifndef INTGRL_TESTS_REFERENCE_CABO_WEATHER_H_
#define INTGRL_TESTS_REFERENCE_CABO_WEATHER_H_

#include <map>
#include <string>

namespace intgrl::reference {

struct CaboDay {
  double irradiation = 0.0;  // kJ m-2 d-1, as in the file
  double min_temperature = 0.0;
  double max_temperature = 0.0;
  double vapour_pressure = 0.0;
  double wind_speed = 0.0;
  double rain = 0.0;
};

struct CaboWeather {
  double longitude = 0.0;
  double latitude = 0.0;
  double elevation = 0.0;
  std::map<int, CaboDay> days;  // by day of the year

  // The day's values; throws std::out_of_range when the file lacks it.
  const CaboDay& Day(int day) const { return days.at(day); }
};

// Throws std::runtime_error when the file cannot be read or a line is malformed.
CaboWeather ReadCaboWeather(const std::string& path);

}  // namespace intgrl::reference

#endif  // INTGRL_TESTS_REFERENCE_CABO_WEATHER_H_
