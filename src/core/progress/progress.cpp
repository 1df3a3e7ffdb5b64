#include "orbita/core/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

namespace orbita {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  if (s < 60) return fmt::format("{:.1f}s", s);
  const auto total = static_cast<long>(s + 0.5);
  if (total < 3600) return fmt::format("{}m{:02d}s", total / 60, static_cast<int>(total % 60));
  return fmt::format("{}h{:02d}m", total / 3600, static_cast<int>((total % 3600) / 60));
}

Progress::Progress(std::string label, double t_end, std::FILE* out, double interval_s)
    : label_(std::move(label)),
      t_end_(t_end),
      out_(out),
      interval_(interval_s),
      tty_(isatty(fileno(out)) != 0) {
  if (tty_) interval_ = 0.25;
}

Progress Progress::counting(std::string label, std::string unit, std::size_t total, std::FILE* out,
                            double interval_s) {
  Progress p(std::move(label), static_cast<double>(total), out, interval_s);
  p.unit_ = std::move(unit);
  return p;
}

void Progress::update(std::uint64_t step, double t, const std::string& extra) {
  // The clock is read every stride_-th call, the stride doubling while reads come less than a
  // millisecond apart and halving when they come more than 10 ms apart: a step of a few hundred
  // ns is then not slowed by a clock read each (interval 0: every call reads), and with the stride
  // capped at 256 a run whose steps turn slow is late with its line by at most 256 steps.
  if (interval_ > 0 && started_ && --countdown_ != 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    started_ = true;
    start_ = last_ = last_read_ = now;
    t_start_ = t;
    countdown_ = stride_;
    return;
  }
  const auto gap = now - last_read_;
  if (gap < std::chrono::milliseconds(1) && stride_ < kMaxStride) stride_ *= 2;
  if (gap > std::chrono::milliseconds(10) && stride_ > 1) stride_ /= 2;
  last_read_ = now;
  countdown_ = stride_;
  if (std::chrono::duration<double>(now - last_).count() < interval_) return;
  last_ = now;
  print(step, t, extra, false);
}

void Progress::finish(std::uint64_t step, double t) {
  if (!started_) {
    start_ = std::chrono::steady_clock::now();
    started_ = true;
  }
  print(step, t, {}, true);
}

void Progress::print(std::uint64_t step, double t, const std::string& extra, bool final) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(step) / elapsed : 0.0;
  const double done = t_end_ > t_start_ ? (t - t_start_) / (t_end_ - t_start_) : 1.0;
  const double eta = done > 0 ? elapsed * (1.0 - done) / done : NAN;
  std::string line = unit_.empty()
                         ? fmt::format("{}: step {}  t = {:.6g} / {:.6g} ({:.1f}%)  {:.4g} steps/s",
                                       label_, step, t, t_end_, 100.0 * std::min(done, 1.0), rate)
                         : fmt::format("{}: {} {} / {:.0f} ({:.1f}%)  {:.4g} {}s/s", label_, unit_,
                                       step, t_end_, 100.0 * std::min(done, 1.0), rate, unit_);
  line += final ? fmt::format("  done in {}", format_duration(elapsed))
                : fmt::format("  ETA {}", format_duration(eta));
  if (!extra.empty()) line += "  " + extra;
  if (tty_) {
    std::fprintf(out_, "\r\033[K%s%s", line.c_str(), final ? "\n" : "");
  } else {
    std::fprintf(out_, "%s\n", line.c_str());
  }
  std::fflush(out_);
}

}  // namespace orbita
