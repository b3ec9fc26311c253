// CABO/TPE weather files: the coordinate line, the day lines, -99.
#include "lang/fst/weather_file.h"

#include <cmath>
#include <cstdlib>

namespace intgrl::lang::fst {
namespace {

constexpr std::array<std::string_view, kWeatherVarCount> kNames{"RDD", "TMMN", "TMMX", "VP", "WN", "RAIN"};
constexpr int kQualityFlagStation = -999;
// The file's irradiation is in kJ m-2 d-1; FST's RDD in J m-2 d-1.
constexpr double kJoulesPerKilojoule = 1000.0;

struct Field {
  std::string_view text;
  std::uint32_t col = 0;  // 1-based
};

std::vector<Field> SplitFields(std::string_view line) {
  std::vector<Field> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == ',')) ++i;
    std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != ',') ++i;
    if (i > begin) out.push_back(Field{line.substr(begin, i - begin), static_cast<std::uint32_t>(begin + 1)});
  }
  return out;
}

std::optional<double> ToNumber(std::string_view text) {
  std::string s(text);
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

// -99 (written -99, -99., -99.0, -99.000) marks a missing value.
bool IsMissing(double v) { return std::fabs(v + 99.0) < 1e-9; }

class Reader {
 public:
  Reader(const SourceFile& file, DiagnosticSink& diags) : file_(file), diags_(diags) {}

  std::optional<WeatherFile> Run() {
    out_.file_id = file_.id();
    bool have_coordinates = false;
    for (std::uint32_t n = 1; n <= file_.line_count(); ++n) {
      std::string_view line = file_.line(n);
      std::vector<Field> fields = SplitFields(line);
      if (fields.empty() || fields[0].text[0] == '*') continue;
      if (!have_coordinates) {
        have_coordinates = ReadCoordinates(n, fields);
        if (!have_coordinates) return std::nullopt;
        continue;
      }
      ReadDay(n, fields);
    }
    if (!have_coordinates) {
      Error(SourceSpan{SourceLoc{file_.id(), 1, 1}, 1},
            "the weather file has no coordinate line (longitude, latitude, elevation, A, B)");
    }
    if (out_.days.empty() && have_coordinates && !failed_) {
      Error(SourceSpan{SourceLoc{file_.id(), static_cast<std::uint32_t>(file_.line_count()), 1}, 1},
            "the weather file has no day lines");
    }
    if (failed_) return std::nullopt;
    return std::move(out_);
  }

 private:
  SourceSpan At(std::uint32_t line, const Field& f) const {
    return SourceSpan{SourceLoc{file_.id(), line, f.col}, static_cast<std::uint32_t>(f.text.size())};
  }

  void Error(SourceSpan span, std::string message) {
    diags_.report(DiagCode::WeatherFile, span, std::move(message));
    failed_ = true;
  }

  std::optional<double> Number(std::uint32_t line, const Field& f, const char* what) {
    std::optional<double> v = ToNumber(f.text);
    if (!v) Error(At(line, f), std::string("the ") + what + " is not a number: '" + std::string(f.text) + "'");
    return v;
  }

  bool ReadCoordinates(std::uint32_t line, const std::vector<Field>& fields) {
    if (fields.size() != 5) {
      Error(At(line, fields[0]), "the coordinate line holds longitude, latitude, elevation and the two "
                                 "Angstrom coefficients: 5 numbers, not " + std::to_string(fields.size()));
      return false;
    }
    std::array<double*, 5> into{&out_.longitude, &out_.latitude, &out_.elevation, &out_.angstrom_a,
                                &out_.angstrom_b};
    static constexpr std::array<const char*, 5> kWhat{"longitude", "latitude", "elevation",
                                                      "Angstrom coefficient A", "Angstrom coefficient B"};
    for (std::size_t i = 0; i < 5; ++i) {
      std::optional<double> v = Number(line, fields[i], kWhat[i]);
      if (!v) return false;
      *into[i] = *v;
    }
    if (std::fabs(out_.latitude) > 90.0) {
      Error(At(line, fields[1]), "the latitude must lie between -90 and 90 degrees");
      return false;
    }
    return true;
  }

  void ReadDay(std::uint32_t line, const std::vector<Field>& fields) {
    std::optional<double> station = ToNumber(fields[0].text);
    if (station && *station == kQualityFlagStation) return;
    if (fields.size() != 9) {
      Error(At(line, fields[0]), "a day line holds station, year, day and six values: 9 numbers, not " +
                                     std::to_string(fields.size()));
      return;
    }
    std::optional<double> year = Number(line, fields[1], "year");
    std::optional<double> day = Number(line, fields[2], "day");
    if (!year || !day) return;
    if (*day != std::floor(*day) || *day < 1 || *day > 366) {
      Error(At(line, fields[2]), "the day must be a whole number from 1 to 366");
      return;
    }
    WeatherDay d;
    d.day = static_cast<int>(*day);
    d.line = line;
    for (int v = 0; v < kWeatherVarCount; ++v) {
      std::optional<double> x = Number(line, fields[3 + v], kNames[v].data());
      if (!x) return;
      if (IsMissing(*x)) continue;
      d.values[v] = v == static_cast<int>(WeatherVar::Rdd) ? *x * kJoulesPerKilojoule : *x;
    }
    if (out_.days.empty()) out_.year = static_cast<int>(*year);
    if (!out_.days.empty() && d.day <= out_.days.back().day) {
      Error(At(line, fields[2]), "day " + std::to_string(d.day) + " follows day " +
                                     std::to_string(out_.days.back().day) +
                                     "; the days of a weather file must increase");
      return;
    }
    out_.days.push_back(d);
  }

  const SourceFile& file_;
  DiagnosticSink& diags_;
  WeatherFile out_;
  bool failed_ = false;
};

}  // namespace

std::string_view WeatherVarName(WeatherVar v) { return kNames[static_cast<int>(v)]; }

std::optional<WeatherVar> WeatherVarNamed(std::string_view name) {
  for (int v = 0; v < kWeatherVarCount; ++v) {
    if (kNames[v] == name) return static_cast<WeatherVar>(v);
  }
  return std::nullopt;
}

const WeatherDay* WeatherFile::find(int day) const {
  for (const WeatherDay& d : days) {
    if (d.day == day) return &d;
  }
  return nullptr;
}

std::optional<WeatherFile> ReadWeatherFile(const SourceFile& file, DiagnosticSink& diags) {
  return Reader(file, diags).Run();
}

}  // namespace intgrl::lang::fst
