// read_gadget_ics: the header of the named part, then every part's particles, checked against
// NumPart_Total; Orbita's own files also give their domain and exact unit system.
#include <fmt/format.h>

#include "gadget/gadget_internal.hpp"
#include "orbita/core/errors.hpp"
#include "snapshot/units_group.hpp"

namespace orbita::io {

namespace {

Domain read_domain(const h5::Group& root) {
  const h5::Group h = root.open_group("Header");
  Domain d;
  const auto lo = h.attr_doubles("BoxLo"), hi = h.attr_doubles("BoxHi");
  const auto per = h.attr_doubles("Periodic");
  if (lo.size() != 3 || hi.size() != 3 || per.size() != 3)
    h.fail("attributes BoxLo, BoxHi and Periodic must have 3 entries");
  for (int a = 0; a < 3; ++a) d.lo[a] = lo[a], d.hi[a] = hi[a], d.periodic[a] = per[a] != 0;
  d.dim = static_cast<int>(h.attr_int("Dimension"));
  if (d.dim < 1 || d.dim > 3)
    h.fail(fmt::format("attribute Dimension = {} is not 1, 2 or 3", d.dim));
  return d;
}

}  // namespace

GadgetFile read_gadget_ics(const std::filesystem::path& path, const GadgetUnitsOverride& units) {
  GadgetFile out;
  out.path = path;
  gadget::Header first;
  {
    const h5::File f = h5::File::open_read(path);
    const h5::Group root(f);
    first = gadget::read_header(root);
    gadget::check_not_cosmological(root, first);
    out.format = gadget::detect_format(root);
    out.units = gadget::read_units(root, units, out.messages);
    if (out.format == IcFormat::orbita) {
      out.orbita_units = read_units_group(root);
      const h5::Group h = root.open_group("Header");
      if (h.has_attr("BoxLo")) out.domain = read_domain(root);
      if (root.has("Parameters")) {
        const h5::Group p = root.open_group("Parameters");
        for (const auto& name : p.attr_names())
          if (name != "resolved_scene_toml") out.parameters[name] = p.attr_string(name);
      }
      out.has_checkpoint = root.has("Checkpoint");
    }
  }
  out.time = first.time;
  out.box_size = first.box_size;
  out.parts = first.files > 1 ? gadget::part_paths(path, first.files)
                              : std::vector<std::filesystem::path>{path};
  for (const auto& part : out.parts) {
    const h5::File f = h5::File::open_read(part);
    const h5::Group root(f);
    const gadget::Header h = gadget::read_header(root);
    for (int t = 0; t < 6; ++t)
      gadget::read_particles(root, t, h.this_file[t], first.mass_table[t], out.types[t]);
  }
  for (int t = 0; t < 6; ++t)
    if (out.types[t].count != first.total[t])
      throw FileError(fmt::format(
          "{}: /Header NumPart_Total[{}] = {} (with NumPart_Total_HighWord), but the {} file "
          "part(s) hold {} particles of type {}",
          path.string(), t, first.total[t], out.parts.size(), out.types[t].count, t));
  return out;
}

}  // namespace orbita::io
