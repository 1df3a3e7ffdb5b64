#pragma once
// Line-of-sight integrated SPH kernels and their exact integrals over polygons, tabulated once per
// kernel shape. For a particle of mass m and smoothing length h the column density at projected
// distance s is  Sigma(s) = m / h^2 Y(s/h),  Y(q) = sigma_3 \int f(sqrt(q^2 + z^2)) dz
// (the 3D kernel integrated along the line of sight; \int Y 2 pi q dq = 1).
//
// Exact pixel integrals follow Petkova, Laibe & Bonnell (2018, J. Comp. Phys. 353, 300): the
// integral of Y over a polygon is a signed sum over its edges of integrals over the triangles
// (particle centre, edge end points). For an edge on a line at distance d from the centre, from the
// foot of the perpendicular to the point at signed distance t along the line,
//   G(d, t) = \int_0^{atan(t/d)} F(d / cos phi) dphi,   F(q) = \int_0^q Y(s) s ds,
// and F = F_max = 1/(2 pi) beyond the support R, so for points outside the support
//   G(d, t) = G(d, t_c) + F_max [atan(|t|/d) - atan(t_c/d)],   t_c = sqrt(R^2 - d^2).
// G is tabulated on (d, t/t_c) in [0, R] x [0, 1] (see Line); the outside part is analytic.
// Pixel values are differences of G over one pixel, so table errors are amplified by
// (h / pixel)^2: the exact edge sums are used for particles up to a few pixels across, larger
// ones are sampled (column.hpp). Neighbouring pixels share edge values with opposite signs, so
// the sum over pixels telescopes: a particle's deposited mass equals m times the exact kernel
// fraction inside the image to rounding error.
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "orbita/kernels/kind.hpp"

namespace orbita::maps {

class ProjectedKernel {
 public:
  // Tabulates Y, F and G for `kind` (a few tens of ms).
  explicit ProjectedKernel(kernels::KernelKind kind);

  kernels::KernelKind kind() const { return kind_; }
  double radius() const { return R_; }
  static constexpr double F_max = 0.15915494309189533577;  // 1/(2 pi)

  // Column density of a unit mass with h = 1 at projected distance q (cubic Hermite, error
  // ~1e-12), and its cumulative F(q).
  double Y(double q) const;
  double F(double q) const;

  // Pixel average of Y over a square pixel of side a (units of h) centred at q^2 = q2, by the
  // corrected midpoint rule  Y + a^2/24 Laplacian(Y)  (error O(a^4)); `a2_24` = a^2 / 24. Both are
  // tabulated in q^2 (no square root; linear interpolation, error ~1e-7 of Y(0)).
  double pixel_average_q2(double q2, double a2_24) const {
    if (q2 >= R2_) return 0.0;
    const double x = q2 * q2_scale_;
    const int i = int(x);
    const double fr = x - i;
    const double* t = yq2_.data() + 2 * std::size_t(i);
    return (t[0] + fr * (t[2] - t[0])) + a2_24 * (t[1] + fr * (t[3] - t[1]));
  }

  // Y at q^2 = q2 from the same q^2 table, for q2 >= 0 (0 beyond the support: the table's last
  // node, at q = R, is exactly 0 and q2 is clamped to it). No branch, no square root.
  double Y_q2(double q2) const {
    const double x = std::min(q2, R2_) * q2_scale_;
    const int i = int(x);
    const double fr = x - i;
    const double* t = yq2_.data() + 2 * std::size_t(i);
    return t[0] + fr * (t[2] - t[0]);
  }
  // pixel_average_q2 without the support test, for callers that only pass q2 <= R^2.
  double pixel_average_q2_inside(double q2, double a2_24) const {
    const double x = std::min(q2, R2_) * q2_scale_;
    const int i = int(x);
    const double fr = x - i;
    const double* t = yq2_.data() + 2 * std::size_t(i);
    return (t[0] + fr * (t[2] - t[0])) + a2_24 * (t[1] + fr * (t[3] - t[1]));
  }

  // A by-value view of the q^2 table for inner pixel loops: the table pointer and scales are
  // locals of the caller, so the compiler knows they do not change when the loop stores pixel
  // values (through a ProjectedKernel reference it must reload them after every store). The table
  // holds node values with their forward differences, (Y_k, Y_{k+1} - Y_k, L_k, L_{k+1} - L_k), so
  // each linear interpolation is one fused multiply-add; the argument is q^2 already multiplied by
  // `scale` (callers scale their per-row and per-column squares once). Same values as Y_q2 /
  // pixel_average_q2_inside to rounding.
  struct Q2Table {
    const double* t;
    double scale, last;  // last = scale R^2: the node at q = R, where Y = 0
    double Y(double x) const {
      x = std::min(x, last);
      const int i = int(x);
      const double* p = t + 4 * i;
      return p[0] + (x - i) * p[1];
    }
    double average(double x, double a2_24) const {
      x = std::min(x, last);
      const int i = int(x);
      const double fr = x - i;
      const double* p = t + 4 * i;
      return (p[0] + fr * p[1]) + a2_24 * (p[2] + fr * p[3]);
    }
  };
  Q2Table q2_table() const { return {yq2d_.data(), q2_scale_, R2_ * q2_scale_}; }

  // Per-line data for G: distance d >= 0 from the particle centre to the line. G is smooth in
  // (d, t/t_c) near d = 0 but behaves like sqrt(R - d) near the support; there the deficit
  // D = F_max atan(t/d) - G, which vanishes like a high power of R - d, is tabulated instead.
  struct Line {
    enum Region { misses, near, far } region = misses;  // d >= R | d < R/2 | R/2 <= d < R
    double d = 0, tc = 0, row = 0, outside_constant = 0;
  };
  Line line(double d) const {
    Line l;
    l.d = d;
    if (d >= R_) return l;
    l.tc = std::sqrt(R_ * R_ - d * d);
    if (d < 0.5 * R_) {
      l.region = Line::near;
      l.row = d * row_scale_;
      if (d > 0) l.outside_constant = table(near_, l.row, u_last_) - F_max * std::atan(l.tc / d);
    } else {
      l.region = Line::far;
      l.row = (d - 0.5 * R_) * row_scale_;
    }
    return l;
  }
  // G(d, t) of the class comment (odd in t, G(0, t) = 0).
  double G(const Line& l, double t) const {
    const double a = std::abs(t);
    double g;
    if (l.d == 0) return 0.0;
    switch (l.region) {
      case Line::misses:
        g = F_max * std::atan(a / l.d);
        break;
      case Line::near:
        g = a < l.tc ? table(near_, l.row, a / l.tc * u_last_)
                     : l.outside_constant + F_max * std::atan(a / l.d);
        break;
      default:
        g = F_max * std::atan(a / l.d) - table(far_, l.row, std::min(a / l.tc, 1.0) * u_last_);
    }
    return t < 0 ? -g : g;
  }
  double G(double d, double t) const { return G(line(d), t); }
  // G with atan(|t| / d) supplied by the caller (`at`; d > 0), e.g. from the identity
  // atan(x) + atan(1/x) = pi/2 shared by the two lines through a pixel vertex.
  double G_atan(const Line& l, double t, double at) const {
    const double a = std::abs(t);
    double g;
    if (l.d == 0) return 0.0;
    switch (l.region) {
      case Line::misses:
        g = F_max * at;
        break;
      case Line::near:
        g = a < l.tc ? table(near_, l.row, a / l.tc * u_last_) : l.outside_constant + F_max * at;
        break;
      default:
        g = F_max * at - table(far_, l.row, std::min(a / l.tc, 1.0) * u_last_);
    }
    return t < 0 ? -g : g;
  }

  // G by direct quadrature (slow; for tests of the table).
  double G_quadrature(double d, double t) const;

 private:
  // Construction (projected_kernel.cpp): the q^2 tables of Y and its Laplacian from the quadrature
  // `Y_exact` times `norm`, and the G and D tables from F.
  void tabulate_q2(const std::function<double(double)>& Y_exact, double norm);
  void tabulate_g();

  // Bilinear interpolation in a table at fractional row r and column c.
  double table(const std::vector<double>& g, double r, double c) const {
    int i = int(r), k = int(c);
    if (i >= nd_ - 1) i = nd_ - 2;
    if (k >= nu_ - 1) k = nu_ - 2;
    const double fr = r - i, fc = c - k;
    const double* g0 = g.data() + std::size_t(i) * nu_ + k;
    const double* g1 = g0 + nu_;
    return (1 - fr) * ((1 - fc) * g0[0] + fc * g0[1]) + fr * ((1 - fc) * g1[0] + fc * g1[1]);
  }

  kernels::KernelKind kind_;
  double R_ = 2;
  int ny_ = 0;                 // Y/F nodes on [0, R]
  std::vector<double> y_, f_;  // Y and F at the nodes (normalised: 2 pi F(R) = 1)
  double R2_ = 4, q2_scale_ = 0;
  std::vector<double> yq2_;  // (Y, Laplacian Y) interleaved at q^2 = k R^2 / (nodes - 1)
  int nd_ = 0, nu_ = 0;      // rows (d) and columns (t/t_c) of each table
  double row_scale_ = 0, u_last_ = 0;
  std::vector<double> near_;  // G(d, u t_c) for d in [0, R/2]
  std::vector<double> far_;   // D(d, u t_c) for d in [R/2, R]
  std::vector<double> yq2d_;  // per node k: Y_k, Y_{k+1} - Y_k, L_k, L_{k+1} - L_k (L = Lap Y)
};

}  // namespace orbita::maps
