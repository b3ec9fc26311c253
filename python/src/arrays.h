// numpy arrays over the engine's result columns, without copying them.
#pragma once

#include <vector>

#include <pybind11/numpy.h>

namespace intgrl::python {

// A float64 array that takes over `column`'s storage: the vector moves into
// a heap object the array's base capsule owns and frees, so no value is
// copied and the column's one allocation becomes the array's.
pybind11::array_t<double> AdoptColumn(std::vector<double>&& column);

// A bool array of `flags` (std::vector<bool> is packed bits, so this one
// is a copy).
pybind11::array_t<bool> BoolArray(const std::vector<bool>& flags);

}  // namespace intgrl::python
