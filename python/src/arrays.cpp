#include "arrays.h"

namespace py = pybind11;

namespace intgrl::python {

py::array_t<double> AdoptColumn(std::vector<double>&& column) {
  auto* owned = new std::vector<double>(std::move(column));
  py::capsule base(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size())}, {sizeof(double)}, owned->data(),
                             base);
}

py::array_t<bool> BoolArray(const std::vector<bool>& flags) {
  py::array_t<bool> out(static_cast<py::ssize_t>(flags.size()));
  bool* data = out.mutable_data();
  for (std::size_t k = 0; k < flags.size(); ++k) data[k] = flags[k];
  return out;
}

}  // namespace intgrl::python
