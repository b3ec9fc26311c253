// How the runs of a listing ended (intgrl/status.h, the public header).
#pragma once

#include "intgrl/status.h"

namespace intgrl::runtime {

using intgrl::RunStatus;

}  // namespace intgrl::runtime
