// `[setup] type = "file"` through `orbita run`: a minimal scene from a GADGET gas file runs; bad
// files exit 2 naming the file and the dataset; an Orbita snapshot read back as initial
// conditions continues its run bit for bit from its checkpoint, and to round-off without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "orbita/io/snapshot.hpp"
#include "orbita/test_support/gadget_files.hpp"
#include "run_process.hpp"

namespace fs = std::filesystem;
using orbita_test::run_orbita;
using orbita_test::scratch;
using orbita_test::write_file;

#define NEED_WRITER() \
  if (!orbita::test::have_h5py()) GTEST_SKIP() << "/usr/bin/python3 has no h5py"

TEST(FileIcs, MinimalSceneRunsFromAGadgetGasFile) {
  NEED_WRITER();
  const fs::path d = scratch("file_ics_min");
  ASSERT_TRUE(orbita::test::write_gadget_ics("gas", d));
  const auto scene = write_file(d / "from_file.toml", R"([run]
t_end = 0.0005
[setup]
type = "file"
path = "ics_gas.hdf5"
)");
  // The scene is minimal; fewer outputs than its default 50 keep the test short.
  const auto r = run_orbita("run " + scene.string() + " --out " + (d / "out").string() +
                            " --set output.snapshot_every=0.00025");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("assumed GADGET's defaults"), std::string::npos) << r.output;
  const auto snaps = orbita::io::list_snapshots(d / "out");
  ASSERT_EQ(snaps.size(), 3u);
  const auto last = orbita::io::read_snapshot(snaps.back());
  EXPECT_EQ(last.gas.count, 400u);
  EXPECT_EQ(last.units.length_cgs, 3.085678e21);  // the file's units, G = 1
  EXPECT_NEAR(last.time, 0.0005, 1e-12);
}

TEST(FileIcs, SwiftFileWithDarkMatterAndStarsRuns) {
  // Gas, dark matter and stars from a SWIFT file (open boundaries: the periodic box is not
  // taken without `periodic = true`) run with self-gravity and come out in PartType0/1/4.
  NEED_WRITER();
  const fs::path d = scratch("file_ics_swift_run");
  ASSERT_TRUE(orbita::test::write_gadget_ics("swift", d));
  const auto scene = write_file(d / "from_swift.toml", R"([run]
t_end = 1e-4
[setup]
type = "file"
path = "ics_swift.hdf5"
)");
  const auto r = run_orbita("run " + scene.string() + " --out " + (d / "out").string() +
                            " --set output.snapshot_every=5e-5");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto snaps = orbita::io::list_snapshots(d / "out");
  ASSERT_FALSE(snaps.empty());
  const auto first = orbita::io::read_snapshot(snaps.front());
  const auto last = orbita::io::read_snapshot(snaps.back());
  EXPECT_EQ(last.gas.count, 25u);
  EXPECT_EQ(last.dark_matter.count, 15u);
  EXPECT_EQ(last.stars.count, 5u);
  EXPECT_EQ(first.dark_matter.ids, last.dark_matter.ids);
  // The particles moved: the run integrated them.
  const auto* x0 = first.stars.find("Coordinates");
  const auto* x1 = last.stars.find("Coordinates");
  ASSERT_TRUE(x0 && x1);
  EXPECT_NE(x0->values, x1->values);
}

TEST(FileIcs, BadFilesExitTwoNamingFileAndDataset) {
  NEED_WRITER();
  const fs::path d = scratch("file_ics_bad");
  ASSERT_TRUE(orbita::test::write_gadget_ics("bad,gadget", d));
  const std::pair<const char*, const char*> cases[] = {
      {"absent.hdf5", "no such file"},
      {"bad_missing.hdf5", "missing dataset Velocities (in /PartType1)"},
      {"bad_rows.hdf5", "dataset Masses has 39 rows"},
      {"bad_cosmo.hdf5", "no comoving integration"},
      {"bad_no_u.hdf5", "missing dataset InternalEnergy"},
      // Point masses with collisionless particles: refused, not dropped silently.
      {"ics_gadget.hdf5", "has point masses (/PartType5) with 30 dark matter and 30 star"}};
  for (const auto& [file, message] : cases) {
    const auto scene = write_file(d / "bad.toml", std::string("[run]\nt_end = 0.01\n[setup]\n"
                                                              "type = \"file\"\npath = \"") +
                                                      file + "\"\n");
    const auto r = run_orbita("run " + scene.string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.code, 2) << file << ": " << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  }
}

namespace {

// A small Sedov blast; `setup` replaces its [setup] table, `steps` is [run] max_steps. t_end and
// snapshot_every are far beyond the steps taken, so no step is shortened to land on an output.
std::string sedov_scene(const std::string& setup, int steps) {
  return "[run]\nt_end = 1.0\nmax_steps = " + std::to_string(steps) +
         "\n[output]\nsnapshot_every = 1.0\n" + setup;
}

const char* kSedovSetup = "[setup]\ntype = \"sedov\"\nn_particles = 1000\n";

std::string file_setup(const fs::path& snap, bool checkpoint) {
  return "[gravity]\nenabled = false\n[setup]\ntype = \"file\"\npath = \"" + snap.string() +
         "\"\ncheckpoint = " + (checkpoint ? "true" : "false") + "\n";
}

orbita::io::Snapshot run_scene(const fs::path& d, const std::string& name, const std::string& text,
                               std::string* log = nullptr) {
  const auto scene = write_file(d / (name + ".toml"), text);
  const auto r = run_orbita("run " + scene.string() + " --out " + (d / name).string());
  EXPECT_EQ(r.code, 0) << r.output;
  if (log) *log = r.output;
  return orbita::io::read_snapshot(orbita::io::list_snapshots(d / name).back());
}

const orbita::io::Dataset& field(const orbita::io::Snapshot& s, const char* name) {
  const auto* f = s.gas.find(name);
  if (!f) throw std::runtime_error(std::string("no gas field ") + name);
  return *f;
}

// max |a - b| / max |b| over the gas field `name` of two snapshots, particles matched by id.
double max_rel_diff(const orbita::io::Snapshot& a, const orbita::io::Snapshot& b,
                    const char* name) {
  EXPECT_EQ(a.gas.count, b.gas.count);
  std::map<std::uint64_t, std::size_t> row_of;
  for (std::size_t i = 0; i < b.gas.count; ++i) row_of[b.gas.ids[i]] = i;
  const auto &x = field(a, name), &y = field(b, name);
  const int k = x.components;
  double diff = 0, scale = 0;
  for (std::size_t i = 0; i < a.gas.count; ++i)
    for (int j = 0; j < k; ++j) {
      const double u = x.values[i * k + j], v = y.values[row_of.at(a.gas.ids[i]) * k + j];
      diff = std::max(diff, std::abs(u - v)), scale = std::max(scale, std::abs(v));
    }
  return scale > 0 ? diff / scale : diff;
}

}  // namespace

TEST(FileIcs, OrbitaSnapshotContinuesBitForBitFromItsCheckpoint) {
  const fs::path d = scratch("file_ics_roundtrip");
  run_scene(d, "a3", sedov_scene(kSedovSetup, 3));  // ends with a snapshot at step 3
  const auto a4 = run_scene(d, "a4", sedov_scene(kSedovSetup, 4));
  const fs::path snap3 = orbita::io::list_snapshots(d / "a3").back();
  const auto s3 = orbita::io::read_snapshot(snap3);

  std::string log;
  const auto b = run_scene(d, "b", sedov_scene(file_setup(snap3, true), 1), &log);
  EXPECT_NE(log.find("continuing from its /Checkpoint"), std::string::npos) << log;
  // The particles read are the snapshot's: b's first snapshot holds them unchanged.
  const auto b0 = orbita::io::read_snapshot(orbita::io::list_snapshots(d / "b").front());
  EXPECT_EQ(b0.gas.ids, s3.gas.ids);
  for (const char* f : {"Coordinates", "Velocities", "Masses", "InternalEnergy", "SmoothingLength"})
    EXPECT_EQ(field(b0, f).values, field(s3, f).values) << f;
  // Its one step is the original's fourth, bit for bit.
  EXPECT_EQ(b.time, a4.time);
  EXPECT_EQ(b.gas.ids, a4.gas.ids);
  for (const auto& f : a4.gas.fields)
    EXPECT_EQ(field(b, f.info.name.c_str()).values, f.values) << f.info.name;

  // A periodic file without [gravity]: self-gravity (the file setups' default) is refused there.
  const auto periodic =
      write_file(d / "periodic.toml", "[run]\nt_end = 1.0\n[setup]\ntype = \"file\"\npath = \"" +
                                          snap3.string() + "\"\n");
  const auto rp = run_orbita("run " + periodic.string() + " --out " + (d / "p").string());
  EXPECT_EQ(rp.code, 2) << rp.output;
  EXPECT_NE(rp.output.find("has a periodic box, and file setups turn self-gravity on by default"),
            std::string::npos)
      << rp.output;

  // Other physics: the checkpoint is not used, and the log says which key differs.
  run_scene(d, "b2", sedov_scene(file_setup(snap3, true) + "[sph]\neta = 1.25\n", 1), &log);
  EXPECT_NE(log.find("not used (the physics differs: sph.eta: 1.25 here, 1.2 in the original)"),
            std::string::npos)
      << log;

  // Without the checkpoint: the particles again (c0, written after the density pass that
  // permutes them into tree order: matched by id), then one step of its own.
  const auto c = run_scene(d, "c", sedov_scene(file_setup(snap3, false), 1), &log);
  EXPECT_EQ(log.find("continuing from"), std::string::npos) << log;
  const auto c0 = orbita::io::read_snapshot(orbita::io::list_snapshots(d / "c").front());
  for (const char* f : {"Coordinates", "Velocities", "Masses", "InternalEnergy"})
    EXPECT_EQ(max_rel_diff(c0, s3, f), 0.0) << f;
  // h and density recomputed at the same positions: within the h iteration's tolerance (1e-6).
  EXPECT_LT(max_rel_diff(c0, s3, "SmoothingLength"), 1e-6);
  EXPECT_LT(max_rel_diff(c0, s3, "Density"), 3e-6);
  // The step itself agrees with the original's next one to the scheme's truncation error, not to
  // round-off: the original's accelerations and du/dt at its step end were evaluated with the
  // predicted v and u of its kick-drift-kick (gas_step.cpp), a restart from the particles
  // evaluates them with the corrected ones. Measured here, at step 4 of a Sedov blast (the
  // strongest case: the blast is starting): dt 7e-4, x 9e-5, v 5e-3, u 1.1e-2 relative to the
  // largest value; bounds 3 times those. c starts at t = 0 (no clock without the checkpoint).
  const double dt_orig = a4.time - s3.time;
  EXPECT_NEAR(c.time / dt_orig, 1.0, 2e-3);
  EXPECT_LT(max_rel_diff(c, a4, "Coordinates"), 3e-4);
  EXPECT_LT(max_rel_diff(c, a4, "Velocities"), 1.5e-2);
  EXPECT_LT(max_rel_diff(c, a4, "InternalEnergy"), 3.5e-2);
  std::printf(
      "without checkpoint: h %.3g, rho %.3g after reading; after one step dt %.3g, x %.3g, v %.3g, "
      "u %.3g\n",
      max_rel_diff(c0, s3, "SmoothingLength"), max_rel_diff(c0, s3, "Density"),
      std::abs(c.time / dt_orig - 1), max_rel_diff(c, a4, "Coordinates"),
      max_rel_diff(c, a4, "Velocities"), max_rel_diff(c, a4, "InternalEnergy"));
}
