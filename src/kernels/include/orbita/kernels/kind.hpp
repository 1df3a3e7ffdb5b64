#pragma once
// The kernel choices, named as in scene files ([sph] kernel = "...").
#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "orbita/core/errors.hpp"

namespace orbita::kernels {

enum class KernelKind { cubic, gaussian, quartic, quintic, wendland_c2, wendland_c4, wendland_c6 };

// (name, kind) pairs in the order used for Section::choice and messages.
inline constexpr std::array<std::pair<std::string_view, KernelKind>, 7> kernel_names{{
    {"cubic", KernelKind::cubic},
    {"gaussian", KernelKind::gaussian},
    {"quartic", KernelKind::quartic},
    {"quintic", KernelKind::quintic},
    {"wendland_c2", KernelKind::wendland_c2},
    {"wendland_c4", KernelKind::wendland_c4},
    {"wendland_c6", KernelKind::wendland_c6},
}};

constexpr std::string_view kernel_name(KernelKind k) {
  for (const auto& [n, kind] : kernel_names)
    if (kind == k) return n;
  return "?";
}

// The kernel named `name`; throws orbita::InputError naming the known ones for any other.
inline KernelKind parse_kernel(std::string_view name) {
  std::string known;
  for (const auto& [n, kind] : kernel_names) {
    if (n == name) return kind;
    known += (known.empty() ? "" : ", ") + std::string(n);
  }
  throw InputError("unknown SPH kernel '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace orbita::kernels
