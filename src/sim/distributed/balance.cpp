// Shares of the weight by measured speed (balance.hpp).
#include "balance.hpp"

#include <algorithm>
#include <span>

namespace orbita::sim::dist {

namespace {
// Below this much measured time on some rank the speeds are not trusted yet.
constexpr double kMinSeconds = 0.05;
}  // namespace

double sph_compute_seconds(const PhaseTimers& t) {
  double s = 0;
  for (const auto& [name, secs] : t.phases())
    if (name == "density" || name == "forces" || name == "tree") s += secs;
  return s;
}

void Balancer::update(const par::Comm& comm, double pairs, double seconds) {
  if (opt_.balance != Balance::measured || comm.size() < 2) return;
  const double mine[2] = {pairs - pairs0_, seconds - seconds0_};
  std::vector<double> all;
  std::vector<int> counts;
  comm.allgather(std::span<const double>(mine, 2), all, counts);
  const std::size_t p = static_cast<std::size_t>(comm.size());
  std::vector<double> speed(p);
  double total_speed = 0;
  for (std::size_t r = 0; r < p; ++r) {
    if (!(all[2 * r] > 0 && all[2 * r + 1] >= kMinSeconds)) return;
    speed[r] = all[2 * r] / all[2 * r + 1];
    total_speed += speed[r];
  }
  double slowest = 0, mean = 0;
  for (std::size_t r = 0; r < p; ++r) {
    const double share = shares_.empty() ? 1.0 / static_cast<double>(p) : shares_[r];
    const double t = share / speed[r];
    slowest = std::max(slowest, t);
    mean += t / static_cast<double>(p);
  }
  imbalance_ = slowest / mean - 1;
  if (imbalance_ <= opt_.rebalance_threshold) return;
  shares_.resize(p);
  for (std::size_t r = 0; r < p; ++r) shares_[r] = speed[r] / total_speed;
  pairs0_ = pairs;
  seconds0_ = seconds;
  ++rebalances_;
}

}  // namespace orbita::sim::dist
