// [setup] type = "file" as a library: the particles of GADGET and SWIFT files in the run's units
// (factors computed here from the cgs values), the type mapping, softening and h estimates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "orbita/core/config.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/test_support/gadget_files.hpp"
#include "orbita/test_support/scratch.hpp"
#include "setups/file_setup.hpp"

namespace fs = std::filesystem;
using namespace orbita;

namespace {

const fs::path& files() {
  static const fs::path dir = [] {
    fs::path d = orbita_test::scratch_dir("file_setup");
    if (test::have_h5py()) test::write_gadget_ics("gadget,swift,gas,bad", d);
    return d;
  }();
  return dir;
}

#define NEED_WRITER() \
  if (!test::have_h5py()) GTEST_SKIP() << "/usr/bin/python3 has no h5py"

sim::FileSetup setup_of(const std::string& keys, std::optional<UnitSystem> units = {}) {
  Config c = Config::parse("[setup]\ntype = \"file\"\n" + keys, "test.toml");
  Section s = c.root().section("setup");
  s.string("type");
  sph::SphOptions o;
  sim::FileSetup fs = sim::read_file_setup(s, o, files(), units);
  c.finish();
  return fs;
}

// G = 1 time unit of length L and mass M (cgs), computed here, not by UnitSystem.
double time_unit(double L, double M) {
  return std::sqrt(L * L * L / (6.67430e-8 * M));
}

}  // namespace

TEST(FileSetup, GadgetFileInTheFilesUnits) {
  NEED_WRITER();
  const sim::FileSetup fs = setup_of("path = \"ics_gadget.hdf5\"");
  const auto w = test::read_written_values(files() / "ics_gadget.values");
  const double L = 3.085678e21, M = 1.989e43;
  EXPECT_EQ(fs.run_units.length_cgs, L);
  EXPECT_EQ(fs.run_units.mass_cgs, M);
  EXPECT_EQ(fs.run_units.length_label, "kpc");
  const double cv = 1e5 / (L / time_unit(L, M));  // km/s in run velocity units (~1/207)
  EXPECT_NEAR(cv, 1.0 / 207.4, 1e-4);
  const sph::GasState& g = fs.ic.gas;
  ASSERT_EQ(g.size(), 40u);
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(g.id[i], static_cast<std::uint64_t>(w.at("PartType0/ParticleIDs")[i]));
    EXPECT_EQ(g.x[i], w.at("PartType0/Coordinates")[3 * i]);  // factor 1: exact
    EXPECT_EQ(g.z[i], w.at("PartType0/Coordinates")[3 * i + 2]);
    EXPECT_EQ(g.m[i], w.at("PartType0/Masses")[i]);
    EXPECT_DOUBLE_EQ(g.vy[i], w.at("PartType0/Velocities")[3 * i + 1] * cv);  // 4 ulp
    EXPECT_DOUBLE_EQ(g.u[i], w.at("PartType0/InternalEnergy")[i] * cv * cv);
    EXPECT_EQ(g.h[i], w.at("PartType0/SmoothingLength")[i] / 2);  // support 2h (cubic)
  }
  // Types 1 -> dark matter (MassTable masses), 2 and 4 -> stars, 5 -> point masses.
  ASSERT_EQ(fs.ic.dark_matter.size(), 30u);
  EXPECT_EQ(fs.ic.dark_matter.m, std::vector<double>(30, 0.0025));
  ASSERT_EQ(fs.ic.stars.size(), 30u);
  EXPECT_EQ(fs.ic.stars.id.front(), static_cast<std::uint64_t>(w.at("PartType2/ParticleIDs")[0]));
  EXPECT_EQ(fs.ic.stars.id.back(), static_cast<std::uint64_t>(w.at("PartType4/ParticleIDs")[9]));
  EXPECT_EQ(fs.ic.stars.x[20], w.at("PartType4/Coordinates")[0]);
  ASSERT_EQ(fs.bodies.size(), 2u);
  EXPECT_EQ(fs.bodies.mass[1], w.at("PartType5/Masses")[1]);
  EXPECT_EQ(fs.bodies.name[0], "point" + std::to_string(fs.bodies.id[0]));
  EXPECT_DOUBLE_EQ(fs.bodies.vel[1].x(), w.at("PartType5/Velocities")[3] * cv);
  // No Softenings: half the mean spacing inside the half-mass radius, stated in a message.
  EXPECT_GT(fs.ic.dark_matter.eps.front(), 0.0);
  EXPECT_TRUE(std::any_of(fs.messages.begin(), fs.messages.end(), [](const std::string& m) {
    return m.find("softening (kernel h)") != std::string::npos;
  }));
  EXPECT_FALSE(fs.checkpoint);
}

TEST(FileSetup, SceneKeysMapTypesAndSetSoftenings) {
  NEED_WRITER();
  const sim::FileSetup fs = setup_of(
      "path = \"ics_gadget.hdf5\"\ntype2 = \"dark_matter\"\nsoftening_dark_matter = 0.1\n"
      "softening_stars = 0.2\n");
  EXPECT_EQ(fs.ic.dark_matter.size(), 50u);
  EXPECT_EQ(fs.ic.stars.size(), 10u);
  EXPECT_EQ(fs.ic.dark_matter.eps, std::vector<double>(50, 0.1));
  EXPECT_EQ(fs.ic.stars.eps, std::vector<double>(10, 0.2));
}

TEST(FileSetup, SceneUnitsConvertTheFile) {
  NEED_WRITER();
  const UnitSystem run = UnitSystem::galactic();
  const sim::FileSetup fs = setup_of("path = \"ics_gadget.hdf5\"", run);
  const auto w = test::read_written_values(files() / "ics_gadget.values");
  const double cl = 3.085678e21 / (1e3 * 3.0856775814913673e18);
  const double cm = 1.989e43 / (1e10 * 1.98840987e33);
  EXPECT_EQ(fs.run_units.name, "galactic");
  EXPECT_DOUBLE_EQ(fs.ic.gas.x[3], w.at("PartType0/Coordinates")[9] * cl);
  EXPECT_DOUBLE_EQ(fs.ic.gas.m[3], w.at("PartType0/Masses")[3] * cm);
  const double cv = 1e5 / (run.length_cgs / time_unit(run.length_cgs, run.mass_cgs));
  EXPECT_DOUBLE_EQ(fs.ic.gas.vx[3], w.at("PartType0/Velocities")[9] * cv);
}

TEST(FileSetup, SwiftFile) {
  NEED_WRITER();
  const sim::FileSetup fs = setup_of("path = \"ics_swift.hdf5\"");
  const auto w = test::read_written_values(files() / "ics_swift.values");
  const double L = 3.08567758149e24, M = 1.98841e43, V = L / 3.08567758149e19;
  const double cv = V / (L / time_unit(L, M));
  const sph::GasState& g = fs.ic.gas;
  ASSERT_EQ(g.size(), 25u);
  for (std::size_t i = 0; i < g.size(); ++i) {
    EXPECT_EQ(g.y[i], w.at("PartType0/Coordinates")[3 * i + 1]);
    EXPECT_DOUBLE_EQ(g.vz[i], w.at("PartType0/Velocities")[3 * i + 2] * cv);
    EXPECT_DOUBLE_EQ(g.u[i], w.at("PartType0/InternalEnergies")[i] * cv * cv);
    EXPECT_DOUBLE_EQ(g.h[i], w.at("PartType0/SmoothingLengths")[i] * 1.825742 / 2);
    EXPECT_EQ(g.rho[i], w.at("PartType0/Densities")[i]);
  }
  EXPECT_EQ(fs.ic.dark_matter.eps, std::vector<double>(15, 0.05));
  EXPECT_EQ(fs.ic.stars.size(), 5u);
  EXPECT_TRUE(std::any_of(fs.messages.begin(), fs.messages.end(), [](const std::string& m) {
    return m.find("starts at t = 0") != std::string::npos;
  }));
}

TEST(FileSetup, GasWithoutSmoothingLengthGetsANeighbourEstimate) {
  NEED_WRITER();
  const sim::FileSetup fs = setup_of("path = \"ics_gas.hdf5\"");
  const sph::GasState& g = fs.ic.gas;
  ASSERT_EQ(g.size(), 400u);
  // A uniform unit sphere of unit mass: h = 1.2 (m/rho)^(1/3) inside, rho = 3/(4 pi). The k-th
  // neighbour distance of a Poisson sample scatters by ~1/(3 sqrt(k)), k = 58: the median of the
  // particles well inside is within 10 %.
  const double expected = 1.2 * std::cbrt((1.0 / 400) / (3.0 / (4 * M_PI)));
  std::vector<double> inner;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (std::hypot(g.x[i], g.y[i], g.z[i]) < 0.5) inner.push_back(g.h[i]);
  ASSERT_GT(inner.size(), 20u);
  std::nth_element(inner.begin(), inner.begin() + inner.size() / 2, inner.end());
  EXPECT_NEAR(inner[inner.size() / 2] / expected, 1.0, 0.1);
  EXPECT_TRUE(std::any_of(fs.messages.begin(), fs.messages.end(), [](const std::string& m) {
    return m.find("assumed GADGET's defaults") != std::string::npos;
  }));
}

TEST(FileSetup, GasWithoutInternalEnergyIsRefusedUnlessTheSceneGivesU) {
  NEED_WRITER();
  try {
    setup_of("path = \"bad_no_u.hdf5\"");
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_no_u.hdf5: missing dataset InternalEnergy"),
              std::string::npos)
        << e.what();
  }
  const sim::FileSetup fs = setup_of("path = \"bad_no_u.hdf5\"\nu = 3.5\n");
  EXPECT_EQ(fs.ic.gas.u, std::vector<double>(40, 3.5));
}

TEST(FileSetup, OrbitaSnapshotKeepsItsUnitsNamesAndValues) {
  // Written by Orbita's own writer (no checkpoint): read back bit for bit in its exact units.
  const fs::path dir = files() / "orbita";
  fs::create_directories(dir);
  GasParticles gas;
  gas.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    gas.id[i] = 10 + i;
    gas.x[i] = 0.1 * (i + 1) + 1e-17, gas.y[i] = -0.3 * i, gas.z[i] = 1.0 / 3.0;
    gas.vx[i] = 0.7 / (i + 1), gas.m[i] = 1e-7 * (i + 1), gas.h[i] = 0.05, gas.u[i] = 1e-3 * i;
    gas.rho[i] = 2.0;
  }
  PointMasses points;
  points.add("Sun", 1.0, 0.00465, {0, 0, 0}, {0, 0, 0});
  points.add("Jupiter", 9.5e-4, 0.0, {5.2, 0, 0}, {0, 0.4385, 0});
  io::SnapshotContent s;
  s.units = UnitSystem::solar();
  s.gas = gas.view();
  s.points = points.view();
  s.point_names = points.name;
  io::write_snapshot(dir / "snapshot_0000.h5", s);

  const sim::FileSetup fs = setup_of("path = \"orbita/snapshot_0000.h5\"");
  EXPECT_EQ(fs.run_units.name, "solar");
  EXPECT_EQ(fs.run_units.time_cgs, UnitSystem::solar().time_cgs);
  EXPECT_EQ(fs.ic.gas.id, gas.id);
  EXPECT_EQ(fs.ic.gas.x, gas.x);
  EXPECT_EQ(fs.ic.gas.vx, gas.vx);
  EXPECT_EQ(fs.ic.gas.m, gas.m);
  EXPECT_EQ(fs.ic.gas.h, gas.h);  // Orbita's h as written
  EXPECT_EQ(fs.ic.gas.u, gas.u);
  EXPECT_EQ(fs.bodies.name, points.name);
  EXPECT_EQ(fs.bodies.id, points.id);
  EXPECT_EQ(fs.bodies.radius, points.radius);
  EXPECT_EQ(fs.bodies.vel[1], points.vel[1]);
  EXPECT_FALSE(fs.ic.box.any_periodic());
  EXPECT_FALSE(fs.checkpoint);
}

TEST(FileSetup, PeriodicBoxFromBoxSizeOnRequest) {
  NEED_WRITER();
  EXPECT_FALSE(setup_of("path = \"ics_swift.hdf5\"").ic.box.any_periodic());  // default: open
  const sim::FileSetup fs = setup_of("path = \"ics_swift.hdf5\"\nperiodic = true\n");
  for (int a = 0; a < 3; ++a) {
    EXPECT_TRUE(fs.ic.box.periodic[a]);
    EXPECT_EQ(fs.ic.box.lo[a], 0.0);
    EXPECT_EQ(fs.ic.box.hi[a], 3.0);  // BoxSize, length factor 1
  }
  // GADGET file with BoxSize 0: a problem with the key.
  EXPECT_THROW(setup_of("path = \"ics_gadget.hdf5\"\nperiodic = true\n"), ConfigError);
}
