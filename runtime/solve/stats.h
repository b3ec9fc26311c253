// The counters a run keeps for --stats (intgrl/stats.h, the public header).
#pragma once

#include "intgrl/stats.h"

namespace intgrl::runtime {

using intgrl::IntegratorStats;

}  // namespace intgrl::runtime
