#include "cabo_weather.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace intgrl::reference {

CaboWeather ReadCaboWeather(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read " + path);
  CaboWeather weather;
  bool have_coordinates = false;
  std::string line;
  while (std::getline(file, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '*') continue;
    std::istringstream fields(line);
    if (!have_coordinates) {
      if (!(fields >> weather.longitude >> weather.latitude >> weather.elevation)) {
        throw std::runtime_error(path + ": bad coordinate line: " + line);
      }
      have_coordinates = true;
      continue;
    }
    int station = 0, year = 0, day = 0;
    CaboDay d;
    if (!(fields >> station >> year >> day >> d.irradiation >> d.min_temperature >> d.max_temperature >>
          d.vapour_pressure >> d.wind_speed >> d.rain)) {
      throw std::runtime_error(path + ": bad day line: " + line);
    }
    if (station == -999) continue;
    weather.days[day] = d;
  }
  return weather;
}

}  // namespace intgrl::reference
