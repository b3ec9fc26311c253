// _intgrl: the compiled part of the intgrl Python package. The package
// (intgrl/__init__.py) is what users import; this module is its engine
// binding: loading listings, running them without the GIL, results as
// numpy arrays over the engine's own columns.
#include <pybind11/pybind11.h>

#include "model_binding.h"
#include "sweep_binding.h"

PYBIND11_MODULE(_intgrl, m) {
  m.doc() = "The compiled engine binding of the intgrl package; use `import intgrl`.";
  intgrl::python::BindModel(m);
  intgrl::python::BindSweep(m);
}
