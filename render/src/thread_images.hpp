#pragma once
// Per-thread accumulation buffers merged after a parallel deposit: threads never write to the
// same memory, and the sum is deterministic for a fixed thread count.
#include <omp.h>

#include <vector>

namespace orbita::render::detail {

class ThreadImages {
 public:
  ThreadImages(std::size_t size, int layers)
      : size_(size), layers_(layers), threads_(omp_get_max_threads()),
        buf_(std::size_t(threads_) * layers * size, 0.0) {}
  int threads() const { return threads_; }
  // Layer `l` of the calling thread's buffer.
  double* mine(int l) { return buf_.data() + (std::size_t(omp_get_thread_num()) * layers_ + l) * size_; }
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
  std::vector<double> buf_;
};

}  // namespace orbita::render::detail
