#pragma once
// Threading over particles: OpenMP only when the range is large enough to pay for a parallel
// region (entering one costs microseconds, a planet's Kepler drift ~50 ns), else a plain loop.
#include <cstddef>

namespace orbita::nbody::detail {

inline constexpr std::size_t kParallelThreshold = 2048;

template <class F>
void parallel_for(std::size_t begin, std::size_t end, F&& f) {
  if (end <= begin) return;
  if (end - begin < kParallelThreshold) {
    for (std::size_t i = begin; i < end; ++i) f(i);
    return;
  }
  const long long b = static_cast<long long>(begin), e = static_cast<long long>(end);
#pragma omp parallel for schedule(static)
  for (long long i = b; i < e; ++i) f(static_cast<std::size_t>(i));
}

}  // namespace orbita::nbody::detail
