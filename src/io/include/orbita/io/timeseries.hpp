#pragma once
// The run's time series, DIR/timeseries.h5: one extendible file, flushed after every row so a
// killed run keeps what it had. /diagnostics (conserved quantities) and /orbits (point masses).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "orbita/core/conserved.hpp"
#include "orbita/core/particles.hpp"
#include "orbita/core/units.hpp"

namespace orbita::io {

// One row of /orbits: per body position, velocity and osculating elements (heliocentric about
// body 0, or about the system's centre of mass for a single body).
struct OrbitsRow {
  double time = 0;
  std::vector<Vec3> position, velocity;
  std::vector<double> semi_major_axis, eccentricity, inclination;
  std::vector<double> longitude_of_node, argument_of_pericentre, mean_anomaly;
};

class TimeseriesWriter {
 public:
  // Creates the file (atomically: temporary name, then rename) with the run's units and
  // parameters. `n_bodies` fixes the /orbits width (0: no /orbits group). With `append`, reopens
  // an existing file (resume) and truncates rows after `t_resume`.
  TimeseriesWriter(const std::filesystem::path& path, const UnitSystem& units,
                   const std::vector<std::string>& body_names, const std::string& scene_toml,
                   bool append = false, double t_resume = 0.0);
  ~TimeseriesWriter();
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

  void append(const Conserved& d);
  void append(const OrbitsRow& o);  // bodies must match the names given at creation
  void flush();
  std::size_t rows() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct Timeseries {
  std::vector<Conserved> rows;  // /diagnostics
  std::vector<std::string> body_names;
  std::vector<double> orbit_time;
  // [row][body]
  std::vector<std::vector<Vec3>> position, velocity;
  std::vector<std::vector<double>> semi_major_axis, eccentricity, inclination;
};

Timeseries read_timeseries(const std::filesystem::path& path);

}  // namespace orbita::io
