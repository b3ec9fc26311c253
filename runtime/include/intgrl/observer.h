// Observers: what a run hands its output to.
//
// The run loop calls an Observer at every output point (the union of the
// PRINT, SAVE and OUTPUT grids); observers turn those samples into the PRINT
// table, CSV rows, in-memory results or plots. They are the odeint
// "observer" of this design: the integrator knows nothing about output.
// A sample is the model's whole slot array; Model::slot() (model.h) says
// where a variable is, and RunInfo lists the run's output variables with
// their slots.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace intgrl {

struct OutputVariable {
  std::string name;
  std::uint32_t slot = 0;
};

// The timer values of a run after CSMP's defaults and adjustments.
struct TimerNumbers {
  double fintim = 0.0;
  double delt = 0.0;
  double delmin = 0.0;
  double delmax = 0.0;
  double prdel = 0.0;
  double outdel = 0.0;
};

struct RunTimer {
  TimerNumbers values;
  double start_time = 0.0;     // TLAST: 0, or where a continued run stopped
  long long steps = 0;         // (FINTIM - TLAST) / DELT
  long long print_every = 0;   // PRDEL / DELT
  long long save_every = 0;    // OUTDEL / DELT
};

// What the listing calls TIME, DELT, DELMIN, DELMAX, FINTIM, PRDEL, OUTDEL
// and KEEP, in that order (RENAME changes them).
using SystemNames = std::array<std::string, 8>;

struct RunInfo {
  int run_number = 1;     // 1-based, counting every run made (family members, reruns)
  int run_count = 1;      // the runs planned; 0 when CALL RERUN may make more
  // A member of a family of runs: the variable and its value in this run.
  std::string family_name;
  double family_value = 0.0;
  bool continued = false;  // a CONTINUE run: it starts at start_time, not 0
  bool rerun = false;      // made by CALL RERUN in TERMINAL
  double start_time = 0.0;
  std::string title;
  std::string method;
  SystemNames system_names;
  const std::string& time_name() const { return system_names[0]; }
  RunTimer timer;
  std::vector<OutputVariable> print;  // PRINT card names, in card order
  std::vector<OutputVariable> all;    // PRINT, SAVE and OUTPUT names, first occurrence order
  // Which of the model's run specifications this run was made from (one
  // per planned run: Model::run_specs); the writers keep what they need of
  // each, made when the listing was loaded.
  std::size_t spec_index = 0;
  // The model's slots, valid during BeginRun (the run's data applied) and
  // EndRun (the values it ended with, also when it failed).
  const double* slots = nullptr;
  // Set for EndRun: the integration steps this run took, and whether a
  // fault or a limit stopped it part-way.
  long long steps_taken = 0;
  bool failed = false;
  // The family variable was given by --set: one run with that value.
  bool family_set = false;
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void BeginRun(const RunInfo&) {}
  // `slots` holds the values of the evaluation at (time, y(time)).
  virtual void Sample(const RunInfo& run, double time, const double* slots, bool print_point,
                      bool save_point) = 0;
  virtual void EndRun(const RunInfo&) {}
  // Text for the print output between the rows: a CALL DEBUG dump. Only the
  // PRINT table writes it.
  virtual void Text(const RunInfo&, const std::string&) {}
};

// Hands every call to several observers, in the order they were added.
class ObserverList : public Observer {
 public:
  void Add(Observer* o) { observers_.push_back(o); }
  void BeginRun(const RunInfo& run) override;
  void Sample(const RunInfo& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunInfo& run) override;
  void Text(const RunInfo& run, const std::string& text) override;

 private:
  std::vector<Observer*> observers_;
};

}  // namespace intgrl
