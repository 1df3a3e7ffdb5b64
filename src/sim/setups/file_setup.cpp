// [setup] type = "file": the keys, the file, the run's units, the box, the particles and the
// original run's checkpoint (file_setup.hpp).
#include "setups/file_setup.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "orbita/core/errors.hpp"
#include "orbita/io/checkpoint.hpp"
#include "setups/file_particles.hpp"
#include "setups/file_units.hpp"

namespace orbita::sim {

namespace {

CollisionlessType read_type_target(Section& s, const char* key) {
  return s.choice<CollisionlessType>(
      key, "stars",
      {{"stars", CollisionlessType::stars}, {"dark_matter", CollisionlessType::dark_matter}});
}

// Orbita's own domain as written; else periodic [0, BoxSize)^3 when asked, else open (its bounds
// the particles' extent, for reference only).
sph::Box file_box(Section& s, const io::GadgetFile& f, const Conversion& c) {
  const bool periodic = s.boolean("periodic", f.domain && f.domain->any_periodic());
  sph::Box b;
  if (f.domain && periodic) {
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = f.domain->lo[a] * c.length, b.hi[a] = f.domain->hi[a] * c.length;
      b.periodic[a] = f.domain->periodic[a];
    }
    return b;
  }
  if (periodic) {
    if (!(f.box_size > 0)) s.report("periodic", f.path.string() + ": /Header BoxSize is 0");
    const double L = f.box_size > 0 ? f.box_size * c.length : 1.0;
    return sph::Box{{0, 0, 0}, {L, L, L}, {true, true, true}};
  }
  b.lo = {0, 0, 0}, b.hi = {0, 0, 0};
  bool first = true;
  for (const auto& t : f.types)
    for (std::size_t i = 0; i < t.count; ++i)
      for (int a = 0; a < 3; ++a) {
        const double x = t.pos[3 * i + a] * c.length;
        b.lo[a] = first ? x : std::min(b.lo[a], x);
        b.hi[a] = first ? x : std::max(b.hi[a], x);
        first = a == 2 ? false : first;
      }
  return b;
}

// The original run's state, when the file is an Orbita snapshot with one and the units agree.
std::optional<State> file_checkpoint(Section& s, const io::GadgetFile& f, const Conversion& c,
                                     std::vector<std::string>& messages) {
  const bool wanted = s.boolean("checkpoint", true);
  if (f.format != io::IcFormat::orbita || !f.has_checkpoint || !wanted) return std::nullopt;
  if (!c.identity()) {
    messages.push_back(
        "the file's /Checkpoint is not used: the scene's [units] differ from the "
        "file's; the run starts from the particles");
    return std::nullopt;
  }
  io::Checkpoint ck = io::read_checkpoint(f.path);
  ck.state.erase("orbita_step");
  ck.state.erase("orbita_e0");
  return ck.state;
}

}  // namespace

FileSetup read_file_setup(Section s, sph::SphOptions& o, const std::filesystem::path& scene_dir,
                          std::optional<UnitSystem> scene_units) {
  const std::filesystem::path given = s.string("path");
  io::GadgetUnitsOverride over;
  over.length_cgs = s.optional_number("length_cgs", Bounds::positive());
  over.mass_cgs = s.optional_number("mass_cgs", Bounds::positive());
  over.velocity_cgs = s.optional_number("velocity_cgs", Bounds::positive());
  const CollisionlessType type2 = read_type_target(s, "type2");
  const CollisionlessType type3 = read_type_target(s, "type3");
  const auto eps_dm = s.optional_number("softening_dark_matter", Bounds::positive());
  const auto eps_stars = s.optional_number("softening_stars", Bounds::positive());
  GasChoices gas;
  gas.u = s.optional_number("u", Bounds::non_negative());
  const std::filesystem::path path = given.is_absolute() ? given : scene_dir / given;

  FileSetup out;
  out.path = path;
  const io::GadgetFile f = io::read_gadget_ics(path, over);
  out.messages = f.messages;
  out.file_units = file_unit_system(f);
  out.run_units = scene_units.value_or(out.file_units);
  const Conversion c = conversion(f.units, out.run_units);
  out.messages.push_back(fmt::format(
      "{} ({} file, {} particles): units from {}: length {:g} cm, mass {:g} g, velocity {:g} "
      "cm/s; run units {}",
      path.string(), io::format_name(f.format),
      f.types[0].count + f.types[1].count + f.types[2].count + f.types[3].count + f.types[4].count +
          f.types[5].count,
      f.units.source, f.units.length_cgs, f.units.mass_cgs, f.units.velocity_cgs,
      out.run_units.name));

  sph::InitialConditions& ic = out.ic;
  ic.dim = f.domain ? f.domain->dim : 3;
  ic.box = file_box(s, f, c);
  gas.dim = ic.dim;
  ic.gas = file_gas(f, c, o, gas, ic.box, out.messages);
  ic.dark_matter =
      file_collisionless(f, c, CollisionlessType::dark_matter, type2, type3, eps_dm, out.messages);
  ic.stars =
      file_collisionless(f, c, CollisionlessType::stars, type2, type3, eps_stars, out.messages);
  out.bodies = file_bodies(f, c);
  out.checkpoint = file_checkpoint(s, f, c, out.messages);
  if (out.checkpoint) out.origin_parameters = f.parameters;
  if (!out.checkpoint && f.time != 0)
    out.messages.push_back(fmt::format(
        "the run starts at t = 0 (the file's Time = {:g} is not carried over)", f.time));
  return out;
}

}  // namespace orbita::sim
