#pragma once
// Neighbour search: a k-d tree over particle positions with the maximum smoothing length per node
// (as in Phantom's kdtree, Price et al. 2018, sec. 2.3.2). Leaves hold up to `leaf_size` particles
// contiguous in tree order; neighbour candidates are gathered once per leaf into a contiguous
// buffer (with periodic images already applied) and then tested per particle, so the inner loops
// run over plain arrays.
//
// Two gather criteria:
//   gather    : nodes within `radius` of the leaf box (density: |r_ij| < R h_i),
//   symmetric : nodes within max(radius, R hmax_node) (forces: |r_ij| < R max(h_i, h_j)).
// Build cost O(N log N): median splits (std::nth_element) on the index array, the subtrees above
// ~32k points built as OpenMP tasks into a node array whose layout follows from the point counts
// alone (subtree_size), so the result does not depend on the thread count.
// The tree holds no copy of the positions (only the index array and the nodes): queries read
// them from the arrays given to build(), refit() or set_identity_order(), which must outlive the
// queries unchanged.
// Each query visits O(neighbours) nodes at fixed neighbour number.
// Extra (halo) particles are appended to the arrays passed to build(), after the own ones
// (n_first).
#include <cstdint>
#include <vector>

#include "orbita/sph/box.hpp"

namespace orbita::sph {

// Neighbour candidates of one leaf: positions (periodic image applied) and particle indices.
struct Candidates {
  std::vector<double> x, y, z;
  std::vector<std::uint32_t> j;
  std::size_t size() const { return j.size(); }
  void clear() {
    x.clear();
    y.clear();
    z.clear();
    j.clear();
  }
  void push(double px, double py, double pz, std::uint32_t idx) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    j.push_back(idx);
  }
};

// The indices k < n with flag[k] = 1, in order, into out (sized n); returns how many. Branch-free
// (a store and an add per k): the pair loops filter candidates with it, where a branch would be
// taken at random and mispredicted.
inline std::size_t pack_flagged(const std::uint32_t* flag, std::size_t n, std::uint32_t* out) {
  std::size_t m = 0;
  for (std::size_t k = 0; k < n; ++k) {
    out[m] = static_cast<std::uint32_t>(k);
    m += flag[k];
  }
  return m;
}

class NeighbourTree {
 public:
  struct Node {
    double lo[3], hi[3];
    double centre[3], half[3];  // box centre and half-widths, cached for the walk
    double hmax = 0;            // maximum smoothing length below this node
    std::uint32_t start = 0, count = 0;
    std::int32_t right = -1;  // index of the right child; left child is this + 1; -1 = leaf
  };

  static constexpr int kDefaultLeafSize = 16;

  // Builds the tree over n points (the arrays are kept, not copied: see above). order()[k] is
  // the particle stored at tree position k. With 0 < n_first < n the root splits the arrays at
  // n_first instead of in space: a rank's own particles and its ghosts (appended after them)
  // then lie in two subtrees, and no leaf mixes the two. (The ghosts are never evaluated; leaves
  // of both kinds, cut where the halo's layers happen to fall, made a rank's leaves looser than
  // those of one tree over the whole lattice: +17 % per density pair on 2 ranks at 64^3.)
  void build(const double* x, const double* y, const double* z, std::size_t n, const Box& box,
             int leaf_size = kDefaultLeafSize, std::size_t n_first = 0);
  // Nodes (internal = 1) or leaves (internal = 0) of the subtree over `count` points split at
  // the median until at most leaf_size remain.
  static std::size_t subtree_size(std::uint32_t count, std::uint32_t leaf_size, int internal);
  // Keeps the topology and tree order of the last build and recomputes every node's box from
  // moved positions (indexed like the arrays given to build; the same n, else RunError; queries
  // then read these arrays). O(N)
  // with no selection: for the substeps of individual time steps, where particles move a small
  // fraction of a leaf. Queries stay exact; boxes grow as particles drift (a particle wrapped
  // across a periodic boundary stretches its leaf over the box), so rebuild every full step.
  void refit(const double* x, const double* y, const double* z, std::size_t n);
  // The tree over n points taken in the order given (order() is the identity), with the layout a
  // build gives (it follows from the counts alone) and tight boxes: what build() returns after
  // the caller permuted its arrays into tree order, without the median selection and with no
  // state from earlier builds, so a restarted run gets the same tree from the same arrays. O(N).
  // The solver's substeps use it (hydro_density.hpp): particles stay in the order of the last
  // build, which a substep's small moves barely spoil. Queries then read these arrays.
  void adopt(const double* x, const double* y, const double* z, std::size_t n, const Box& box,
             int leaf_size = kDefaultLeafSize);
  // Declares that the caller permuted its arrays into tree order: indices become positions, and
  // queries read the positions from x, y, z (the permuted arrays).
  void set_identity_order(const double* x, const double* y, const double* z);
  // Sets per-node hmax from h, indexed like the arrays given to build (original order).
  void update_hmax(const double* h);

  const std::vector<std::uint32_t>& order() const { return order_; }
  const std::vector<std::uint32_t>& leaves() const { return leaves_; }
  const Node& node(std::size_t i) const { return nodes_[i]; }
  std::size_t node_count() const { return nodes_.size(); }
  std::size_t size() const { return order_.size(); }

  // Candidates around leaf `leaf` (index into leaves()). kernel_radius > 0 selects the symmetric
  // criterion with reach kernel_radius * hmax_node.
  void gather(std::size_t leaf, double radius, double kernel_radius, Candidates& out) const;
  // Candidates within `radius` of an arbitrary point; with kernel_radius > 0 also those whose
  // node reaches the point, |r - r_j| < kernel_radius * hmax_node (scatter, for interpolation).
  void gather_point(double px, double py, double pz, double radius, double kernel_radius,
                    Candidates& out) const;

 private:
  void set_box(Node& nd, std::uint32_t start, std::uint32_t count) const;
  void build_node(std::size_t node, std::size_t leaf, std::uint32_t start, std::uint32_t count,
                  std::uint32_t leaf_size);
  void layout_node(std::size_t node, std::size_t leaf, std::uint32_t start, std::uint32_t count,
                   std::uint32_t leaf_size);
  void push_leaf(const Node& n, const double shift[3], Candidates& out) const;
  template <class Accept>
  void walk(const double glo[3], const double ghi[3], Accept&& accept, Candidates& out) const;

  Box box_;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> leaves_;
  std::vector<std::uint32_t> order_;
  const double* pos_[3] = {nullptr, nullptr, nullptr};  // the caller's positions, by index
};

}  // namespace orbita::sph
