#include "ball_lattice.hpp"

namespace orbita::sph {

namespace {
LatticePoints inside(double R, double n_cube) {
  const LatticePoints all =
      make_lattice(LatticeType::close_packed, 3, {-R, -R, -R}, {R, R, R}, n_cube);
  LatticePoints in;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all.x[i] * all.x[i] + all.y[i] * all.y[i] + all.z[i] * all.z[i] < R * R) {
      in.x.push_back(all.x[i]);
      in.y.push_back(all.y[i]);
      in.z.push_back(all.z[i]);
    }
  return in;
}
}  // namespace

LatticePoints ball_lattice(double R, double n) {
  const double first = n * 6.0 / 3.14159265358979323846;
  const LatticePoints a = inside(R, first);
  if (a.size() == 0) return a;
  return inside(R, first * n / static_cast<double>(a.size()));
}

}  // namespace orbita::sph
