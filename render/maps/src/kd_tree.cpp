#include "kd_tree.hpp"

#include <algorithm>
#include <limits>

namespace orbita::maps::detail {

KdTree::KdTree(const double* x, const double* y, const double* z, std::size_t n) : p_(n) {
  for (std::size_t i = 0; i < n; ++i) p_[i] = {{x[i], y[i], z[i]}, std::uint32_t(i)};
  nodes_.reserve(4 * (n / kLeaf + 1));
  if (n > 0) build(0, std::uint32_t(n));
}

// Depth-first: a node's left child follows it in nodes_.
void KdTree::build(std::uint32_t start, std::uint32_t count) {
  Node nd;
  nd.start = start, nd.count = count;
  for (int d = 0; d < 3; ++d) nd.lo[d] = nd.hi[d] = p_[start].x[d];
  for (std::uint32_t i = start; i < start + count; ++i)
    for (int d = 0; d < 3; ++d)
      nd.lo[d] = std::min(nd.lo[d], p_[i].x[d]), nd.hi[d] = std::max(nd.hi[d], p_[i].x[d]);
  const std::size_t id = nodes_.size();
  nodes_.push_back(nd);
  if (count <= std::uint32_t(kLeaf)) return;
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (nd.hi[d] - nd.lo[d] > nd.hi[axis] - nd.lo[axis]) axis = d;
  const std::uint32_t half = count / 2;
  const auto first = p_.begin() + start;
  std::nth_element(first, first + half, first + count,
                   [axis](const Rec& a, const Rec& b) { return a.x[axis] < b.x[axis]; });
  build(start, half);
  nodes_[id].right = std::int32_t(nodes_.size());
  build(start + half, count - half);
}

namespace {
inline double box_distance2(const double* lo, const double* hi, const double* q) {
  double s = 0;
  for (int d = 0; d < 3; ++d) {
    const double e = q[d] < lo[d] ? lo[d] - q[d] : (q[d] > hi[d] ? q[d] - hi[d] : 0.0);
    s += e * e;
  }
  return s;
}
}  // namespace

double KdTree::kth_distance2(std::size_t t, int k, double bound2, std::vector<double>& heap) const {
  heap.clear();
  if (k < 1 || p_.size() <= std::size_t(k)) return std::numeric_limits<double>::infinity();
  const double* q = p_[t].x;
  // `heap`: a max-heap of the k smallest squared distances found so far; `worst` what a node or
  // point must beat.
  double worst = bound2;
  struct Item {
    std::int32_t node;
    double d2;
  };
  Item stack[128];
  int top = 0;
  stack[top++] = {0, 0.0};
  while (top > 0) {
    const Item it = stack[--top];
    if (it.d2 > worst) continue;
    const Node& nd = nodes_[std::size_t(it.node)];
    if (nd.right < 0) {
      for (std::uint32_t i = nd.start; i < nd.start + nd.count; ++i) {
        if (i == t) continue;
        const double dx = p_[i].x[0] - q[0], dy = p_[i].x[1] - q[1], dz = p_[i].x[2] - q[2];
        const double d2 = dx * dx + dy * dy + dz * dz;
        if (d2 > worst) continue;
        if (heap.size() < std::size_t(k)) {
          heap.push_back(d2);
          std::push_heap(heap.begin(), heap.end());
          if (heap.size() == std::size_t(k)) worst = std::min(worst, heap.front());
        } else {
          std::pop_heap(heap.begin(), heap.end());
          heap.back() = d2;
          std::push_heap(heap.begin(), heap.end());
          worst = heap.front();
        }
      }
      continue;
    }
    const std::int32_t a = it.node + 1, b = nd.right;
    const double da = box_distance2(nodes_[std::size_t(a)].lo, nodes_[std::size_t(a)].hi, q);
    const double db = box_distance2(nodes_[std::size_t(b)].lo, nodes_[std::size_t(b)].hi, q);
    // The nearer child is popped first.
    if (da <= db) {
      if (db <= worst) stack[top++] = {b, db};
      if (da <= worst) stack[top++] = {a, da};
    } else {
      if (da <= worst) stack[top++] = {a, da};
      if (db <= worst) stack[top++] = {b, db};
    }
  }
  return heap.size() == std::size_t(k) ? heap.front() : std::numeric_limits<double>::infinity();
}

}  // namespace orbita::maps::detail
