// The observer interface of the run loop (intgrl/observer.h, the public
// header), by the names the runtime uses for it.
#pragma once

#include "intgrl/observer.h"

namespace intgrl::runtime {

using intgrl::Observer;
using intgrl::ObserverList;
using intgrl::OutputVariable;
using RunHeader = intgrl::RunInfo;

}  // namespace intgrl::runtime
