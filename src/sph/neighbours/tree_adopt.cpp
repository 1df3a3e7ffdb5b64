// NeighbourTree::adopt: a build's layout over points in the order given, then a refit for the
// boxes (see tree.hpp).
#include <algorithm>
#include <numeric>

#include "orbita/sph/tree.hpp"

namespace orbita::sph {

// The node and leaf numbering of build_node (pre-order, left half count/2) without the median
// selection.
void NeighbourTree::layout_node(std::size_t ni, std::size_t leaf, std::uint32_t start,
                                std::uint32_t count, std::uint32_t leaf_size) {
  Node& nd = nodes_[ni];
  nd.start = start;
  nd.count = count;
  nd.right = -1;
  if (count <= leaf_size) {
    leaves_[leaf] = static_cast<std::uint32_t>(ni);
    return;
  }
  const std::uint32_t half = count / 2;
  const std::size_t right = ni + 1 + subtree_size(half, leaf_size, 1);
  nd.right = static_cast<std::int32_t>(right);
  layout_node(ni + 1, leaf, start, half, leaf_size);
  layout_node(right, leaf + subtree_size(half, leaf_size, 0), start + half, count - half,
              leaf_size);
}

void NeighbourTree::adopt(const double* x, const double* y, const double* z, std::size_t n,
                          const Box& box, int leaf_size) {
  box_ = box;
  const std::uint32_t L = static_cast<std::uint32_t>(std::max(1, leaf_size));
  const auto count = static_cast<std::uint32_t>(n);
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  nodes_.assign(n > 0 ? subtree_size(count, L, 1) : 0, Node{});
  leaves_.assign(n > 0 ? subtree_size(count, L, 0) : 0, 0u);
  if (n == 0) return;
  layout_node(0, 0, 0, count, L);
  refit(x, y, z, n);
}

}  // namespace orbita::sph
