#include "runtime/sweep/reducer.h"

#include <cctype>
#include <cmath>
#include <limits>

namespace intgrl::sweep {
namespace {

constexpr ReducerInfo kReducers[] = {
    {ReducerKind::Max, "max", 0, 1, "max(e)"},
    {ReducerKind::Min, "min", 0, 1, "min(e)"},
    {ReducerKind::Mean, "mean", 0, 1, "mean(e)"},
    {ReducerKind::Rms, "rms", 0, 1, "rms(e)"},
    {ReducerKind::Final, "final", 0, 1, "final(e)"},
    {ReducerKind::At, "at", 1, 2, "at(T, e)"},
    {ReducerKind::Integral, "integral", 0, 1, "integral(e)"},
    {ReducerKind::Argmax, "argmax", 0, 1, "argmax(e)"},
    {ReducerKind::Argmin, "argmin", 0, 1, "argmin(e)"},
    {ReducerKind::Cross, "cross", 0, 2, "cross(e, level)"},
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// max and min: a NaN sticks.
class Extreme : public Reducer {
 public:
  explicit Extreme(bool largest) : largest_(largest) {}
  void Add(double, double v) override {
    if (std::isnan(v) || std::isnan(best_)) {
      best_ = kNaN;
    } else if (!seen_ || (largest_ ? v > best_ : v < best_)) {
      best_ = v;
    }
    seen_ = true;
  }
  std::optional<double> Result() const override { return seen_ ? std::optional(best_) : std::nullopt; }

 private:
  bool largest_;
  bool seen_ = false;
  double best_ = 0.0;
};

// argmax and argmin: the first time of the extreme, NaNs skipped.
class ArgExtreme : public Reducer {
 public:
  explicit ArgExtreme(bool largest) : largest_(largest) {}
  void Add(double t, double v) override {
    if (std::isnan(v)) return;
    if (!seen_ || (largest_ ? v > best_ : v < best_)) {
      best_ = v;
      time_ = t;
      seen_ = true;
    }
  }
  std::optional<double> Result() const override { return seen_ ? std::optional(time_) : std::nullopt; }

 private:
  bool largest_;
  bool seen_ = false;
  double best_ = 0.0;
  double time_ = 0.0;
};

// mean and rms: sums in long double, then one division.
class Average : public Reducer {
 public:
  explicit Average(bool squares) : squares_(squares) {}
  void Add(double, double v) override {
    sum_ += squares_ ? static_cast<long double>(v) * v : v;
    ++count_;
  }
  std::optional<double> Result() const override {
    if (count_ == 0) return std::nullopt;
    auto m = static_cast<double>(sum_ / count_);
    return squares_ ? std::sqrt(m) : m;
  }

 private:
  bool squares_;
  long double sum_ = 0.0L;
  long long count_ = 0;
};

class Final : public Reducer {
 public:
  void Add(double, double v) override {
    last_ = v;
    seen_ = true;
  }
  std::optional<double> Result() const override { return seen_ ? std::optional(last_) : std::nullopt; }

 private:
  bool seen_ = false;
  double last_ = 0.0;
};

class Integral : public Reducer {
 public:
  void Add(double t, double v) override {
    if (seen_) sum_ += 0.5L * (static_cast<long double>(t) - t0_) * (static_cast<long double>(v) + v0_);
    t0_ = t;
    v0_ = v;
    seen_ = true;
  }
  std::optional<double> Result() const override {
    return seen_ ? std::optional(static_cast<double>(sum_)) : std::nullopt;
  }

 private:
  bool seen_ = false;
  double t0_ = 0.0, v0_ = 0.0;
  long double sum_ = 0.0L;
};

// at(T, e): the point at T, or the straight line between the points around it.
class At : public Reducer {
 public:
  explicit At(double target) : target_(target) {}
  void Add(double t, double v) override {
    if (done_) return;
    if (t == target_) {
      value_ = v;
      done_ = true;
    } else if (seen_ && t0_ < target_ && target_ < t) {
      value_ = v0_ + (v - v0_) * (target_ - t0_) / (t - t0_);
      done_ = true;
    }
    t0_ = t;
    v0_ = v;
    seen_ = true;
  }
  std::optional<double> Result() const override { return done_ ? std::optional(value_) : std::nullopt; }

 private:
  double target_;
  bool seen_ = false, done_ = false;
  double t0_ = 0.0, v0_ = 0.0, value_ = 0.0;
};

// cross(e, level): the first change of side of `level`.
class Cross : public Reducer {
 public:
  explicit Cross(double level) : level_(level) {}
  void Add(double t, double v) override {
    if (done_ || std::isnan(v)) return;
    double d = v - level_;
    if (seen_ && d0_ != 0.0 && (d == 0.0 || (d > 0.0) != (d0_ > 0.0))) {
      time_ = d == 0.0 ? t : t0_ + (t - t0_) * (d0_ / (d0_ - d));
      done_ = true;
      return;
    }
    // A run of points exactly at level keeps the side of the point before it.
    if (d != 0.0 || !seen_) {
      t0_ = t;
      d0_ = d;
    }
    seen_ = true;
  }
  std::optional<double> Result() const override { return done_ ? std::optional(time_) : std::nullopt; }

 private:
  double level_;
  bool seen_ = false, done_ = false;
  double t0_ = 0.0, d0_ = 0.0, time_ = 0.0;
};

}  // namespace

const ReducerInfo* FindReducer(const std::string& name) {
  std::string lower;
  for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const ReducerInfo& r : kReducers) {
    if (lower == r.name) return &r;
  }
  return nullptr;
}

std::vector<std::string> ReducerNames() {
  std::vector<std::string> names;
  for (const ReducerInfo& r : kReducers) names.push_back(r.name);
  return names;
}

std::unique_ptr<Reducer> MakeReducer(ReducerKind kind, double constant) {
  switch (kind) {
    case ReducerKind::Max: return std::make_unique<Extreme>(true);
    case ReducerKind::Min: return std::make_unique<Extreme>(false);
    case ReducerKind::Mean: return std::make_unique<Average>(false);
    case ReducerKind::Rms: return std::make_unique<Average>(true);
    case ReducerKind::Final: return std::make_unique<Final>();
    case ReducerKind::At: return std::make_unique<At>(constant);
    case ReducerKind::Integral: return std::make_unique<Integral>();
    case ReducerKind::Argmax: return std::make_unique<ArgExtreme>(true);
    case ReducerKind::Argmin: return std::make_unique<ArgExtreme>(false);
    case ReducerKind::Cross: return std::make_unique<Cross>(constant);
  }
  return nullptr;
}

}  // namespace intgrl::sweep
