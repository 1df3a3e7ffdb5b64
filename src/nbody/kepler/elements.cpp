// Osculating elements <-> Cartesian state (Murray & Dermott 1999, sec. 2.8). The eccentricity
// vector e = ((v^2 - mu/r) r - (r.v) v)/mu points to pericentre, h = r x v is normal to the orbit,
// n = z x h points to the ascending node, 1/a = 2/r - v^2/mu (vis-viva).
#include "orbita/nbody/elements.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "orbita/core/errors.hpp"

namespace orbita::nbody {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kCircular = 1e-14;    // e below this: pericentre undefined, omega := 0
constexpr double kEquatorial = 1e-14;  // sin(inc) below this: node undefined, Omega := 0

double wrap_2pi(double x) {
  x = std::fmod(x, kTwoPi);
  return x < 0.0 ? x + kTwoPi : x;
}

// Angle from unit vector `from` to vector `to`, measured positively about the unit normal `h`.
double angle_about(const Vec3& h, const Vec3& from, const Vec3& to) {
  return std::atan2(h.dot(from.cross(to)), from.dot(to));
}

}  // namespace

Elements cartesian_to_elements(double mu, const Vec3& r, const Vec3& v) {
  if (!(mu > 0.0)) throw InputError("cartesian_to_elements: mu must be > 0");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double rn = r.norm();
  const double v2 = v.squaredNorm();
  const Vec3 h = r.cross(v);
  const double hn = h.norm();
  const Vec3 evec = ((v2 - mu / rn) * r - r.dot(v) * v) / mu;

  Elements el;
  const double inv_a = 2.0 / rn - v2 / mu;
  el.a = inv_a == 0.0 ? std::numeric_limits<double>::infinity() : 1.0 / inv_a;
  if (!(rn > 0.0) || !(hn > 0.0)) {
    // Collision point or radial orbit: no orbital plane. a (if r > 0) and e = 1 are meaningful.
    el.e = rn > 0.0 ? 1.0 : nan;
    if (!(rn > 0.0)) el.a = nan;
    el.inc = el.Omega = el.omega = el.M = el.f = nan;
    return el;
  }
  const Vec3 hhat = h / hn;
  el.e = evec.norm();
  const double hxy = std::hypot(h.x(), h.y());
  el.inc = std::atan2(hxy, h.z());
  Vec3 node(1.0, 0.0, 0.0);
  if (hxy > kEquatorial * hn) {
    node = Vec3(-h.y(), h.x(), 0.0) / hxy;
    el.Omega = wrap_2pi(std::atan2(h.x(), -h.y()));
  }
  if (el.e > kCircular) {
    el.omega = wrap_2pi(angle_about(hhat, node, evec));
    el.f = angle_about(hhat, evec, r);
  } else {
    el.omega = 0.0;
    el.f = angle_about(hhat, node, r);
  }
  el.M = true_to_mean_anomaly(el.f, el.e);
  return el;
}

StateVector elements_to_cartesian(double mu, const Elements& el) {
  if (!(mu > 0.0)) throw InputError("elements_to_cartesian: mu must be > 0");
  if (!(el.e >= 0.0)) throw InputError("elements_to_cartesian: e must be >= 0");
  if (el.e == 1.0) throw InputError("elements_to_cartesian: parabolic orbit (e = 1) has no a");
  if (el.e < 1.0 && !(el.a > 0.0))
    throw InputError("elements_to_cartesian: a bound orbit (e < 1) needs a > 0");
  if (el.e > 1.0 && !(el.a < 0.0))
    throw InputError("elements_to_cartesian: a hyperbolic orbit (e > 1) needs a < 0");
  if (el.e > 1.0 && !(std::cos(el.f) > -1.0 / el.e))
    throw InputError("elements_to_cartesian: true anomaly beyond the hyperbola's asymptote");
  const double p = el.a * (1.0 - el.e * el.e);  // semi-latus rectum, > 0 in both cases
  const double cf = std::cos(el.f), sf = std::sin(el.f);
  const double rn = p / (1.0 + el.e * cf);
  const double cO = std::cos(el.Omega), sO = std::sin(el.Omega);
  const double co = std::cos(el.omega), so = std::sin(el.omega);
  const double ci = std::cos(el.inc), si = std::sin(el.inc);
  // Perifocal unit vectors: P towards pericentre, Q 90 degrees ahead in the orbital plane.
  const Vec3 P(cO * co - sO * so * ci, sO * co + cO * so * ci, so * si);
  const Vec3 Q(-cO * so - sO * co * ci, -sO * so + cO * co * ci, co * si);
  const double vscale = std::sqrt(mu / p);
  return {rn * (cf * P + sf * Q), vscale * (-sf * P + (el.e + cf) * Q)};
}

}  // namespace orbita::nbody
