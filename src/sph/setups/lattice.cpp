#include "orbita/sph/lattice.hpp"

#include <algorithm>
#include <cmath>

namespace orbita::sph {

LatticePoints make_lattice(LatticeType type, int dim, const std::array<double, 3>& lo,
                           const std::array<double, 3>& hi, double n_target) {
  if (type == LatticeType::glass)
    return make_glass(dim, lo, hi, static_cast<std::size_t>(std::max(2.0, std::round(n_target))),
                      GlassParams{});
  LatticePoints p;
  double V = 1;
  for (int a = 0; a < dim; ++a) V *= hi[a] - lo[a];
  auto cells = [&](int a, double per_cell_points) {
    // Number of lattice cells along axis a for spacing from the target number density.
    const double spacing = std::pow(V * per_cell_points / n_target, 1.0 / dim);
    return std::max(1, static_cast<int>(std::lround((hi[a] - lo[a]) / spacing)));
  };
  // Room for every point at once: a count beyond memory fails here with std::bad_alloc instead of
  // after minutes of growing the arrays.
  auto reserve = [&p](double points) {
    const auto n = static_cast<std::size_t>(std::min(points, 1e19));
    p.x.reserve(n), p.y.reserve(n), p.z.reserve(n);
  };
  if (dim == 1 || type == LatticeType::cubic) {
    std::array<int, 3> n{1, 1, 1};
    for (int a = 0; a < dim; ++a) n[a] = cells(a, 1.0);
    reserve(double(n[0]) * n[1] * n[2]);
    std::array<double, 3> d{};
    for (int a = 0; a < 3; ++a) d[a] = a < dim ? (hi[a] - lo[a]) / n[a] : 0.0;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          p.x.push_back(dim > 0 ? lo[0] + (i + 0.5) * d[0] : 0.0);
          p.y.push_back(dim > 1 ? lo[1] + (j + 0.5) * d[1] : 0.0);
          p.z.push_back(dim > 2 ? lo[2] + (k + 0.5) * d[2] : 0.0);
        }
    return p;
  }
  if (dim == 2) {
    // Hexagonal: rows dy = sqrt(3)/2 dx apart, alternate rows shifted by dx/2; an even number of
    // rows keeps it periodic. Area per point sqrt(3)/2 dx^2.
    const double dx0 = std::sqrt(2.0 * V / (std::sqrt(3.0) * n_target));
    const int nx = std::max(1, static_cast<int>(std::lround((hi[0] - lo[0]) / dx0)));
    int ny =
        std::max(2, static_cast<int>(std::lround((hi[1] - lo[1]) / (dx0 * std::sqrt(3.0) / 2))));
    ny += ny % 2;
    reserve(double(nx) * ny);
    const double dx = (hi[0] - lo[0]) / nx, dy = (hi[1] - lo[1]) / ny;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        p.x.push_back(lo[0] + (i + 0.25 + 0.5 * (j % 2)) * dx);
        p.y.push_back(lo[1] + (j + 0.5) * dy);
        p.z.push_back(0.0);
      }
    return p;
  }
  // Face-centred cubic: 4 points per cubic cell.
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = cells(a, 4.0);
  reserve(4.0 * n[0] * n[1] * n[2]);
  std::array<double, 3> d{};
  for (int a = 0; a < 3; ++a) d[a] = (hi[a] - lo[a]) / n[a];
  static constexpr double basis[4][3] = {
      {0.25, 0.25, 0.25}, {0.75, 0.75, 0.25}, {0.75, 0.25, 0.75}, {0.25, 0.75, 0.75}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (const auto& b : basis) {
          p.x.push_back(lo[0] + (i + b[0]) * d[0]);
          p.y.push_back(lo[1] + (j + b[1]) * d[1]);
          p.z.push_back(lo[2] + (k + b[2]) * d[2]);
        }
  return p;
}

}  // namespace orbita::sph
