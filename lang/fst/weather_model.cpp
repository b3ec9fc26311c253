// WEATHER: finding the file, checking its days, the statements that read it.
#include "lang/fst/weather_model.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "lang/ast_util.h"
#include "lang/fst/weather_file.h"

namespace intgrl::lang::fst {
namespace {

namespace fs = std::filesystem;

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// `name` in `dir`, compared without regard to case.
std::optional<fs::path> FindIgnoringCase(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    if (Upper(e.path().filename().string()) == Upper(name)) return e.path();
  }
  return std::nullopt;
}

void CollectExpr(const Expr& e, std::set<std::string>& out) {
  if (e.kind == ExprKind::Name) out.insert(e.name);
  for (const ExprPtr& a : e.args) CollectExpr(*a, out);
}

void CollectStmts(const std::vector<StmtPtr>& list, std::set<std::string>& out) {
  for (const StmtPtr& s : list) {
    if (s->value) CollectExpr(*s->value, out);
    if (s->index) CollectExpr(*s->index, out);
    if (s->condition) CollectExpr(*s->condition, out);
    for (const ExprPtr& a : s->args) CollectExpr(*a, out);
    for (const Target& t : s->inputs) out.insert(t.name);
    CollectStmts(s->body, out);
    for (const IfBranch& br : s->branches) {
      if (br.condition) CollectExpr(*br.condition, out);
      CollectStmts(br.body, out);
    }
  }
}

// Every name the listing reads: in statements and on output and FINISH cards.
std::set<std::string> NamesRead(const Listing& listing) {
  std::set<std::string> out;
  for (const Segment& seg : listing.segments) {
    for (const Section& section : seg.sections) CollectStmts(section.statements, out);
  }
  for (const RunDeck& deck : listing.runs) {
    for (const OutputCard& c : deck.outputs) {
      for (const NameRef& n : c.names) out.insert(n.name);
    }
    for (const FinishCard& c : deck.finishes) {
      for (const FinishItem& i : c.items) out.insert(i.variable.name);
    }
  }
  return out;
}

double LargestFintim(const Listing& listing) {
  double fintim = 0.0;
  for (const RunDeck& deck : listing.runs) {
    for (const TimerCard& t : deck.timers) {
      for (const DataItem& i : t.items) {
        if (i.name == "FINTIM" && !i.values.empty()) fintim = std::max(fintim, i.values.back());
      }
    }
  }
  return fintim;
}

class Supplier {
 public:
  Supplier(Listing& listing, const FstSetup& setup, SourceManager& sources, DiagnosticSink& diags)
      : listing_(listing), setup_(setup), w_(setup.weather), sources_(sources), diags_(diags) {}

  void Run() {
    if (!CheckSpec()) return;
    std::optional<fs::path> path = Locate();
    if (!path) return;
    std::string error;
    std::uint32_t id = sources_.load(path->string(), error);
    if (id == 0) {
      diags_.report(DiagCode::WeatherFile, w_.span, "cannot read the weather file " + path->string() + ": " + error);
      return;
    }
    std::optional<WeatherFile> file = ReadWeatherFile(*sources_.file(id), diags_);
    if (!file) return;
    Supply(*file);
  }

 private:
  bool CheckSpec() {
    bool ok = true;
    auto need = [&](bool given, const char* name) {
      if (given) return;
      diags_.report(DiagCode::BadDataValue, w_.span, std::string("the WEATHER cards do not give ") + name);
      ok = false;
    };
    need(!w_.cntr.empty(), "CNTR (the country code, CNTR='NLD')");
    need(w_.istn_at.loc.valid(), "ISTN (the station number)");
    need(w_.iyear_at.loc.valid(), "IYEAR (the year)");
    return ok;
  }

  std::string FileName() const {
    int y = w_.iyear % 1000;
    char suffix[8];
    std::snprintf(suffix, sizeof suffix, "%03d", y);
    return w_.cntr + std::to_string(w_.istn) + "." + suffix;
  }

  std::optional<fs::path> Locate() {
    const std::string name = FileName();
    const fs::path listing_dir = setup_.listing_dir.empty() ? fs::path(".") : fs::path(setup_.listing_dir);
    std::string dir = w_.wtrdir;
    for (char& c : dir) {
      if (c == '\\') c = '/';
    }
    const bool windows_drive = dir.size() >= 2 && dir[1] == ':';
    if (!dir.empty() && !windows_drive) {
      fs::path d = fs::path(dir).is_absolute() ? fs::path(dir) : listing_dir / dir;
      if (std::optional<fs::path> p = FindIgnoringCase(d, name)) return p;
    }
    std::optional<fs::path> beside = FindIgnoringCase(listing_dir, name);
    if (beside && !w_.wtrdir.empty()) {
      diags_.report(DiagCode::WeatherFileBeside, w_.wtrdir_at,
                    "WTRDIR '" + w_.wtrdir + "' does not hold " + name + " on this machine; the " +
                        beside->filename().string() + " beside the listing is read");
    }
    if (beside) return beside;
    diags_.report(DiagCode::WeatherFile, w_.wtrdir_at.loc.valid() ? w_.wtrdir_at : w_.span,
                  "the weather file " + name + " is neither in WTRDIR '" + w_.wtrdir + "' nor beside the listing (" +
                      listing_dir.string() + ")");
    return std::nullopt;
  }

  void Supply(const WeatherFile& file) {
    const std::set<std::string> read = NamesRead(listing_);
    const int first = static_cast<int>(std::floor(setup_.sttime.value_or(0.0)));
    const int last = static_cast<int>(std::floor(LargestFintim(listing_)));
    DataCard params;
    params.kind = DataKind::Param;
    params.span = w_.span;
    auto param = [&](const char* name, double v) {
      if (!read.contains(name)) return;
      DataItem item;
      item.name = name;
      item.span = w_.span;
      item.values = {v};
      params.items.push_back(item);
    };
    param("LAT", file.latitude);
    param("LONG", file.longitude);
    param("ELEV", file.elevation);
    param("YEAR", w_.iyear);
    if (!params.items.empty()) listing_.runs.front().data.push_back(std::move(params));
    for (int v = 0; v < kWeatherVarCount; ++v) {
      const std::string name(WeatherVarName(static_cast<WeatherVar>(v)));
      if (read.contains(name)) SupplyDaily(file, v, name, first, last);
    }
    if (read.contains("DOY")) AddStatement("DOY", DayOfTime());
  }

  ExprPtr DayOfTime() {
    std::vector<ExprPtr> args;
    args.push_back(MakeName("TIME", w_.span));
    return MakeCall("AINT", std::move(args), w_.span);
  }

  void SupplyDaily(const WeatherFile& file, int v, const std::string& name, int first, int last) {
    for (int day = first; day <= last; ++day) {
      const WeatherDay* d = file.find(day);
      if (d == nullptr) {
        diags_.report(DiagCode::WeatherDayRange, w_.span,
                      "the run goes from day " + std::to_string(first) + " to day " + std::to_string(last) +
                          ", but the weather file has no day " + std::to_string(day))
            .notes.push_back(DiagNote{SourceSpan{SourceLoc{file.file_id, 1, 1}, 1}, "the weather file"});
        return;
      }
      if (!d->values[v]) {
        diags_.report(DiagCode::WeatherMissing, SourceSpan{SourceLoc{file.file_id, d->line, 1}, 1},
                      name + " is missing (-99) on day " + std::to_string(day) +
                          " of the weather file, and the listing reads " + name)
            .notes.push_back(DiagNote{w_.span, "the WEATHER card"});
        return;
      }
    }
    FunctionTable table;
    table.name = "ZZW." + name;
    table.span = w_.span;
    for (const WeatherDay& d : file.days) {
      if (!d.values[v]) continue;
      table.x.push_back(d.day);
      table.y.push_back(*d.values[v]);
    }
    listing_.runs.front().functions.push_back(std::move(table));
    std::vector<ExprPtr> args;
    args.push_back(MakeName("ZZW." + name, w_.span));
    args.push_back(DayOfTime());
    AddStatement(name, MakeCall("AFGEN", std::move(args), w_.span));
  }

  void AddStatement(const std::string& name, ExprPtr value) {
    Segment& seg = listing_.segment(SegmentKind::Dynamic);
    if (seg.sections.empty()) {
      seg.present = true;
      seg.span = w_.span;
      seg.sections.push_back(Section{true, w_.span, {}});
    }
    StmtPtr s = MakeAssignment(name, std::move(value), w_.span, name + " = weather of day AINT(TIME)");
    auto& list = seg.sections.front().statements;
    list.insert(list.begin(), std::move(s));
  }

  Listing& listing_;
  const FstSetup& setup_;
  const WeatherSpec& w_;
  SourceManager& sources_;
  DiagnosticSink& diags_;
};

}  // namespace

void SupplyWeather(Listing& listing, const FstSetup& setup, SourceManager& sources, DiagnosticSink& diags) {
  if (!setup.weather.present) return;
  Supplier(listing, setup, sources, diags).Run();
}

}  // namespace intgrl::lang::fst
