// [[bodies]] -> barycentric PointMasses.
#include <cmath>
#include <numbers>
#include <set>

#include "orbita/nbody/elements.hpp"
#include "orbita/nbody/options.hpp"

namespace orbita::nbody {

namespace {

enum class Frame { barycentric, heliocentric };
enum class AngleUnit { deg, rad };

const char* const kElementKeys[] = {"a", "e", "inc", "Omega", "omega", "M", "f"};

bool has_elements(const Section& b) {
  for (const char* k : kElementKeys)
    if (b.has(k)) return true;
  return false;
}

// Relative state of body i about body 0 from its elements, mu = G (m0 + m).
StateVector state_from_elements(Section& b, double mu) {
  const AngleUnit unit =
      b.choice<AngleUnit>("angles", "deg", {{"deg", AngleUnit::deg}, {"rad", AngleUnit::rad}});
  const double k = unit == AngleUnit::deg ? std::numbers::pi / 180.0 : 1.0;
  Elements el;
  el.a = b.number("a");
  el.e = b.number("e", 0.0, Bounds::non_negative());
  el.inc = k * b.number("inc", 0.0);
  el.Omega = k * b.number("Omega", 0.0);
  el.omega = k * b.number("omega", 0.0);
  if (b.has("M") && b.has("f"))
    b.report("f", "give either the mean anomaly M or the true anomaly f");
  if (el.e == 1.0) b.report("e", "parabolic orbits (e = 1) need position and velocity");
  if (el.e < 1.0 && !(el.a > 0.0)) b.report("a", "a bound orbit (e < 1) needs a > 0");
  if (el.e > 1.0 && !(el.a < 0.0)) b.report("a", "a hyperbolic orbit (e > 1) needs a < 0");
  if (b.has("f")) {
    el.f = k * b.number("f");
    if (el.e > 1.0 && !(std::cos(el.f) > -1.0 / el.e))
      b.report("f", "true anomaly beyond the asymptote of the hyperbola");
  } else {
    el.f = mean_to_true_anomaly(k * b.number("M", 0.0), el.e);
  }
  // Reading goes on without an orbit; the scene is refused at the end.
  if (b.has_problems()) return {Vec3::Zero(), Vec3::Zero()};
  return elements_to_cartesian(mu, el);
}

// Bodies that touch (radii) or sit at the same point cannot be integrated: refused at the key.
void check_separations(std::vector<Section>& tables, const PointMasses& b) {
  for (std::size_t j = 1; j < b.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      const double d = (b.pos[j] - b.pos[i]).norm();
      const std::string other = "body " + std::to_string(i) + " ('" + b.name[i] + "')";
      if (d == 0.0)
        tables[j].report("position", "at the same position as " + other);
      else if (d <= b.radius[i] + b.radius[j])
        tables[j].report("radius", "overlaps " + other + ": distance " + std::to_string(d) +
                                       " <= sum of radii " +
                                       std::to_string(b.radius[i] + b.radius[j]));
    }
}

}  // namespace

PointMasses read_bodies(Section root, const Options& opts) {
  auto tables = root.array_of_tables("bodies");
  if (tables.empty()) {
    root.report("bodies", "at least one [[bodies]] table is required");
    return {};
  }
  PointMasses out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < tables.size(); ++i) {
    Section& b = tables[i];
    std::string name = b.string("name", "body" + std::to_string(i));
    if (!names.insert(name).second) b.report("name", "duplicate body name '" + name + "'");
    double m = b.number("mass", Bounds::non_negative());
    const double radius = b.number("radius", 0.0, Bounds::non_negative());
    if (i == 0 && !(m > 0.0)) {
      b.report("mass", "body 0 is the central body and needs mass > 0");
      m = 1.0;  // reading goes on; the scene is refused at the end
    }
    Vec3 x = Vec3::Zero(), v = Vec3::Zero();
    const bool cartesian = b.has("position") || b.has("velocity");
    if (cartesian && has_elements(b))
      b.report("position", "give either position + velocity or orbital elements, not both");
    if (has_elements(b) && i == 0) {
      b.report("a", "body 0 is the centre of the elements and cannot have elements");
    } else if (has_elements(b)) {
      const Frame frame =
          b.choice<Frame>("frame", "heliocentric", {{"heliocentric", Frame::heliocentric}});
      (void)frame;  // elements are always relative to body 0
      const StateVector s = state_from_elements(b, opts.G * (out.mass[0] + m));
      x = out.pos[0] + s.r;
      v = out.vel[0] + s.v;
    } else if (cartesian || i > 0) {
      const Frame frame = b.choice<Frame>(
          "frame", "barycentric",
          {{"barycentric", Frame::barycentric}, {"heliocentric", Frame::heliocentric}});
      x = b.vec3("position");
      v = b.vec3("velocity");
      if (frame == Frame::heliocentric && i > 0) {
        x += out.pos[0];
        v += out.vel[0];
      }
    }
    out.add(std::move(name), m, radius, x, v);
  }
  bool bad = false;
  for (const auto& t : tables) bad = bad || t.has_problems();
  if (!bad) check_separations(tables, out);
  // Move to the barycentre: subtract the centre-of-mass position and velocity.
  double mtot = 0.0;
  Vec3 xc = Vec3::Zero(), vc = Vec3::Zero();
  for (std::size_t i = 0; i < out.size(); ++i) {
    mtot += out.mass[i];
    xc += out.mass[i] * out.pos[i];
    vc += out.mass[i] * out.vel[i];
  }
  xc /= mtot;
  vc /= mtot;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out.pos[i] -= xc;
    out.vel[i] -= vc;
  }
  return out;
}

}  // namespace orbita::nbody
