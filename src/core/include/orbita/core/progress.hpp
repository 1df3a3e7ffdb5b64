#pragma once
// Progress line for long runs: step, simulated time, steps/s and ETA. On a terminal it redraws
// one line; otherwise it prints a line every `interval` seconds (logs stay readable).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace orbita {

class Progress {
 public:
  // `t_end` is the simulated end time; `label` names the task ("run", "render").
  Progress(std::string label, double t_end, std::FILE* out = stderr, double interval_s = 10.0);
  // A progress line over `total` items named `unit` ("frame 3 / 61 ... frames/s"), for tasks
  // that count work rather than simulated time; pass the item count as both step and t.
  static Progress counting(std::string label, std::string unit, std::size_t total,
                           std::FILE* out = stderr, double interval_s = 10.0);
  // Reports the state after a step; prints only when due (cheap to call every step).
  void update(std::uint64_t step, double t, const std::string& extra = {});
  // Final line with totals.
  void finish(std::uint64_t step, double t);
  bool is_terminal() const { return tty_; }

 private:
  void print(std::uint64_t step, double t, const std::string& extra, bool final);
  std::string label_;
  std::string unit_;  // empty: simulated-time mode
  double t_end_;
  std::FILE* out_;
  double interval_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_, last_read_;
  static constexpr std::uint32_t kMaxStride = 256;
  std::uint32_t stride_ = 1, countdown_ = 1;  // calls between clock reads, calls left
  double t_start_ = 0.0;
  bool started_ = false;
};

// Formats seconds as "1h02m", "3m05s" or "12.3s".
std::string format_duration(double seconds);

}  // namespace orbita
