// The Model face of the gas driver (run.hpp steps it and writes its outputs).
#include <memory>

#include "distributed/distributed_model.hpp"
#include "orbita/sim/gas_system.hpp"
#include "orbita/sim/model.hpp"

namespace orbita::sim {

namespace {

class GasModel final : public Model {
 public:
  explicit GasModel(std::unique_ptr<GasSystem> sys) : sys_(std::move(sys)) {}

  double time() const override { return sys_->time(); }
  double dt() const override { return sys_->next_dt(); }
  void step(double t_max) override { sys_->step(t_max); }
  GasParticles gas() const override { return sys_->gas().output_fields(); }
  std::optional<ParticleGroupView> gas_view() const override { return gas_view_of(sys_->gas()); }
  PointMasses bodies() const override { return sys_->bodies(); }
  CollisionlessParticles collisionless(CollisionlessType t) const override {
    return sys_->collisionless().of(t);
  }
  std::optional<Fault> find_fault() const override {
    return sim::find_fault(gas_fields_of(sys_->gas()), sys_->bodies());
  }
  Domain domain() const override { return sys_->domain(); }
  Conserved diagnostics() const override { return sys_->conserved(); }
  std::vector<std::string> take_messages() override { return sys_->take_messages(); }
  const PhaseTimers& timers() const override { return sys_->timers(); }
  std::uint64_t particle_steps() const override { return sys_->particle_updates(); }
  std::size_t particle_count() const override {
    return sys_->gas().size() + sys_->collisionless().size() + sys_->bodies().size();
  }
  State save() const override { return sys_->save(); }
  StateSnapshot save_snapshot() const override { return sys_->save_snapshot(); }
  void restore(const State& s) override { sys_->restore(s); }

 private:
  std::unique_ptr<GasSystem> sys_;
};

}  // namespace

std::unique_ptr<Model> make_gas_model(std::unique_ptr<GasSystem> sys) {
  if (sys->distribution()) return make_distributed_gas_model(std::move(sys));
  return std::make_unique<GasModel>(std::move(sys));
}

}  // namespace orbita::sim
