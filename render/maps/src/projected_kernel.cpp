#include "orbita/maps/projected_kernel.hpp"

#include <array>
#include <functional>

#include "orbita/kernels/kernels.hpp"

namespace orbita::maps {
namespace {

// 8-point Gauss-Legendre rule on [-1, 1] (exact for polynomials of degree 15).
constexpr std::array<double, 4> kGlX{0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                     0.9602898564975363};
constexpr std::array<double, 4> kGlW{0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                     0.1012285362903763};

// \int_a^b g with `panels` composite 8-point Gauss-Legendre panels.
double integrate(const std::function<double(double)>& g, double a, double b, int panels) {
  double s = 0;
  const double w = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double c = a + (p + 0.5) * w, hw = 0.5 * w;
    for (int k = 0; k < 4; ++k) s += kGlW[k] * hw * (g(c - hw * kGlX[k]) + g(c + hw * kGlX[k]));
  }
  return s;
}

// \int_a^b g by the 2-point Gauss-Legendre rule (for the narrow panels of the G tables).
template <class G>
double integrate2(const G& g, double a, double b) {
  const double c = 0.5 * (a + b), hw = 0.5 * (b - a) * 0.5773502691896257;
  return 0.5 * (b - a) * (g(c - hw) + g(c + hw));
}

constexpr int kQ2Nodes = 8193;  // (Y, Laplacian) nodes in q^2
constexpr int kYNodes = 2049;   // Hermite nodes for Y and F on [0, R]
constexpr int kZPanels = 24;    // panels for the line-of-sight integral
constexpr int kGRows = 513;     // d nodes per half of [0, R]
constexpr int kGCols = 1025;    // t/t_c nodes (bilinear error ~5e-8 F_max)

}  // namespace

ProjectedKernel::ProjectedKernel(kernels::KernelKind kind) : kind_(kind) {
  // Shape f, 3D normalisation and support of the kernel named by `kind`.
  std::function<double(double)> f;
  double sigma3 = 0;
  kernels::with_kernel(kind, [&](auto k) {
    using K = decltype(k);
    f = [](double q) { return K::f(q); };
    sigma3 = K::sigma[2];
    R_ = K::radius;
  });
  // Y(s) = 2 sigma_3 \int_0^{sqrt(R^2 - s^2)} f(sqrt(s^2 + z^2)) dz.
  auto Y_exact = [&](double s) {
    const double zmax = std::sqrt(std::max(0.0, R_ * R_ - s * s));
    if (zmax == 0) return 0.0;
    return 2 * sigma3 *
           integrate([&](double z) { return f(std::sqrt(s * s + z * z)); }, 0, zmax, kZPanels);
  };
  ny_ = kYNodes;
  y_.resize(ny_);
  f_.resize(ny_);
  const double ds = R_ / (ny_ - 1);
  for (int i = 0; i < ny_; ++i) y_[i] = Y_exact(i * ds);
  f_[0] = 0;
  for (int i = 1; i < ny_; ++i)
    f_[i] =
        f_[i - 1] + integrate([&](double s) { return Y_exact(s) * s; }, (i - 1) * ds, i * ds, 1);
  // Normalise so the projected kernel integrates to exactly one: 2 pi F(R) = 1.
  const double norm = 1.0 / (2 * M_PI * f_.back());
  for (int i = 0; i < ny_; ++i) y_[i] *= norm, f_[i] *= norm;
  f_.back() = F_max;

  tabulate_q2(Y_exact, norm);
  tabulate_g();
}

// Y and its Laplacian Y'' + Y'/q on a grid uniform in q^2, for the corrected midpoint rule.
void ProjectedKernel::tabulate_q2(const std::function<double(double)>& Y_exact, double norm) {
  // Derivatives of the quadrature Y by central differences (step 1e-3 of R: truncation ~1e-7,
  // rounding ~1e-13 / 1e-6 relative; they are multiplied by (pixel / h)^2 / 24 < 2e-3).
  R2_ = R_ * R_;
  const int nq = kQ2Nodes;
  q2_scale_ = (nq - 1) / R2_;
  yq2_.assign(2 * std::size_t(nq + 1), 0.0);
  const double e = 1e-3 * R_;
  for (int k = 0; k < nq; ++k) {
    const double q = std::sqrt(k / q2_scale_);
    const double y0 = norm * Y_exact(q);
    yq2_[2 * k] = y0;
    double lap;
    if (q < e) {  // at the centre: Laplacian = 2 Y''(0) (both directions), Y even in q
      lap = 2 * 2 * (norm * Y_exact(e) - y0) / (e * e);
    } else {
      const double yp = norm * Y_exact(q + e), ym = norm * Y_exact(q - e);
      lap = (yp - 2 * y0 + ym) / (e * e) + (yp - ym) / (2 * e * q);
    }
    yq2_[2 * k + 1] = lap;
  }

  // The same nodes with forward differences (Q2Table); the extra node past q = R repeats zeros.
  yq2d_.assign(4 * std::size_t(nq + 1), 0.0);
  for (int k = 0; k < nq; ++k) {
    const double* t = yq2_.data() + 2 * std::size_t(k);
    double* d = yq2d_.data() + 4 * std::size_t(k);
    d[0] = t[0], d[1] = t[2] - t[0], d[2] = t[1], d[3] = t[3] - t[1];
  }
}

// G (near) and D (far) by cumulative quadrature along each line.
void ProjectedKernel::tabulate_g() {
  nd_ = kGRows;
  nu_ = kGCols;
  row_scale_ = (nd_ - 1) / (0.5 * R_);
  u_last_ = nu_ - 1;
  near_.assign(std::size_t(nd_) * nu_, 0.0);
  far_.assign(std::size_t(nd_) * nu_, 0.0);
  for (int i = 0; i < nd_; ++i) {
    for (int half = 0; half < 2; ++half) {
      const double d = (half ? 0.5 * R_ : 0.0) + i / row_scale_;
      if (d <= 0 || d >= R_) continue;  // rows identically zero
      const double tc = std::sqrt(R_ * R_ - d * d);
      auto g = [&](double tau) { return d / (d * d + tau * tau) * F(std::hypot(d, tau)); };
      auto deficit = [&](double tau) {
        return d / (d * d + tau * tau) * (F_max - F(std::hypot(d, tau)));
      };
      double* row = (half ? far_ : near_).data() + std::size_t(i) * nu_;
      for (int k = 1; k < nu_; ++k) {
        const double a = tc * (k - 1) / u_last_, b = tc * k / u_last_;
        row[k] = row[k - 1] + (half ? integrate2(deficit, a, b) : integrate2(g, a, b));
      }
    }
  }
}

double ProjectedKernel::Y(double q) const {
  if (q >= R_) return 0.0;
  // Linear is enough for Y (used for display and tests); F below is Hermite.
  const double x = q / R_ * (ny_ - 1);
  const int i = std::min(int(x), ny_ - 2);
  const double fr = x - i;
  return (1 - fr) * y_[i] + fr * y_[i + 1];
}

double ProjectedKernel::F(double q) const {
  if (q >= R_) return F_max;
  // Cubic Hermite with the exact derivative F'(q) = Y(q) q at the nodes.
  const double ds = R_ / (ny_ - 1);
  const double x = q / ds;
  const int i = std::min(int(x), ny_ - 2);
  const double s = x - i, s2 = s * s, s3 = s2 * s;
  const double d0 = y_[i] * i * ds * ds, d1 = y_[i + 1] * (i + 1) * ds * ds;
  return (2 * s3 - 3 * s2 + 1) * f_[i] + (s3 - 2 * s2 + s) * d0 + (-2 * s3 + 3 * s2) * f_[i + 1] +
         (s3 - s2) * d1;
}

double ProjectedKernel::G_quadrature(double d, double t) const {
  if (d == 0) return 0.0;
  const double a = std::abs(t);
  auto integrand = [&](double tau) { return d / (d * d + tau * tau) * F(std::hypot(d, tau)); };
  // Split where the line leaves the support (F has a kink there).
  const double tc = d < R_ ? std::sqrt(R_ * R_ - d * d) : 0.0;
  const double g = a <= tc ? integrate(integrand, 0, a, 256)
                           : integrate(integrand, 0, tc, 256) + integrate(integrand, tc, a, 256);
  return t < 0 ? -g : g;
}

}  // namespace orbita::maps
