// yt's Gadget HDF5 frontend opens an Orbita snapshot with gas, dark matter, stars and point
// masses, and reads every type's coordinates, velocities and masses in the right units
// (tests/io/check_yt.py, run with /usr/bin/python3; skipped when yt is not importable).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "orbita/core/collisionless.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/test_support/scratch.hpp"

namespace fs = std::filesystem;
using namespace orbita;

namespace {

bool have_yt() {
  return std::system("/usr/bin/python3 -c 'import yt' > /dev/null 2>&1") == 0;
}

template <class P>
void fill(P& p, std::size_t n, double offset, double mass) {
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.id[i] = static_cast<std::uint64_t>(offset * 1000) + i;
    p.x[i] = offset + 0.37 * static_cast<double>(i);
    p.y[i] = -offset + 0.11 * static_cast<double>(i * i % 7);
    p.z[i] = 0.05 * static_cast<double>(i) - 1.0;
    p.m[i] = mass * (1.0 + 0.01 * static_cast<double>(i));
    p.vx[i] = 0.3 - 0.01 * static_cast<double>(i), p.vy[i] = offset, p.vz[i] = -0.2;
  }
}

void list(std::ofstream& out, const std::string& field, const std::vector<double>& x,
          const std::vector<double>& y, const std::vector<double>& z) {
  out.precision(17);
  out << field;
  for (std::size_t i = 0; i < x.size(); ++i) out << ' ' << x[i] << ' ' << y[i] << ' ' << z[i];
  out << '\n';
}

template <class P>
void list(std::ofstream& out, const char* type, const P& p) {
  list(out, std::string(type) + "/Coordinates", p.x, p.y, p.z);
  list(out, std::string(type) + "/Velocities", p.vx, p.vy, p.vz);
  out << type << "/Masses";
  for (double v : p.m) out << ' ' << v;
  out << '\n';
}

void list_points(std::ofstream& out, const PointMasses& p) {
  std::vector<double> c[6];
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int a = 0; a < 3; ++a) c[a].push_back(p.pos[i][a]), c[3 + a].push_back(p.vel[i][a]);
  list(out, "PartType5/Coordinates", c[0], c[1], c[2]);
  list(out, "PartType5/Velocities", c[3], c[4], c[5]);
  out << "PartType5/Masses";
  for (double v : p.mass) out << ' ' << v;
  out << '\n';
}

}  // namespace

TEST(YtSnapshot, GadgetFrontendReadsEveryType) {
  if (!have_yt()) GTEST_SKIP() << "/usr/bin/python3 cannot import yt (Debian: python3-yt)";
  const fs::path d = orbita_test::scratch_dir("yt");
  GasParticles gas;
  fill(gas, 30, 1.0, 0.001);
  for (std::size_t i = 0; i < gas.size(); ++i) gas.h[i] = 0.5, gas.rho[i] = 1, gas.u[i] = 2;
  CollisionlessParticles dm, stars;
  fill(dm, 20, 2.0, 0.01);
  fill(stars, 10, 3.0, 0.002);
  for (double& e : dm.eps) e = 0.1;
  for (double& e : stars.eps) e = 0.05;
  PointMasses points;
  points.add("bh", 0.1, 0.0, {0.5, 0.25, -0.5}, {0, 0, 0});
  points.add("star", 0.02, 0.0, {4.0, -2.0, 1.0}, {0, 0.1, 0});

  io::SnapshotContent s;
  s.units = UnitSystem::galactic();
  s.gas = gas.view();
  s.dark_matter = dm.view(CollisionlessType::dark_matter);
  s.stars = stars.view(CollisionlessType::stars);
  s.points = points.view();
  s.point_names = points.name;
  s.domain.lo = {-10, -10, -10};
  s.domain.hi = {10, 10, 10};
  const fs::path snap = d / "snapshot_0000.h5";
  io::write_snapshot(snap, s);

  {
    std::ofstream out(d / "expected.values");
    list(out, "PartType0", gas);
    list(out, "PartType1", dm);
    list(out, "PartType4", stars);
    list_points(out, points);
    out << "length_cgs " << s.units.length_cgs << "\nmass_cgs " << s.units.mass_cgs << "\ntime_cgs "
        << s.units.time_cgs << '\n';
  }
  const std::string cmd = "/usr/bin/python3 " ORBITA_SOURCE_DIR "/tests/io/check_yt.py '" +
                          snap.string() + "' '" + (d / "expected.values").string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}
