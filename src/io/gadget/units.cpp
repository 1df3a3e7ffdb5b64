// The units of a GADGET/SWIFT/Orbita file. In order: the scene's keys (each replaces the file's
// value), SWIFT's /Units U_L, U_M, U_t (Orbita writes them too; velocity = U_L/U_t), GADGET's
// UnitLength_in_cm, UnitMass_in_g, UnitVelocity_in_cm_per_s in /Units, /Header or /Parameters
// (GADGET-4 writes them into /Parameters), and last GADGET's defaults (kpc, 1e10 Msun, km/s).
#include <fmt/format.h>

#include "gadget/gadget_internal.hpp"

namespace orbita::io::gadget {

namespace {

struct Found {
  std::optional<double> length, mass, velocity;
  std::string source;
};

double positive_attr(const h5::Group& g, const std::string& name) {
  const double v = g.attr_doubles(name).at(0);
  if (!(v > 0)) g.fail(fmt::format("attribute {} = {} is not positive", name, v));
  return v;
}

Found from_file(const h5::Group& root) {
  Found f;
  if (root.has("Units")) {
    const h5::Group u = root.open_group("Units");
    const char* swift[3] = {"Unit length in cgs (U_L)", "Unit mass in cgs (U_M)",
                            "Unit time in cgs (U_t)"};
    if (u.has_attr(swift[0]) && u.has_attr(swift[1]) && u.has_attr(swift[2])) {
      f.length = positive_attr(u, swift[0]);
      f.mass = positive_attr(u, swift[1]);
      f.velocity = *f.length / positive_attr(u, swift[2]);
      f.source = "/Units (SWIFT)";
      return f;
    }
  }
  for (const char* group : {"Units", "Header", "Parameters"}) {
    if (!root.has(group)) continue;
    const h5::Group g = root.open_group(group);
    if (!g.has_attr("UnitLength_in_cm") && !g.has_attr("UnitMass_in_g") &&
        !g.has_attr("UnitVelocity_in_cm_per_s"))
      continue;
    for (const char* a : {"UnitLength_in_cm", "UnitMass_in_g", "UnitVelocity_in_cm_per_s"})
      if (!g.has_attr(a))
        g.fail(fmt::format("missing attribute {} (the other units are there)", a));
    f.length = positive_attr(g, "UnitLength_in_cm");
    f.mass = positive_attr(g, "UnitMass_in_g");
    f.velocity = positive_attr(g, "UnitVelocity_in_cm_per_s");
    f.source = std::string("/") + group;
    return f;
  }
  return f;
}

}  // namespace

FileUnits read_units(const h5::Group& root, const GadgetUnitsOverride& scene,
                     std::vector<std::string>& messages) {
  const Found f = from_file(root);
  FileUnits u;
  u.length_cgs = scene.length_cgs.value_or(f.length.value_or(kGadgetLengthCgs));
  u.mass_cgs = scene.mass_cgs.value_or(f.mass.value_or(kGadgetMassCgs));
  u.velocity_cgs = scene.velocity_cgs.value_or(f.velocity.value_or(kGadgetVelocityCgs));
  const bool all_scene = scene.length_cgs && scene.mass_cgs && scene.velocity_cgs;
  if (all_scene)
    u.source = "scene";
  else if (!f.source.empty())
    u.source = f.source +
               (scene.length_cgs || scene.mass_cgs || scene.velocity_cgs ? " and the scene" : "");
  else
    u.source = "GADGET defaults";
  if (f.source.empty() && !all_scene)
    messages.push_back(fmt::format(
        "{}: no units in the file (/Units, /Header or /Parameters UnitLength_in_cm, "
        "UnitMass_in_g, UnitVelocity_in_cm_per_s): assumed GADGET's defaults for those the scene "
        "does not give (kpc = {:g} cm, 1e10 Msun = {:g} g, km/s); [setup] length_cgs, mass_cgs "
        "and velocity_cgs set them",
        root.file(), kGadgetLengthCgs, kGadgetMassCgs));
  return u;
}

}  // namespace orbita::io::gadget
