// The functional blocks with memory, and the block registry.
//
// A memory block keeps its history in hidden slots of the model's slot
// array and changes it only at KEEP = 1 evaluations (an accepted time point:
// the evaluation that starts each integration step); inside a step it
// answers from the history, so a value decided at the start of a step holds
// for all of the step's stages (csmp-language.md 2.4 and 10.3). Where the
// notes leave a definition open, the reading chosen is said at the block.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "stdlib/functions.h"

namespace intgrl::stdlib {
namespace {

// Times are n*DELT; an event time computed another way may differ in the
// last bits. Two times this close count as equal.
bool Reached(double time, double event) {
  return time >= event - 1e-12 * std::max(1.0, std::fabs(event));
}

// CALL DEBUG(N,T): at each of the first N evaluations with TIME >= T (of
// any kind, KEEP 0 or 1: Stenstrom's dump prints KEEP 0), a copy of every
// slot. s[0] counts the dumps of the run; the hidden slots are reset when a
// run starts, so each run makes its own N [INF: the printouts show one run].
double Debug(const double* a, double* s, const BlockContext& c) {
  if (c.dumps == nullptr || c.slots == nullptr || s[0] >= a[0] || c.time < a[1]) return s[0];
  s[0] += 1.0;
  c.dumps->push_back(DebugSnapshot{static_cast<int>(s[0]),
                                   std::vector<double>(c.slots, c.slots + c.slot_count)});
  return s[0];
}

// WRITE and PRINT (FST's FORTRAN subprograms): statement a[0]'s a[1]
// values, copied for the print output as CALL DEBUG's dumps are; the run
// renders them with the statement's layout (runtime/run/fortran_write.h).
double FortranWrite(const double* a, double*, const BlockContext& c) {
  if (c.dumps == nullptr) return 0.0;
  const auto n = static_cast<std::size_t>(a[1]);
  c.dumps->push_back(DebugSnapshot{0, std::vector<double>(a + 2, a + 2 + n), static_cast<int>(a[0])});
  return 0.0;
}

// MODINT(IC,X1,X2,X3): `state` is the integrator's own state slot; the
// result is its derivative. The reset takes effect at a KEEP point.
double Modint(const double* a, double* state, const BlockContext& c) {
  if (c.keep && a[1] <= 0.0 && a[2] > 0.0) state[0] = a[0];
  return a[1] > 0.0 ? a[3] : 0.0;
}

// DERIV(IC,X): backward difference between the last two KEEP points (the
// manual's formula is not known; csmp-language.md 11.8). Slots: samples
// seen, last time, last X, output.
double Deriv(const double* a, double* s, const BlockContext& c) {
  if (s[0] == 0.0) s[3] = a[0];
  if (!c.keep) return s[3];
  if (s[0] > 0.0 && c.time > s[1]) s[3] = (a[1] - s[2]) / (c.time - s[1]);
  s[0] = s[0] + 1.0;
  s[1] = c.time;
  s[2] = a[1];
  return s[3];
}

double Zhold(const double* a, double* s, const BlockContext& c) {
  if (c.keep && a[0] > 0.0) s[0] = a[1];
  return s[0];
}

// HSTRSS(IC,P1,P2,X) as csmp-language.md 7.2 defines it: if X is rising and
// Y_prev <= X-P2, Y = X-P2; if X is falling and Y_prev >= X-P1, Y = X-P1;
// otherwise Y = Y_prev; Y(0) = IC. Rising and falling compare X with its
// value at the last KEEP point. (Clamping Y_prev into [X-P2, X-P1] agrees
// with this only while Y is inside that band: it moved an IC outside the
// band at once, even with X constant.) Slots: started, Y and X at the last
// KEEP point.
double Hstrss(const double* a, double* s, const BlockContext& c) {
  const double x = a[3];
  if (s[0] == 0.0) {
    s[0] = 1.0;
    s[1] = a[0];
    s[2] = x;
    return s[1];
  }
  double y = s[1];
  if (x > s[2] && y <= x - a[2]) {
    y = x - a[2];
  } else if (x < s[2] && y >= x - a[1]) {
    y = x - a[1];
  }
  if (c.keep) {
    s[1] = y;
    s[2] = x;
  }
  return y;
}

// RST(X1,X2,X3): decided at each KEEP point; a toggle happens at every KEEP
// point at which X3 > 0 (and X1, X2 are not).
double Rst(const double* a, double* s, const BlockContext& c) {
  if (!c.keep) return s[0];
  if (a[0] > 0.0) {
    s[0] = 0.0;
  } else if (a[1] > 0.0) {
    s[0] = 1.0;
  } else if (a[2] > 0.0) {
    s[0] = 1.0 - s[0];
  }
  return s[0];
}

// Impulse counts IMPULS can step past: below 2^53, so a count still steps by 1.
constexpr double kMaxImpulseCount = 1e15;

// IMPULS(P1,P2): 1 during the step that starts at the first KEEP point at or
// after P1 + k*P2. Slots: impulses given, output.
double Impuls(const double* a, double* s, const BlockContext& c) {
  if (!c.keep) return s[1];
  double next = a[0] + s[0] * a[1];
  bool once_only = a[1] <= 0.0;
  s[1] = 0.0;
  if ((!once_only || s[0] == 0.0) && Reached(c.time, next)) {
    s[1] = 1.0;
    s[0] = s[0] + 1.0;
    if (once_only) return s[1];
    // Skip impulse times that fell inside the step just taken: by arithmetic
    // to the last one, as a P2 far below DELT would take a loop pass each,
    // then a few passes for what Reached's tolerance counts as reached.
    const double passed = std::floor((c.time - a[0]) / a[1]);
    if (passed < kMaxImpulseCount) s[0] = std::max(s[0], passed);
    for (int k = 0; k < 4 && Reached(c.time, a[0] + s[0] * a[1]); ++k) s[0] = s[0] + 1.0;
  }
  return s[1];
}

// PULSE(P,X): on from the KEEP point at which X > 0 (the trigger time T),
// and on while TIME - T < P or X > 0. Decided at KEEP points, held between.
// The width is exactly P when a KEEP point falls at T + P. Slots: on,
// trigger time, output.
// The reading chosen (csmp-language.md 7.3, 11 item 7): Stenstrom's ex. 2
// run 3 prints CIN = 10 in the row at T + P = 6.0 and 0 from 6.25, and its
// C(6.25) = 6.0135 is close to the exact 6.0129 of a pulse that ends at 6.0.
// intgrl's row at a time is the KEEP evaluation at that time, and the pulse
// is already off there, so that row shows 0 where the printout shows 10;
// keeping it on at T + P instead would hold it on through the whole next
// step and put C(6.25) at 6.5006, which the printout rules out.
double Pulse(const double* a, double* s, const BlockContext& c) {
  if (!c.keep) return s[2];
  if (s[0] != 0.0 && Reached(c.time, s[1] + a[0]) && !(a[1] > 0.0)) s[0] = 0.0;
  if (s[0] == 0.0 && a[1] > 0.0) {
    s[0] = 1.0;
    s[1] = c.time;
  }
  s[2] = s[0];
  return s[2];
}

// IBM's Scientific Subroutine Package RANDU: IY = IX*65539 modulo 2**31,
// YFL = IY * 2**-31. The state is an integer below 2**31, exact in a double.
// SSP writes the factor as .4656613E-9, the single-precision spelling of
// 2**-31; in double that constant is 2.7e-8 too large and would give values
// >= 1 for IY near 2**31, so the exact 2**-31 is used: the result is in [0,1).
double Randu(double& ix) {
  auto x = static_cast<std::uint64_t>(ix);
  x = (x * 65539ULL) & 0x7fffffffULL;
  ix = static_cast<double>(x);
  return std::ldexp(static_cast<double>(x), -31);
}

// The seed: an odd positive integer below 2**31, as RANDU requires.
double Seed(double p) {
  auto x = static_cast<std::uint64_t>(std::fabs(std::trunc(p))) & 0x7fffffffULL;
  return static_cast<double>(x | 1ULL);
}

// GAUSS(P1,P2,P3): SSP GAUSS, the sum of 12 RANDU numbers less 6, scaled; a
// new value at every KEEP point. Slots: started, RANDU state, output.
double Gauss(const double* a, double* s, const BlockContext& c) {
  if (s[0] == 0.0) {
    s[0] = 1.0;
    s[1] = Seed(a[0]);
  } else if (!c.keep) {
    return s[2];
  }
  double sum = 0.0;
  for (int i = 0; i < 12; ++i) sum += Randu(s[1]);
  s[2] = (sum - 6.0) * a[2] + a[1];
  return s[2];
}

// RNDGEN(P): SSP RANDU; a new value at every KEEP point. Slots: started,
// RANDU state, output.
double Rndgen(const double* a, double* s, const BlockContext& c) {
  if (s[0] == 0.0) {
    s[0] = 1.0;
    s[1] = Seed(a[0]);
  } else if (!c.keep) {
    return s[2];
  }
  s[2] = Randu(s[1]);
  return s[2];
}

// Sampling intervals in TIME beyond which DELAY is taken to have no dead
// time: 1e15 is below 2^53, so the sample count still steps by 1.
constexpr double kMaxDelaySamples = 1e15;

// DELAY(N,P,X): X is sampled at the times k*P/N into a ring of N+2 samples,
// and the output interpolates linearly at TIME-P; before TIME reaches P it is
// 0 (the manual's reading per csmp-language.md 7.1). Samples are taken at
// KEEP points; one that fell due between two KEEP points gets X interpolated
// to its time from the two KEEP points' values (not the later X, which made Y
// lag X(TIME-P) by up to DELT when P/N is not a multiple of DELT). Slots:
// samples taken, TIME and X at the last KEEP point, ring.
double Delay(const double* a, double* s, const BlockContext& c) {
  int n = static_cast<int>(a[0]);
  double p = a[1];
  int ring = n + 2;
  double interval = p / n;
  double* samples = s + 3;
  // A dead time of zero is none: Y = X. So is a negative, NaN or vanishingly
  // short one (TIME beyond kMaxDelaySamples intervals, where the sample
  // count no longer counts in a double): the sampling loop below would
  // never end for any of them.
  if (!(interval > 0.0) || !(c.time / interval < kMaxDelaySamples)) return a[2];
  if (c.keep) {
    // Only the last `ring` samples due can still be read: skip the others
    // (each would be overwritten unread), so that a P/N far below DELT costs
    // at most `ring` samples per KEEP point.
    const double last_due = std::floor(c.time / interval);
    if (last_due - s[0] > ring) s[0] = last_due - ring;
    while (Reached(c.time, s[0] * interval)) {
      double due = s[0] * interval;
      double value = a[2];
      if (s[0] > 0.0 && due < c.time && c.time > s[1]) {
        double f = std::clamp((due - s[1]) / (c.time - s[1]), 0.0, 1.0);
        value = s[2] + f * (a[2] - s[2]);
      }
      samples[static_cast<int>(std::fmod(s[0], ring))] = value;
      s[0] = s[0] + 1.0;
    }
    s[1] = c.time;
    s[2] = a[2];
  }
  double delayed = c.time - p;
  if (!Reached(delayed, 0.0)) return 0.0;
  double u = std::max(0.0, delayed / interval);
  double k0 = std::floor(u);
  if (k0 + 1.0 >= s[0]) return samples[static_cast<int>(std::fmod(std::max(0.0, s[0] - 1.0), ring))];
  double f = u - k0;
  double y0 = samples[static_cast<int>(std::fmod(k0, ring))];
  double y1 = samples[static_cast<int>(std::fmod(k0 + 1.0, ring))];
  return y0 + f * (y1 - y0);
}

// Out-of-range input to a function generator: the end value is used and a
// warning is given once per side (CSMP messages 116/117). Slots: table
// index, warnings given (1 below, 2 above, 3 both).
bool InRange(const char* block, const Table& t, double x, double* s, const BlockContext& c,
             double& end_value) {
  int warned = static_cast<int>(s[1]);
  if (x < t.x.front() || x > t.x.back()) {
    bool below = x < t.x.front();
    end_value = below ? t.y.front() : t.y.back();
    int bit = below ? 1 : 2;
    if ((warned & bit) == 0 && c.events != nullptr) {
      s[1] = warned | bit;
      c.events->push_back(BlockEvent{block,
                                     fmt::format("input to {} {} its table's range: X = {} "
                                                 "at TIME = {}; the {} value {} is used",
                                                 block, below ? "is below" : "is above", x, c.time,
                                                 below ? "first" : "last", end_value),
                                     0, !below});
    }
    return false;
  }
  return true;
}

// The interval index i with x[i-1] < x <= x[i] (i >= 1).
std::size_t Interval(const Table& t, double x) {
  auto it = std::lower_bound(t.x.begin(), t.x.end(), x);
  auto i = static_cast<std::size_t>(it - t.x.begin());
  return std::clamp<std::size_t>(i, 1, t.x.size() - 1);
}

double Afgen(const double* a, double* s, const BlockContext& c) {
  const Table& t = (*c.tables)[static_cast<std::size_t>(s[0])];
  double end_value = 0.0;
  if (!InRange("AFGEN", t, a[1], s, c, end_value)) return end_value;
  std::size_t i = Interval(t, a[1]);
  double f = (a[1] - t.x[i - 1]) / (t.x[i] - t.x[i - 1]);
  return t.y[i - 1] + f * (t.y[i] - t.y[i - 1]);
}

// CSPLIN (FST): the natural cubic spline through the table's points, its
// second derivatives computed once with the table (stdlib/spline.h). Out of
// the table's range the end value, with AFGEN's warning.
double Csplin(const double* a, double* s, const BlockContext& c) {
  const Table& t = (*c.tables)[static_cast<std::size_t>(s[0])];
  double end_value = 0.0;
  if (!InRange("CSPLIN", t, a[1], s, c, end_value)) return end_value;
  return SplineAt(t.x, t.y, t.curvature, Interval(t, a[1]), a[1]);
}

// NLFGEN: for x in (x[i-1], x[i]] the points x[i-2], x[i-1], x[i]; in the
// first interval the first three points (csmp-language.md 7.2, found by
// experiment against Stenstrom's example 8).
double Nlfgen(const double* a, double* s, const BlockContext& c) {
  const Table& t = (*c.tables)[static_cast<std::size_t>(s[0])];
  double x = a[1];
  double end_value = 0.0;
  if (!InRange("NLFGEN", t, x, s, c, end_value)) return end_value;
  if (t.x.size() < 3) return Afgen(a, s, c);
  std::size_t i = Interval(t, x);
  std::size_t k = i < 2 ? 0 : i - 2;
  double x0 = t.x[k], x1 = t.x[k + 1], x2 = t.x[k + 2];
  double l0 = (x - x1) * (x - x2) / ((x0 - x1) * (x0 - x2));
  double l1 = (x - x0) * (x - x2) / ((x1 - x0) * (x1 - x2));
  double l2 = (x - x0) * (x - x1) / ((x2 - x0) * (x2 - x1));
  return t.y[k] * l0 + t.y[k + 1] * l1 + t.y[k + 2] * l2;
}

constexpr Block kBlocks[] = {
#define BLOCK(name, lo, hi, outputs, kind, slots, impl, output, event, signature, doc) \
  {#name, lo, hi, BlockKind::kind, slots, impl, signature, doc, BlockOutput::output, BlockTimeEvent::event, \
   outputs},
#include "stdlib/blocks.def"
#undef BLOCK
};

}  // namespace

int DelayStateSlots(int points) { return 3 + points + 2; }

const Block* FindBlock(std::string_view name) {
  for (const Block& b : kBlocks) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

std::span<const Block> AllBlocks() { return kBlocks; }

}  // namespace intgrl::stdlib
