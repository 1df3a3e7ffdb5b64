#include "setups/file_particles.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"
#include "setups/estimates.hpp"

namespace orbita::sim {

namespace {

constexpr double kSwiftCubicGamma = 1.825742;  // SWIFT: kernel support H = gamma h (3D cubic)

double support_radius(kernels::KernelKind k) {
  return kernels::with_kernel(k, [](auto kernel) { return decltype(kernel)::radius; });
}

// The factor from the file's smoothing lengths to Orbita's h (see file_particles.hpp).
double h_factor(const io::GadgetFile& f, const io::GadgetParticles& gas, double support) {
  if (f.format == io::IcFormat::orbita) return 1.0;
  if (gas.h_dataset == "SmoothingLengths") return kSwiftCubicGamma / support;
  return 1.0 / support;
}

}  // namespace

sph::GasState file_gas(const io::GadgetFile& f, const Conversion& c, const sph::SphOptions& o,
                       const GasChoices& choices, const sph::Box& box,
                       std::vector<std::string>& messages) {
  const io::GadgetParticles& p = f.types[0];
  const std::size_t n = p.count;
  sph::GasState g;
  g.resize(n);
  if (n == 0) return g;
  if (p.u.empty() && !choices.u && o.eos.evolves_u())
    throw FileError(f.path.string() +
                    ": missing dataset InternalEnergy (or InternalEnergies) (in /PartType0); an "
                    "adiabatic gas needs it, or a uniform [setup] u");
  for (std::size_t i = 0; i < n; ++i) {
    g.id[i] = p.ids[i];
    g.x[i] = p.pos[3 * i] * c.length, g.y[i] = p.pos[3 * i + 1] * c.length;
    g.z[i] = p.pos[3 * i + 2] * c.length;
    g.vx[i] = p.vel[3 * i] * c.velocity, g.vy[i] = p.vel[3 * i + 1] * c.velocity;
    g.vz[i] = p.vel[3 * i + 2] * c.velocity;
    g.m[i] = p.mass[i] * c.mass;
    g.u[i] = p.u.empty() ? choices.u.value_or(0.0) : p.u[i] * c.specific_energy;
    g.omega[i] = 1.0;
    g.ax[i] = g.ay[i] = g.az[i] = 0.0;
  }
  const double R = support_radius(o.kernel), d = choices.dim;
  if (!p.h.empty()) {
    const double k = h_factor(f, p, R) * c.length;
    for (std::size_t i = 0; i < n; ++i) g.h[i] = p.h[i] * k;
  } else if (!p.rho.empty()) {
    for (std::size_t i = 0; i < n; ++i)
      g.h[i] = o.eta * std::pow(g.m[i] / (p.rho[i] * c.density), 1.0 / d);
    messages.push_back("gas: no SmoothingLength in the file: h = eta (m/rho)^(1/d) from Density");
  } else {
    g.h = neighbour_smoothing_lengths(g, box, choices.dim, o.eta, R);
    messages.push_back(
        "gas: no SmoothingLength or Density in the file: h from the distance to the k-th "
        "nearest neighbour");
  }
  for (std::size_t i = 0; i < n; ++i)
    g.rho[i] = p.rho.empty() ? g.m[i] * std::pow(o.eta / g.h[i], d) : p.rho[i] * c.density;
  return g;
}

CollisionlessParticles file_collisionless(const io::GadgetFile& f, const Conversion& c,
                                          CollisionlessType which, CollisionlessType type2,
                                          CollisionlessType type3, std::optional<double> softening,
                                          std::vector<std::string>& messages) {
  CollisionlessParticles out;
  const double missing = std::numeric_limits<double>::quiet_NaN();
  bool any_missing = false;
  for (int t = 1; t <= 4; ++t) {
    const CollisionlessType to = t == 1   ? CollisionlessType::dark_matter
                                 : t == 2 ? type2
                                 : t == 3 ? type3
                                          : CollisionlessType::stars;
    if (to != which) continue;
    const io::GadgetParticles& p = f.types[t];
    const std::size_t base = out.size();
    out.resize(base + p.count);
    for (std::size_t i = 0; i < p.count; ++i) {
      const std::size_t k = base + i;
      out.id[k] = p.ids[i];
      out.x[k] = p.pos[3 * i] * c.length, out.y[k] = p.pos[3 * i + 1] * c.length;
      out.z[k] = p.pos[3 * i + 2] * c.length;
      out.vx[k] = p.vel[3 * i] * c.velocity, out.vy[k] = p.vel[3 * i + 1] * c.velocity;
      out.vz[k] = p.vel[3 * i + 2] * c.velocity;
      out.ax[k] = out.ay[k] = out.az[k] = out.phi[k] = 0.0;
      out.m[k] = p.mass[i] * c.mass;
      out.eps[k] = p.softening.empty() ? missing : p.softening[i] * c.length;
      any_missing = any_missing || p.softening.empty();
    }
  }
  if (out.size() == 0 || !any_missing) return out;
  double eps = softening.value_or(0.0);
  if (!softening) {
    eps = default_softening(out);
    messages.push_back(fmt::format(
        "{}: no Softenings in the file nor [setup] softening_{}: softening (kernel h) {:.6g}, half "
        "the mean interparticle spacing inside the half-mass radius",
        type_name(which), type_name(which), eps));
  }
  for (double& e : out.eps)
    if (std::isnan(e)) e = eps;
  return out;
}

PointMasses file_bodies(const io::GadgetFile& f, const Conversion& c) {
  const io::GadgetParticles& p = f.types[5];
  PointMasses b;
  for (std::size_t i = 0; i < p.count; ++i) {
    const std::string name = p.names.empty() ? fmt::format("point{}", p.ids[i]) : p.names[i];
    const double radius = p.radius.empty() ? 0.0 : p.radius[i] * c.length;
    b.add(name, p.mass[i] * c.mass, radius,
          Vec3(p.pos[3 * i], p.pos[3 * i + 1], p.pos[3 * i + 2]) * c.length,
          Vec3(p.vel[3 * i], p.vel[3 * i + 1], p.vel[3 * i + 2]) * c.velocity);
    b.id.back() = p.ids[i];
  }
  return b;
}

}  // namespace orbita::sim
