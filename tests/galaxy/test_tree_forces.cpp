// Tree forces on collisionless particles against direct summation (issue 15): a Hernquist sphere
// of 2e4 dark matter particles sampled from its distribution function, kernel softening eps =
// 0.017 (0.01 a at 1e5, scaled as N^(-1/3)); the relative error |a_tree - a_direct| / |a_direct|
// on 1,000 random targets has a median <= 1e-3 at the default opening angle and at the galaxy
// scenes' 0.8 (measured: 2.4e-4 and 5.6e-4 at 1e5 in bench_galaxy).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "orbita/galaxy/sphere.hpp"
#include "orbita/gravity/gravity.hpp"

namespace orbita::galaxy {
namespace {

double median_error(const CollisionlessParticles& p, const gravity::TreeOptions& opt) {
  const auto all = gravity::GasView::of(p.x, p.y, p.z, p.m, p.eps);
  std::vector<double> ax, ay, az;
  gravity::tree_accelerations(all, opt, ax, ay, az);
  std::vector<std::size_t> pick(p.size());
  for (std::size_t i = 0; i < pick.size(); ++i) pick[i] = i;
  std::mt19937_64 rng(3);
  std::shuffle(pick.begin(), pick.end(), rng);
  pick.resize(1000);
  std::vector<double> tx, ty, tz, tm, te;
  for (std::size_t i : pick)
    tx.push_back(p.x[i]), ty.push_back(p.y[i]), tz.push_back(p.z[i]), tm.push_back(p.m[i]),
        te.push_back(p.eps[i]);
  const auto targets = gravity::GasView::of(tx, ty, tz, tm, te);
  std::vector<double> dx, dy, dz;
  gravity::direct_accelerations(all, targets, opt, gravity::GasOutput::of(pick.size(), dx, dy, dz));
  std::vector<double> err;
  for (std::size_t j = 0; j < pick.size(); ++j) {
    const std::size_t i = pick[j];
    err.push_back(std::hypot(ax[i] - dx[j], ay[i] - dy[j], az[i] - dz[j]) /
                  std::hypot(dx[j], dy[j], dz[j]));
  }
  std::nth_element(err.begin(), err.begin() + static_cast<std::ptrdiff_t>(err.size() / 2),
                   err.end());
  return err[err.size() / 2];
}

TEST(TreeForces, CollisionlessMedianErrorWithinOneInAThousand) {
  SphereParams sp;
  sp.n_particles = 20000;
  sp.softening = 0.017;
  const CollisionlessParticles p = make_sphere(sp);
  gravity::TreeOptions opt;  // the defaults: theta 0.6, kernel softening
  const double at_default = median_error(p, opt);
  opt.theta = 0.8;
  const double at_scenes = median_error(p, opt);
  RecordProperty("median_default", std::to_string(at_default));
  RecordProperty("median_theta_0.8", std::to_string(at_scenes));
  EXPECT_LE(at_default, 1e-3);
  EXPECT_LE(at_scenes, 1e-3);
  // The tree is an approximation: a zero error would mean the comparison compares nothing.
  EXPECT_GT(at_scenes, 1e-6);
}

}  // namespace
}  // namespace orbita::galaxy
