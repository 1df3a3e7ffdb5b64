// `orbita render` and `orbita info` on damaged files, --field aliases and the map data files, run
// as a user does (DISPLAY unset) on a tiny Sedov run: 512 particles, snapshots at t = 0, 0.01,
// 0.02 and 0.03.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "orbita/io/snapshot.hpp"
#include "run_process.hpp"

#ifdef ORBITA_HAVE_RENDER

namespace fs = std::filesystem;
using orbita_test::run_orbita;
using orbita_test::scene;
using orbita_test::scratch;

namespace {

// A fresh copy of the tiny Sedov run (made once per test program) in scratch directory `name`.
fs::path sedov_run(const std::string& name) {
  static const fs::path made = [] {
    const fs::path d = scratch("sedov_render") / "run";
    const auto r = run_orbita("run " + scene("sedov.toml") + " --out " + d.string() +
                              " --set setup.n_particles=512 --set run.t_end=0.03");
    EXPECT_EQ(r.code, 0) << r.output;
    return d;
  }();
  const fs::path d = scratch(name) / "run";
  fs::copy(made, d, fs::copy_options::recursive);
  fs::remove_all(d / "render");
  return d;
}

std::string render(const fs::path& run, const std::string& options = {}) {
  return "render " + run.string() + " --resolution 32 " + options;
}

bool has_h5py() {
  return std::system("/usr/bin/python3 -c 'import h5py' 2>/dev/null") == 0;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(RenderDamaged, TruncatedSnapshotIsNamedAndTheOthersRendered) {
  const fs::path run = sedov_run("render_truncated");
  ASSERT_EQ(orbita::io::list_snapshots(run).size(), 4u);
  const fs::path bad = run / "snapshot_0002.h5";
  fs::resize_file(bad, fs::file_size(bad) / 2);
  const auto r = run_orbita(render(run, "--movie"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("render: skipping damaged snapshot " + bad.string() + ": "),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("orbita: error: render: 1 of 4 snapshots could not be read: "
                          "snapshot_0002.h5"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(count(r.output, bad.string()), 1u) << r.output;
  for (const char* label : {"0000", "0001", "0003"}) {
    EXPECT_TRUE(fs::exists(run / "render" / ("Density_column_" + std::string(label) + ".png")));
    EXPECT_TRUE(
        fs::exists(run / "render" / "maps" / ("map_" + std::string(label) + "_density_column.h5")));
  }
  EXPECT_FALSE(fs::exists(run / "render" / "Density_column_0002.png"));
  std::stringstream pvd;
  pvd << std::ifstream(run / "render" / "snapshots.pvd").rdbuf();
  EXPECT_EQ(count(pvd.str(), "<DataSet"), 3u) << pvd.str();
  EXPECT_EQ(pvd.str().find("0002"), std::string::npos) << pvd.str();
  if (std::system("command -v ffmpeg > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(run / "render" / "movie.mp4")) << r.output;
  }
}

TEST(RenderDamaged, FlippedBytesAndAMissingDatasetAreNamed) {
  const fs::path run = sedov_run("render_flipped");
  {
    // The HDF5 signature of snapshot 1 (its first 8 bytes) inverted.
    std::fstream f(run / "snapshot_0001.h5", std::ios::in | std::ios::out | std::ios::binary);
    char head[8];
    f.read(head, 8);
    for (char& c : head) c = char(~c);
    f.seekp(0);
    f.write(head, 8);
  }
  if (has_h5py()) {
    const std::string cmd = "/usr/bin/python3 -c \"import h5py; f = h5py.File('" +
                            (run / "snapshot_0003.h5").string() +
                            "', 'r+'); del f['PartType0/SmoothingLength']\"";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    // Edited on purpose: accepted again by re-sealing, so the render reads it and names the gap.
    const auto s = run_orbita("seal " + (run / "snapshot_0003.h5").string());
    ASSERT_EQ(s.code, 0) << s.output;
  }
  const auto r = run_orbita(render(run));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("skipping damaged snapshot " + (run / "snapshot_0001.h5").string()),
            std::string::npos)
      << r.output;
  if (has_h5py()) {
    EXPECT_NE(r.output.find("snapshot_0003.h5: PartType0 has no SmoothingLength dataset"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("2 of 4 snapshots could not be read: snapshot_0001.h5, "
                            "snapshot_0003.h5"),
              std::string::npos)
        << r.output;
  }
  EXPECT_TRUE(fs::exists(run / "render" / "Density_column_0000.png"));
  EXPECT_TRUE(fs::exists(run / "render" / "Density_column_0002.png"));
}

TEST(RenderDamaged, NoReadableSnapshotIsBadInputNamingTheDirectory) {
  const fs::path run = sedov_run("render_all_damaged");
  for (const auto& p : orbita::io::list_snapshots(run)) fs::resize_file(p, 100);
  auto r = run_orbita(render(run));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("orbita: error: render: none of the 4 snapshots in " + run.string() +
                          " could be read"),
            std::string::npos)
      << r.output;
  for (const auto& p : orbita::io::list_snapshots(run)) fs::remove(p);
  r = run_orbita(render(run));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no snapshot_NNNN.h5 in " + run.string()), std::string::npos) << r.output;
}

TEST(InfoDamaged, DamagedSnapshotIsBadInputNamingTheFile) {
  const fs::path run = sedov_run("info_damaged");
  const fs::path bad = run / "snapshot_0001.h5";
  fs::resize_file(bad, fs::file_size(bad) / 2);
  auto r = run_orbita("info " + bad.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.string()), std::string::npos) << r.output;
  fs::resize_file(run / "timeseries.h5", 200);
  r = run_orbita("info " + (run / "timeseries.h5").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find((run / "timeseries.h5").string()), std::string::npos) << r.output;
  r = run_orbita("info " + (run / "snapshot_0042.h5").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("snapshot_0042.h5: no such file"), std::string::npos) << r.output;
}

TEST(RenderFields, AliasesAndAnyCaseNameTheDataset) {
  const fs::path run = sedov_run("render_alias");
  auto r = run_orbita(render(run, "--field rho --no-vtk --no-map-data"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(run / "render" / "Density_column_0003.png"));
  EXPECT_FALSE(fs::exists(run / "render" / "maps"));
  r = run_orbita(render(run, "--field pressure --mode slice --no-vtk"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(run / "render" / "Pressure_slice_0003.png"));
  EXPECT_TRUE(fs::exists(run / "render" / "maps" / "map_0003_pressure_slice.h5"));
  r = run_orbita(render(run, "--field vx --no-vtk --no-map-data"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(run / "render" / "Velocities_x_column_0003.png"));
  r = run_orbita(render(run, "--field densty"));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("gas has no field 'densty' (available: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean 'Density'?"), std::string::npos) << r.output;
}

TEST(RenderMapData, MapFileOpensInH5pyWithAxesUnitsAndTheGasMass) {
  if (!has_h5py()) GTEST_SKIP() << "python3-h5py is not installed";
  const fs::path run = sedov_run("render_map_h5py");
  const auto r = run_orbita(render(run, "--no-vtk"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string script = std::string(ORBITA_SOURCE_DIR) + "/tests/cli/check_map.py";
  for (const char* label : {"0000", "0003"}) {
    const std::string cmd =
        "/usr/bin/python3 " + script + " " +
        (run / "render" / "maps" / ("map_" + std::string(label) + "_density_column.h5")).string() +
        " " + (run / ("snapshot_" + std::string(label) + ".h5")).string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
}

#endif
