#include "leapfrog_bodies.hpp"

#include <algorithm>
#include <cmath>

#include "active_mask.hpp"
#include "body_potential.hpp"
#include "orbita/gravity/gravity.hpp"

namespace orbita::sim {

LeapfrogBodies::LeapfrogBodies(const GravityOptions& g, double force_factor, BodySet& bodies,
                               PhaseTimers& timers, const par::Comm* comm)
    : opt_(g), force_factor_(force_factor), bodies_(bodies), timers_(timers), comm_(comm) {}

std::vector<double> LeapfrogBodies::softening() const {
  std::vector<double> eps(bodies_.size(), opt_.point_softening);
  for (std::size_t k = 0; k < eps.size(); ++k)
    eps[k] = std::max(eps[k], bodies_.accretion_radius[k]);
  return eps;
}

void LeapfrogBodies::accelerate(sph::GasState& gas) {
  PointMasses& p = bodies_.points;
  const std::size_t np = p.size();
  for (auto& a : p.acc) a = Vec3::Zero();
  if (np == 0) return;
  auto t = timers_.scope("points");
  const std::vector<double> eps = softening();
  const auto gv = gravity::GasView::of(gas.x, gas.y, gas.z, gas.m, gas.h);
  const gravity::GasOutput go{gas.ax.data(), gas.ay.data(), gas.az.data(), nullptr,
                              active_mask(gas)};
  gravity::point_mass_gas_forces(gv, gravity::PointView::of(p.pos, p.mass, &eps), opt_.tree, go,
                                 gravity::PointOutput{p.acc.data(), nullptr});
  if (comm_ && comm_->size() > 1) comm_->sum_ordered({p.acc.data()->data(), 3 * np});
  const double G = opt_.tree.G;
  for (std::size_t i = 0; i < np; ++i)
    for (std::size_t j = i + 1; j < np; ++j) {
      const Vec3 d = p.pos[j] - p.pos[i];
      const double e = std::max(eps[i], eps[j]), r2 = d.squaredNorm() + e * e;
      const Vec3 f = G * d / (r2 * std::sqrt(r2));
      p.acc[i] += p.mass[j] * f;
      p.acc[j] -= p.mass[i] * f;
    }
}

void LeapfrogBodies::kick(double dt) {
  PointMasses& p = bodies_.points;
  for (std::size_t k = 0; k < p.size(); ++k) p.vel[k] += dt * p.acc[k];
}

void LeapfrogBodies::drift(double dt) {
  PointMasses& p = bodies_.points;
  for (std::size_t k = 0; k < p.size(); ++k) p.pos[k] += dt * p.vel[k];
}

double LeapfrogBodies::timestep() const {
  double dt = INFINITY;
  const std::vector<double> eps = softening();
  const PointMasses& p = bodies_.points;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double a = p.acc[k].norm();
    if (a > 0 && eps[k] > 0) dt = std::min(dt, force_factor_ * std::sqrt(eps[k] / a));
  }
  return dt;
}

void LeapfrogBodies::add_potential(const sph::GasState& g, Conserved& c) const {
  const bool pairs = !comm_ || comm_->root();  // the body-body terms once over the ranks
  c.potential += body_potential(g, bodies_.points, softening(), opt_.tree, true, pairs);
}

}  // namespace orbita::sim
