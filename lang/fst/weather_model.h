// The WEATHER card's station-year, supplied to the model.
//
// The file is <WTRDIR><CNTR><ISTN>.<last three digits of IYEAR>, found
// without regard to case (FST ran on case-blind file systems). A relative
// WTRDIR is taken from the listing's folder; a WTRDIR that does not exist on
// this machine (the D:\... of a Windows PC) falls back, with a warning, to
// the listing's folder.
//
// Each daily variable the listing reads (RDD, TMMN, TMMX, VP, WN, RAIN)
// becomes a statement at the top of DYNAMIC, the value of the day TIME is
// in: NAME = AFGEN(ZZW.NAME, AINT(TIME)) over a table of the file's days.
// DOY is AINT(TIME) (TIME counts days of IYEAR); YEAR, LAT, LONG and ELEV
// are parameters. Before the run, every day from STTIME to the largest
// FINTIM must be in the file (E1102) and hold every variable the listing
// reads (-99 is E1101).
#pragma once

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "lang/fst/fst_setup.h"
#include "lang/source.h"

namespace intgrl::lang::fst {

void SupplyWeather(Listing& listing, const FstSetup& setup, SourceManager& sources, DiagnosticSink& diags);

}  // namespace intgrl::lang::fst
