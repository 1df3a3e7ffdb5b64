#pragma once
// Wall-clock time per named phase ("neighbours", "density", "forces", ...), for run summaries and
// benchmarks. Phases are kept in first-use order.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace orbita {

class PhaseTimers {
 public:
  class Scope {
   public:
    Scope(PhaseTimers& t, std::size_t i) : t_(t), i_(i), start_(std::chrono::steady_clock::now()) {}
    ~Scope() {
      t_.phases_[i_].second +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseTimers& t_;
    std::size_t i_;
    std::chrono::steady_clock::time_point start_;
  };

  // Times the enclosing scope under `name`: `auto s = timers.scope("density");`
  Scope scope(const std::string& name) {
    for (std::size_t i = 0; i < phases_.size(); ++i)
      if (phases_[i].first == name) return Scope(*this, i);
    phases_.emplace_back(name, 0.0);
    return Scope(*this, phases_.size() - 1);
  }
  const std::vector<std::pair<std::string, double>>& phases() const { return phases_; }
  double total() const {
    double s = 0;
    for (const auto& p : phases_) s += p.second;
    return s;
  }

 private:
  std::vector<std::pair<std::string, double>> phases_;
};

}  // namespace orbita
