#include "orbita/core/particle_budget.hpp"

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

namespace orbita {

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

double resident_bytes() {
  // /proc/self/statm: total and resident pages.
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0.0;
  long total = 0, resident = 0;
  const bool ok = std::fscanf(f, "%ld %ld", &total, &resident) == 2;
  std::fclose(f);
  const long page = ::sysconf(_SC_PAGESIZE);
  return ok && page > 0 ? static_cast<double>(resident) * static_cast<double>(page) : 0.0;
}

double peak_resident_bytes() {
  rusage u{};
  if (::getrusage(RUSAGE_SELF, &u) != 0) return 0.0;
  return static_cast<double>(u.ru_maxrss) * 1024.0;  // kilobytes on Linux
}

std::int64_t particle_count(Section& s, std::int64_t fallback, const ParticleBudget& b) {
  const auto n = s.integer("n_particles", fallback, Bounds{b.at_least, 1e9, false, false});
  const double need = static_cast<double>(n) * b.peak_bytes_per_particle;
  const double have = physical_memory_bytes();
  if (have > 0 && need > have) {
    constexpr double gib = 1073741824.0;
    s.report("n_particles", fmt::format("{} particles need about {:.1f} GiB; this machine has "
                                        "{:.1f} GiB",
                                        n, need / gib, have / gib));
    return fallback;
  }
  return n;
}

}  // namespace orbita
