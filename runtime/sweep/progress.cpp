#include "runtime/sweep/progress.h"

#include <unistd.h>

#include <fmt/format.h>

namespace intgrl::sweep {
namespace {

using Clock = std::chrono::steady_clock;

// A terminal is redrawn five times a second; a log gets a line every 5 s.
constexpr auto kBarInterval = std::chrono::milliseconds(200);
constexpr auto kLineInterval = std::chrono::seconds(5);
constexpr int kBarWidth = 30;

std::string Duration(double seconds) {
  if (seconds < 0 || seconds > 1e8) return "?";
  auto s = static_cast<long long>(seconds + 0.5);
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
}

}  // namespace

Progress::Progress(std::ostream& out, Style style, long long total)
    : out_(out), style_(style), total_(total), start_(Clock::now()), last_draw_(start_) {}

Progress::Style Progress::StyleFor(int fd, bool quiet) {
  if (quiet) return Style::Quiet;
  return isatty(fd) ? Style::Bar : Style::Lines;
}

std::string Progress::Line(long long done, long long failed) const {
  double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  double rate = elapsed > 0 ? done / elapsed : 0.0;
  std::string eta = rate > 0 ? Duration((total_ - done) / rate) : "?";
  std::string failures = failed > 0 ? fmt::format(", {} failed", failed) : "";
  return fmt::format("{}/{} runs{}, {:.1f} runs/s, {} elapsed, {} left", done, total_, failures, rate,
                     Duration(elapsed), done == total_ ? "0s" : eta);
}

void Progress::Update(long long done, long long failed) {
  if (style_ == Style::Quiet) return;
  auto now = Clock::now();
  if (now - last_draw_ < (style_ == Style::Bar ? std::chrono::duration_cast<Clock::duration>(kBarInterval)
                                               : std::chrono::duration_cast<Clock::duration>(kLineInterval))) {
    return;
  }
  last_draw_ = now;
  if (style_ == Style::Bar) {
    int filled = total_ > 0 ? static_cast<int>(kBarWidth * done / total_) : kBarWidth;
    out_ << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(kBarWidth - filled), '.') << "] " << Line(done, failed) << "\x1b[K"
         << std::flush;
  } else {
    out_ << "intgrl sweep: " << Line(done, failed) << "\n" << std::flush;
  }
  drawn_ = true;
}

void Progress::Finish(long long done, long long failed) {
  if (style_ == Style::Quiet) return;
  if (style_ == Style::Bar && drawn_) out_ << "\r\x1b[K";
  out_ << "intgrl sweep: " << Line(done, failed) << "\n" << std::flush;
}

}  // namespace intgrl::sweep
