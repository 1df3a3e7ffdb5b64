#pragma once
// What a snapshot is made of, from the model and the scene (run_output.cpp, rank_parts.cpp).
#include <optional>

#include "orbita/core/collisionless.hpp"
#include "orbita/core/particles.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/sim/run.hpp"

namespace orbita::sim {

// The model's particles, which the snapshot's views borrow: the gas lent by the model where it
// can (no copy), else copied, as the other particle sets are.
struct OutputParticles {
  explicit OutputParticles(const Model& m) : OutputParticles(m, m.gas_view()) {}
  OutputParticles(const Model& m, std::optional<ParticleGroupView> lent)
      : gas_lent(std::move(lent)),
        gas(gas_lent ? GasParticles{} : m.gas()),
        bodies(m.bodies()),
        dark_matter(m.collisionless(CollisionlessType::dark_matter)),
        stars(m.collisionless(CollisionlessType::stars)) {}
  std::optional<ParticleGroupView> gas_lent;
  GasParticles gas;
  PointMasses bodies;
  CollisionlessParticles dark_matter, stars;
};

inline io::SnapshotContent content_of(const Scene& s, std::uint64_t step, std::size_t index,
                                      const OutputParticles& p) {
  const GasParticles& gas = p.gas;
  const PointMasses& bodies = p.bodies;
  io::SnapshotContent c;
  c.time = s.model->time();
  c.step = step;
  c.index = index;
  c.units = s.units;
  c.parameters = s.config.resolved_flat();
  c.scene_toml = s.config.resolved_toml();
  c.gas = p.gas_lent ? *p.gas_lent : gas.view();
  c.points = bodies.view();
  c.point_names = bodies.name;
  c.dark_matter = p.dark_matter.view(CollisionlessType::dark_matter);
  c.stars = p.stars.view(CollisionlessType::stars);
  c.domain = s.model->domain();
  return c;
}

}  // namespace orbita::sim
