// The METHODs intgrl can run, one row each: the one place that knows a
// method by its name. A fixed-step Runge-Kutta method is a row of the
// tableau table (tableau.cpp) and is listed here through it, with its name,
// order, stages, description and flags; the other methods are rows of
// method_table.cpp. runtime/solve/methods.cpp makes an integrator for a row.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "runtime/methods/tableau.h"

namespace intgrl::runtime {

enum class MethodKind { RungeKutta, Adams, Rks, Milne, Stiff, CvodeBdf, CvodeAdams, Rkdriv };

struct MethodInfo {
  std::string_view name;
  MethodKind kind;
  bool variable_step;
  std::string_view doc;
  const Tableau* tableau = nullptr;  // RungeKutta: its formula
  // Under --ibm-float the states stay double precision (RKSDP, "Runge-Kutta
  // double precision"); every other method rounds them to S/360 floats.
  bool double_precision = false;
};

// The method a METHOD card or --method names. CSMP III accepts
// abbreviations (METHOD TRAP runs TRAPZ): a name that is not a method's
// whole name but the beginning of exactly one, at least four letters long,
// names that one. nullptr if there is none.
const MethodInfo* FindMethod(std::string_view name);
std::span<const MethodInfo> AllMethods();

// The method of a run that no METHOD card or --method names: RKS, CSMP's
// default.
const MethodInfo& DefaultMethod();

// Why intgrl does not run `name`, a METHOD of CSMP's it knows but has no row
// for (CENTRL); empty for any other name.
std::string_view WhyNotRun(std::string_view name);

// Every METHOD name intgrl can run, for messages: "RKS, RECT, ...".
std::string KnownMethods();

}  // namespace intgrl::runtime
