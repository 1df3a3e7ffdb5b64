// timeseries.h5: rows round-trip, are on disk after flush(), and resume truncates later rows.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "orbita/core/errors.hpp"
#include "orbita/io/timeseries.hpp"
#include "orbita/test_support/scratch.hpp"

namespace fs = std::filesystem;
using namespace orbita;

namespace {
Conserved diag(double t) {
  Conserved r;
  r.time = t;
  r.dt = 0.1;
  r.kinetic = 1 + t;
  r.potential = -2 - t;
  r.thermal = 0.5;
  r.momentum = Vec3(t, 0, 1e-15);
  r.angular_momentum = Vec3(0, 0, 3);
  return r;
}
io::OrbitsRow orbit(double t) {
  io::OrbitsRow o;
  o.time = t;
  o.position = {Vec3(0, 0, 0), Vec3(1 + t, 2, 3)};
  o.velocity = {Vec3(0, 0, 0), Vec3(0, 1, 0)};
  o.semi_major_axis = {NAN, 1.0 + t};
  o.eccentricity = {NAN, 0.1};
  o.inclination = {NAN, 0.2};
  o.longitude_of_node = {NAN, 0};
  o.argument_of_pericentre = {NAN, 0};
  o.mean_anomaly = {NAN, t};
  return o;
}
}  // namespace

TEST(Timeseries, RowsRoundTripAndResumeTruncates) {
  const fs::path dir = orbita_test::scratch_dir("ts");
  const fs::path p = dir / "timeseries.h5";
  {
    io::TimeseriesWriter w(p, UnitSystem::solar(), {"Sun", "Earth"}, "[run]\n");
    for (int i = 0; i < 10; ++i) {
      w.append(diag(i));
      w.append(orbit(i));
    }
    w.flush();
    // Flushed rows are readable while the writer is still open (a killed run keeps them).
    const auto t = io::read_timeseries(p);
    EXPECT_EQ(t.rows.size(), 10u);
  }
  auto t = io::read_timeseries(p);
  ASSERT_EQ(t.rows.size(), 10u);
  EXPECT_EQ(t.rows[3].kinetic, 4.0);
  EXPECT_EQ(t.rows[4].momentum, Vec3(4, 0, 1e-15));
  EXPECT_EQ(t.body_names, (std::vector<std::string>{"Sun", "Earth"}));
  ASSERT_EQ(t.position.size(), 10u);
  EXPECT_EQ(t.position[5][1], Vec3(6, 2, 3));
  EXPECT_EQ(t.semi_major_axis[7][1], 8.0);
  EXPECT_TRUE(std::isnan(t.eccentricity[7][0]));
  {
    io::TimeseriesWriter w(p, UnitSystem::solar(), {"Sun", "Earth"}, "[run]\n", true, 4.0);
    w.append(diag(5.5));
    w.append(orbit(5.5));
  }
  t = io::read_timeseries(p);
  ASSERT_EQ(t.rows.size(), 6u);  // rows 0..4 kept, then the new one
  EXPECT_EQ(t.rows.back().time, 5.5);
  EXPECT_EQ(t.orbit_time.size(), 6u);
  EXPECT_EQ(t.semi_major_axis.back()[1], 6.5);
  fs::remove_all(dir);
}

TEST(Timeseries, OrbitRowOfWrongWidthIsRejected) {
  const fs::path p = orbita_test::scratch_root() / "ts_w.h5";
  io::TimeseriesWriter w(p, UnitSystem::code(), {"A", "B", "C"}, "");
  EXPECT_THROW(w.append(orbit(0)), RunError);
  fs::remove(p);
}
