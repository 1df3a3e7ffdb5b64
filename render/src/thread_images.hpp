#pragma once
// Per-thread accumulation buffers merged after a parallel deposit: threads never write to the
// same memory, and the sum is deterministic for a fixed thread count. And the particle order
// that keeps each thread's writes local.
#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "orbita/render/interpolate.hpp"

namespace orbita::render::detail {

class ThreadImages {
 public:
  ThreadImages(std::size_t size, int layers)
      : size_(size),
        layers_(layers),
        threads_(omp_get_max_threads()),
        // calloc: large blocks come zeroed from the kernel (mmap), so no memset pass over
        // threads x layers x size doubles before the deposit.
        buf_(static_cast<double*>(
            std::calloc(std::size_t(threads_) * layers * size, sizeof(double)))) {
    if (!buf_ && size > 0) throw std::bad_alloc();
  }
  int threads() const { return threads_; }
  // Layer `l` of the calling thread's buffer.
  double* mine(int l) {
    return buf_.get() + (std::size_t(omp_get_thread_num()) * layers_ + l) * size_;
  }
  // Sum over threads of layer `l`, into out (size elements).
  void merge(int l, std::vector<double>& out) const {
    out.assign(size_, 0.0);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < size_; ++k) {
      double s = 0;
      for (int t = 0; t < threads_; ++t) s += buf_[(std::size_t(t) * layers_ + l) * size_ + k];
      out[k] = s;
    }
  }

 private:
  std::size_t size_;
  int layers_, threads_;
  struct Free {
    void operator()(double* p) const { std::free(p); }
  };
  std::unique_ptr<double[], Free> buf_;
};

// Particle indices ordered by the 64 x 64-pixel tile holding their centre (counting sort; off-image
// centres go to the nearest border tile). Consecutive particles then write to nearby pixels, so
// each thread's chunk stays in cache instead of scattering over the whole image; the sum is the
// same set of deposits, so this changes results only by the order of additions (rounding).
inline std::vector<std::size_t> tile_order(const SphSample& p, const PlaneSpec& s) {
  constexpr int kTile = 64;
  const int tx = (s.nx + kTile - 1) / kTile, ty = (s.ny + kTile - 1) / kTile;
  const double fx = s.nx / (s.x1 - s.x0) / kTile, fy = s.ny / (s.y1 - s.y0) / kTile;
  const std::size_t n = p.u.size();
  std::vector<int> key(n);
  std::vector<std::size_t> start(std::size_t(tx) * ty + 1, 0), order(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int a = int(std::clamp((p.u[j] - s.x0) * fx, 0.0, tx - 1.0));
    const int b = int(std::clamp((p.v[j] - s.y0) * fy, 0.0, ty - 1.0));
    key[j] = b * tx + a;
    ++start[key[j] + 1];
  }
  for (std::size_t t = 1; t < start.size(); ++t) start[t] += start[t - 1];
  for (std::size_t j = 0; j < n; ++j) order[start[key[j]]++] = j;
  return order;
}

}  // namespace orbita::render::detail
