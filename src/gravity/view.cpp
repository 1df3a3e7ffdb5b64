// Validation and std::vector helpers of the gravity views.
#include "orbita/gravity/view.hpp"

#include <string>

#include "orbita/core/errors.hpp"

namespace orbita::gravity {
namespace {

void need(const void* p, const char* what, const char* field) {
  if (p == nullptr) throw InputError(std::string(what) + ": array '" + field + "' is missing");
}

void same_size(std::size_t n, std::size_t got, const char* field) {
  if (got != n)
    throw InputError("gravity view: array '" + std::string(field) + "' has " + std::to_string(got) +
                     " entries, expected " + std::to_string(n));
}

}  // namespace

void GasView::validate(const char* what) const {
  if (n == 0) return;
  need(x, what, "x"), need(y, what, "y"), need(z, what, "z"), need(m, what, "m"),
      need(h, what, "h");
}

GasView GasView::of(const std::vector<double>& x, const std::vector<double>& y,
                    const std::vector<double>& z, const std::vector<double>& m,
                    const std::vector<double>& h, const std::vector<double>* zeta) {
  const std::size_t n = x.size();
  same_size(n, y.size(), "y"), same_size(n, z.size(), "z"), same_size(n, m.size(), "m");
  same_size(n, h.size(), "h");
  if (zeta) same_size(n, zeta->size(), "zeta");
  return {n, x.data(), y.data(), z.data(), m.data(), h.data(), zeta ? zeta->data() : nullptr};
}

void GasOutput::validate(const char* what) const {
  need(ax, what, "ax"), need(ay, what, "ay"), need(az, what, "az");
}

GasOutput GasOutput::of(std::size_t n, std::vector<double>& ax, std::vector<double>& ay,
                        std::vector<double>& az, std::vector<double>* phi) {
  ax.resize(n), ay.resize(n), az.resize(n);
  if (phi) phi->resize(n);
  return {ax.data(), ay.data(), az.data(), phi ? phi->data() : nullptr};
}

void PointView::validate(const char* what) const {
  if (n == 0) return;
  need(pos, what, "pos"), need(m, what, "m");
}

PointView PointView::of(const std::vector<Vec3>& pos, const std::vector<double>& m,
                        const std::vector<double>* eps) {
  same_size(pos.size(), m.size(), "m");
  if (eps) same_size(pos.size(), eps->size(), "eps");
  return {pos.size(), pos.data(), m.data(), eps ? eps->data() : nullptr};
}

}  // namespace orbita::gravity
