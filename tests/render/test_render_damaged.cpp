// render_run on runs with damaged snapshots: the others are rendered, the damaged ones listed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "orbita/core/errors.hpp"
#include "orbita/io/snapshot.hpp"
#include "orbita/render/render_run.hpp"
#include "run_fixtures.hpp"

namespace orbita::render {
namespace {

namespace fs = std::filesystem;

RenderOptions small_options() {
  RenderOptions o;
  o.resolution = 32;
  o.quiet = true;
  return o;
}

void truncate_to_half(const fs::path& p) {
  fs::resize_file(p, fs::file_size(p) / 2);
}

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RenderDamaged, OthersAreRenderedAndTheDamagedOneListed) {
  const fs::path run = testing::make_run("damaged_one", {4, 400, 10});
  truncate_to_half(io::snapshot_path(run, 2));
  RenderOptions o = small_options();
  o.movie = std::system("command -v ffmpeg > /dev/null 2>&1") == 0;
  const RenderSummary sum = render_run(run, o);
  EXPECT_EQ(sum.snapshots, 4u);
  ASSERT_EQ(sum.damaged.size(), 1u);
  EXPECT_EQ(sum.damaged[0].path, io::snapshot_path(run, 2));
  EXPECT_FALSE(sum.damaged[0].reason.empty());
  EXPECT_EQ(damage_summary(sum), "1 of 4 snapshots could not be read: snapshot_0002.h5");
  for (const char* label : {"0000", "0001", "0003"}) {
    EXPECT_TRUE(fs::exists(run / "render" / ("Density_column_" + std::string(label) + ".png")));
    EXPECT_TRUE(fs::exists(run / "render" / "vtk" / ("gas_" + std::string(label) + ".vtu")));
    EXPECT_TRUE(
        fs::exists(run / "render" / "maps" / ("map_" + std::string(label) + "_density_column.h5")));
  }
  EXPECT_FALSE(fs::exists(run / "render" / "Density_column_0002.png"));
  EXPECT_FALSE(fs::exists(run / "render" / "vtk" / "gas_0002.vtu"));
  // The collections list only files that exist.
  for (const char* pvd : {"snapshots.pvd", "maps.pvd"}) {
    const std::string t = text(run / "render" / pvd);
    EXPECT_EQ(t.find("0002"), std::string::npos) << t;
    for (std::size_t at = t.find("file=\""); at != std::string::npos;
         at = t.find("file=\"", at + 1)) {
      const std::size_t end = t.find('"', at + 6);
      EXPECT_TRUE(fs::exists(run / "render" / t.substr(at + 6, end - at - 6)))
          << t.substr(at, end - at);
    }
  }
  if (o.movie) {
    EXPECT_FALSE(sum.movie.empty()) << (sum.notes.empty() ? "" : sum.notes[0]);
    EXPECT_FALSE(fs::exists(run / "render" / ("movie.mp4.tmp." + std::to_string(::getpid()))));
  }
}

TEST(RenderDamaged, ADamagedTimeSeriesCostsOnlyTheCharts) {
  const fs::path run = testing::make_run("damaged_ts", {2, 300, 10});
  truncate_to_half(run / "timeseries.h5");
  const RenderSummary sum = render_run(run, small_options());
  EXPECT_TRUE(sum.damaged.empty());
  ASSERT_TRUE(sum.damaged_timeseries.has_value());
  EXPECT_NE(damage_summary(sum).find("timeseries.h5 could not be read"), std::string::npos);
  EXPECT_TRUE(fs::exists(run / "render" / "Density_column_0001.png"));
}

TEST(RenderDamaged, EveryDamagedSnapshotIsBadInputNamingTheDirectory) {
  const fs::path run = testing::make_run("damaged_all", {2, 0, 5});
  truncate_to_half(io::snapshot_path(run, 0));
  std::ofstream(io::snapshot_path(run, 1), std::ios::trunc) << "not HDF5";
  try {
    render_run(run, small_options());
    FAIL() << "a run without a readable snapshot was rendered";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "render: none of the 2 snapshots in " + run.string() + " could be read");
  }
  EXPECT_FALSE(fs::exists(run / "render"));
}

}  // namespace
}  // namespace orbita::render
