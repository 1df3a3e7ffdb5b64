// Octree construction: particles are sorted along a Morton (Z-order) curve, so every octree cell is
// a contiguous key range; cells are split recursively until they hold at most leaf_size particles.
// Multipoles are accumulated bottom-up with the parallel-axis theorem for the quadrupole.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "orbita/core/errors.hpp"
#include "orbita/gravity/tree.hpp"

namespace orbita::gravity {
namespace {

constexpr int kMortonLevels = 21;  // 3 x 21 bits fit one 64-bit key

// Spreads the low 21 bits of v so that bit k lands on bit 3k.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

Tree::Tree(const GasView& src, const TreeOptions& opts) : opts_(opts), source_(src) {
  opts_.validate();
  src.validate("gravity tree sources");
  const std::size_t n = src.n;
  if (n > std::numeric_limits<std::uint32_t>::max() / 2)
    throw InputError("gravity tree: too many particles for 32-bit indices");
  if (n == 0) return;

  // Bounding cube of all particles.
  double lo[3] = {src.x[0], src.y[0], src.z[0]}, hi[3] = {lo[0], lo[1], lo[2]};
  for (std::size_t i = 0; i < n; ++i) {
    const double p[3] = {src.x[i], src.y[i], src.z[i]};
    for (int a = 0; a < 3; ++a) {
      if (!std::isfinite(p[a])) throw RunError("gravity tree: non-finite particle position");
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  const double side = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
  const double scale = ((1u << kMortonLevels) - 1) / side;

  std::vector<std::uint64_t> sorted(n);
  {
    std::vector<std::uint64_t> key(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto q = [&](double v, int a) {
        return static_cast<std::uint64_t>((v - lo[a]) * scale);
      };
      key[i] =
          spread3(q(src.x[i], 0)) << 2 | spread3(q(src.y[i], 1)) << 1 | spread3(q(src.z[i], 2));
    }
    order_.resize(n);
    std::iota(order_.begin(), order_.end(), 0u);
    std::sort(order_.begin(), order_.end(),
              [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
    for (std::size_t k = 0; k < n; ++k) sorted[k] = key[order_[k]];
  }  // the keys in particle order are freed before the nodes are made

  // Room for exactly the nodes the build makes: a growing array would hold its old and new
  // copies at once.
  nodes_.reserve(count_nodes(0, static_cast<std::uint32_t>(n), 0, sorted));
  build(0, static_cast<std::uint32_t>(n), 0, sorted);
}

namespace {

// The octant of each child: the keys of [begin, end) are sorted, so a child is the key range
// whose octant at `level` is `oct`. Calls child(first, stop) for each non-empty one, in order.
template <class Child>
void for_each_octant(std::uint32_t begin, std::uint32_t end, int level,
                     const std::vector<std::uint64_t>& keys, Child&& child) {
  const int shift = 3 * (kMortonLevels - 1 - level);
  std::uint32_t first = begin;
  for (std::uint64_t oct = 0; oct < 8 && first < end; ++oct) {
    const auto stop = static_cast<std::uint32_t>(
        std::partition_point(keys.begin() + first, keys.begin() + end,
                             [&](std::uint64_t k) { return ((k >> shift) & 7) <= oct; }) -
        keys.begin());
    if (stop > first) child(first, stop);
    first = stop;
  }
}

}  // namespace

bool Tree::is_leaf(std::uint32_t begin, std::uint32_t end, int level) const {
  return end - begin <= static_cast<std::uint32_t>(opts_.leaf_size) || level == kMortonLevels;
}

std::size_t Tree::count_nodes(std::uint32_t begin, std::uint32_t end, int level,
                              const std::vector<std::uint64_t>& keys) const {
  if (is_leaf(begin, end, level)) return 1;
  std::size_t count = 1;
  for_each_octant(begin, end, level, keys, [&](std::uint32_t first, std::uint32_t stop) {
    count += count_nodes(first, stop, level + 1, keys);
  });
  return count;
}

std::int32_t Tree::build(std::uint32_t begin, std::uint32_t end, int level,
                         const std::vector<std::uint64_t>& keys) {
  const auto idx = static_cast<std::int32_t>(nodes_.size());
  nodes_.emplace_back();
  nodes_[idx].begin = begin;
  nodes_[idx].end = end;
  const bool leaf = is_leaf(begin, end, level);
  nodes_[idx].leaf = leaf;
  if (leaf) {
    summarise_leaf(nodes_[idx]);
  } else {
    // The children are built first (the parent is addressed by index).
    std::vector<std::int32_t> children;
    for_each_octant(begin, end, level, keys, [&](std::uint32_t first, std::uint32_t stop) {
      children.push_back(build(first, stop, level + 1, keys));
    });
    summarise_parent(nodes_[idx], children);
  }
  Node& node = nodes_[idx];
  finish_node(node);
  node.next = static_cast<std::int32_t>(nodes_.size());
  return idx;
}

// A leaf's box, mass, centre of mass, largest h and quadrupole from its particles.
void Tree::summarise_leaf(Node& node) const {
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = std::numeric_limits<double>::infinity(), hi[a] = -lo[a];
  double mx[3] = {0, 0, 0}, mass = 0, hmax = 0;
  for (std::uint32_t k = node.begin; k < node.end; ++k) {
    const double p[3] = {x(k), y(k), z(k)};
    const double mk = m(k);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
      mx[a] += mk * p[a];
    }
    mass += mk;
    hmax = std::max(hmax, h(k));
  }
  node.mass = mass;
  node.hmax = hmax;
  for (int a = 0; a < 3; ++a) node.lo[a] = lo[a], node.hi[a] = hi[a];
  for (int a = 0; a < 3; ++a) node.com[a] = mass > 0 ? mx[a] / mass : 0.5 * (lo[a] + hi[a]);
  double q[6] = {0, 0, 0, 0, 0, 0};
  for (std::uint32_t k = node.begin; k < node.end; ++k) {
    const double d[3] = {x(k) - node.com[0], y(k) - node.com[1], z(k) - node.com[2]};
    const double mk = m(k);
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    q[0] += mk * (3 * d[0] * d[0] - d2);
    q[1] += mk * 3 * d[0] * d[1];
    q[2] += mk * 3 * d[0] * d[2];
    q[3] += mk * (3 * d[1] * d[1] - d2);
    q[4] += mk * 3 * d[1] * d[2];
    q[5] += mk * (3 * d[2] * d[2] - d2);
  }
  std::copy(q, q + 6, node.quad);
}

// A parent's box, mass, centre of mass and largest h from its children, and its quadrupole about
// its own centre of mass by the parallel-axis theorem.
void Tree::summarise_parent(Node& node, const std::vector<std::int32_t>& children) const {
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) lo[a] = std::numeric_limits<double>::infinity(), hi[a] = -lo[a];
  double mx[3] = {0, 0, 0}, mass = 0, hmax = 0;
  for (const std::int32_t c : children) {
    const Node& ch = nodes_[c];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], ch.lo[a]), hi[a] = std::max(hi[a], ch.hi[a]);
      mx[a] += ch.mass * ch.com[a];
    }
    mass += ch.mass;
    hmax = std::max(hmax, ch.hmax);
  }
  for (int a = 0; a < 3; ++a) node.com[a] = mass > 0 ? mx[a] / mass : 0.5 * (lo[a] + hi[a]);
  double q[6] = {0, 0, 0, 0, 0, 0};
  for (const std::int32_t c : children) {
    const Node& ch = nodes_[c];
    const double d[3] = {ch.com[0] - node.com[0], ch.com[1] - node.com[1], ch.com[2] - node.com[2]};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    q[0] += ch.quad[0] + ch.mass * (3 * d[0] * d[0] - d2);
    q[1] += ch.quad[1] + ch.mass * 3 * d[0] * d[1];
    q[2] += ch.quad[2] + ch.mass * 3 * d[0] * d[2];
    q[3] += ch.quad[3] + ch.mass * (3 * d[1] * d[1] - d2);
    q[4] += ch.quad[4] + ch.mass * 3 * d[1] * d[2];
    q[5] += ch.quad[5] + ch.mass * (3 * d[2] * d[2] - d2);
  }
  std::copy(q, q + 6, node.quad);
  node.mass = mass;
  node.hmax = hmax;
  for (int a = 0; a < 3; ++a) node.lo[a] = lo[a], node.hi[a] = hi[a];
}

// Opening radius r_crit = l / theta + delta, where l is the longest side of the node's tight box
// and delta the offset of the centre of mass from the box centre (Barnes 1994's correction, which
// keeps nodes whose mass sits at one edge from being accepted too early).
void Tree::finish_node(Node& node) const {
  double l = 0, delta2 = 0;
  for (int a = 0; a < 3; ++a) {
    l = std::max(l, node.hi[a] - node.lo[a]);
    const double c = 0.5 * (node.lo[a] + node.hi[a]) - node.com[a];
    delta2 += c * c;
  }
  node.rcrit = opts_.theta > 0 ? l / opts_.theta + std::sqrt(delta2)
                               : std::numeric_limits<double>::infinity();
}

std::vector<std::int32_t> Tree::groups() const {
  std::vector<std::int32_t> g;
  const auto nn = static_cast<std::int32_t>(nodes_.size());
  for (std::int32_t i = 0; i < nn;) {
    const Node& nd = nodes_[i];
    if (nd.leaf || nd.end - nd.begin <= static_cast<std::uint32_t>(opts_.group_size)) {
      g.push_back(i);
      i = nd.next;
    } else {
      ++i;
    }
  }
  return g;
}

}  // namespace orbita::gravity
