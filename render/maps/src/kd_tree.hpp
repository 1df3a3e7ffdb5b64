#pragma once
// A k-d tree over 3D points for k-nearest-neighbour queries (render/maps has no dependency on
// orbita::sph, whose tree gathers within a radius instead). Median splits on the widest axis of
// each node's box down to leaves of at most kLeaf points; queries descend nearer child first
// and prune nodes whose box is farther than the current k-th candidate.
#include <array>
#include <cstdint>
#include <vector>

namespace orbita::maps::detail {

class KdTree {
 public:
  static constexpr int kLeaf = 12;
  // Builds over n points (copied, in tree order). O(n log n).
  KdTree(const double* x, const double* y, const double* z, std::size_t n);

  // Squared distance from point `self` (an index into the arrays given to the constructor) to
  // its k-th nearest other point, or +infinity when there are fewer than k others. `heap` is
  // the caller's scratch (one per thread).
  double kth_distance2(std::size_t self, int k, std::vector<double>& heap) const;
  // The points in tree order (original indices): queries in this order touch nearby memory.
  const std::vector<std::uint32_t>& order() const { return order_; }

 private:
  struct Node {
    std::array<double, 3> lo, hi;
    std::uint32_t start, count;
    std::int32_t left = -1, right = -1;  // -1: leaf
  };
  std::int32_t build(std::uint32_t start, std::uint32_t count);
  void search(std::int32_t node, const std::array<double, 3>& q, std::uint32_t self, int k,
              std::vector<double>& heap) const;

  std::vector<std::array<double, 3>> p_;  // tree order
  std::vector<std::uint32_t> order_;      // tree position -> original index
  std::vector<std::uint32_t> where_;      // original index -> tree position
  std::vector<Node> nodes_;
};

}  // namespace orbita::maps::detail
