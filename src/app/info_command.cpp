// `orbita info FILE.h5`: what a snapshot or time series holds.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <new>

#include "commands.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/io/timeseries.hpp"

namespace orbita::app {

namespace {

void print_group(const char* title, const io::ParticleGroup& g) {
  fmt::print("{}: {} particles\n", title, g.count);
  for (const auto& d : g.fields) {
    double lo = 0, hi = 0;
    if (!d.values.empty()) {
      auto [a, b] = std::minmax_element(d.values.begin(), d.values.end());
      lo = *a;
      hi = *b;
    }
    fmt::print("  {:<16} x{}  [{:.4g}, {:.4g}] {}  - {}\n", d.info.name, d.components, lo, hi,
               d.units, d.info.description);
  }
  if (!g.names.empty()) {
    std::string names;
    for (const auto& n : g.names) names += (names.empty() ? "" : ", ") + n;
    fmt::print("  Names: {}\n", names);
  }
}

// Reads `file` with `read`; any failure (a damaged file) becomes a FileError naming the file and
// the reason, whatever the reader threw.
template <class Read>
auto read_or_fail(const std::filesystem::path& file, Read read) {
  const std::string name = file.string();
  auto named = [&](const std::string& why) {
    return why.find(name) == std::string::npos ? name + ": " + why : why;
  };
  if (!std::filesystem::exists(file)) throw FileError(name + ": no such file");
  try {
    return read(file);
  } catch (const InputError& e) {
    throw FileError(named(e.what()));
  } catch (const std::bad_alloc&) {
    throw FileError(name + ": cannot be read (a dataset's size is beyond memory: damaged file?)");
  } catch (const std::exception& e) {
    throw FileError(named(std::string("cannot be read: ") + e.what()));
  }
}

}  // namespace

int info_command(const std::filesystem::path& file) {
  if (file.filename() == "timeseries.h5") {
    const io::Timeseries t = read_or_fail(file, io::read_timeseries);
    fmt::print("{}: time series, {} rows", file.string(), t.rows.size());
    if (!t.rows.empty())
      fmt::print(" from t = {:.6g} to {:.6g}", t.rows.front().time, t.rows.back().time);
    fmt::print("\n");
    if (!t.rows.empty() && t.rows.front().total() != 0) {
      const double e0 = t.rows.front().total();
      double worst = 0;
      for (const Conserved& r : t.rows) worst = std::max(worst, std::abs((r.total() - e0) / e0));
      fmt::print("  max |dE/E0| = {:.3e}\n", worst);
    }
    if (!t.body_names.empty()) {
      fmt::print("  orbits: {} rows of {} bodies\n", t.orbit_time.size(), t.body_names.size());
      for (std::size_t b = 1; b < t.body_names.size() && !t.semi_major_axis.empty(); ++b)
        fmt::print("    {:<12} a = {:.6g}  e = {:.4f}  (last row)\n", t.body_names[b],
                   t.semi_major_axis.back()[b], t.eccentricity.back()[b]);
    }
    return 0;
  }
  const io::Snapshot s = read_or_fail(file, io::read_snapshot);
  fmt::print("{}: snapshot at t = {:.6g} ({:.6g} {}), step {}\n", file.string(), s.time,
             s.units.display_time(s.time), s.units.display_time_label, s.step);
  fmt::print("units: {} (L = {:.6g} cm, M = {:.6g} g, T = {:.6g} s, G = 1)\n", s.units.name,
             s.units.length_cgs, s.units.mass_cgs, s.units.time_cgs);
  print_group("gas (PartType0)", s.gas);
  print_group("point masses (PartType5)", s.points);
  fmt::print("parameters: {} keys{}\n", s.parameters.size(),
             s.checkpoint.empty() ? "" : "; checkpoint present (resumable)");
  for (const auto& [k, v] : s.parameters) fmt::print("  {} = {}\n", k, v);
  return 0;
}

}  // namespace orbita::app
