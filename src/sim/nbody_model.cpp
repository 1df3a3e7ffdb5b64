// The N-body-only model: point masses moved by an nbody::Integrator.
#include <memory>
#include <optional>

#include "orbita/core/errors.hpp"
#include "orbita/nbody/integrator.hpp"
#include "orbita/sim/diagnostics.hpp"
#include "orbita/sim/health_check.hpp"
#include "orbita/sim/model.hpp"

namespace orbita::sim {

namespace {

class NBodyModel final : public Model {
 public:
  NBodyModel(const nbody::Options& opts, PointMasses bodies)
      : opts_(opts), initial_(std::move(bodies)), integrator_(nbody::make_integrator(opts)) {
    integrator_->init(initial_, 0.0);
  }

  double time() const override { return integrator_->time(); }
  double dt() const override { return dt_last_; }
  void step(double t_max) override {
    // Not timed per step: two clock reads would be ~10 % of a planetary system's step, and the
    // run's summary already gives the loop's time (the only phase here).
    const double t0 = integrator_->time();
    integrator_->step_toward(t_max);
    dt_last_ = integrator_->time() - t0;
    ++steps_;
    updates_ += initial_.size();
  }
  PointMasses bodies() const override { return synchronised(); }
  // The per-step check looks at the integrator's own arrays: synchronising every step would
  // cost as much as an output every step (with a corrector, ~20 steps' worth). Only a bad
  // internal state is synchronised, to name the body and field.
  std::optional<Fault> find_fault() const override {
    if (integrator_->state_finite()) return std::nullopt;
    return sim::find_fault(GasParticles{}, synchronised());
  }
  Conserved diagnostics() const override {
    Conserved d = point_mass_diagnostics(synchronised());
    d.time = time();
    d.dt = dt_last_;
    return d;
  }
  std::vector<std::string> take_messages() override {
    std::vector<std::string> out;
    for (const auto& e : integrator_->take_events()) out.push_back(e.description);
    return out;
  }
  const PhaseTimers& timers() const override { return timers_; }
  std::uint64_t particle_steps() const override { return updates_; }
  State save() const override { return integrator_->save(); }
  void restore(const State& s) override {
    integrator_->restore(s, initial_);
    ++steps_;  // invalidates the synchronised cache
  }

 private:
  // Synchronising (and applying correctors) costs a few Kepler drifts; a time-series row and a
  // snapshot at the same step share one.
  const PointMasses& synchronised() const {
    if (cache_step_ != steps_) {
      integrator_->synchronised_into(cache_);
      cache_step_ = steps_;
    }
    return cache_;
  }

  nbody::Options opts_;
  PointMasses initial_;
  std::unique_ptr<nbody::Integrator> integrator_;
  PhaseTimers timers_;
  std::uint64_t steps_ = 0;
  std::uint64_t updates_ = 0;  // bodies of the start advanced, summed over this process's steps
  double dt_last_ = 0.0;
  mutable std::uint64_t cache_step_ = ~std::uint64_t{0};
  mutable PointMasses cache_;
};

}  // namespace

std::unique_ptr<Model> make_nbody_model(Section root) {
  const nbody::Options opts = nbody::parse_options(root.section("nbody"));
  PointMasses bodies = nbody::read_bodies(root, opts);
  if (bodies.size() == 0) {
    root.report("bodies", "an N-body scene needs at least one [[bodies]] table");
    return nullptr;  // the scene is refused at Config::finish
  }
  return std::make_unique<NBodyModel>(opts, std::move(bodies));
}

}  // namespace orbita::sim
