#pragma once
// Particle arrangements filling an axis-aligned region, for initial conditions.
//   cubic:        simple cubic (square in 2D, uniform in 1D)
//   close_packed: face-centred cubic in 3D, hexagonal in 2D (uniform in 1D); both tile a
//                 periodic box with an integer number of cells.
//   glass:        a relaxed, isotropic but irregular arrangement (see make_glass)
#include <array>
#include <cstdint>
#include <vector>

#include "orbita/kernels/kind.hpp"

namespace orbita::sph {

enum class LatticeType { cubic, close_packed, glass };

struct LatticePoints {
  std::vector<double> x, y, z;
  std::size_t size() const { return x.size(); }
};

// Fills [lo, hi) (only the first `dim` axes; others are 0) with a lattice of about
// `n_target` points; the spacing is adjusted per axis so that the region is tiled exactly.
// LatticeType::glass gives make_glass(dim, lo, hi, round(n_target), GlassParams{}) (periodic on
// the region; exactly n_target points unless tiled, see GlassParams::tile_points).
LatticePoints make_lattice(LatticeType type, int dim, const std::array<double, 3>& lo,
                           const std::array<double, 3>& hi, double n_target);

// Glass: n random points relaxed in the periodic region [lo, hi) until the SPH summation density
// is nearly uniform. Each iteration moves every point along the kernel-weighted repulsion
//   dx_i = -step h^2 sum_j (m/rho0) grad W(r_ij, h)       (h = eta (V/n)^(1/d), fixed)
// i.e. down the gradient of the SPH density, the weighted-Voronoi-tessellation relaxation of
// Diehl et al. (2015, PASA 32, e048) and Arth et al. (2019, arXiv:1907.11250), and the pressure-
// only "glass" of White (1996) / Springel (2005) with the dynamics replaced by heavy-ball
// momentum: after the first quarter of the iterations (random start, large moves) each
// displacement adds `momentum` times the previous one, which turns the diffusive O((L/dx)^2)
// convergence of long-wavelength density modes into O(L/dx). `step` is in units of h^2 times
// grad(rho)/rho0; moves are capped at dx/4 per iteration. Deterministic for a given seed.
// Measured density scatter (std of rho/rho0 about its mean, adaptive h): M4 eta 1.2 0.5 % in
// 2D (1600 points) and 3D (2744); M6 eta 1.0 0.23 % in 2D; random starts 144 % and 48 %.
// Large glasses are tiled (as GADGET's and Phantom's users replicate a glass file): above
// `tile_points` points the region is cut into M near-cubic tiles, one periodic tile of
// round(n/M) points is relaxed and copied into all M, so the cost no longer grows with n and the
// count is M round(n/M) (within M/2 of n; exactly n when M divides it, as 2^24 = 512 tiles of
// 32^3). The copies join seamlessly because the tile is periodic; the glass then repeats with the
// tile's period (32 spacings by default), far beyond the kernel's reach. 0 never tiles.
struct GlassParams {
  kernels::KernelKind kernel = kernels::KernelKind::cubic;
  double eta = 1.2;
  int iterations = 150;
  double step = 0.1;
  double momentum = 0.9;
  std::uint64_t seed = 1;
  std::size_t tile_points = 32768;
};
LatticePoints make_glass(int dim, const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                         std::size_t n, const GlassParams& p);

// Relative error rho/rho0 - 1 of the summation density at every point of an infinite perfect
// lattice of the given type (line, square/triangular, simple cubic/face-centred cubic), with the
// self-consistent adaptive h = eta (m/rho)^(1/d) as the solver computes it; optionally with the
// Dehnen & Aly (2012) self-contribution correction (Wendland kernels, 3D only). An independent
// reference for the solver on periodic lattices and the table of kernel discreteness errors.
double lattice_density_error(kernels::KernelKind kernel, LatticeType type, int dim, double eta,
                             bool dehnen_aly_correction = false);

}  // namespace orbita::sph
