// Model.sweep's engine: intgrl::Sweep (intgrl/sweep.h), the C++ sweep
// engine `intgrl sweep` runs on, bound as _intgrl.prepare_sweep and
// _intgrl.Sweep. The run list, the metrics, the threads and the RUN order
// are that engine's; this binding only hands the options in and the rows
// out, as numpy columns of a pandas DataFrame (intgrl/_sweep.py).
#pragma once

#include <pybind11/pybind11.h>

namespace intgrl::python {

void BindSweep(pybind11::module_& m);

}  // namespace intgrl::python
