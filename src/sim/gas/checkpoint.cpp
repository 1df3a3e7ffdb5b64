// The gas driver's checkpoint: the gas arrays (with the per-particle state that outlives a
// step, dt_stable), the clock, the bodies and what each operator keeps. The integer block clocks
// are rebuilt at each block start.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "distributed/distribution.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/sim/gas_system.hpp"

namespace orbita::sim {

namespace {

constexpr std::size_t kBodyRow = 16;  // id, mass, radius, pos, vel, acc, spin, accretion radius

const std::vector<double>& entry(const State& st, const std::string& key) {
  const auto it = st.find(key);
  if (it == st.end()) throw InputError("checkpoint lacks '" + key + "'");
  return it->second;
}

std::vector<double> body_rows(const BodySet& b) {
  std::vector<double> rows;
  const PointMasses& p = b.points;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double row[kBodyRow] = {static_cast<double>(p.id[k]),
                                  p.mass[k],
                                  p.radius[k],
                                  p.pos[k].x(),
                                  p.pos[k].y(),
                                  p.pos[k].z(),
                                  p.vel[k].x(),
                                  p.vel[k].y(),
                                  p.vel[k].z(),
                                  p.acc[k].x(),
                                  p.acc[k].y(),
                                  p.acc[k].z(),
                                  b.spin[k].x(),
                                  b.spin[k].y(),
                                  b.spin[k].z(),
                                  b.accretion_radius[k]};
    rows.insert(rows.end(), std::begin(row), std::end(row));
  }
  return rows;
}

// Bodies from their rows; those of the run's initial set keep their names, new ones (sinks) are
// named by id.
BodySet bodies_from_rows(const std::vector<double>& rows, const PointMasses& initial) {
  if (rows.size() % kBodyRow) throw InputError("checkpoint bodies are malformed");
  BodySet b;
  for (std::size_t r = 0; r < rows.size() / kBodyRow; ++r) {
    const double* p = &rows[r * kBodyRow];
    const auto id = static_cast<std::uint64_t>(p[0]);
    std::string name = "sink" + std::to_string(id);
    for (std::size_t k = 0; k < initial.size(); ++k)
      if (initial.id[k] == id) name = initial.name[k];
    b.points.add(name, p[1], p[2], {p[3], p[4], p[5]}, {p[6], p[7], p[8]});
    b.points.id.back() = id;
    b.points.acc.back() = {p[9], p[10], p[11]};
    b.spin.push_back({p[12], p[13], p[14]});
    b.accretion_radius.push_back(p[15]);
  }
  return b;
}

// Ids as the doubles a checkpoint stores, made block by block when written (no full copy).
io::CheckpointArray ids_as_doubles(const std::vector<std::uint64_t>& id) {
  return io::CheckpointArray(id.size(), [&id](std::size_t first, std::span<double> out) {
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = static_cast<double>(id[first + k]);
  });
}

// The collisionless particles' arrays that outlive a step, by checkpoint name.
std::vector<std::pair<const char*, std::vector<double>*>> collisionless_arrays(
    CollisionlessSet& c) {
  CollisionlessParticles& p = c.p;
  return {{"coll_x", &p.x},   {"coll_y", &p.y},   {"coll_z", &p.z},     {"coll_vx", &p.vx},
          {"coll_vy", &p.vy}, {"coll_vz", &p.vz}, {"coll_ax", &p.ax},   {"coll_ay", &p.ay},
          {"coll_az", &p.az}, {"coll_m", &p.m},   {"coll_eps", &p.eps}, {"coll_dt", &c.dt_stable}};
}

}  // namespace

State GasSystem::save() const {
  return save_snapshot().materialise();
}

StateSnapshot GasSystem::save_snapshot() const {
  StateSnapshot s;
  State& st = s.owned;
  for (const auto& [name, a] : gas_.named_arrays())
    s.borrowed[std::string("sph_") + name] = std::span<const double>(*a);
  s.borrowed["sph_id"] = ids_as_doubles(gas_.id);
  // The optional arrays the run does not use, as they would hold (so that a checkpoint is the
  // same whichever arrays a run keeps): every particle's alpha, and no grad-h term.
  const std::size_t n = gas_.size();
  if (gas_.alpha.empty())
    s.borrowed["sph_alpha"] = io::CheckpointArray::constant(n, options().alpha);
  if (gas_.zeta.empty()) s.borrowed["sph_zeta"] = io::CheckpointArray::constant(n, 0.0);
  st["clock"] = {time_, static_cast<double>(steps_), hydro_->global_h()};
  if (bodies_.size() > 0 || ledger_) st["bodies"] = body_rows(bodies_);
  if (!coll_->empty()) {
    for (const auto& [name, a] : collisionless_arrays(*coll_))
      s.borrowed[name] = std::span<const double>(*a);
    s.borrowed["coll_id"] = ids_as_doubles(coll_->p.id);
    st["coll_star"] = std::vector<double>(coll_->star.begin(), coll_->star.end());
  }
  for (const auto& op : operators_) op->save(st);
  return s;
}

void GasSystem::restore(const State& st) {
  const std::vector<double>& ids = entry(st, "sph_id");
  gas_.resize(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) gas_.id[i] = static_cast<std::uint64_t>(ids[i]);
  // The arrays in use; a checkpoint's entries of optional arrays this run does not use (alpha
  // without a viscosity switch, zeta without the grad-h term) hold their implied values.
  for (auto& [name, a] : gas_.named_arrays()) {
    const std::string key = std::string("sph_") + name;
    if (key == "sph_zeta" && !st.count(key)) {
      // Checkpoints before the density pass computed zeta kept it as self-gravity's
      // "gravity_zeta", in the same order; without either the run never used it.
      const auto old = st.find("gravity_zeta");
      if (old != st.end())
        *a = old->second;
      else
        a->assign(ids.size(), 0.0);
    } else {
      *a = entry(st, key);
    }
    if (a->size() != ids.size())
      throw InputError(fmt::format("checkpoint array 'sph_{}' has the wrong length", name));
  }
  if (dist_) {
    static const std::vector<double> none;
    const auto it = st.find("mpi_counts");
    dist_->keep_restored_share(gas_, it == st.end() ? none : it->second);
  }
  const std::vector<double>& clock = entry(st, "clock");
  if (clock.size() != 3) throw InputError("checkpoint clock is malformed");
  time_ = clock[0];
  steps_ = static_cast<std::uint64_t>(clock[1]);
  hydro_->set_global_h(clock[2]);
  if (st.count("bodies")) bodies_ = bodies_from_rows(st.at("bodies"), bodies_.points);
  if (st.count("coll_id")) restore_collisionless(st);
  for (auto& op : operators_) op->restore(st);
  // The derivatives (a, du/dt, ...) were restored with the state: no re-evaluation, the next
  // step continues bit for bit.
  if (dist_) reduce_next_step();
}

void GasSystem::restore_collisionless(const State& st) {
  const std::vector<double>& ids = entry(st, "coll_id");
  const std::vector<double>& star = entry(st, "coll_star");
  const std::size_t n = ids.size();
  CollisionlessSet& c = *coll_;
  c.p.resize(n);
  for (std::size_t i = 0; i < n; ++i) c.p.id[i] = static_cast<std::uint64_t>(ids[i]);
  for (auto& [name, a] : collisionless_arrays(c)) {
    *a = entry(st, name);
    if (a->size() != n)
      throw InputError(fmt::format("checkpoint array '{}' has the wrong length", name));
  }
  if (star.size() != n) throw InputError("checkpoint array 'coll_star' has the wrong length");
  c.star.assign(star.begin(), star.end());
  c.active.assign(n, 1);
  c.bin.assign(n, 0);
  c.tick_begin.assign(n, 0);
  c.tick_end.assign(n, 0);
}

}  // namespace orbita::sim
