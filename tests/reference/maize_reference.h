// maize_reference.h: the maize water-stress model of Bastiaans and Mugi (2023;
// waterstress-maize-tz/MaizePurestand_Water-Stress.fst of ../shared/fst-reference)
// written by hand in C++ from the listing's equations, with FST's EUDRIV driver
// (crop_reference.h). It does not use intgrl.

#ifndef INTGRL_TESTS_REFERENCE_MAIZE_REFERENCE_H_
#define INTGRL_TESTS_REFERENCE_MAIZE_REFERENCE_H_

#include <vector>

#include "cabo_weather.h"
#include "crop_reference.h"

namespace intgrl::reference {

// Every time point from STTIME = 1 to FINTIM = 177 (DELT = 1), each with the
// listing's PRINT variables. The 2019 tables end at day 153: after it AFGEN
// holds their last values (crop_reference.h).
std::vector<CropRow> RunMaize(const CaboWeather& weather);

}  // namespace intgrl::reference

#endif  // INTGRL_TESTS_REFERENCE_MAIZE_REFERENCE_H_
