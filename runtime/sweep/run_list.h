// The run list of a sweep: every combination of the swept values, numbered.
//
// --grid and --list axes combine as a product in the order given, the first
// the outermost loop. All --random axes together are one more factor of
// --samples points, standing where the first --random option stands. Point
// i (0-based; RUN is i+1 for a listing that makes one run) is computed from
// i alone: no point depends on another having been made, so any subset (a
// shard, a resume) gets the values the whole list would.
//
// A random value is Quantile(u) with u from (seed, sample, axis)
// (counter_random.h); under --lhs, u is taken from stratum perm(sample) of
// N equal strata of (0, 1), perm being a permutation per axis drawn from the
// seed alone. With grids as well, every grid point sees the same samples
// (sample is the point's random digit, not its RUN): common random numbers,
// so that differences between grid points are not sampling noise.
//
// A List axis marked `together` joins the factor of the List axis before
// it: the two take their values side by side (the library's paired lists).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/sweep/sweep_axis.h"

namespace intgrl::sweep {

struct RandomOptions {
  long long samples = 0;    // --samples
  std::uint64_t seed = 1;   // --seed
  bool latin_hypercube = false;  // --lhs
};

// The axes' own consistency, before any run list is made: no name swept
// twice, and a `together` List after a List of as many values. False, with
// `error` set, at the first problem.
bool CheckAxes(const std::vector<SweepAxis>& axes, std::string& error);

class RunList {
 public:
  // `axes` in the order the options were given (CheckAxes passed); `random`
  // is used when one of them is Random (the caller checks that samples > 0
  // then).
  RunList(std::vector<SweepAxis> axes, RandomOptions random);

  long long size() const { return size_; }
  const std::vector<SweepAxis>& axes() const { return axes_; }
  // The value of every axis, in axis order, at point `index` (0-based).
  std::vector<double> Point(long long index) const;

 private:
  struct Factor {
    long long size = 0;
    std::vector<std::size_t> axes;  // the axes this factor sets
  };
  double RandomValue(std::size_t axis, long long sample) const;

  std::vector<SweepAxis> axes_;
  RandomOptions random_;
  std::vector<Factor> factors_;             // outermost first
  std::vector<std::size_t> random_ordinal_; // per axis: its place among the random axes
  std::vector<std::vector<std::uint32_t>> strata_;  // --lhs: per random axis, sample -> stratum
  long long size_ = 1;
};

}  // namespace intgrl::sweep
