#include "accretion.hpp"

#include <fmt/format.h>

#include <cmath>

#include "orbita/core/errors.hpp"

namespace orbita::sim {

Accretion::Accretion(double G, std::optional<SinkParams> sinks, BodySet& bodies)
    : G_(G), sinks_(std::move(sinks)), bodies_(bodies) {}

Change Accretion::after_step(sph::GasState& gas, double t, std::vector<std::string>& messages) {
  const std::size_t n_before = gas.size();
  const Conserved before = kinematic_totals(gas, bodies_);
  double m_before = 0;
  for (double m : bodies_.points.mass) m_before += m;
  Change c;
  c.gas = accrete(gas, bodies_, G_) > 0;
  double m_after = 0;
  for (double m : bodies_.points.mass) m_after += m;
  c.body_masses = m_after != m_before;
  if (sinks_) {
    const std::string made = create_sink(gas, bodies_, *sinks_, next_sink_id_);
    if (!made.empty()) {
      ++next_sink_id_;
      messages.push_back(fmt::format("t = {:.6f}: {}", t, made));
      c.gas = c.body_masses = true;
    }
  }
  if (gas.size() != n_before) {
    const Conserved after = kinematic_totals(gas, bodies_);
    ++ledger_.events;
    ledger_.accreted += n_before - gas.size();
    ledger_.max_mass_change = std::max(ledger_.max_mass_change, std::abs(after.mass - before.mass));
    ledger_.max_L_change =
        std::max(ledger_.max_L_change, (after.angular_momentum - before.angular_momentum).norm());
  }
  return c;
}

void Accretion::save(State& st) const {
  st["sinks_next_id"] = {static_cast<double>(next_sink_id_)};
}

void Accretion::restore(const State& st) {
  const auto it = st.find("sinks_next_id");
  if (it == st.end() || it->second.size() != 1)
    throw InputError("checkpoint lacks 'sinks_next_id' (the sink id counter)");
  next_sink_id_ = static_cast<std::uint64_t>(it->second[0]);
}

}  // namespace orbita::sim
