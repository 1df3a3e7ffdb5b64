// Locally essential sets (essential.hpp).
#include "orbita/gravity/essential.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "box_distance.hpp"
#include "dispatch.hpp"

namespace orbita::gravity {

void EssentialSet::clear() {
  x.clear(), y.clear(), z.clear(), m.clear(), h.clear(), zeta.clear();
  particles = point_masses = 0;
}

double softening_support(const TreeOptions& o) {
  return detail::with_softening(o, [](const auto& soft) { return soft.support; });
}

namespace {

// l / theta + delta of the walk's opening radius (Tree::finish_node), at another angle.
double opening_radius(const Node& n, double theta) {
  double l = 0, delta2 = 0;
  for (int a = 0; a < 3; ++a) {
    l = std::max(l, n.hi[a] - n.lo[a]);
    const double c = 0.5 * (n.lo[a] + n.hi[a]) - n.com[a];
    delta2 += c * c;
  }
  return theta > 0 ? l / theta + std::sqrt(delta2) : INFINITY;
}

bool far_from_all(const Node& n, std::span<const TargetBox> boxes, double theta, double support) {
  const double rcrit = opening_radius(n, theta);
  for (const TargetBox& b : boxes) {
    const double reach = support * n.hmax;
    if (detail::box_box_dist2(n.lo, n.hi, b.lo, b.hi) <= reach * reach) return false;
    if (detail::point_box_dist2(n.com, b.lo, b.hi) <= rcrit * rcrit) return false;
  }
  return true;
}

void push(EssentialSet& out, double x, double y, double z, double m, double h, double zeta) {
  out.x.push_back(x), out.y.push_back(y), out.z.push_back(z);
  out.m.push_back(m), out.h.push_back(h), out.zeta.push_back(zeta);
}

// Five point masses with the node's mass, centre of mass and traceless quadrupole
// Q = sum m (3 x x^T - r^2 I): in the eigenbasis of Q (eigenvalues q1 <= q2 <= q3, sum 0) a pair
// of masses M/6 at +-d_k along axis k adds s_k = M d_k^2 / 3 to sum m r^2 and 3 s_k - S to Q_kk
// (S = sum s). s_k = (q_k - q1) / 3 (no pair along axis 1) matches Q; the rest, M/3, sits at
// the centre of mass. The points are softened by nothing (h = 0): the export test keeps every
// target beyond the node's members' kernels.
void push_node(EssentialSet& out, const Node& n) {
  Eigen::Matrix3d q;
  q << n.quad[0], n.quad[1], n.quad[2], n.quad[1], n.quad[3], n.quad[4], n.quad[2], n.quad[4],
      n.quad[5];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(q);
  const Eigen::Vector3d e = eig.eigenvalues();  // ascending
  double centre = n.mass;
  for (int k = 1; k < 3 && n.mass > 0; ++k) {
    const double s = std::max(0.0, (e[k] - e[0]) / 3);
    if (s == 0) continue;
    const double d = std::sqrt(3 * s / n.mass), mu = n.mass / 6;
    const Eigen::Vector3d axis = eig.eigenvectors().col(k);
    for (const double sign : {1.0, -1.0})
      push(out, n.com[0] + sign * d * axis[0], n.com[1] + sign * d * axis[1],
           n.com[2] + sign * d * axis[2], mu, 0.0, 0.0);
    centre -= 2 * mu;
  }
  push(out, n.com[0], n.com[1], n.com[2], centre, 0.0, 0.0);
}

}  // namespace

void essential_set(const Tree& tree, std::span<const TargetBox> boxes, double theta, double support,
                   EssentialSet& out) {
  if (boxes.empty() || tree.size() == 0) return;
  const auto& nodes = tree.nodes();
  const auto nn = static_cast<std::int32_t>(nodes.size());
  for (std::int32_t i = 0; i < nn;) {
    const Node& n = nodes[static_cast<std::size_t>(i)];
    if (far_from_all(n, boxes, theta, support)) {
      push_node(out, n);
      ++out.point_masses;
      i = n.next;
    } else if (n.leaf) {
      for (std::uint32_t k = n.begin; k < n.end; ++k)
        push(out, tree.x(k), tree.y(k), tree.z(k), tree.m(k), tree.h(k),
             tree.has_zeta() ? tree.zeta(k) : 0.0);
      out.particles += n.end - n.begin;
      i = n.next;
    } else {
      ++i;
    }
    if (i < 0) break;
  }
}

std::vector<TargetBox> target_boxes(const Tree& tree, const std::uint8_t* active,
                                    std::size_t max_particles) {
  std::vector<TargetBox> boxes;
  const auto& nodes = tree.nodes();
  const auto nn = static_cast<std::int32_t>(nodes.size());
  for (std::int32_t i = 0; i < nn;) {
    const Node& n = nodes[static_cast<std::size_t>(i)];
    if (!n.leaf && n.end - n.begin > max_particles) {
      ++i;
      continue;
    }
    bool any = active == nullptr;
    for (std::uint32_t k = n.begin; k < n.end && !any; ++k) any = active[tree.original(k)] != 0;
    if (any) {
      TargetBox b;
      std::copy(n.lo, n.lo + 3, b.lo);
      std::copy(n.hi, n.hi + 3, b.hi);
      boxes.push_back(b);
    }
    i = n.next;
    if (i < 0) break;
  }
  return boxes;
}

}  // namespace orbita::gravity
