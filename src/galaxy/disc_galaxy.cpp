// Disc galaxy particles (MakeNewDisk, Springel et al. 2005): the disc and the gas from their
// analytic profiles with Jeans/epicyclic velocities (disc_model.hpp), the bulge and a live halo
// from Eddington's inversion in the total potential with the disc spherically averaged.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "moment_table.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/galaxy/disc_model.hpp"
#include "orbita/galaxy/eddington.hpp"
#include "orbita/galaxy/frame.hpp"
#include "orbita/galaxy/profiles.hpp"

namespace orbita::galaxy {

namespace {

// x = R/Rd holding the mass fraction q of an exponential disc: 1 - (1 + x) e^{-x} = q (bisection).
double exponential_radius(double q) {
  double lo = 0, hi = 60;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (1 - (1 + mid) * std::exp(-mid) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A point of an exponential disc with sech^2(z/z0) layers: R from M(<R), z = z0 atanh(2u - 1)
// (the inverse of the sech^2 profile's cumulative (1 + tanh(z/z0))/2), phi uniform.
struct DiscPoint {
  double R, phi, z;
};
DiscPoint disc_point(double Rd, double z0, Random& rng) {
  DiscPoint d;
  d.R = Rd * exponential_radius(rng.uniform());
  d.phi = 2 * std::numbers::pi * rng.uniform();
  d.z = z0 * std::atanh(2 * rng.uniform_open0() - 1);
  return d;
}

// Cartesian position and velocity of particle i of `ps` (gas or collisionless) from cylindrical
// (R, phi, z) and (v_R, v_phi, v_z).
template <class P>
void place(P& ps, std::size_t i, const DiscPoint& d, double vR, double vphi, double vz) {
  const double c = std::cos(d.phi), s = std::sin(d.phi);
  ps.x[i] = d.R * c, ps.y[i] = d.R * s, ps.z[i] = d.z;
  ps.vx[i] = vR * c - vphi * s, ps.vy[i] = vR * s + vphi * c, ps.vz[i] = vz;
}

// Stars of the disc: v_R, v_phi - <v_phi>, v_z Gaussian with the Jeans/epicyclic moments.
CollisionlessParticles stellar_disc(const GalaxyModel& g, const MomentTable& table, std::size_t n,
                                    Random& rng) {
  const DiscGalaxyParams& p = g.p;
  CollisionlessParticles s;
  s.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const DiscPoint d = disc_point(p.disc_scale_length, p.disc_scale_height, rng);
    const DiscMoments m = table.moments(d.R);
    const double vR = m.sigma_R * rng.normal(), vphi = m.mean_vphi + m.sigma_phi * rng.normal();
    place(s, i, d, vR, vphi, m.sigma_z * rng.normal());
    s.m[i] = p.stellar_disc_mass() / static_cast<double>(n);
    s.eps[i] = p.softening_stars;
  }
  return s;
}

// Gas disc: circular orbits with the pressure correction, u from the key, h = eta (m/rho)^(1/3)
// from the analytic density rho = Sigma_g(R) / (2 z0) sech^2(z/z0).
void gas_disc(const GalaxyModel& model, const MomentTable& table, std::size_t n,
              const sph::SphOptions& o, Random& rng, sph::GasState& g) {
  const DiscGalaxyParams& p = model.p;
  g.resize(n);
  std::vector<double> rho(n);
  const double z0 = p.gas_scale_height;
  for (std::size_t i = 0; i < n; ++i) {
    const DiscPoint d = disc_point(p.gas_scale_length, z0, rng);
    place(g, i, d, 0.0, table.gas(d.R), 0.0);
    g.m[i] = p.gas_mass() / static_cast<double>(n);
    g.u[i] = p.gas_u;
    const double sech = 1 / std::cosh(d.z / z0);
    rho[i] =
        exponential_surface_density(p.gas_mass(), p.gas_scale_length, d.R) / (2 * z0) * sech * sech;
  }
  sph::finish_particles(g, 3, o.eta, rho);
}

// A spheroid (bulge or halo) from Eddington's inversion of its density in the total potential:
// the other spheroids plus the spherically averaged discs (profiles.hpp, as MakeNewDisk does).
CollisionlessParticles spheroid(const gravity::MassModel& tracer,
                                const std::vector<gravity::MassModel>& others,
                                const DiscGalaxyParams& p, std::size_t n, double r_trunc,
                                double scale, double eps, Random& rng) {
  const std::vector<DiscMass> discs{{p.stellar_disc_mass(), p.disc_scale_length},
                                    {p.gas_mass(), p.gas_scale_length}};
  const SphericalSystem sys = composite_system(tracer, others, discs);
  const EddingtonDf df(sys, EddingtonGrid{1e-4 * scale, 1e4 * scale});
  if (df.negative_values() > 0)
    throw InputError("disc galaxy: the halo or bulge has no isotropic equilibrium (f(E) < 0)");
  CollisionlessParticles s = sample_spherical(sys, df, n, r_trunc, rng);
  for (std::size_t i = 0; i < n; ++i) s.eps[i] = eps;
  return s;
}

double scale_of(const gravity::MassModel& m) {
  if (const auto* h = std::get_if<gravity::HernquistModel>(&m)) return h->scale;
  return std::get<gravity::NfwModel>(m).scale();
}

}  // namespace

GalaxySetup make_disc_galaxy(const DiscGalaxyParams& p, sph::SphOptions& o) {
  validate(p);
  const ParticleSplit n = split_particles(p);
  GalaxySetup out;
  sph::InitialConditions& ic = out.ic;
  ic.dim = 3;
  // Independent streams per component: changing one component's count leaves the others.
  Random rng_halo(p.seed), rng_disc(p.seed + 1), rng_gas(p.seed + 2), rng_bulge(p.seed + 3);
  const gravity::MassModel halo = halo_model(p);
  const gravity::MassModel bulge = bulge_model(p);
  std::vector<gravity::MassModel> halo_others, bulge_others{halo};
  if (p.bulge_mass > 0) halo_others.push_back(bulge);
  if (p.halo == HaloKind::live)
    ic.dark_matter = spheroid(halo, halo_others, p, n.halo, p.halo_truncation(), scale_of(halo),
                              p.softening_dark_matter, rng_halo);
  else
    out.static_potential.push_back(halo);
  const GalaxyModel model(p);
  const MomentTable table(model, std::min(p.disc_scale_length, p.gas_scale_length), o.eos.gamma);
  if (n.disc > 0) ic.stars = stellar_disc(model, table, n.disc, rng_disc);
  if (n.bulge > 0)
    ic.stars.append(spheroid(bulge, bulge_others, p, n.bulge, p.bulge_truncation * p.bulge_scale,
                             p.bulge_scale, p.softening_stars, rng_bulge));
  if (n.gas > 0) {
    o.eos.type = sph::EosType::adiabatic;
    gas_disc(model, table, n.gas, o, rng_gas, ic.gas);
  }
  to_centre_of_mass_frame(ic);
  number_particles(ic);
  // An open box well beyond the outermost particle.
  double L = 10 * p.disc_scale_length;
  const auto extend = [&L](const auto& c) {
    for (std::size_t i = 0; i < c.x.size(); ++i)
      L = std::max({L, std::abs(c.x[i]), std::abs(c.y[i]), std::abs(c.z[i])});
  };
  extend(ic.dark_matter), extend(ic.stars), extend(ic.gas);
  L *= 2;
  ic.box = sph::Box{{-L, -L, -L}, {L, L, L}, {false, false, false}};
  return out;
}

}  // namespace orbita::galaxy
