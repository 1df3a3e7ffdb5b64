#include "orbita/sph/tree.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace orbita::sph {

void NeighbourTree::build(const double* x, const double* y, const double* z, std::size_t n,
                          const Box& box, int leaf_size) {
  box_ = box;
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  xs_.assign(x, x + n);
  ys_.assign(y, y + n);
  zs_.assign(z, z + n);
  nodes_.clear();
  leaves_.clear();
  nodes_.reserve(4 * n / std::max(1, leaf_size) + 4);
  nodes_.emplace_back();
  if (n > 0) build_node(0, 0, static_cast<std::uint32_t>(n), std::max(1, leaf_size));
  // Positions into tree order.
  std::vector<double> tmp(n);
  for (auto* a : {&xs_, &ys_, &zs_}) {
    for (std::size_t k = 0; k < n; ++k) tmp[k] = (*a)[order_[k]];
    a->swap(tmp);
  }
}

void NeighbourTree::build_node(std::size_t ni, std::uint32_t start, std::uint32_t count,
                               int leaf_size) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  const double* pos[3] = {xs_.data(), ys_.data(), zs_.data()};
  for (std::uint32_t k = start; k < start + count; ++k) {
    const std::uint32_t p = order_[k];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], pos[a][p]);
      hi[a] = std::max(hi[a], pos[a][p]);
    }
  }
  {
    Node& nd = nodes_[ni];
    for (int a = 0; a < 3; ++a) {
      nd.lo[a] = lo[a];
      nd.hi[a] = hi[a];
      nd.centre[a] = 0.5 * (lo[a] + hi[a]);
      nd.half[a] = 0.5 * (hi[a] - lo[a]);
    }
    nd.start = start;
    nd.count = count;
    nd.right = -1;
  }
  if (count <= static_cast<std::uint32_t>(leaf_size)) {
    leaves_.push_back(static_cast<std::uint32_t>(ni));
    return;
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
  const std::uint32_t half = count / 2;
  const double* pa = pos[axis];
  std::nth_element(order_.begin() + start, order_.begin() + start + half,
                   order_.begin() + start + count,
                   [pa](std::uint32_t i, std::uint32_t j) { return pa[i] < pa[j]; });
  const std::size_t left = nodes_.size();
  nodes_.emplace_back();
  build_node(left, start, half, leaf_size);
  const std::size_t right = nodes_.size();
  nodes_.emplace_back();
  nodes_[ni].right = static_cast<std::int32_t>(right);
  build_node(right, start + half, count - half, leaf_size);
}

void NeighbourTree::set_identity_order() { std::iota(order_.begin(), order_.end(), 0u); }

void NeighbourTree::update_hmax(const double* h) {
  // Nodes are in depth-first pre-order: children follow their parent, so a reverse sweep sees
  // both children before the parent.
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& nd = nodes_[i];
    if (nd.right < 0) {
      double hm = 0;
      for (std::uint32_t k = nd.start; k < nd.start + nd.count; ++k) hm = std::max(hm, h[order_[k]]);
      nd.hmax = hm;
    } else {
      nd.hmax = std::max(nodes_[i + 1].hmax, nodes_[nd.right].hmax);
    }
  }
}

void NeighbourTree::push_leaf(const Node& n, const double shift[3], Candidates& out) const {
  for (std::uint32_t k = n.start; k < n.start + n.count; ++k)
    out.push(xs_[k] + shift[0], ys_[k] + shift[1], zs_[k] + shift[2], order_[k]);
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
    walk(g.lo, g.hi,
         [&](double d2, const Node& n) {
           const double reach = std::max(radius, kernel_radius * n.hmax);
           return d2 < reach * reach;
         },
         out);
  } else {
    walk(g.lo, g.hi, [&](double d2, const Node&) { return d2 < r2; }, out);
  }
}

void NeighbourTree::gather_point(double px, double py, double pz, double radius,
                                 double kernel_radius, Candidates& out) const {
  out.clear();
  const double p[3] = {px, py, pz};
  walk(p, p,
       [&](double d2, const Node& n) {
         const double reach = std::max(radius, kernel_radius * n.hmax);
         return d2 < reach * reach;
       },
       out);
}

}  // namespace orbita::sph
