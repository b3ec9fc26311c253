// JSON output (--json): metadata and series of every run, in one document.
//
//   {"listing": ..., "status": "ok", "statistics": {...},
//    "runs": [{"run": 1, ["family": {"name": "K", "value": 0.3},] "start_time": 0,
//              "continued": false, "rerun": false, "title": ..., "method": ..., "timer": {...},
//              "parameters": {...}, "variables": [...],
//              "series": {"TIME": [...], "TH": [...], ...}, "print_point": [...]}],
//    "errors": [...]}
//
// "TIME" and the timer keys are the listing's names for them (RENAME TIME=DISP
// makes the series key DISP).
//
// nlohmann-json writes a double in the shortest form that reads back as the
// same double, so values round-trip bit for bit, as the CSV's do. Objects
// keep their insertion order (ordered_json), so columns appear as listed.
#include <algorithm>
#include <ostream>

#include <nlohmann/json.hpp>

#include "runtime/output/output.h"
#include "runtime/compile/program.h"
#include "runtime/run/timer.h"

namespace intgrl::runtime {
namespace {

using Json = nlohmann::ordered_json;

// The timer values under the listing's names for them (RENAME).
// "steps" is the steps the run took: FINTIM/DELT for a fixed-step method
// run to the end, the method's own count for a variable-step one.
Json TimerJson(const RunTimer& t, const lang::SystemNames& names, long long steps_taken) {
  using lang::NameOf;
  using lang::SystemName;
  Json j;
  j[NameOf(names, SystemName::Fintim)] = t.values.fintim;
  j[NameOf(names, SystemName::Delt)] = t.values.delt;
  j[NameOf(names, SystemName::Delmin)] = t.values.delmin;
  j[NameOf(names, SystemName::Delmax)] = t.values.delmax;
  j[NameOf(names, SystemName::Prdel)] = t.values.prdel;
  j[NameOf(names, SystemName::Outdel)] = t.values.outdel;
  j["steps"] = steps_taken;
  return j;
}

}  // namespace

void JsonWriter::BeginRun(const RunHeader& run) {
  RunRecord r;
  r.header = run;
  r.columns = columns_.empty() ? run.all : columns_;
  r.values.assign(r.columns.size(), {});
  runs_.push_back(std::move(r));
}

void JsonWriter::Sample(const RunHeader&, double time, const double* slots, bool print_point, bool) {
  RunRecord& r = runs_.back();
  if (r.times.empty()) {
    for (const OutputVariable& p : parameters_) r.parameter_values.push_back(slots[p.slot]);
  }
  r.times.push_back(time);
  for (std::size_t j = 0; j < r.columns.size(); ++j) r.values[j].push_back(slots[r.columns[j].slot]);
  r.print_points.push_back(print_point);
}

// The steps the run took (CVODE's own, not FINTIM/DELT), and the data
// values of a run that failed before its first sample.
void JsonWriter::EndRun(const RunHeader& run) {
  RunRecord& r = runs_.back();
  r.header.steps_taken = run.steps_taken;
  r.header.failed = run.failed;
  if (r.times.empty() && run.slots != nullptr) {
    for (const OutputVariable& p : parameters_) r.parameter_values.push_back(run.slots[p.slot]);
  }
}

void JsonWriter::Write(std::ostream& out, const JsonSummary& summary) const {
  Json doc;
  doc["listing"] = summary.listing;
  doc["status"] = summary.status;
  doc["statistics"] = {{"runs", summary.runs},
                       {"steps", summary.steps},
                       {"derivative_evaluations", summary.evaluations}};
  Json runs = Json::array();
  for (const RunRecord& r : runs_) {
    Json j;
    j["run"] = r.header.run_number;
    if (!r.header.family_name.empty()) {
      j["family"] = {{"name", r.header.family_name}, {"value", r.header.family_value}};
    }
    j["start_time"] = r.header.start_time;
    j["continued"] = r.header.continued;
    j["rerun"] = r.header.rerun;
    j["title"] = r.header.title;
    j["method"] = r.header.method;
    j["timer"] = TimerJson(r.header.timer, r.header.system_names, r.header.steps_taken);
    if (r.header.failed) j["failed"] = true;
    if (r.header.family_set) j["family_set"] = true;
    Json params = Json::object();
    for (std::size_t i = 0; i < r.parameter_values.size(); ++i) params[parameters_[i].name] = r.parameter_values[i];
    j["parameters"] = params;
    Json names = Json::array();
    for (const OutputVariable& v : r.columns) names.push_back(v.name);
    j["variables"] = names;
    j["samples"] = r.times.size();
    Json series;
    series[r.header.time_name()] = r.times;
    for (std::size_t c = 0; c < r.columns.size(); ++c) series[r.columns[c].name] = r.values[c];
    j["series"] = series;
    j["print_point"] = r.print_points;
    runs.push_back(std::move(j));
  }
  doc["runs"] = std::move(runs);
  doc["errors"] = summary.errors;
  out << doc.dump(-1, ' ', false, Json::error_handler_t::replace) << '\n';
  out.flush();
}

}  // namespace intgrl::runtime
