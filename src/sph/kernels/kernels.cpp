#include "orbita/sph/kernels.hpp"

#include <string>

#include "orbita/core/errors.hpp"

namespace orbita::sph {

KernelKind parse_kernel(std::string_view name) {
  std::string known;
  for (const auto& [n, kind] : kernel_names) {
    if (n == name) return kind;
    known += (known.empty() ? "" : ", ") + std::string(n);
  }
  throw InputError("unknown SPH kernel '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace orbita::sph
