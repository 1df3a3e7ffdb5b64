#include "kd_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orbita::maps::detail {

KdTree::KdTree(const double* x, const double* y, const double* z, std::size_t n)
    : p_(n), order_(n), where_(n) {
  for (std::size_t i = 0; i < n; ++i) p_[i] = {x[i], y[i], z[i]}, order_[i] = std::uint32_t(i);
  nodes_.reserve(2 * (n / kLeaf + 1));
  if (n > 0) build(0, std::uint32_t(n));
  for (std::size_t t = 0; t < n; ++t) where_[order_[t]] = std::uint32_t(t);
}

std::int32_t KdTree::build(std::uint32_t start, std::uint32_t count) {
  Node nd;
  nd.start = start, nd.count = count;
  nd.lo = p_[start], nd.hi = p_[start];
  for (std::uint32_t i = start; i < start + count; ++i)
    for (int d = 0; d < 3; ++d)
      nd.lo[d] = std::min(nd.lo[d], p_[i][d]), nd.hi[d] = std::max(nd.hi[d], p_[i][d]);
  const auto id = std::int32_t(nodes_.size());
  nodes_.push_back(nd);
  if (count <= std::uint32_t(kLeaf)) return id;
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (nd.hi[d] - nd.lo[d] > nd.hi[axis] - nd.lo[axis]) axis = d;
  // Split at the median: points and their original indices permuted together.
  const std::uint32_t half = count / 2;
  std::vector<std::uint32_t> perm(count);
  for (std::uint32_t i = 0; i < count; ++i) perm[i] = i;
  std::nth_element(
      perm.begin(), perm.begin() + half, perm.end(),
      [&](std::uint32_t a, std::uint32_t b) { return p_[start + a][axis] < p_[start + b][axis]; });
  std::vector<std::array<double, 3>> pts(count);
  std::vector<std::uint32_t> ord(count);
  for (std::uint32_t i = 0; i < count; ++i)
    pts[i] = p_[start + perm[i]], ord[i] = order_[start + perm[i]];
  std::copy(pts.begin(), pts.end(), p_.begin() + start);
  std::copy(ord.begin(), ord.end(), order_.begin() + start);
  const std::int32_t l = build(start, half);
  const std::int32_t r = build(start + half, count - half);
  nodes_[std::size_t(id)].left = l, nodes_[std::size_t(id)].right = r;
  return id;
}

namespace {
double box_distance2(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                     const std::array<double, 3>& q) {
  double s = 0;
  for (int d = 0; d < 3; ++d) {
    const double e = q[d] < lo[d] ? lo[d] - q[d] : (q[d] > hi[d] ? q[d] - hi[d] : 0.0);
    s += e * e;
  }
  return s;
}
}  // namespace

// `heap`: a max-heap of the k smallest squared distances found so far.
void KdTree::search(std::int32_t node, const std::array<double, 3>& q, std::uint32_t self, int k,
                    std::vector<double>& heap) const {
  const Node& nd = nodes_[std::size_t(node)];
  const bool full = heap.size() == std::size_t(k);
  if (full && box_distance2(nd.lo, nd.hi, q) >= heap.front()) return;
  if (nd.left < 0) {
    for (std::uint32_t i = nd.start; i < nd.start + nd.count; ++i) {
      if (i == self) continue;
      const double dx = p_[i][0] - q[0], dy = p_[i][1] - q[1], dz = p_[i][2] - q[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (heap.size() < std::size_t(k)) {
        heap.push_back(d2);
        std::push_heap(heap.begin(), heap.end());
      } else if (d2 < heap.front()) {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = d2;
        std::push_heap(heap.begin(), heap.end());
      }
    }
    return;
  }
  const Node &a = nodes_[std::size_t(nd.left)], &b = nodes_[std::size_t(nd.right)];
  const bool left_first = box_distance2(a.lo, a.hi, q) <= box_distance2(b.lo, b.hi, q);
  search(left_first ? nd.left : nd.right, q, self, k, heap);
  search(left_first ? nd.right : nd.left, q, self, k, heap);
}

double KdTree::kth_distance2(std::size_t self, int k, std::vector<double>& heap) const {
  heap.clear();
  if (k < 1 || p_.size() <= std::size_t(k)) return std::numeric_limits<double>::infinity();
  const std::uint32_t t = where_[self];
  search(0, p_[t], t, k, heap);
  return heap.front();
}

}  // namespace orbita::maps::detail
