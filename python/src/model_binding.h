// The compiled model as the extension exposes it (_intgrl.Model); the
// package's intgrl.Model (intgrl/_model.py) wraps it with the checks and
// conveniences users see.
#pragma once

#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "intgrl/model.h"

namespace intgrl::python {

struct LoadArgs {
  std::string dialect = "auto";  // auto, csmp3, dslvs, fst
  bool ibm_float = false;
  bool float32 = false;
  bool cols72 = false;
  std::string nstar = "increment";  // increment, repeat
};

LoadOptions MakeLoadOptions(const LoadArgs& args);

// A loaded model, shared (immutable, so several Python threads may run it).
class ModelHandle {
 public:
  explicit ModelHandle(std::shared_ptr<const Model> model) : model_(std::move(model)) {}
  const Model& model() const { return *model_; }
  std::shared_ptr<const Model> shared() const { return model_; }

 private:
  std::shared_ptr<const Model> model_;
};

// (ModelHandle or None, diagnostics, unreadable): the load never raises
// for the listing's errors; the package turns them into IntgrlError.
pybind11::tuple LoadFileBinding(const std::string& path, const LoadArgs& args);
pybind11::tuple LoadStringBinding(const std::string& name, const std::string& text, const LoadArgs& args);

// Runs every run of the listing without the GIL; a dict with "status",
// "diagnostics", "stats" and "runs" (each run a dict: run_number, title,
// method, family_name, family_value, time, print_points, names, columns).
// `vars`: variables to record besides the output variables.
pybind11::dict RunBinding(const ModelHandle& m, const pybind11::dict& set, const std::string& method,
                          const pybind11::list& vars, const std::string& tier, long long max_steps,
                          double timeout);

void BindModel(pybind11::module_& m);

}  // namespace intgrl::python
