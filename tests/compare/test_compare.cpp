// `orbita compare` end to end: the reports of a small Sod tube and a shortened close encounter,
// checked against numbers recomputed here from the run directories, and the refusal of bad --vary
// keys and values before any run starts.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <toml.hpp>

#include "../cli/run_process.hpp"
#include "orbita/analysis/riemann.hpp"
#include "orbita/io/snapshot.hpp"

namespace {

using orbita_test::run_orbita;
using orbita_test::scene;
using orbita_test::scratch;

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// name -> [[variant]] table of report.toml
std::map<std::string, toml::value> variants(const std::filesystem::path& report) {
  const toml::value doc = toml::parse(report.string());
  std::map<std::string, toml::value> out;
  for (const auto& v : toml::find<toml::array>(doc, "variant"))
    out[toml::find<std::string>(v, "name")] = v;
  return out;
}

double number(const toml::value& v, const std::string& key) {
  return toml::find<double>(v, key);
}

// The L1 density error written by hand: mean over the particles with |x| < 0.5 of
// |rho_i - rho_exact(x_i / t)| at the last snapshot, Sod's states (the scene's values).
double sod_l1(const std::filesystem::path& run_dir) {
  const auto snaps = orbita::io::list_snapshots(run_dir);
  const orbita::io::Snapshot s = orbita::io::read_snapshot(snaps.back());
  const orbita::analysis::ExactRiemann ex({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 5.0 / 3.0);
  const auto& x = s.gas.find("Coordinates")->values;
  const auto& rho = s.gas.find("Density")->values;
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < s.gas.count; ++i) {
    if (std::abs(x[3 * i]) >= 0.5) continue;
    sum += std::abs(rho[i] - ex.sample(x[3 * i] / s.time).rho);
    ++n;
  }
  return sum / n;
}

int check_html(const std::filesystem::path& html, int min_images) {
  const std::string cmd = "/usr/bin/python3 " + std::string(ORBITA_SOURCE_DIR) +
                          "/tests/compare/check_report.py " + html.string() + " " +
                          std::to_string(min_images);
  return std::system(cmd.c_str());
}

// The lecture's default comparisons of the Sod tube, on the 1D line with 400 particles (t = 0.2,
// as the scene; the tube's width and lattice keys removed, the line has none): 7 runs of ~1 s.
TEST(Compare, SodReportMatchesRunDirectories) {
  const auto dir = scratch("compare_sod") / "cmp";
  const auto r = run_orbita("compare " + scene("sod.toml") +
                            " --set setup.dim=1 --set setup.n_particles=400 --set setup.width= "
                            "--set setup.lattice= --out " +
                            dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"report.html", "report.md", "report.toml"})
    ASSERT_TRUE(std::filesystem::exists(dir / f)) << f;
  const auto rows = variants(dir / "report.toml");
  // base + euler + lecture + global + evolved + gaussian + wendland_c4
  ASSERT_EQ(rows.size(), 7u);
  const std::string md = read_text(dir / "report.md");
  for (const auto& [name, v] : rows) {
    ASSERT_EQ(toml::find<std::string>(v, "status"), "ok") << name;
    // The table's L1 is the one recomputed from the run directory (to rounding: same formula,
    // summed in the same order) and the report shows it.
    const double l1 = number(v, "l1_density");
    EXPECT_NEAR(l1, sod_l1(dir / name), 1e-12 * l1) << name;
    EXPECT_NE(md.find(fmt::format("{:.2e}", l1)), std::string::npos) << name;
    EXPECT_GT(l1, 0.0);
    EXPECT_LT(l1, 0.2) << name;  // every variant follows the shock tube (exact mean rho ~0.5)
  }
  // The base scene integrates with the leapfrog: it beats the lecture's Euler in energy error.
  const double leapfrog = number(rows.at("base"), "energy_error_max");
  const double euler = number(rows.at("integrator.type=euler"), "energy_error_max");
  EXPECT_LT(leapfrog, euler);
  EXPECT_NE(md.find("integrator.type=euler's max energy error"), std::string::npos);
  // The page is valid HTML with the energy chart and the three profiles embedded (render builds).
#ifdef ORBITA_HAVE_RENDER
  const int images = 4;
#else
  const int images = 0;
#endif
  if (std::system("/usr/bin/python3 -c 'import html.parser' 2>/dev/null") != 0)
    GTEST_SKIP() << "/usr/bin/python3 is missing";
  EXPECT_EQ(check_html(dir / "report.html", images), 0);
  // The variant directories are ordinary run directories with the compare record.
  EXPECT_TRUE(std::filesystem::exists(dir / "sph.kernel=wendland_c4" / "compare_run.toml"));
  EXPECT_TRUE(std::filesystem::exists(dir / "sph.kernel=wendland_c4" / "timeseries.h5"));
}

// The close encounter shortened to t = 600 (~95 inner orbits, through the first encounters): the
// fixed-step WH map loses energy at the encounters, the hybrid does not.
TEST(Compare, CloseEncounterFixedStepWhFarAboveHybrid) {
  const auto dir = scratch("compare_ce") / "cmp";
  const auto r =
      run_orbita("compare " + scene("close_encounter.toml") +
                 " --set run.t_end=600 --set output.snapshot_every=100 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto rows = variants(dir / "report.toml");
  ASSERT_TRUE(rows.count("base") && rows.count("nbody.integrator=wh")) << r.output;
  const double hybrid = number(rows.at("base"), "energy_error_max");
  const double wh = number(rows.at("nbody.integrator=wh"), "energy_error_max");
  EXPECT_GE(wh, 1e3 * hybrid) << "WH " << wh << ", hybrid " << hybrid;
  for (const auto& [name, v] : rows) EXPECT_EQ(toml::find<std::string>(v, "status"), "ok") << name;
  if (std::system("/usr/bin/python3 -c 'import html.parser' 2>/dev/null") == 0) {
    EXPECT_EQ(check_html(dir / "report.html", 0), 0);
  }
}

// A variant that fails while it runs is a row marked failed with the run's message; the report
// is written and the exit code is 1.
TEST(Compare, FailedVariantIsARowNotACrash) {
  const auto dir = scratch("compare_fail") / "cmp";
  const auto r = run_orbita("compare " + scene("sod.toml") +
                            " --set setup.dim=1 --set setup.n_particles=400 --set setup.width= "
                            "--set setup.lattice= --vary run.max_energy_error=0,1e-12 --out " +
                            dir.string());
  EXPECT_EQ(r.code, 1) << r.output;
  const auto rows = variants(dir / "report.toml");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(toml::find<std::string>(rows.at("run.max_energy_error=0"), "status"), "ok");
  const auto& bad = rows.at("run.max_energy_error=1e-12");
  EXPECT_EQ(toml::find<std::string>(bad, "status"), "failed");
  EXPECT_NE(toml::find<std::string>(bad, "message").find("max_energy_error"), std::string::npos);
  EXPECT_NE(read_text(dir / "report.md").find("the run failed (exit code 1)"), std::string::npos);
}

// A bad key or value of --vary gets the scene's own message (with "did you mean") and exit code 2
// before anything runs: no directory is made.
TEST(Compare, BadVaryRefusedBeforeAnyRun) {
  const auto base = scratch("compare_bad");
  const auto key = run_orbita("compare " + scene("sod.toml") + " --vary sph.kernal=cubic --out " +
                              (base / "a").string());
  EXPECT_EQ(key.code, 2) << key.output;
  EXPECT_NE(key.output.find("kernal"), std::string::npos) << key.output;
  EXPECT_NE(key.output.find("did you mean"), std::string::npos) << key.output;
  EXPECT_FALSE(std::filesystem::exists(base / "a"));
  const auto value = run_orbita("compare " + scene("sod.toml") +
                                " --vary sph.kernel=cubic,cubc --out " + (base / "b").string());
  EXPECT_EQ(value.code, 2) << value.output;
  EXPECT_NE(value.output.find("cubc"), std::string::npos) << value.output;
  EXPECT_NE(value.output.find("did you mean"), std::string::npos) << value.output;
  EXPECT_FALSE(std::filesystem::exists(base / "b"));
}

}  // namespace
