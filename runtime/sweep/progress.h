// A sweep's progress on stderr: on a terminal a bar redrawn in place with
// the runs done, the rate and the time left; otherwise (a log file, a batch
// job) a plain line every few seconds; nothing under --quiet.
#pragma once

#include <chrono>
#include <ostream>

namespace intgrl::sweep {

class Progress {
 public:
  enum class Style { Bar, Lines, Quiet };

  Progress(std::ostream& out, Style style, long long total);
  // Called often; draws only when it is time to.
  void Update(long long done, long long failed);
  // The last line, with the totals.
  void Finish(long long done, long long failed);

  // Bar when `fd` is a terminal, else Lines; Quiet if `quiet`.
  static Style StyleFor(int fd, bool quiet);

 private:
  std::string Line(long long done, long long failed) const;

  std::ostream& out_;
  Style style_;
  long long total_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  bool drawn_ = false;
};

}  // namespace intgrl::sweep
