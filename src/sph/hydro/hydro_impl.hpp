#pragma once
// Hydro for kernel K in Dim dimensions (instantiated in hydro_<kernel>.cpp): the neighbour tree,
// the three smoothing-length modes and the density (hydro_density.hpp), the force loop
// (hydro_forces.hpp) and the time-step limiter (hydro_limiter.hpp). The per-particle and per-pair
// physics they apply is in density_sum.hpp, hydro_pair.hpp and timestep.hpp.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "density_sum.hpp"
#include "force_scratch.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"
#include "orbita/sph/hydro.hpp"
#include "orbita/sph/tree.hpp"
#include "timestep.hpp"

namespace orbita::sph {

template <class K, int Dim>
class HydroImpl final : public Hydro {
 public:
  static constexpr double R = K::radius;
  // Below this many particles the OpenMP fork/join costs more than the loops.
  static constexpr std::size_t kParallelMin = 4000;

  HydroImpl(const SphOptions& o, const Box& b)
      : opt_(o),
        box_(b),
        self_eps_(kernels::self_correction_epsilon(o.self_correction, o.kernel, Dim, R, o.eta)) {}

  void density(GasState& s) override;
  void index(GasState& s) override {
    sort_into_tree_order(s);
    tree_.update_hmax(s.h.data());
  }
  void forces(GasState& s) override;
  void limit_timesteps(const GasState& s, double factor, std::vector<double>& cap) override;
  const std::vector<double>& limiter_caps() const override { return caps_; }
  void update_viscosity(GasState& s, double dt) override { update_viscosity_switch(opt_, s, dt); }
  void update_viscosity(GasState& s, const std::vector<double>& dt) override {
    update_viscosity_switch(opt_, s, dt);
  }
  double timestep(const GasState& s) const override { return stable_timestep(opt_, s); }
  void particle_timesteps(const GasState& s, std::vector<double>& dt) const override {
    particle_stable_timesteps(opt_, s, dt);
  }
  std::uint64_t force_interactions() const override { return force_interactions_; }
  std::uint64_t density_interactions() const override { return density_interactions_; }
  PhaseTimers& timers() override { return timers_; }
  const PhaseTimers& timers() const override { return timers_; }
  const SphOptions& options() const override { return opt_; }
  const Box& box() const override { return box_; }
  double support_radius() const override { return R; }
  double global_h() const override { return h_global_; }
  void set_global_h(double h) override { h_global_ = h; }

 private:
  enum class HSolve { converged, outgrown, failed };

  // Density (hydro_density.hpp).
  void sort_into_tree_order(GasState& s);
  void mark_active_leaves(const GasState& s);
  static std::size_t own_prefix(const GasState& s);
  void set_epsilon_from_h0(double mean_mass);
  void update_global_h(const GasState& s, double mean_mass);
  void fixed_h_leaf(GasState& s, std::size_t l, DensityScratch& w, std::uint64_t& count);
  bool adaptive_leaf(GasState& s, std::size_t l, DensityScratch& w, std::uint64_t& count);
  HSolve solve_h(GasState& s, std::uint32_t i, DensityScratch& w, double cache_h,
                 std::uint64_t& count) const;
  // Forces and limiter (hydro_forces.hpp, hydro_limiter.hpp).
  void force_leaf(GasState& s, std::size_t l, ForceScratch& w, std::uint64_t& count,
                  std::vector<std::uint32_t>& nb);
  void limiter_leaf(const GasState& s, std::size_t l, double factor, Candidates& c,
                    std::vector<double>& cap) const;
  void limit_pairs(const GasState& s, std::uint32_t i, const std::vector<std::uint32_t>& nb,
                   double capi);

  SphOptions opt_;
  Box box_;
  NeighbourTree tree_;
  PhaseTimers timers_;
  std::vector<double> pterm_;  // forces() scratch, released at its end
  std::vector<std::uint8_t> leaf_active_;
  std::vector<double> caps_;
  double h_global_ = 0;
  double self_eps_ = 0;  // Dehnen & Aly eps (0: no correction)
  std::uint64_t force_interactions_ = 0, density_interactions_ = 0;
};

template <class K>
std::unique_ptr<Hydro> make_hydro_for(const SphOptions& o, const Box& b) {
  switch (o.dim) {
    case 1:
      return std::make_unique<HydroImpl<K, 1>>(o, b);
    case 2:
      return std::make_unique<HydroImpl<K, 2>>(o, b);
    case 3:
      return std::make_unique<HydroImpl<K, 3>>(o, b);
    default:
      break;
  }
  throw InputError("SPH dimension must be 1, 2 or 3, not " + std::to_string(o.dim));
}

}  // namespace orbita::sph
