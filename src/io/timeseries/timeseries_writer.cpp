// DIR/timeseries.h5. Rows are buffered and written + flushed to disk at least once a second of
// wall time (and at every explicit flush(): each snapshot, the end of the run), so a killed run
// keeps all but at most its last second, while a row per step stays cheap.
#include <chrono>
#include <map>

#include "orbita/core/errors.hpp"
#include "orbita/io/atomic_file.hpp"
#include "orbita/io/timeseries.hpp"
#include "snapshot/units_group.hpp"
#include "timeseries/extendible.hpp"

namespace orbita::io {

namespace {
struct Column {
  ExtendibleDataset ds;
  std::vector<double> buffer;
};
}  // namespace

struct TimeseriesWriter::Impl {
  h5::File file;
  std::map<std::string, Column> diag, orbits;
  std::size_t n_bodies = 0;
  std::size_t diag_rows = 0;
  std::chrono::steady_clock::time_point last_flush = std::chrono::steady_clock::now();

  void maybe_flush() {
    if (std::chrono::steady_clock::now() - last_flush > std::chrono::seconds(1)) flush();
  }
  void flush() {
    for (auto* cols : {&diag, &orbits})
      for (auto& [name, c] : *cols) {
        c.ds.append(c.buffer.data(), c.buffer.size() / c.ds.row_size());
        c.buffer.clear();
      }
    file.flush();
    last_flush = std::chrono::steady_clock::now();
  }
};

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path, const UnitSystem& u,
                                   const std::vector<std::string>& body_names,
                                   const std::string& scene_toml, bool append, double t_resume)
    : impl_(std::make_unique<Impl>()) {
  auto& m = *impl_;
  m.n_bodies = body_names.size();
  const hsize_t nb = m.n_bodies;
  if (append && std::filesystem::exists(path)) {
    m.file = h5::File::open_write(path);
    h5::Group root(m.file);
    h5::Group d = root.open_group("diagnostics");
    for (const ConservedField& c : conserved_fields())
      m.diag.emplace(c.name, Column{ExtendibleDataset(d, c.name), {}});
    const auto times = d.read_doubles("time");
    hsize_t keep = 0;
    while (keep < times.size() && times[keep] <= t_resume) ++keep;
    for (auto& [n, c] : m.diag) c.ds.truncate(keep);
    m.diag_rows = keep;
    if (root.has("orbits")) {
      h5::Group o = root.open_group("orbits");
      for (const auto& n : o.children())
        if (n != "names") m.orbits.emplace(n, Column{ExtendibleDataset(o, n), {}});
      const auto ot = o.read_doubles("time");
      hsize_t okeep = 0;
      while (okeep < ot.size() && ot[okeep] <= t_resume) ++okeep;
      for (auto& [n, c] : m.orbits) c.ds.truncate(okeep);
    }
    return;
  }
  {
    // Created under a temporary name and renamed once its layout is complete; rows are then
    // appended in place.
    AtomicFile tmp(path);
    {
      h5::File f = h5::File::create(tmp.temp_path());
      h5::Group root(f);
      write_units_group(root, u);
      root.create_group("Parameters").attr("resolved_scene_toml", scene_toml);
      h5::Group d = root.create_group("diagnostics");
      for (const ConservedField& c : conserved_fields()) {
        std::vector<hsize_t> inner;
        if (c.components > 1) inner.push_back(static_cast<hsize_t>(c.components));
        m.diag.emplace(c.name, Column{ExtendibleDataset(d, c.name, std::move(inner), u.label(c.dim),
                                                        c.description),
                                      {}});
      }
      const std::string tl = u.label(dim::time);
      if (nb > 0) {
        h5::Group o = root.create_group("orbits");
        o.write_strings("names", body_names);
        o.dataset_attr("names", "units", "1");
        o.dataset_attr("names", "description", "Name of each point mass (the column order)");
        auto addo = [&](const char* n, std::vector<hsize_t> inner, std::string units,
                        const char* desc) {
          m.orbits.emplace(n, Column{ExtendibleDataset(o, n, std::move(inner), units, desc), {}});
        };
        addo("time", {}, tl, "Simulated time of the row");
        addo("position", {nb, 3}, u.label(dim::length), "Barycentric position of each point mass");
        addo("velocity", {nb, 3}, u.label(dim::velocity),
             "Barycentric velocity of each point mass");
        addo("semi_major_axis", {nb}, u.label(dim::length),
             "Osculating semi-major axis about body 0 (negative: hyperbolic)");
        addo("eccentricity", {nb}, "1", "Osculating eccentricity about body 0");
        addo("inclination", {nb}, "rad", "Osculating inclination to the reference plane");
        addo("longitude_of_node", {nb}, "rad", "Longitude of the ascending node");
        addo("argument_of_pericentre", {nb}, "rad", "Argument of pericentre");
        addo("mean_anomaly", {nb}, "rad", "Mean anomaly (hyperbolic: hyperbolic mean anomaly)");
      }
      m.diag.clear();
      m.orbits.clear();
      f.flush();
    }
    tmp.commit();
  }
  // Re-open the renamed file for appending.
  m.file = h5::File::open_write(path);
  h5::Group root(m.file);
  h5::Group d = root.open_group("diagnostics");
  for (const auto& n : d.children()) m.diag.emplace(n, Column{ExtendibleDataset(d, n), {}});
  if (nb > 0) {
    h5::Group o = root.open_group("orbits");
    for (const auto& n : o.children())
      if (n != "names") m.orbits.emplace(n, Column{ExtendibleDataset(o, n), {}});
  }
}

TimeseriesWriter::~TimeseriesWriter() {
  try {
    impl_->flush();
  } catch (...) {
    // A destructor must not throw; the last rows are lost only if the disk failed.
  }
}

void TimeseriesWriter::append(const Conserved& r) {
  double v[3];
  for (const ConservedField& f : conserved_fields()) {
    f.get(r, v);
    auto& b = impl_->diag.at(f.name).buffer;
    b.insert(b.end(), v, v + f.components);
  }
  ++impl_->diag_rows;
  impl_->maybe_flush();
}

void TimeseriesWriter::append(const OrbitsRow& r) {
  auto& m = *impl_;
  if (m.orbits.empty()) return;
  if (r.position.size() != m.n_bodies)
    throw RunError("time series: orbit row has " + std::to_string(r.position.size()) +
                   " bodies, file has " + std::to_string(m.n_bodies));
  m.orbits.at("time").buffer.push_back(r.time);
  auto vecs = [&](const char* n, const std::vector<Vec3>& v) {
    auto& b = m.orbits.at(n).buffer;
    for (const auto& x : v) b.insert(b.end(), {x.x(), x.y(), x.z()});
  };
  auto scal = [&](const char* n, const std::vector<double>& v) {
    auto& b = m.orbits.at(n).buffer;
    b.insert(b.end(), v.begin(), v.end());
    b.resize(b.size() + m.n_bodies - v.size(), std::numeric_limits<double>::quiet_NaN());
  };
  vecs("position", r.position);
  vecs("velocity", r.velocity);
  scal("semi_major_axis", r.semi_major_axis);
  scal("eccentricity", r.eccentricity);
  scal("inclination", r.inclination);
  scal("longitude_of_node", r.longitude_of_node);
  scal("argument_of_pericentre", r.argument_of_pericentre);
  scal("mean_anomaly", r.mean_anomaly);
  m.maybe_flush();
}

void TimeseriesWriter::flush() {
  impl_->flush();
}
std::size_t TimeseriesWriter::rows() const {
  return impl_->diag_rows;
}

}  // namespace orbita::io
