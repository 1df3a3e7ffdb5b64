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

void NeighbourTree::push_leaf(const Node& n, const double shift[3], bool per_particle_image,
                              double cx, double cy, double cz, Candidates& out) const {
  for (std::uint32_t k = n.start; k < n.start + n.count; ++k) {
    double px = xs_[k] - shift[0], py = ys_[k] - shift[1], pz = zs_[k] - shift[2];
    if (per_particle_image) {
      // Leaf as large as the box: choose the image nearest the query centre particle by particle.
      px = cx + box_.separation(0, px - cx);
      py = cy + box_.separation(1, py - cy);
      pz = cz + box_.separation(2, pz - cz);
    }
    out.push(px, py, pz, order_[k]);
  }
}

template <class Accept>
void NeighbourTree::walk(const double glo[3], const double ghi[3], Accept&& accept,
                         Candidates& out) const {
  if (nodes_.empty() || order_.empty()) return;
  double gc[3], ge[3];
  for (int a = 0; a < 3; ++a) {
    gc[a] = 0.5 * (glo[a] + ghi[a]);
    ge[a] = 0.5 * (ghi[a] - glo[a]);
  }
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    double d2 = 0, shift[3] = {0, 0, 0};
    bool per_particle = false;
    for (int a = 0; a < 3; ++a) {
      const double ne = n.half[a];
      double dc = n.centre[a] - gc[a];
      if (box_.periodic[a]) {
        const double L = box_.length(a);
        if (ne + ge[a] < 0.25 * L) {
          // Both centres lie in the box, so |dc| < L and one image shift suffices.
          if (dc > 0.5 * L) {
            dc -= L;
            shift[a] = L;
          } else if (dc < -0.5 * L) {
            dc += L;
            shift[a] = -L;
          }
        } else {
          // Too large for one image: do not prune on this axis.
          dc = 0;
          per_particle = true;
        }
      }
      const double d = std::max(0.0, std::abs(dc) - ne - ge[a]);
      d2 += d * d;
    }
    if (!accept(d2, n)) continue;
    if (n.right < 0) {
      push_leaf(n, shift, per_particle, gc[0], gc[1], gc[2], out);
    } else {
      stack[top++] = static_cast<std::uint32_t>(n.right);
      stack[top++] = static_cast<std::uint32_t>(&n - nodes_.data()) + 1;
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
