#pragma once
// Locally essential sets (Salmon & Warren 1994; the pseudo-particles of GADGET-2, Springel 2005):
// what one part of the particles (a rank's) must hand to a region (another rank's targets, as a
// set of boxes) so that a tree over the region's own particles and the set gives the region's
// targets their forces to the tree's accuracy. The part's tree is walked against every box at
// once:
//   a node far from every box passes as point masses (below):
//                dist(com_N, box) > l_N / theta + delta_N   and
//                dist(B_N, box)   > support * h_N            for every box;
//   a leaf that fails the test passes its particles (x, y, z, m, h, zeta) one by one;
//   any other node that fails it is opened.
// The first condition is the tree walk's own opening test. The second keeps every target outside
// the kernels of the node's members, so their softening terms vanish there; a target's own
// kernel may still reach the node (a large h in sparse gas), and then the walk softens its pairs
// with the node's points by the target's h, as it would the node's members. A
// node passes as five point masses with its mass, centre of mass and quadrupole (essential.cpp),
// so the receiving tree sees every multipole the walk would have used.
#include <span>
#include <vector>

#include "orbita/gravity/tree.hpp"

namespace orbita::gravity {

// A region to export to: the bounding box of some target particles.
struct TargetBox {
  double lo[3], hi[3];
};

// Sources in the layout of a GasView (zeta is 0 for a point mass).
struct EssentialSet {
  std::vector<double> x, y, z, m, h, zeta;
  std::size_t particles = 0, point_masses = 0;
  std::size_t size() const { return m.size(); }
  void clear();
};

// The softening kernel's support in units of h (0 for Newtonian softening).
double softening_support(const TreeOptions& o);

// Appends to `out` what `tree` must send to `boxes` (none: nothing). `support` is the softening
// kernel's support in units of h (0 for Newtonian softening).
void essential_set(const Tree& tree, std::span<const TargetBox> boxes, double theta, double support,
                   EssentialSet& out);

// The boxes of a region's targets: the tree's largest nodes of at most `max_particles`
// particles that hold an active target (active: by original index; null = all).
std::vector<TargetBox> target_boxes(const Tree& tree, const std::uint8_t* active,
                                    std::size_t max_particles);

}  // namespace orbita::gravity
