#pragma once
// Options of the self-gravity solvers.
#include <string>

#include "orbita/kernels/kind.hpp"

namespace orbita {
class Section;
}

namespace orbita::gravity {

// How close pairs are softened.
//   newtonian : plain 1/r (point masses; pairs at r = 0 are skipped). For N-body style use.
//   kernel    : the SPH kernel's own softened potential, softening length = each particle's h
//               (kernel_softening.hpp), symmetrised over the pair's two h.
enum class Softening { newtonian, kernel };

struct TreeOptions {
  // Opening angle of the Barnes-Hut criterion: a node of size l whose centre of mass lies a
  // distance d from the target group is accepted when d > l / theta + delta (see tree_walk.cpp).
  // Smaller is more accurate; 0 opens every node (direct summation through the tree).
  double theta = 0.6;
  double G = 1.0;  // gravitational constant in code units
  Softening softening = Softening::kernel;
  kernels::KernelKind kernel = kernels::KernelKind::cubic;  // must be the SPH density kernel
  bool grad_h = true;   // add the grad-h (zeta) term when GasView::zeta is given
  int leaf_size = 12;   // max particles in a leaf
  int group_size = 32;  // max particles in a target group sharing one interaction list

  // Throws InputError on out-of-range values.
  void validate() const;
};

const char* to_string(Softening s);

// Reads the scene's gravity table, e.g. [sph.gravity]: theta, softening ("kernel" | "newtonian"),
// grad_h, leaf_size, group_size. G and the kernel are not read here: the caller sets them from
// the unit system and the SPH kernel choice, so gravity and hydrodynamics cannot disagree.
TreeOptions read_tree_options(Section& s);

}  // namespace orbita::gravity
