#include "orbita/sph/tree.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "orbita/core/errors.hpp"

namespace orbita::sph {

namespace {

// Subtrees over more points than this are built as separate OpenMP tasks.
constexpr std::uint32_t kTaskMin = 32768;

// {n(c), n(c + 1)} for n(c) = 1 if c <= L, else internal + n(c/2) + n(c - c/2). With k = c/2 both
// c and c + 1 split into halves from {k, k + 1}, so the pair follows from {n(k), n(k + 1)}: the
// recursion is O(log c) instead of visiting every node.
std::pair<std::size_t, std::size_t> size_pair(std::uint32_t c, std::uint32_t L, int internal) {
  if (c + 1 <= L) return {1, 1};
  const auto [a, b] = size_pair(c / 2, L, internal);
  if (c % 2 == 0) return {c <= L ? 1 : internal + 2 * a, internal + a + b};
  return {c <= L ? 1 : internal + a + b, internal + 2 * b};
}

}  // namespace

std::size_t NeighbourTree::subtree_size(std::uint32_t count, std::uint32_t leaf_size,
                                        int internal) {
  return size_pair(count, std::max(1u, leaf_size), internal).first;
}

void NeighbourTree::build(const double* x, const double* y, const double* z, std::size_t n,
                          const Box& box, int leaf_size, std::size_t n_first) {
  box_ = box;
  pos_[0] = x, pos_[1] = y, pos_[2] = z;
  const std::uint32_t L = static_cast<std::uint32_t>(std::max(1, leaf_size));
  const auto count = static_cast<std::uint32_t>(n);
  const bool two = n_first > 0 && n_first < n;
  const auto first = static_cast<std::uint32_t>(two ? n_first : n);
  order_.resize(n);
  if (two) {
    nodes_.assign(1 + subtree_size(first, L, 1) + subtree_size(count - first, L, 1), Node{});
    leaves_.assign(subtree_size(first, L, 0) + subtree_size(count - first, L, 0), 0u);
  } else {
    nodes_.assign(n > 0 ? subtree_size(count, L, 1) : 0, Node{});
    leaves_.assign(n > 0 ? subtree_size(count, L, 0) : 0, 0u);
  }
  if (n == 0) return;
#pragma omp parallel if (n > kTaskMin)
  {
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < n; ++k) order_[k] = static_cast<std::uint32_t>(k);
#pragma omp single
    {
      if (two) {  // the root splits the array at n_first; each part is a subtree of its own
        Node& root = nodes_[0];
        set_box(root, 0, count);
        root.start = 0;
        root.count = count;
        const std::size_t right = 1 + subtree_size(first, L, 1);
        root.right = static_cast<std::int32_t>(right);
        build_node(1, 0, 0, first, L);
        build_node(right, subtree_size(first, L, 0), first, count - first, L);
      } else {
        build_node(0, 0, 0, count, L);
      }
    }
  }
}

// Tight box of tree slots [start, start + count), with its cached centre and half-widths.
void NeighbourTree::set_box(Node& nd, std::uint32_t start, std::uint32_t count) const {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (std::uint32_t k = start; k < start + count; ++k) {
    const std::uint32_t i = order_[k];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], pos_[a][i]);
      hi[a] = std::max(hi[a], pos_[a][i]);
    }
  }
  for (int a = 0; a < 3; ++a) {
    nd.lo[a] = lo[a];
    nd.hi[a] = hi[a];
    nd.centre[a] = 0.5 * (lo[a] + hi[a]);
    nd.half[a] = 0.5 * (hi[a] - lo[a]);
  }
}

void NeighbourTree::build_node(std::size_t ni, std::size_t leaf, std::uint32_t start,
                               std::uint32_t count, std::uint32_t leaf_size) {
  Node& nd = nodes_[ni];
  set_box(nd, start, count);
  nd.start = start;
  nd.count = count;
  nd.right = -1;
  const double* lo = nd.lo;
  const double* hi = nd.hi;
  const auto first = order_.begin() + start, last = first + count;
  if (count <= leaf_size) {
    leaves_[leaf] = static_cast<std::uint32_t>(ni);
    return;
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
  const std::uint32_t half = count / 2;
  // The median split on the index array alone: the same comparisons, so the same selection, as
  // on records of position and index, without a copy of the positions.
  const double* p = pos_[axis];
  std::nth_element(first, first + half, last,
                   [p](std::uint32_t i, std::uint32_t j) { return p[i] < p[j]; });
  // Pre-order layout: the left child follows its parent, the right child follows the left
  // subtree; leaves are numbered left to right.
  const std::size_t right = ni + 1 + subtree_size(half, leaf_size, 1);
  const std::size_t right_leaf = leaf + subtree_size(half, leaf_size, 0);
  nd.right = static_cast<std::int32_t>(right);
  if (count > kTaskMin) {
#pragma omp task default(shared) firstprivate(ni, leaf, start, half, leaf_size)
    build_node(ni + 1, leaf, start, half, leaf_size);
    build_node(right, right_leaf, start + half, count - half, leaf_size);
#pragma omp taskwait
  } else {
    build_node(ni + 1, leaf, start, half, leaf_size);
    build_node(right, right_leaf, start + half, count - half, leaf_size);
  }
}

void NeighbourTree::refit(const double* x, const double* y, const double* z, std::size_t n) {
  if (n != order_.size())
    throw RunError("NeighbourTree::refit: " + std::to_string(n) + " points for a tree of " +
                   std::to_string(order_.size()));
  pos_[0] = x, pos_[1] = y, pos_[2] = z;
  const std::size_t nl = leaves_.size();
#pragma omp parallel for schedule(static) if (n > kTaskMin)
  for (std::size_t l = 0; l < nl; ++l) {
    Node& nd = nodes_[leaves_[l]];
    set_box(nd, nd.start, nd.count);
  }
  // Pre-order: a reverse sweep meets both children before their parent.
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& nd = nodes_[i];
    if (nd.right < 0) continue;
    const Node& l = nodes_[i + 1];
    const Node& r = nodes_[nd.right];
    for (int a = 0; a < 3; ++a) {
      nd.lo[a] = std::min(l.lo[a], r.lo[a]);
      nd.hi[a] = std::max(l.hi[a], r.hi[a]);
      nd.centre[a] = 0.5 * (nd.lo[a] + nd.hi[a]);
      nd.half[a] = 0.5 * (nd.hi[a] - nd.lo[a]);
    }
  }
}

void NeighbourTree::set_identity_order(const double* x, const double* y, const double* z) {
  std::iota(order_.begin(), order_.end(), 0u);
  pos_[0] = x, pos_[1] = y, pos_[2] = z;
}

void NeighbourTree::update_hmax(const double* h) {
  // Nodes are in depth-first pre-order: children follow their parent, so a reverse sweep sees
  // both children before the parent.
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& nd = nodes_[i];
    if (nd.right < 0) {
      double hm = 0;
      for (std::uint32_t k = nd.start; k < nd.start + nd.count; ++k)
        hm = std::max(hm, h[order_[k]]);
      nd.hmax = hm;
    } else {
      nd.hmax = std::max(nodes_[i + 1].hmax, nodes_[nd.right].hmax);
    }
  }
}

void NeighbourTree::push_leaf(const Node& n, const double shift[3], Candidates& out) const {
  for (std::uint32_t k = n.start; k < n.start + n.count; ++k) {
    const std::uint32_t i = order_[k];
    out.push(pos_[0][i] + shift[0], pos_[1][i] + shift[1], pos_[2][i] + shift[2], i);
  }
}

template <class Accept>
void NeighbourTree::walk(const double glo[3], const double ghi[3], Accept&& accept,
                         Candidates& out) const {
  if (nodes_.empty() || order_.empty()) return;
  double ge[3];
  for (int a = 0; a < 3; ++a) ge[a] = 0.5 * (ghi[a] - glo[a]);
  // Periodic images: particles seen at x_j + s, s in {-L, 0, L} per periodic axis; each image
  // is a separate walk whose root test prunes it unless the group is near that boundary.
  // (Reaches up to one box length are handled.)
  int range[3];
  for (int a = 0; a < 3; ++a) range[a] = box_.periodic[a] ? 1 : 0;
  std::uint32_t stack[128];
  for (int ix = -range[0]; ix <= range[0]; ++ix)
    for (int iy = -range[1]; iy <= range[1]; ++iy)
      for (int iz = -range[2]; iz <= range[2]; ++iz) {
        const double shift[3] = {ix * box_.length(0), iy * box_.length(1), iz * box_.length(2)};
        double gc[3];
        for (int a = 0; a < 3; ++a) gc[a] = 0.5 * (glo[a] + ghi[a]) - shift[a];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
          const std::uint32_t ni = stack[--top];
          const Node& n = nodes_[ni];
          double d2 = 0;
          for (int a = 0; a < 3; ++a) {
            const double d = std::max(0.0, std::abs(n.centre[a] - gc[a]) - n.half[a] - ge[a]);
            d2 += d * d;
          }
          if (!accept(d2, n)) continue;
          if (n.right < 0) {
            push_leaf(n, shift, out);
          } else {
            stack[top++] = static_cast<std::uint32_t>(n.right);
            stack[top++] = ni + 1;
          }
        }
      }
}

void NeighbourTree::gather(std::size_t leaf, double radius, double kernel_radius,
                           Candidates& out) const {
  out.clear();
  const Node& g = nodes_[leaves_[leaf]];
  const double r2 = radius * radius;
  if (kernel_radius > 0) {
    walk(
        g.lo, g.hi,
        [&](double d2, const Node& n) {
          const double reach = std::max(radius, kernel_radius * n.hmax);
          return d2 < reach * reach;
        },
        out);
  } else {
    walk(
        g.lo, g.hi, [&](double d2, const Node&) { return d2 < r2; }, out);
  }
}

void NeighbourTree::gather_point(double px, double py, double pz, double radius,
                                 double kernel_radius, Candidates& out) const {
  out.clear();
  const double p[3] = {px, py, pz};
  walk(
      p, p,
      [&](double d2, const Node& n) {
        const double reach = std::max(radius, kernel_radius * n.hmax);
        return d2 < reach * reach;
      },
      out);
}

}  // namespace orbita::sph
