// The one-rank communicator and the conveniences every communicator shares.
#include "orbita/core/comm.hpp"

#include <cstdlib>

namespace orbita::par {

void Comm::sum_ordered(std::span<double> v) const {
  if (size() == 1) return;
  std::vector<double> all;
  std::vector<int> counts;
  allgather(v, all, counts);
  const std::size_t n = v.size();
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0;
    for (int r = 0; r < size(); ++r) s += all[static_cast<std::size_t>(r) * n + k];
    v[k] = s;
  }
}

double Comm::min(double v) const {
  min(std::span<double>(&v, 1));
  return v;
}

double Comm::max(double v) const {
  max(std::span<double>(&v, 1));
  return v;
}

std::uint64_t Comm::sum(std::uint64_t v) const {
  double d = static_cast<double>(v);
  sum_exact(std::span<double>(&d, 1));
  return static_cast<std::uint64_t>(d);
}

bool Comm::any(bool v) const {
  return max(v ? 1.0 : 0.0) > 0;
}

bool Comm::root_says(bool v) const {
  double d = v ? 1.0 : 0.0;
  broadcast(std::span<double>(&d, 1));
  return d > 0;
}

namespace {

class SerialComm final : public Comm {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void min(std::span<double>) const override {}
  void max(std::span<double>) const override {}
  void sum_exact(std::span<double>) const override {}
  void allgather(std::span<const double> mine, std::vector<double>& all,
                 std::vector<int>& counts) const override {
    all.assign(mine.begin(), mine.end());
    counts.assign(1, static_cast<int>(mine.size()));
  }
  void gather(std::span<const double> mine, std::vector<double>& all,
              std::vector<int>& counts) const override {
    allgather(mine, all, counts);
  }
  void broadcast(std::span<double>) const override {}
  void exchange(const std::vector<std::vector<double>>& send,
                std::vector<std::vector<double>>& recv) const override {
    recv = send;
  }
  [[noreturn]] void abort(int code) const override { std::exit(code); }
};

}  // namespace

std::shared_ptr<const Comm> serial_comm() {
  static const std::shared_ptr<const Comm> one = std::make_shared<SerialComm>();
  return one;
}

}  // namespace orbita::par
