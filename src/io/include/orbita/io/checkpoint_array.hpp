#pragma once
// One /Checkpoint dataset as its writer sees it: a view of values held elsewhere (a model's own
// array), or values made block by block on demand (ids as doubles, an array of one value
// throughout), so that writing a checkpoint makes no full-size copy of any particle array.
#include <algorithm>
#include <cstddef>
#include <functional>
#include <span>
#include <utility>
#include <vector>

namespace orbita::io {

class CheckpointArray {
 public:
  // Puts values [first, first + out.size()) into out.
  using Fill = std::function<void(std::size_t first, std::span<double> out)>;

  CheckpointArray() = default;
  // A view (implicit: a span is the usual checkpoint entry).
  CheckpointArray(std::span<const double> values) : size_(values.size()), values_(values) {}
  CheckpointArray(std::size_t size, Fill fill) : size_(size), fill_(std::move(fill)) {}
  // `size` copies of `value`.
  static CheckpointArray constant(std::size_t size, double value);

  std::size_t size() const { return size_; }
  // The values when they are held elsewhere; null for made ones.
  const double* data() const { return fill_ ? nullptr : values_.data(); }
  // Values [first, first + out.size()) into out, whichever kind.
  void copy(std::size_t first, std::span<double> out) const;
  // Calls f(first, values) for consecutive blocks of at most `block` values covering the array
  // (views in one block, without a copy); `scratch` is the buffer of the made blocks.
  template <class F>
  void for_each_block(std::size_t block, std::vector<double>& scratch, F&& f) const {
    if (!fill_) {
      if (size_ > 0) f(std::size_t{0}, values_);
      return;
    }
    block = std::max<std::size_t>(block, 1);
    scratch.resize(std::min(block, size_));
    for (std::size_t first = 0; first < size_; first += block) {
      const std::span<double> out(scratch.data(), std::min(block, size_ - first));
      fill_(first, out);
      f(first, std::span<const double>(out));
    }
  }
  // A copy of every value.
  std::vector<double> materialise() const;

 private:
  std::size_t size_ = 0;
  std::span<const double> values_;
  Fill fill_;
};

}  // namespace orbita::io
