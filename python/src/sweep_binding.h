// INTERIM, to be replaced by issue 15's sweep engine (runtime/sweep/) when
// it lands: the metric language, the generators and the RUN order must be
// that one C++ implementation's. Until then m.sweep runs grid and list
// points here, on Model::Run with a pool of threads, and the package
// reduces the recorded columns to metrics (intgrl/_sweep.py).
#pragma once

#include <pybind11/pybind11.h>

namespace intgrl::python {

void BindSweep(pybind11::module_& m);

}  // namespace intgrl::python
