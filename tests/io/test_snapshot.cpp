// Snapshot files: every dataset and attribute survives a write/read round trip, and writes are
// atomic (temporary name, then rename).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "h5/h5.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/io/atomic_file.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/test_support/scratch.hpp"

namespace fs = std::filesystem;
using namespace orbita;

namespace {

fs::path temp_dir(const std::string& name) {
  return orbita_test::scratch_dir("io_" + name);
}

GasParticles make_gas(std::size_t n) {
  GasParticles g;
  g.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    g.id[i] = 100 + i;
    g.x[i] = 0.1 * i;
    g.y[i] = -0.2 * i;
    g.z[i] = 0.3 * i + 1e-17;
    g.vx[i] = 1.0 + i;
    g.vy[i] = 2.0;
    g.vz[i] = -3.0 * i;
    g.ax[i] = 1e-3 * i;
    g.ay[i] = 0;
    g.az[i] = -1e-3;
    g.m[i] = 1.0 / n;
    g.h[i] = 0.05 + 1e-4 * i;
    g.rho[i] = 1.0 + 0.01 * i;
    g.P[i] = 0.6 * g.rho[i];
    g.u[i] = 1.5;
  }
  return g;
}

PointMasses make_bodies() {
  PointMasses b;
  b.add("Sun", 1.0, 0.00465, Vec3(1e-3, 2e-3, 0), Vec3(0, -1e-4, 0));
  b.add("Jupiter", 9.5e-4, 4.7e-4, Vec3(5.2, 0, 0.01), Vec3(0, 0.438, 0));
  b.add("Comet", 0.0, 0.0, Vec3(-30, 1, 2), Vec3(0.01, 0, 0));
  return b;
}

}  // namespace

TEST(Snapshot, RoundTripsEveryDatasetAndAttribute) {
  const fs::path dir = temp_dir("roundtrip");
  const GasParticles gas = make_gas(5000);  // above the compression threshold
  const PointMasses bodies = make_bodies();
  io::SnapshotContent c;
  c.time = 12.5;
  c.step = 321;
  c.index = 7;
  c.units = UnitSystem::solar();
  c.parameters = {{"run.t_end", "100.0"}, {"sph.kernel", "\"cubic\""}};
  c.scene_toml = "[run]\nt_end = 100.0\n";
  c.gas = gas.view();
  c.points = bodies.view();
  c.point_names = bodies.name;
  c.box_size = 2.0;
  c.domain.dim = 2;
  c.domain.lo = {-1, -0.5, 0}, c.domain.hi = {1, 0.5, 0};
  c.domain.periodic = {true, false, false};
  const io::CheckpointState ck = {{"jacobi_pos", {1, 2, 3, 4.5}}, {"time", {12.5}}};
  c.checkpoint = io::view_of(ck);
  const fs::path p = io::snapshot_path(dir, 7);
  EXPECT_EQ(p.filename(), "snapshot_0007.h5");
  io::write_snapshot(p, c);

  const io::Snapshot s = io::read_snapshot(p);
  EXPECT_EQ(s.time, 12.5);
  EXPECT_EQ(s.step, 321u);
  EXPECT_EQ(s.box_size, 2.0);
  EXPECT_EQ(s.domain.dim, 2);
  EXPECT_EQ(s.domain.lo, c.domain.lo);
  EXPECT_EQ(s.domain.hi, c.domain.hi);
  EXPECT_EQ(s.domain.periodic, c.domain.periodic);
  EXPECT_EQ(s.units.name, "solar");
  EXPECT_EQ(s.units.time_cgs, c.units.time_cgs);
  EXPECT_EQ(s.units.display_time_label, "yr");
  EXPECT_EQ(s.parameter("sph.kernel"), "\"cubic\"");
  EXPECT_EQ(s.parameter("run.t_end"), "100.0");
  EXPECT_EQ(s.scene_toml, c.scene_toml);
  EXPECT_EQ(s.checkpoint.at("jacobi_pos"), ck.at("jacobi_pos"));

  ASSERT_EQ(s.gas.count, gas.size());
  EXPECT_EQ(s.gas.ids, gas.id);
  const auto view = gas.view();
  for (const auto& f : view.fields) {
    const io::Dataset* d = s.gas.find(f.info.name);
    ASSERT_NE(d, nullptr) << f.info.name;
    EXPECT_EQ(d->components, f.components);
    EXPECT_EQ(d->info.description, f.info.description);
    EXPECT_EQ(d->units, c.units.label(f.info.dim));
    EXPECT_DOUBLE_EQ(d->cgs_conversion, c.units.to_cgs(f.info.dim));
    for (std::size_t i = 0; i < gas.size(); ++i)
      for (int k = 0; k < f.components; ++k)
        ASSERT_EQ(d->values[i * f.components + k], f.at(i, k)) << f.info.name << " " << i;
  }
  for (const char* name : {"Coordinates", "Velocities", "Masses", "ParticleIDs", "SmoothingLength",
                           "Density", "Pressure", "InternalEnergy", "Acceleration"})
    EXPECT_TRUE(name == std::string("ParticleIDs") || s.gas.find(name)) << name;

  ASSERT_EQ(s.points.count, 3u);
  EXPECT_EQ(s.points.names, bodies.name);
  const io::Dataset* pos = s.points.find("Coordinates");
  ASSERT_NE(pos, nullptr);
  EXPECT_EQ(pos->values[3 * 1 + 0], 5.2);
  EXPECT_EQ(pos->values[3 * 1 + 2], 0.01);
  EXPECT_EQ(s.points.find("Masses")->values[2], 0.0);

  // The GADGET header attributes the readers need.
  io::h5::File f = io::h5::File::open_read(p);
  io::h5::Group header = io::h5::Group(f).open_group("Header");
  for (const char* a :
       {"Time", "NumPart_ThisFile", "NumPart_Total", "NumPart_Total_HighWord", "MassTable",
        "BoxSize", "NumFilesPerSnapshot", "Redshift", "Omega0", "OmegaLambda", "HubbleParam",
        "Flag_Sfr", "Flag_Cooling", "Flag_Feedback", "Flag_DoublePrecision"})
    EXPECT_TRUE(header.has_attr(a)) << a;
  const auto npart = header.attr_doubles("NumPart_Total");
  EXPECT_EQ(npart[0], 5000.0);
  EXPECT_EQ(npart[5], 3.0);
  fs::remove_all(dir);
}

TEST(Snapshot, EmptyGasStillHasEveryDataset) {
  const fs::path dir = temp_dir("empty");
  const PointMasses bodies = make_bodies();
  io::SnapshotContent c;
  c.points = bodies.view();
  c.point_names = bodies.name;
  io::write_snapshot(dir / "snapshot_0000.h5", c);
  const io::Snapshot s = io::read_snapshot(dir / "snapshot_0000.h5");
  EXPECT_EQ(s.gas.count, 0u);
  EXPECT_NE(s.gas.find("Density"), nullptr);
  EXPECT_NE(s.gas.find("SmoothingLength"), nullptr);
  fs::remove_all(dir);
}

TEST(Snapshot, WriteIsAtomic) {
  const fs::path dir = temp_dir("atomic");
  const fs::path target = dir / "snapshot_0000.h5";
  {
    std::ofstream(target) << "previous good content";
    io::AtomicFile f(target);
    std::ofstream(f.temp_path()) << "half-written";
    EXPECT_TRUE(fs::exists(f.temp_path()));
    // Destroyed without commit (as when the writer throws): the old file is untouched and the
    // temporary is gone.
  }
  std::ifstream in(target);
  std::string content((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(content, "previous good content");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);

  io::SnapshotContent c;
  io::write_snapshot(target, c);
  EXPECT_NO_THROW(io::read_snapshot(target));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  fs::remove_all(dir);
}

TEST(Snapshot, BadFilesGiveFileErrorsNamingTheFile) {
  const fs::path dir = temp_dir("bad");
  try {
    io::read_snapshot(dir / "missing.h5");
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.h5"), std::string::npos);
  }
  std::ofstream(dir / "text.h5") << "not hdf5";
  EXPECT_THROW(io::read_snapshot(dir / "text.h5"), FileError);
  EXPECT_THROW(io::list_snapshots(dir / "nope"), FileError);
  fs::remove_all(dir);
}

TEST(Snapshot, ListsSnapshotsInOrder) {
  const fs::path dir = temp_dir("list");
  for (int i : {2, 0, 1}) io::write_snapshot(io::snapshot_path(dir, i), {});
  std::ofstream(dir / "snapshot_0003.h5.tmp.1") << "x";  // a crashed write is not listed
  const auto l = io::list_snapshots(dir);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0].filename(), "snapshot_0000.h5");
  EXPECT_EQ(l[2].filename(), "snapshot_0002.h5");
  fs::remove_all(dir);
}
