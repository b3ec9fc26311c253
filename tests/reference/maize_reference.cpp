#include "maize_reference.h"

#include <algorithm>

namespace intgrl::reference {
namespace {

constexpr double kRue = 1.435, kRho = 0.07, kTranspc = 0.2, kP = 0.8;
constexpr double kRdepth = 6., kFieldCap = 0.21, kWiltingP = 0.13;
constexpr double kWtotI = 0.1, kWsoilI = 126.;
constexpr double kStTime = 1., kFinTim = 177., kDelt = 1.;

// The 2019 crop's tables (the listing's active FUNCTION cards).
const Table kLaiTb = {{1., 0.1},    {27., 1.198}, {55., 2.349}, {83., 1.993},
                      {120., 1.183}, {135., 0.},  {153., 0.}};
const Table kFabsTb = {{1., 0.001},  {27., 0.106},  {55., 0.349},
                       {83., 0.623}, {120., 0.490}, {153., 0.388}};
const Table kObsWtB = {{1., 0.}, {27., 368.}, {55., 906.}, {83., 2896.}, {120., 5378.}, {153., 5671.}};

struct States {
  double wtot = kWtotI, iabstot = 0., wsoil = kWsoilI, wrain = 0., wtransp = 0., wperc = 0.;
};

}  // namespace

std::vector<CropRow> RunMaize(const CaboWeather& weather) {
  std::vector<CropRow> rows;
  States s;
  for (double time = kStTime;; time += kDelt) {
    const CaboDay& day = weather.Day(static_cast<int>(time));
    const double rain = day.rain;
    const double avrad = day.irradiation * 1000. * 1E-6;  // RDD (J m-2 d-1) in MJ

    const double fabs = Afgen(kFabsTb, time);
    const double lai = Afgen(kLaiTb, time);
    const double iabs = (1. - kRho) * 0.5 * avrad * fabs;
    const double growthpot = kRue * iabs * 10.;

    const double soilvolroot = 10. * 10. * kRdepth;
    const double wsoilmin = soilvolroot * kWiltingP;
    const double wsoilmax = soilvolroot * kFieldCap;
    const double wcritical = wsoilmin + (1. - kP) * (wsoilmax - wsoilmin);
    const double ratio = Insw(s.wsoil - wcritical, (s.wsoil - wsoilmin) / (wcritical - wsoilmin), 1.);
    const double growth = ratio * growthpot;
    const double rtransppot = (growthpot / 10.) * kTranspc;
    const double rtranspact = ratio * rtransppot;

    const double wsoilexp = s.wsoil + (rain - rtranspact) * kDelt;
    const double rperc = std::max(0., wsoilexp - wsoilmax);
    const double rwsoil = rain - rtranspact - rperc;
    const double balance = (s.wsoil - kWsoilI) - (s.wrain - s.wtransp - s.wperc);

    rows.push_back({time,
                    {{"LAI", lai},          {"FABS", fabs},       {"AVRAD", avrad},
                     {"IABS", iabs},        {"WSOIL", s.wsoil},   {"RTRANSPACT", rtranspact},
                     {"RATIOACTPOT", ratio}, {"GROWTH", growth},  {"IABSTOT", s.iabstot},
                     {"WRAIN", s.wrain},    {"WTRANSP", s.wtransp}, {"WPERC", s.wperc},
                     {"WTOT", s.wtot},      {"OBSWT", Afgen(kObsWtB, time)}, {"BALANCE", balance}}});
    if (time >= kFinTim) break;

    s.wtot += kDelt * growth;
    s.iabstot += kDelt * iabs;
    s.wsoil += kDelt * rwsoil;
    s.wrain += kDelt * rain;
    s.wtransp += kDelt * rtranspact;
    s.wperc += kDelt * rperc;
  }
  return rows;
}

}  // namespace intgrl::reference
