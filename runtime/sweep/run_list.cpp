#include "runtime/sweep/run_list.h"

#include <random>

#include "runtime/sweep/counter_random.h"

namespace intgrl::sweep {
namespace {

// A permutation of 0..n-1 drawn from `key` alone: Fisher-Yates with a
// std::mt19937_64 (whose output sequence the standard fixes) and an index
// taken by multiply-shift, not std::uniform_int_distribution, whose
// algorithm differs between standard libraries.
std::vector<std::uint32_t> Permutation(long long n, std::uint64_t key) {
  std::vector<std::uint32_t> p(static_cast<std::size_t>(n));
  for (long long i = 0; i < n; ++i) p[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(i);
  std::mt19937_64 engine(key);
  for (long long i = n - 1; i > 0; --i) {
    auto j = static_cast<long long>((static_cast<unsigned __int128>(engine()) * static_cast<unsigned __int128>(i + 1)) >> 64);
    std::swap(p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(j)]);
  }
  return p;
}

}  // namespace

bool CheckAxes(const std::vector<SweepAxis>& axes, std::string& error) {
  for (std::size_t a = 0; a < axes.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (axes[b].name == axes[a].name) {
        error = axes[a].name + " is swept twice (" + axes[b].option + ", " + axes[a].option + ")";
        return false;
      }
    }
    if (!axes[a].together) continue;
    const SweepAxis* before = a > 0 ? &axes[a - 1] : nullptr;
    if (axes[a].kind != SweepAxis::Kind::List || before == nullptr || before->kind != SweepAxis::Kind::List) {
      error = axes[a].option + ": only a list of values can be taken together with the list before it";
      return false;
    }
    if (before->values.size() != axes[a].values.size()) {
      error = before->name + " and " + axes[a].name + " are taken together, value by value, but have " +
              std::to_string(before->values.size()) + " and " + std::to_string(axes[a].values.size()) +
              " values (" + before->option + ", " + axes[a].option + ")";
      return false;
    }
  }
  return true;
}

RunList::RunList(std::vector<SweepAxis> axes, RandomOptions random)
    : axes_(std::move(axes)), random_(random), random_ordinal_(axes_.size(), 0) {
  std::size_t random_count = 0;
  int random_factor = -1;
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    if (axes_[a].together) {  // a List paired with the List before it (CheckAxes)
      factors_.back().axes.push_back(a);
      continue;
    }
    if (axes_[a].kind != SweepAxis::Kind::Random) {
      factors_.push_back(Factor{static_cast<long long>(axes_[a].values.size()), {a}});
      continue;
    }
    random_ordinal_[a] = random_count++;
    if (random_factor < 0) {
      random_factor = static_cast<int>(factors_.size());
      factors_.push_back(Factor{random_.samples, {}});
    }
    factors_[static_cast<std::size_t>(random_factor)].axes.push_back(a);
  }
  for (const Factor& f : factors_) size_ *= f.size;
  if (random_.latin_hypercube) {
    for (std::size_t d = 0; d < random_count; ++d) {
      strata_.push_back(Permutation(random_.samples, HashPair(random_.seed, 0x4c48530000000000ULL + d)));
    }
  }
}

double RunList::RandomValue(std::size_t axis, long long sample) const {
  std::size_t d = random_ordinal_[axis];
  double u = SampleUniform(random_.seed, static_cast<std::uint64_t>(sample), d);
  if (random_.latin_hypercube) {
    u = (strata_[d][static_cast<std::size_t>(sample)] + u) / static_cast<double>(random_.samples);
  }
  return axes_[axis].distribution.Quantile(u);
}

std::vector<double> RunList::Point(long long index) const {
  std::vector<double> values(axes_.size(), 0.0);
  for (std::size_t f = factors_.size(); f-- > 0;) {
    const Factor& factor = factors_[f];
    long long digit = index % factor.size;
    index /= factor.size;
    for (std::size_t a : factor.axes) {
      values[a] = axes_[a].kind == SweepAxis::Kind::Random ? RandomValue(a, digit)
                                                           : axes_[a].values[static_cast<std::size_t>(digit)];
    }
  }
  return values;
}

}  // namespace intgrl::sweep
