#pragma once
// Per-thread accumulation buffers merged after a parallel deposit: threads never write to the
// same memory, and the sum is deterministic for a fixed thread count.
#include <omp.h>

#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

namespace orbita::maps::detail {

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

}  // namespace orbita::maps::detail
