#include "orbita/io/checkpoint_array.hpp"

#include <stdexcept>

namespace orbita::io {

CheckpointArray CheckpointArray::constant(std::size_t size, double value) {
  return CheckpointArray(size, [value](std::size_t, std::span<double> out) {
    std::fill(out.begin(), out.end(), value);
  });
}

void CheckpointArray::copy(std::size_t first, std::span<double> out) const {
  if (first > size_ || out.size() > size_ - first)
    throw std::out_of_range("CheckpointArray::copy: values beyond the array");
  if (fill_)
    fill_(first, out);
  else
    std::copy(values_.begin() + first, values_.begin() + first + out.size(), out.begin());
}

std::vector<double> CheckpointArray::materialise() const {
  std::vector<double> v(size_);
  copy(0, v);
  return v;
}

}  // namespace orbita::io
