// sucros1_reference.h: SUCROS1 (Goudriaan & van Laar 1994; the listing
// sucros1-springwheat/s97-1.fst of ../shared/fst-reference) written by hand in
// C++, from the listing's equations and its FORTRAN subroutines GLA, SUBEAI,
// TOTASS, ASTRO and ASSIM, with FST's EUDRIV driver (crop_reference.h). It does
// not use intgrl. Tests compare intgrl's run of the listing as written with it.

#ifndef INTGRL_TESTS_REFERENCE_SUCROS1_REFERENCE_H_
#define INTGRL_TESTS_REFERENCE_SUCROS1_REFERENCE_H_

#include <vector>

#include "cabo_weather.h"
#include "crop_reference.h"

namespace intgrl::reference {

// Every time point from STTIME = 80 (DELT = 1) to the first one that meets a
// FINISH condition (DVS > 2, ERRSH > 1e-6 or CHKDIF > 0.001) or FINTIM = 300;
// each row holds the listing's PRINT variables.
std::vector<CropRow> RunSucros1(const CaboWeather& weather);

}  // namespace intgrl::reference

#endif  // INTGRL_TESTS_REFERENCE_SUCROS1_REFERENCE_H_
