#pragma once
// A k-d tree over 3D points for k-nearest-neighbour queries (render/maps has no dependency on
// orbita::sph, whose tree gathers within a radius instead). Median splits on the widest axis of
// each node's box, in place on one array of point records, down to leaves of at most kLeaf
// points; queries walk the tree nearer child first with an explicit stack and prune nodes
// farther than the current k-th candidate, or than a bound the caller knows (the k-th distance
// of a nearby point plus the distance to it: the triangle inequality).
#include <array>
#include <cstdint>
#include <vector>

namespace orbita::maps::detail {

class KdTree {
 public:
  static constexpr int kLeaf = 16;
  // Builds over n points (copied, in tree order). O(n log n).
  KdTree(const double* x, const double* y, const double* z, std::size_t n);

  std::size_t size() const { return p_.size(); }
  // Original index of the point at tree position t; its coordinates.
  std::uint32_t index(std::size_t t) const { return p_[t].i; }
  const double* point(std::size_t t) const { return p_[t].x; }

  // Squared distance from the point at tree position t to its k-th nearest other point, given
  // `bound2` >= that (infinity when unknown); +infinity when there are fewer than k others.
  // `heap` is the caller's scratch (one per thread).
  double kth_distance2(std::size_t t, int k, double bound2, std::vector<double>& heap) const;

 private:
  struct Rec {
    double x[3];
    std::uint32_t i;
  };
  struct Node {
    double lo[3], hi[3];
    std::uint32_t start, count;
    std::int32_t right = -1;  // left child is this + 1; -1: leaf
  };
  void build(std::uint32_t start, std::uint32_t count);

  std::vector<Rec> p_;  // tree order
  std::vector<Node> nodes_;
};

}  // namespace orbita::maps::detail
