// The volume of locally essential sets (essential_volume.hpp).
#include "essential_volume.hpp"

#include <algorithm>
#include <cstdio>

#include "orbita/gravity/essential.hpp"
#include "orbita/test_support/gravity_samples.hpp"

using namespace orbita::gravity;

void print_essential_volumes(double theta) {
  std::printf(
      "locally essential sets, Plummer sphere cut at x = 0, theta %.2f: what half B sends to "
      "half A\n%9s %7s %9s %10s %7s %9s %10s\n",
      theta, "N", "boxes", "B", "particles", "nodes", "sources", "fraction");
  for (const std::size_t n : {10000u, 100000u, 1000000u}) {
    const test::Gas g = test::plummer(n, 1.0, 1.0, 42);
    test::Gas a, b;
    for (std::size_t i = 0; i < g.size(); ++i)
      (g.x[i] < 0 ? a : b).push(g.x[i], g.y[i], g.z[i], g.m[i], g.h[i]);
    TreeOptions o;
    o.theta = theta;
    const Tree ta(a.view(), o), tb(b.view(), o);
    // The box size of SelfGravity::essential_sources: 256 boxes per rank, at least a group.
    const auto boxes =
        target_boxes(ta, nullptr, std::max<std::size_t>(o.group_size, a.size() / 256));
    EssentialSet set;
    essential_set(tb, boxes, theta, softening_support(o), set);
    std::printf("%9zu %7zu %9zu %10zu %7zu %9zu %10.3f\n", n, boxes.size(), b.size(), set.particles,
                set.point_masses, set.size(),
                static_cast<double>(set.size()) / static_cast<double>(b.size()));
  }
}
