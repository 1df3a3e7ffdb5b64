// Glass initial conditions by density-gradient relaxation (weighted Voronoi tessellation style,
// Diehl et al. 2015; Arth et al. 2019), see make_glass in orbita/sph/lattice.hpp.
#include <algorithm>
#include <cmath>
#include <random>

#include "orbita/core/errors.hpp"
#include "orbita/kernels/kernels.hpp"
#include "orbita/sph/lattice.hpp"
#include "orbita/sph/tree.hpp"

namespace orbita::sph {

namespace {

// One relaxation sweep: every point moves by -step h^2 grad(rho)/rho0 (unit-mass density
// normalised by the mean number density n0), limited to `cap` per sweep.
template <class K, int D>
void relax_once(LatticePoints& p, const Box& box, double h, double n0, double step, double cap,
                double momentum, std::vector<double>& dx, std::vector<double>& dy,
                std::vector<double>& dz) {
  const std::size_t n = p.size();
  NeighbourTree tree;
  tree.build(p.x.data(), p.y.data(), p.z.data(), n, box);
  const double reach = K::radius * h;
  const auto& leaves = tree.leaves();
#pragma omp parallel
  {
    Candidates c;
#pragma omp for schedule(dynamic, 8)
    for (std::size_t l = 0; l < leaves.size(); ++l) {
      tree.gather(l, reach, 0.0, c);
      const auto& node = tree.node(leaves[l]);
      for (std::uint32_t k = node.start; k < node.start + node.count; ++k) {
        const std::uint32_t i = tree.order()[k];
        double gx = 0, gy = 0, gz = 0;
        for (std::size_t m = 0; m < c.size(); ++m) {
          const double rx = p.x[i] - c.x[m], ry = p.y[i] - c.y[m], rz = p.z[i] - c.z[m];
          const double r2 = rx * rx + ry * ry + rz * rz;
          if (r2 >= reach * reach || r2 == 0.0) continue;
          const double f = kernels::Kernel<K, D>::grad_factor(std::sqrt(r2), h);  // (1/r) dW/dr < 0
          gx += f * rx;
          gy += f * ry;
          gz += f * rz;
        }
        // grad rho_i / rho0 = sum_j grad W_ij / n0; move down the gradient.
        double sx = momentum * dx[i] - step * h * h * gx / n0,
               sy = momentum * dy[i] - step * h * h * gy / n0,
               sz = momentum * dz[i] - step * h * h * gz / n0;
        const double s = std::sqrt(sx * sx + sy * sy + sz * sz);
        if (s > cap) sx *= cap / s, sy *= cap / s, sz *= cap / s;
        dx[i] = sx;
        dy[i] = sy;
        dz[i] = sz;
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = box.wrap(0, p.x[i] + dx[i]);
    if (D > 1) p.y[i] = box.wrap(1, p.y[i] + dy[i]);
    if (D > 2) p.z[i] = box.wrap(2, p.z[i] + dz[i]);
  }
}

// The tiled glass (GlassParams::tile_points): tiles per axis m_a ~ L_a / side with the side of a
// cube of tile_points points, one tile relaxed and copied, in tile order (x fastest), each copy
// wrapped into the region against the rounding of its offset.
LatticePoints tiled_glass(int dim, const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                          std::size_t n, const GlassParams& gp) {
  double V = 1;
  for (int a = 0; a < dim; ++a) V *= hi[a] - lo[a];
  const double side =
      std::pow(V * static_cast<double>(gp.tile_points) / static_cast<double>(n), 1.0 / dim);
  std::array<std::size_t, 3> m{1, 1, 1};
  std::array<double, 3> tile_hi = hi, width{0, 0, 0};
  std::size_t tiles = 1;
  for (int a = 0; a < dim; ++a) {
    m[a] = static_cast<std::size_t>(std::max(1.0, std::round((hi[a] - lo[a]) / side)));
    width[a] = (hi[a] - lo[a]) / static_cast<double>(m[a]);
    tile_hi[a] = lo[a] + width[a];
    tiles *= m[a];
  }
  GlassParams one = gp;
  one.tile_points = 0;
  const auto per_tile = static_cast<std::size_t>(
      std::max(2.0, std::round(static_cast<double>(n) / static_cast<double>(tiles))));
  const LatticePoints t = make_glass(dim, lo, tile_hi, per_tile, one);
  Box box{lo, hi, {dim > 0, dim > 1, dim > 2}};
  LatticePoints p;
  p.x.resize(tiles * per_tile);
  p.y.assign(p.x.size(), 0.0);
  p.z.assign(p.x.size(), 0.0);
  std::size_t k = 0;
  for (std::size_t c = 0; c < m[2]; ++c)
    for (std::size_t b = 0; b < m[1]; ++b)
      for (std::size_t a = 0; a < m[0]; ++a) {
        const double ox = static_cast<double>(a) * width[0], oy = static_cast<double>(b) * width[1],
                     oz = static_cast<double>(c) * width[2];
        for (std::size_t i = 0; i < per_tile; ++i, ++k) {
          p.x[k] = box.wrap(0, t.x[i] + ox);
          if (dim > 1) p.y[k] = box.wrap(1, t.y[i] + oy);
          if (dim > 2) p.z[k] = box.wrap(2, t.z[i] + oz);
        }
      }
  return p;
}

}  // namespace

LatticePoints make_glass(int dim, const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                         std::size_t n, const GlassParams& gp) {
  if (dim < 1 || dim > 3) throw InputError("glass: dim must be 1, 2 or 3");
  if (n < 2) throw InputError("glass: needs at least 2 points");
  if (!(gp.eta > 0) || !(gp.step > 0) || gp.iterations < 0)
    throw InputError("glass: eta and step must be positive, iterations non-negative");
  Box box{lo, hi, {false, false, false}};
  double V = 1;
  for (int a = 0; a < dim; ++a) {
    if (!(hi[a] > lo[a])) throw InputError("glass: region must have positive extent");
    box.periodic[a] = true;
    V *= hi[a] - lo[a];
  }
  for (int a = dim; a < 3; ++a) box.hi[a] = box.lo[a];
  if (gp.tile_points > 0 && n > gp.tile_points) return tiled_glass(dim, lo, hi, n, gp);
  const double n0 = static_cast<double>(n) / V;
  const double spacing = std::pow(1.0 / n0, 1.0 / dim);
  const double h = gp.eta * spacing;
  // The kernel support must fit in the periodic region (minimum image is not used here, but a
  // support wider than half the box would count the same neighbour twice).
  for (int a = 0; a < dim; ++a)
    if (kernels::with_kernel(gp.kernel, [](auto k) { return decltype(k)::radius; }) * h >
        0.5 * box.length(a))
      throw InputError("glass: too few points for the kernel support in this region");

  LatticePoints p;
  std::mt19937_64 rng(gp.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  p.x.resize(n);
  p.y.assign(n, 0.0);
  p.z.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = lo[0] + u(rng) * (hi[0] - lo[0]);
    if (dim > 1) p.y[i] = lo[1] + u(rng) * (hi[1] - lo[1]);
    if (dim > 2) p.z[i] = lo[2] + u(rng) * (hi[2] - lo[2]);
  }
  const double cap = 0.25 * spacing;
  std::vector<double> dx(n, 0.0), dy(n, 0.0), dz(n, 0.0);
  kernels::with_kernel(gp.kernel, [&](auto k) {
    using K = decltype(k);
    for (int it = 0; it < gp.iterations; ++it) {
      const double beta = it < gp.iterations / 4 ? 0.0 : gp.momentum;
      if (dim == 1)
        relax_once<K, 1>(p, box, h, n0, gp.step, cap, beta, dx, dy, dz);
      else if (dim == 2)
        relax_once<K, 2>(p, box, h, n0, gp.step, cap, beta, dx, dy, dz);
      else
        relax_once<K, 3>(p, box, h, n0, gp.step, cap, beta, dx, dy, dz);
    }
  });
  return p;
}

}  // namespace orbita::sph
