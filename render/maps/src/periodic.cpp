// Periodic images of the particles near periodic faces (periodic.hpp).
#include "orbita/maps/periodic.hpp"

#include "orbita/core/errors.hpp"

namespace orbita::maps {

std::size_t add_periodic_images(SphSample& p, const PeriodicBox& box, double support_radius,
                                bool images_w) {
  std::array<bool, 3> use{};
  std::array<double, 3> L{};
  for (int d = 0; d < 3; ++d) {
    use[d] = box.periodic[d] && (d < 2 || images_w);
    L[d] = box.hi[d] - box.lo[d];
    if (use[d] && !(L[d] > 0))
      throw InputError("render: periodic box axis " + std::to_string(d) + " has hi <= lo");
  }
  if (!use[0] && !use[1] && !use[2]) return 0;
  const std::size_t n = p.u.size();
  const bool has_rho = p.rho.size() == n, has_a = p.a.size() == n;
  std::array<std::vector<double>*, 3> x{&p.u, &p.v, &p.w};
  std::size_t added = 0;
  for (std::size_t j = 0; j < n; ++j) {
    // Per axis the shifts that bring a copy of the support back over the box: +L when the
    // support crosses the low face, -L when it crosses the high one (both for a support wider
    // than the box is impossible in a valid run: h < L / (2 R)).
    std::array<int, 3> shifts[3];
    std::array<int, 3> count{1, 1, 1};
    const double r = support_radius * p.h[j];
    for (int d = 0; d < 3; ++d) {
      shifts[d] = {0, 0, 0};
      if (!use[d]) continue;
      const double xd = (*x[d])[j];
      if (xd - box.lo[d] < r) shifts[d][count[d]++] = 1;
      if (box.hi[d] - xd < r) shifts[d][count[d]++] = -1;
    }
    const double u = p.u[j], v = p.v[j], w = p.w[j], m = p.m[j], h = p.h[j];
    const double rho = has_rho ? p.rho[j] : 0.0, val = has_a ? p.a[j] : 0.0;
    for (int a = 0; a < count[0]; ++a)
      for (int b = 0; b < count[1]; ++b)
        for (int c = 0; c < count[2]; ++c) {
          if (a == 0 && b == 0 && c == 0) continue;  // the particle itself
          p.u.push_back(u + shifts[0][a] * L[0]);
          p.v.push_back(v + shifts[1][b] * L[1]);
          p.w.push_back(w + shifts[2][c] * L[2]);
          p.m.push_back(m);
          p.h.push_back(h);
          if (has_rho) p.rho.push_back(rho);
          if (has_a) p.a.push_back(val);
          ++added;
        }
  }
  return added;
}

}  // namespace orbita::maps
