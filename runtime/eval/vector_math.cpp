// SLEEF for the lanes (vector_math.h).
#include "runtime/eval/vector_math.h"

#include <iterator>
#include <string_view>

namespace intgrl::runtime {

// SLEEF's functions are declared here by name only: sleef.h declares the
// vector ones only where the compiler targets AVX, and this file must not
// (it runs on any x86-64). Their addresses go to the JIT, which calls them
// with the vector ABI of their real types; C++ never calls them.
extern "C" {
#define INTGRL_SLEEF(name)          \
  void Sleef_##name##d1_u10purecfma(); \
  void Sleef_##name##d2_u10avx2128();  \
  void Sleef_##name##d4_u10avx2();     \
  void Sleef_##name##d8_u10avx512f();
#include "runtime/eval/vector_math.def"
#undef INTGRL_SLEEF
}

namespace {

struct Variant {
  std::string_view name;  // SLEEF's: sin, atan2, ...
  const void* by_width[4];  // W = 1, 2, 4, 8
};

// Not constexpr: a function's address is not a constant expression for C++.
const Variant kVariants[] = {
#define INTGRL_SLEEF(name)                                                                    \
  {#name,                                                                                     \
   {reinterpret_cast<const void*>(&Sleef_##name##d1_u10purecfma),                             \
    reinterpret_cast<const void*>(&Sleef_##name##d2_u10avx2128),                              \
    reinterpret_cast<const void*>(&Sleef_##name##d4_u10avx2),                                 \
    reinterpret_cast<const void*>(&Sleef_##name##d8_u10avx512f)}},
#include "runtime/eval/vector_math.def"
#undef INTGRL_SLEEF
};

constexpr const char* kSuffix[] = {"d1_u10purecfma", "d2_u10avx2128", "d4_u10avx2", "d8_u10avx512f"};
constexpr int kWidths[] = {1, 2, 4, 8};

// The intrinsics with a SLEEF function, and its name and argument count.
struct Mapping {
  std::string_view intrinsic;
  std::string_view sleef;
  int arguments;
  bool trigonometric;  // SIN, COS: the argument reduction's classes (vector_math.h)
};
constexpr Mapping kMappings[] = {
    {"SIN", "sin", 1, true},      {"COS", "cos", 1, true},    {"EXP", "exp", 1, false},
    {"ALOG", "log", 1, false},    {"ALOG10", "log10", 1, false}, {"ATAN", "atan", 1, false},
    {"TANH", "tanh", 1, false},   {"ATAN2", "atan2", 2, false},
    {"LOG", "log", 1, false},     {"LOG10", "log10", 1, false},  // ALOG's and ALOG10's other names
};

// SLEEF 3.5's TRIGRANGEMAX2 and TRIGRANGEMAX for doubles (sleefsimddp.c).
constexpr double kTrigonometricClasses[] = {15.0, 1e14};

VectorFunction Named(std::string_view sleef, int arguments, int width, bool trigonometric = false) {
  for (int k = 0; k < 4; ++k) {
    if (kWidths[k] != width) continue;
    VectorFunction f{"Sleef_" + std::string(sleef) + kSuffix[k], arguments, {}};
    if (trigonometric) f.classes.assign(std::begin(kTrigonometricClasses), std::end(kTrigonometricClasses));
    return f;
  }
  return {};
}

std::vector<int> DetectWidths() {
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) return {};
  if (__builtin_cpu_supports("avx512f")) return {1, 2, 4, 8};
  return {1, 2, 4};
#else
  return {};
#endif
}

}  // namespace

const std::vector<int>& VectorMathWidths() {
  static const std::vector<int> widths = DetectWidths();
  return widths;
}

VectorCalls PlanVectorCalls(int lanes, const std::vector<int>& widths) {
  if (widths.empty() || lanes <= 0) return {};
  for (int w : widths) {
    if (w >= lanes) return {w, 1};
  }
  const int w = widths.back();
  return {w, (lanes + w - 1) / w};
}

VectorFunction VectorMathFunction(std::string_view intrinsic, int width) {
  for (const Mapping& m : kMappings) {
    if (m.intrinsic == intrinsic) return Named(m.sleef, m.arguments, width, m.trigonometric);
  }
  return {};
}

VectorFunction VectorPowFunction(int width) { return Named("pow", 2, width); }

std::vector<std::pair<std::string, const void*>> VectorMathSymbols() {
  std::vector<std::pair<std::string, const void*>> symbols;
  for (const Variant& v : kVariants) {
    for (int k = 0; k < 4; ++k) symbols.emplace_back("Sleef_" + std::string(v.name) + kSuffix[k], v.by_width[k]);
  }
  return symbols;
}

}  // namespace intgrl::runtime
