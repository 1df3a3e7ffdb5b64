#include "h5/h5.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/timeseries.hpp"

namespace orbita::io {

Timeseries read_timeseries(const std::filesystem::path& path) {
  h5::File f = h5::File::open_read(path);
  h5::Group root(f);
  Timeseries t;
  h5::Group d = root.open_group("diagnostics");
  t.rows.resize(d.read_doubles("time").size());
  for (const ConservedField& c : conserved_fields()) {
    if (!c.set) continue;
    const std::vector<double> v = d.read_doubles(c.name);
    if (v.size() != t.rows.size() * static_cast<std::size_t>(c.components))
      throw FileError(path.string() + ": /diagnostics/" + c.name + " has the wrong shape");
    for (std::size_t r = 0; r < t.rows.size(); ++r) c.set(t.rows[r], &v[r * c.components]);
  }
  if (!root.has("orbits")) return t;
  h5::Group o = root.open_group("orbits");
  t.body_names = o.read_strings("names");
  t.orbit_time = o.read_doubles("time");
  const std::size_t rows = t.orbit_time.size(), nb = t.body_names.size();
  const auto pos = o.read_doubles("position"), vel = o.read_doubles("velocity");
  const auto a = o.read_doubles("semi_major_axis"), e = o.read_doubles("eccentricity"),
             inc = o.read_doubles("inclination");
  if (pos.size() != rows * nb * 3)
    throw FileError(path.string() + ": /orbits/position has the wrong shape");
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<Vec3> p(nb), v(nb);
    for (std::size_t b = 0; b < nb; ++b) {
      const std::size_t k = (r * nb + b) * 3;
      p[b] = Vec3(pos[k], pos[k + 1], pos[k + 2]);
      v[b] = Vec3(vel[k], vel[k + 1], vel[k + 2]);
    }
    t.position.push_back(std::move(p));
    t.velocity.push_back(std::move(v));
    t.semi_major_axis.emplace_back(a.begin() + r * nb, a.begin() + (r + 1) * nb);
    t.eccentricity.emplace_back(e.begin() + r * nb, e.begin() + (r + 1) * nb);
    t.inclination.emplace_back(inc.begin() + r * nb, inc.begin() + (r + 1) * nb);
  }
  return t;
}

}  // namespace orbita::io
