// Running engine work with the GIL released, and stopping it on Ctrl-C.
//
// Python runs its SIGINT handler (KeyboardInterrupt) only in the main
// thread, and only when that thread executes Python code. So when called
// from the main thread, the work runs on a thread of its own while the
// main thread waits with the GIL released and looks at Python's signals
// every 20 ms (PyErr_CheckSignals, with the GIL held for that moment); a
// KeyboardInterrupt sets the work's `interrupted` flag, which the run loop
// polls once per step (RunLimits::interrupted), and is raised once the
// work has stopped. From any other thread the work runs in place, with
// the GIL released: signals are not delivered there.
#pragma once

#include <csignal>
#include <functional>

namespace intgrl::python {

// Calls work(flag) without the GIL (the caller holds it); raises
// pybind11::error_already_set (KeyboardInterrupt) if a signal handler
// raised while it ran. `flag` lives as long as the call.
void RunWithoutGil(const std::function<void(const volatile std::sig_atomic_t* interrupted)>& work);

}  // namespace intgrl::python
