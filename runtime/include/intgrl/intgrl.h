// intgrl's public interface: load a listing once, run it many times, get
// its results in memory or through the writers. The command line uses
// nothing else. docs/api.md has an example; examples/embed/ is a separate
// project built against an installed intgrl.
#pragma once

#include "intgrl/diagnostic.h"
#include "intgrl/model.h"
#include "intgrl/observer.h"
#include "intgrl/results.h"
#include "intgrl/stats.h"
#include "intgrl/status.h"
#include "intgrl/sweep.h"
#include "intgrl/writers.h"
