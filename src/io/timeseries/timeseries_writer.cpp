// DIR/timeseries.h5. Rows are buffered and written + flushed to disk at least once a second of
// wall time (and at every explicit flush(): each snapshot, the end of the run), so a killed run
// keeps all but at most its last second, while a row per step stays cheap.
#include <algorithm>
#include <chrono>
#include <map>
#include <optional>

#include "orbita/core/errors.hpp"
#include "orbita/io/atomic_file.hpp"
#include "orbita/io/timeseries.hpp"
#include "snapshot/units_group.hpp"
#include "timeseries/disk_reserve.hpp"
#include "timeseries/extendible.hpp"

namespace orbita::io {

namespace {

// HDF5's clean-up at exit closes every file still open, and crashes on one whose writes failed
// (see ~TimeseriesWriter). Every other file is closed by its owner, so the clean-up is not
// installed: this runs before main, ahead of any other HDF5 call.
[[maybe_unused]] const bool kNoHdf5CleanupAtExit = [] { return H5dont_atexit() >= 0; }();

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

  void open(const std::filesystem::path& path, std::optional<double> t_resume);
  void maybe_flush() {
    if (std::chrono::steady_clock::now() - last_flush > std::chrono::seconds(1)) flush();
  }
  // Set when a write failed (full disk, file-size limit): the file is then left as the last
  // successful flush wrote it, and never touched again.
  bool failed = false;

  // An upper bound of what the next flush adds to the file: the chunks the buffered rows start
  // (chunk shapes as in extendible.cpp) and room for the chunk index and object headers.
  std::uint64_t bytes_to_flush() const {
    constexpr std::uint64_t kMetadata = 128 * 1024;
    std::uint64_t bytes = kMetadata;
    for (const auto* cols : {&diag, &orbits})
      for (const auto& [name, c] : *cols) {
        const std::uint64_t row = std::max<std::size_t>(c.ds.row_size(), 1);
        const std::uint64_t chunk_rows = std::max<std::uint64_t>(1, 8192 / row);
        const std::uint64_t rows = c.ds.rows(), add = c.buffer.size() / row;
        const std::uint64_t chunks =
            (rows + add + chunk_rows - 1) / chunk_rows - (rows + chunk_rows - 1) / chunk_rows;
        bytes += chunks * chunk_rows * row * sizeof(double);
      }
    return bytes;
  }

  void flush() {
    if (failed) throw FileError("cannot write " + file.name() + ": an earlier write failed");
    try {
      reserve_space(file, bytes_to_flush());
      for (auto* cols : {&diag, &orbits})
        for (auto& [name, c] : *cols) {
          c.ds.append(c.buffer.data(), c.buffer.size() / c.ds.row_size());
          c.buffer.clear();
        }
      file.flush();
    } catch (...) {
      failed = true;
      throw;
    }
    last_flush = std::chrono::steady_clock::now();
  }
};

namespace {

// How many leading rows have a time at or before t.
hsize_t rows_up_to(const std::vector<double>& times, double t) {
  hsize_t keep = 0;
  while (keep < times.size() && times[keep] <= t) ++keep;
  return keep;
}

// The /orbits datasets, one row per output time: the point masses' state and osculating elements.
void create_orbit_columns(h5::Group& root, const UnitSystem& u,
                          const std::vector<std::string>& body_names) {
  const hsize_t nb = body_names.size();
  h5::Group o = root.create_group("orbits");
  o.write_strings("names", body_names);
  o.dataset_attr("names", "units", "1");
  o.dataset_attr("names", "description", "Name of each point mass (the column order)");
  auto add = [&](const char* n, std::vector<hsize_t> inner, std::string units, const char* desc) {
    ExtendibleDataset(o, n, std::move(inner), units, desc);
  };
  add("time", {}, u.label(dim::time), "Simulated time of the row");
  add("position", {nb, 3}, u.label(dim::length), "Barycentric position of each point mass");
  add("velocity", {nb, 3}, u.label(dim::velocity), "Barycentric velocity of each point mass");
  add("semi_major_axis", {nb}, u.label(dim::length),
      "Osculating semi-major axis about body 0 (negative: hyperbolic)");
  add("eccentricity", {nb}, "1", "Osculating eccentricity about body 0");
  add("inclination", {nb}, "rad", "Osculating inclination to the reference plane");
  add("longitude_of_node", {nb}, "rad", "Longitude of the ascending node");
  add("argument_of_pericentre", {nb}, "rad", "Argument of pericentre");
  add("mean_anomaly", {nb}, "rad", "Mean anomaly (hyperbolic: hyperbolic mean anomaly)");
}

// Creates the file with its units, parameters and empty datasets under a temporary name and
// renames it into place once its layout is complete; rows are then appended in place.
void create_file(const std::filesystem::path& path, const UnitSystem& u,
                 const std::vector<std::string>& body_names, const std::string& scene_toml) {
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
      ExtendibleDataset(d, c.name, std::move(inner), u.label(c.dim), c.description);
    }
    if (!body_names.empty()) create_orbit_columns(root, u, body_names);
    f.flush();
  }
  tmp.commit();
}

}  // namespace

// Opens an existing file's columns; when resuming, drops the rows after t_resume.
void TimeseriesWriter::Impl::open(const std::filesystem::path& path,
                                  std::optional<double> t_resume) {
  file = h5::File::open_write(path);
  h5::Group root(file);
  h5::Group d = root.open_group("diagnostics");
  for (const ConservedField& c : conserved_fields())
    diag.emplace(c.name, Column{ExtendibleDataset(d, c.name), {}});
  if (t_resume) {
    diag_rows = rows_up_to(d.read_doubles("time"), *t_resume);
    for (auto& [n, c] : diag) c.ds.truncate(diag_rows);
  }
  if (!root.has("orbits")) return;
  h5::Group o = root.open_group("orbits");
  for (const auto& n : o.children())
    if (n != "names") orbits.emplace(n, Column{ExtendibleDataset(o, n), {}});
  if (t_resume) {
    const hsize_t keep = rows_up_to(o.read_doubles("time"), *t_resume);
    for (auto& [n, c] : orbits) c.ds.truncate(keep);
  }
}

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path, const UnitSystem& u,
                                   const std::vector<std::string>& body_names,
                                   const std::string& scene_toml, bool append, double t_resume)
    : impl_(std::make_unique<Impl>()) {
  impl_->n_bodies = body_names.size();
  if (append && std::filesystem::exists(path)) {
    impl_->open(path, t_resume);
    return;
  }
  create_file(path, u, body_names, scene_toml);
  impl_->open(path, std::nullopt);
}

TimeseriesWriter::~TimeseriesWriter() {
  try {
    if (!impl_->failed) impl_->flush();
  } catch (...) {
    // A destructor must not throw; the last rows are lost only if the disk failed.
  }
  // After a failed write HDF5 can neither flush nor close the file (H5Fclose fails, and the
  // library's own clean-up at exit then crashes on the half-closed file): its HDF5 objects are
  // left open, as its last successful flush wrote it, and the process ends without closing them;
  // the writer's own memory is freed.
  if (impl_->failed) {
    for (auto* cols : {&impl_->diag, &impl_->orbits})
      for (auto& [name, c] : *cols) c.ds.abandon();
    impl_->file.abandon();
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
