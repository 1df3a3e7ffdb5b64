// `orbita render` on the two-body run, with DISPLAY unset: a PNG per snapshot that shows the
// orbit (not blank), a .vtu per snapshot and a .pvd collection for ParaView.
#include <gtest/gtest.h>

#include "orbita/io/snapshot.hpp"
#include "run_process.hpp"

#ifdef ORBITA_HAVE_RENDER
#include "orbita/render/image.hpp"

namespace fs = std::filesystem;
using orbita_test::run_orbita;
using orbita_test::scene;
using orbita_test::scratch;

TEST(RenderEndToEnd, TwoBodyPicturesAndParaViewFiles) {
  const fs::path dir = scratch("render") / "run";
  auto r = run_orbita("run " + scene("two_body.toml") +
                      " --set run.t_end=6.280187886225074 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  r = run_orbita("render " + dir.string());  // run_orbita unsets DISPLAY
  ASSERT_EQ(r.code, 0) << r.output;
  const auto snaps = orbita::io::list_snapshots(dir);
  std::size_t png = 0, vtu = 0, pvd = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "render")) {
    png += e.path().extension() == ".png";
    vtu += e.path().extension() == ".vtu";
    pvd += e.path().extension() == ".pvd";
  }
  EXPECT_GE(png, snaps.size());
  EXPECT_GE(vtu, snaps.size());
  EXPECT_GE(pvd, 1u);

  // The last frame shows a full orbit: a dark background with a bright trail covering a good
  // part of the picture, not a blank or uniform image.
  fs::path last;
  for (const auto& e : fs::directory_iterator(dir / "render"))
    if (e.path().extension() == ".png" && e.path().filename().string().rfind("orbits_", 0) == 0 &&
        (last.empty() || e.path() > last))
      last = e.path();
  ASSERT_FALSE(last.empty());
  const auto img = orbita::render::read_png(last);
  ASSERT_GT(img.width, 100);
  std::size_t bright = 0, dark = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.pixel(x, y);
      const int lum = p[0] + p[1] + p[2];
      bright += lum > 300;
      dark += lum < 60;
    }
  const double n = double(img.width) * img.height;
  EXPECT_GT(dark / n, 0.5);      // dark background
  EXPECT_GT(bright / n, 0.002);  // trail, bodies and labels are drawn
  EXPECT_LT(bright / n, 0.3);
}

TEST(RenderEndToEnd, RenderOfMissingRunIsBadInput) {
  auto r = run_orbita("render /nonexistent/run");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/run"), std::string::npos) << r.output;
  r = run_orbita("render /tmp --mode sideways");
  EXPECT_EQ(r.code, 2) << r.output;
}
#endif
