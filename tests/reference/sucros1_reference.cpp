#include "sucros1_reference.h"

#include <algorithm>
#include <cmath>

namespace intgrl::reference {
namespace {

// The listing's parameters (PARAMETER, PARAM and INCON cards).
constexpr double kDoyEm = 90.0, kAmx = 1.11E-3, kEff = 12.5E-6, kKdf = 0.60, kScp = 0.20;
constexpr double kQ10 = 2.0, kTref = 25.0;
constexpr double kMainLv = 0.03, kMainSt = 0.015, kMainRt = 0.015, kMainSo = 0.01;
constexpr double kAsrqRt = 1.444, kAsrqLv = 1.463, kAsrqSt = 1.513, kAsrqSo = 1.415;
constexpr double kFrtrl = 0.20, kConvl = 0.947, kRgrl = 0.009, kSla = 0.022, kEar = 0.63E-3;
constexpr double kLaiCr = 4.0, kFrdr = 1.0, kTbase = 0.0;
constexpr double kCfLv = 0.459, kCfSt = 0.494, kCfRt = 0.467, kCfSo = 0.471;
constexpr double kStTime = 80.0, kFinTim = 300.0, kDelt = 1.0;

const Table kDvrVt = {{-10., 0.}, {0., 0.}, {30., 0.027}};
const Table kDvrRt = {{-10., 0.}, {0., 0.}, {30., 0.031}};
const Table kAmDvsT = {{0.0, 1.0}, {1.0, 1.0}, {2.0, 0.5}, {2.5, 0.0}};
const Table kAmTmpT = {{-10., 0.}, {0., 0.}, {10., 1.}, {25., 1.}, {35., 0.}, {50., 0.}};
const Table kFshTb = {{0.00, 0.50}, {0.10, 0.50}, {0.20, 0.60}, {0.35, 0.78}, {0.40, 0.83},
                      {0.50, 0.87}, {0.60, 0.90}, {0.70, 0.93}, {0.80, 0.95}, {0.90, 0.97},
                      {1.00, 0.98}, {1.10, 0.99}, {1.20, 1.00}, {2.50, 1.00}};
const Table kFlvTb = {{0.00, 0.65}, {0.10, 0.65}, {0.25, 0.70}, {0.50, 0.50},
                      {0.70, 0.15}, {0.95, 0.00}, {2.50, 0.00}};
const Table kFstTb = {{0.00, 0.35}, {0.10, 0.35}, {0.25, 0.30}, {0.50, 0.50},
                      {0.70, 0.85}, {0.95, 1.00}, {1.05, 0.00}, {2.50, 0.00}};
const Table kFsoTb = {{0.00, 0.00}, {0.95, 0.00}, {1.05, 1.00}, {2.50, 1.00}};

struct Astro {
  double sc, ds0, sinld, cosld, dayl, dsinb, dsinbe;
};

// SUBROUTINE ASTRO (the latitude checks cannot fail at Wageningen).
Astro ComputeAstro(double doy, double lat) {
  const double pi = 3.141592654;
  const double rad = pi / 180.;
  const double dec = -std::asin(std::sin(23.45 * rad) * std::cos(2. * pi * (doy + 10.) / 365.));
  Astro a{};
  a.sinld = std::sin(rad * lat) * std::sin(dec);
  a.cosld = std::cos(rad * lat) * std::cos(dec);
  const double aob = a.sinld / a.cosld;
  a.dayl = 12.0 * (1. + 2. * std::asin(aob) / pi);
  a.dsinb = 3600. * (a.dayl * a.sinld + 24. * a.cosld * std::sqrt(1. - aob * aob) / pi);
  a.dsinbe = 3600. * (a.dayl * (a.sinld + 0.4 * (a.sinld * a.sinld + a.cosld * a.cosld * 0.5)) +
                      12.0 * a.cosld * (2.0 + 3.0 * 0.4 * a.sinld) * std::sqrt(1. - aob * aob) / pi);
  a.sc = 1370. * (1. + 0.033 * std::cos(2. * pi * doy / 365.));
  a.ds0 = a.sc * a.dsinb;
  return a;
}

// SUBROUTINE ASSIM: canopy assimilation by a five-point Gauss over depth.
double Assim(double amax, double lai, double sinb, double pardr, double pardf) {
  static constexpr double kX[5] = {0.0469101, 0.2307534, 0.5, 0.7692465, 0.9530899};
  static constexpr double kW[5] = {0.1184635, 0.2393144, 0.2844444, 0.2393144, 0.1184635};
  const double sqv = std::sqrt(1. - kScp);
  const double refh = (1. - sqv) / (1. + sqv);
  const double refs = refh * 2. / (1. + 2. * sinb);
  const double clustf = kKdf / (0.8 * sqv);
  const double kbl = (0.5 / sinb) * clustf;
  const double kdrt = kbl * sqv;
  double fgros = 0.;
  for (int i1 = 0; i1 < 5; ++i1) {
    const double laic = lai * kX[i1];
    const double visdf = (1. - refh) * pardf * kKdf * std::exp(-kKdf * laic);
    const double vist = (1. - refs) * pardr * kdrt * std::exp(-kdrt * laic);
    const double visd = (1. - kScp) * pardr * kbl * std::exp(-kbl * laic);
    const double visshd = visdf + vist - visd;
    const double fgrsh = amax > 0. ? amax * (1. - std::exp(-visshd * kEff / amax)) : 0.;
    const double vispp = (1. - kScp) * pardr / sinb;
    double fgrsun = 0.;
    for (int i2 = 0; i2 < 5; ++i2) {
      const double vissun = visshd + vispp * kX[i2];
      const double fgrs = amax > 0. ? amax * (1. - std::exp(-vissun * kEff / amax)) : 0.;
      fgrsun = fgrsun + fgrs * kW[i2];
    }
    const double fslla = clustf * std::exp(-kbl * laic);
    const double fgl = fslla * fgrsun + (1. - fslla) * fgrsh;
    fgros = fgros + fgl * kW[i1];
  }
  return fgros * lai;
}

struct TotAss {
  double dayl, dtga, ds0;
};

// SUBROUTINE TOTASS: daily gross assimilation by a three-point Gauss over the day.
TotAss ComputeTotAss(double doy, double lat, double dtr, double amax, double lai) {
  static constexpr double kX[3] = {0.112702, 0.500000, 0.887298};
  static constexpr double kW[3] = {0.277778, 0.444444, 0.277778};
  const double pi = 3.141592654;
  const Astro a = ComputeAstro(doy, lat);
  double dtgas = 0.;
  for (int i1 = 0; i1 < 3; ++i1) {
    const double hour = 12.0 + a.dayl * 0.5 * kX[i1];
    const double sinb = std::max(0., a.sinld + a.cosld * std::cos(2. * pi * (hour + 12.) / 24.));
    const double par = 0.5 * dtr * sinb * (1. + 0.4 * sinb) / a.dsinbe;
    const double atmtr = par / (0.5 * a.sc * sinb);
    double frdf;
    if (atmtr <= 0.22) {
      frdf = 1.;
    } else if (atmtr > 0.22 && atmtr <= 0.35) {
      frdf = 1. - 6.4 * ((atmtr - 0.22) * (atmtr - 0.22));
    } else {
      frdf = 1.47 - 1.66 * atmtr;
    }
    frdf = std::max(frdf, 0.15 + 0.85 * (1. - std::exp(-0.1 / sinb)));
    const double pardf = par * frdf;
    const double pardr = par - pardf;
    dtgas = dtgas + Assim(amax, lai, sinb, pardr, pardf) * kW[i1];
  }
  return {a.dayl, dtgas * a.dayl * 3600., a.ds0};
}

// SUBROUTINE GLA: the daily increase of leaf area index.
double Gla(double time, double dteff, double dvs, double lai, double glv) {
  double glai = kSla * glv;
  if (dvs < 0.3 && lai < 0.75) glai = (lai * (std::exp(kRgrl * dteff * kDelt) - 1.)) / kDelt;
  if (time <= kDoyEm) glai = 0.;
  return glai;
}

// SUBROUTINE SUBEAI: the growth rate of the ear area index.
double Subeai(double dvs, double tadrw, double rdrdv, double eai) {
  double reai = 0.;
  if (dvs >= 0.8 && eai == 0.) reai = (kEar * tadrw) / kDelt;
  if (dvs >= 1.3) reai = -rdrdv * eai;
  return reai;
}

struct States {
  double dvs = 0., lai = 0.012, eai = 0., wrt = 0.8, wlvg = 0.5, wlvd = 0., wst = 0.3, wso = 0.;
  double tnass = (0.5 * kCfLv + 0.3 * kCfSt + 0.8 * kCfRt) * 44. / 12.;  // TNASSI
};

}  // namespace

std::vector<CropRow> RunSucros1(const CaboWeather& weather) {
  std::vector<CropRow> rows;
  States s;
  for (double time = kStTime;; time += kDelt) {
    const CaboDay& day = weather.Day(static_cast<int>(time));
    const double doy = std::trunc(time);
    const double dtr = day.irradiation * 1000.;  // RDD, J m-2 d-1
    const double davtmp = 0.5 * (day.max_temperature + day.min_temperature);
    const double ddtmp = day.max_temperature - 0.25 * (day.max_temperature - day.min_temperature);
    const double dteff = std::max(0., davtmp - kTbase);

    const double emerg = Insw(time - kDoyEm, 0., 1.);
    const double dvr = Insw(s.dvs - 1., Afgen(kDvrVt, davtmp), Afgen(kDvrRt, davtmp)) * emerg;
    const double amax = kAmx * Afgen(kAmDvsT, s.dvs) * Afgen(kAmTmpT, ddtmp) * emerg;
    const double tai = 0.5 * s.eai + s.lai;
    const TotAss ta = ComputeTotAss(doy, weather.latitude, dtr, amax, tai);
    const double gphot = ta.dtga * 30. / 44.;

    const double wlv = s.wlvg + s.wlvd;
    const double maints = kMainLv * s.wlvg + kMainSt * s.wst + kMainRt * s.wrt + kMainSo * s.wso;
    const double mndvs = s.wlvg / Notnul(wlv);
    const double teff = std::pow(kQ10, (davtmp - kTref) / 10.);
    const double maint = maints * teff * mndvs * emerg;

    const double fsh = Afgen(kFshTb, s.dvs);
    const double frt = 1. - fsh;
    const double flv = Afgen(kFlvTb, s.dvs);
    const double fst = Afgen(kFstTb, s.dvs);
    const double fso = Afgen(kFsoTb, s.dvs);
    const double errsh = std::fabs(flv + fst + fso - 1.);

    const double asrq = fsh * (kAsrqLv * flv + kAsrqSt * fst + kAsrqSo * fso) + kAsrqRt * frt;
    const double transl = Insw(s.dvs - 1., 0., s.wst * dvr * kFrtrl);
    const double gtw = (gphot - maint + kConvl * transl * kCfSt * 30. / 12.) / asrq;
    const double grt = frt * gtw;
    const double glv = flv * fsh * gtw;
    const double gst = fst * fsh * gtw - transl;
    const double gso = fso * fsh * gtw;

    const double glai = Gla(time, dteff, s.dvs, s.lai, glv);
    const double tadrw = wlv + s.wst + s.wso;
    const double tdrw = tadrw + s.wrt;
    const double hi = s.wso / Notnul(tadrw);
    const double rdrdv = Insw(s.dvs - 1.0, 0., dvr / (std::max(0.1, 2. - s.dvs)) * kFrdr);
    const double reai = Subeai(s.dvs, tadrw, rdrdv, s.eai);
    const double rdrsh = Limit(0., 0.03, 0.03 * (s.lai - kLaiCr) / kLaiCr);
    const double rdr = std::max(rdrdv, rdrsh);
    const double dlai = s.lai * rdr;
    const double rlai = glai - dlai;
    const double dlv = s.wlvg * dlai / Notnul(s.lai);
    const double rwlvg = glv - dlv;

    const double chkin = wlv * kCfLv + s.wst * kCfSt + s.wrt * kCfRt + s.wso * kCfSo;
    const double chkfl = s.tnass * (12. / 44.);
    const double co2rt = 44. / 12. * (kAsrqRt * 12. / 30. - kCfRt);
    const double co2lv = 44. / 12. * (kAsrqLv * 12. / 30. - kCfLv);
    const double co2st = 44. / 12. * (kAsrqSt * 12. / 30. - kCfSt);
    const double co2so = 44. / 12. * (kAsrqSo * 12. / 30. - kCfSo);
    const double rtnass = ((gphot - maint) * 44. / 30.) -
                          (grt * co2rt + glv * co2lv + (gst + transl) * co2st + gso * co2so +
                           (1. - kConvl) * transl * kCfSt * 44. / 12.);
    const double chkdif = (chkin - chkfl) / Notnul(chkin);

    rows.push_back({time,
                    {{"DOY", doy},       {"DTR", dtr},     {"DVS", s.dvs},   {"TDRW", tdrw},
                     {"TADRW", tadrw},   {"WLVG", s.wlvg}, {"WLVD", s.wlvd}, {"WLV", wlv},
                     {"WST", s.wst},     {"WSO", s.wso},   {"WRT", s.wrt},   {"LAI", s.lai},
                     {"EAI", s.eai},     {"HI", hi},       {"GPHOT", gphot}, {"DAYL", ta.dayl},
                     {"DS0", ta.ds0},    {"TRANSL", transl}, {"CHKIN", chkin}, {"CHKFL", chkfl},
                     {"CHKDIF", chkdif}, {"ERRSH", errsh}, {"MAINT", maint}}});
    if (s.dvs > 2. || errsh > 1.E-6 || chkdif > 0.001 || time >= kFinTim) break;

    s.dvs += kDelt * dvr;
    s.lai += kDelt * rlai;
    s.eai += kDelt * reai;
    s.wrt += kDelt * grt;
    s.wlvg += kDelt * rwlvg;
    s.wlvd += kDelt * dlv;
    s.wst += kDelt * gst;
    s.wso += kDelt * gso;
    s.tnass += kDelt * rtnass;
  }
  return rows;
}

}  // namespace intgrl::reference
