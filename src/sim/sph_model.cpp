// The SPH model: gas particles advanced by orbita::sph::Simulation, for scenes with [sph] or
// [setup] tables.
#include <memory>

#include "orbita/core/errors.hpp"
#include "orbita/sim/coupling/coupled_model.hpp"
#include "orbita/sim/model.hpp"
#include "orbita/sph/simulation.hpp"

namespace orbita::sim {

namespace {

class SphModel final : public Model {
 public:
  // `coupling` (optional): self-gravity / point masses integrated with the gas (sph::Coupling).
  SphModel(sph::SphOptions o, sph::InitialConditions ic,
           std::unique_ptr<sph::Coupling> coupling = nullptr)
      : sim_(o, std::move(ic)), coupling_(std::move(coupling)) {
    if (coupling_) sim_.set_coupling(coupling_.get());
  }

  double time() const override { return sim_.time(); }
  double dt() const override { return sim_.next_dt(); }
  void step(double t_max) override { sim_.step(t_max); }

  GasParticles gas() const override { return sim_.gas().output_fields(); }
  Domain domain() const override {
    Domain d;
    d.dim = sim_.options().dim;
    d.lo = sim_.box().lo, d.hi = sim_.box().hi, d.periodic = sim_.box().periodic;
    return d;
  }

  Diagnostics diagnostics() const override {
    const sph::Conserved c = sim_.conserved();
    Diagnostics d;
    d.time = sim_.time();
    d.dt = sim_.next_dt();
    d.energy_kinetic = c.kinetic;
    d.energy_thermal = c.thermal;
    d.energy_potential = c.potential;
    d.momentum = c.momentum;
    d.angular_momentum = c.angular_momentum;
    return d;
  }

  const PhaseTimers& timers() const override { return sim_.hydro().timers(); }

  State save() const override {
    State st;
    const sph::GasState& s = sim_.gas();
    for (const auto& [name, a] : s.named_arrays()) st[std::string("sph_") + name] = *a;
    std::vector<double> ids(s.id.begin(), s.id.end());
    st["sph_id"] = std::move(ids);
    st["sph_clock"] = {sim_.time(), sim_.next_dt(), static_cast<double>(sim_.steps()),
                       sim_.hydro().global_h()};
    return st;
  }

  void restore(const State& st) override {
    sph::GasState& s = sim_.gas();
    auto get = [&](const std::string& key) -> const std::vector<double>& {
      const auto it = st.find(key);
      if (it == st.end()) throw InputError("SPH checkpoint lacks '" + key + "'");
      return it->second;
    };
    const std::vector<double>& ids = get("sph_id");
    s.resize(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) s.id[i] = static_cast<std::uint64_t>(ids[i]);
    for (auto& [name, a] : s.named_arrays()) {
      // Checkpoints from before individual time steps lack dt_stable: rebuilt below.
      if (std::string(name) == "dt_stable" && !st.count("sph_dt_stable")) continue;
      const std::vector<double>& v = get(std::string("sph_") + name);
      if (v.size() != ids.size())
        throw InputError(std::string("SPH checkpoint array '") + name + "' has the wrong length");
      *a = v;
    }
    if (!st.count("sph_dt_stable")) sim_.hydro().particle_timesteps(s, s.dt_stable);
    const std::vector<double>& clock = get("sph_clock");
    if (clock.size() != 4) throw InputError("SPH checkpoint clock is malformed");
    sim_.set_clock(clock[0], clock[1], static_cast<std::uint64_t>(clock[2]));
    sim_.hydro().set_global_h(clock[3]);
    // The derivatives (ax, dudt, ...) were restored with the state, so no refresh: the next
    // step continues bit for bit.
  }

 private:
  sph::Simulation sim_;
  std::unique_ptr<sph::Coupling> coupling_;
};

}  // namespace

std::unique_ptr<Model> make_sph_model(Section root, const UnitSystem& units) {
  // Self-gravity, point masses, sinks and the gravity setups (evrard, cloud, disc): gas, gravity
  // and bodies advanced together by coupling::CoupledSystem.
  if (coupling::wants_coupled_model(root)) return coupling::make_coupled_model(root, units);
  sph::SphOptions o = sph::read_options(root, 3);
  sph::InitialConditions ic = sph::make_initial_conditions(root.section("setup"), o);
  // Self-gravity and point masses plug in here as an sph::Coupling built from [gravity]
  // (src/sim/coupling); without one a [gravity] table is reported as unknown.
  return std::make_unique<SphModel>(o, std::move(ic));
}

}  // namespace orbita::sim
