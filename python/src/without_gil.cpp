#include "without_gil.h"

#include <chrono>
#include <exception>
#include <future>
#include <thread>

#include <pybind11/pybind11.h>

namespace py = pybind11;

namespace intgrl::python {
namespace {

bool InMainThread() {
  py::object threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

}  // namespace

void RunWithoutGil(const std::function<void(const volatile std::sig_atomic_t*)>& work) {
  volatile std::sig_atomic_t interrupted = 0;
  if (!InMainThread()) {
    py::gil_scoped_release release;
    work(&interrupted);
    return;
  }
  bool raised = false;
  std::exception_ptr failure;
  {
    py::gil_scoped_release release;
    std::future<void> done = std::async(std::launch::async, [&] { work(&interrupted); });
    while (done.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      if (raised) continue;
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        raised = true;
        interrupted = 1;
      }
    }
    try {
      done.get();
    } catch (...) {
      failure = std::current_exception();
    }
  }
  if (raised) throw py::error_already_set();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace intgrl::python
