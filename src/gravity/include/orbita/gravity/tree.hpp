#pragma once
// Barnes-Hut octree over gas particles (Barnes & Hut 1986, Nature 324, 446), with multipoles to
// quadrupole order about each node's centre of mass. Built from a GasView, whose arrays it reads
// through its Morton order (it holds no copy of them: they must outlive it unchanged); no global
// state; rebuild it whenever particles move.
#include <cstdint>
#include <vector>

#include "orbita/gravity/options.hpp"
#include "orbita/gravity/view.hpp"

namespace orbita::gravity {

// One octree node, stored depth first: the first child of an internal node is the next node and
// `next` skips the whole subtree, so a walk needs no stack.
struct Node {
  double com[3];  // centre of mass
  double mass;
  double quad[6];            // traceless quadrupole about com: sum m (3 x_a x_b - r^2 delta_ab),
                             // order xx, xy, xz, yy, yz, zz
  double lo[3], hi[3];       // tight bounding box of the node's particles
  double hmax;               // largest smoothing length in the node
  double rcrit;              // opening radius l/theta + delta (tree_walk.cpp)
  std::uint32_t begin, end;  // particle range in tree order
  std::int32_t next;         // node after this subtree (-1 = none)
  bool leaf;
};

// Mean interaction-list lengths per target particle of a walk (for benchmarks and docs).
struct WalkCounts {
  double nodes = 0;   // accepted multipoles
  double far = 0;     // particle-particle, Newtonian
  double near = 0;    // particle-particle, candidates for kernel softening
  double groups = 0;  // number of target groups
};

class Tree {
 public:
  // Builds the tree over `sources`. The accuracy parameter opts.theta is baked into Node::rcrit.
  Tree(const GasView& sources, const TreeOptions& opts);

  std::size_t size() const { return order_.size(); }
  const std::vector<Node>& nodes() const { return nodes_; }
  // Original index of the particle at tree position k.
  std::uint32_t original(std::size_t k) const { return order_[k]; }
  const TreeOptions& options() const { return opts_; }

  // The sources' arrays (indexed by original index; zeta may be null) and the particle at each
  // tree position: source k in tree (Morton) order is x()[order()[k]].
  const GasView& sources() const { return source_; }
  const std::uint32_t* order() const { return order_.data(); }
  double x(std::size_t k) const { return source_.x[order_[k]]; }
  double y(std::size_t k) const { return source_.y[order_[k]]; }
  double z(std::size_t k) const { return source_.z[order_[k]]; }
  double m(std::size_t k) const { return source_.m[order_[k]]; }
  double h(std::size_t k) const { return source_.h[order_[k]]; }
  bool has_zeta() const { return source_.zeta != nullptr; }
  double zeta(std::size_t k) const { return source_.zeta[order_[k]]; }

  // Gravitational acceleration and potential at every particle of `targets` from all sources of
  // this tree (targets may be the sources themselves: pass the same view). Overwrites `out`.
  // OpenMP threaded over target groups.
  void accelerations(const GasView& targets, const GasOutput& out) const;

  // Interaction-list lengths of a walk with the sources as targets.
  WalkCounts count_interactions() const;

  // Nodes chosen as target groups: the largest nodes with at most opts.group_size particles.
  std::vector<std::int32_t> groups() const;

 private:
  std::int32_t build(std::uint32_t begin, std::uint32_t end, int level,
                     const std::vector<std::uint64_t>& keys);
  // The nodes build() makes over [begin, end) (for an exact reservation).
  std::size_t count_nodes(std::uint32_t begin, std::uint32_t end, int level,
                          const std::vector<std::uint64_t>& keys) const;
  bool is_leaf(std::uint32_t begin, std::uint32_t end, int level) const;
  void summarise_leaf(Node& node) const;
  void summarise_parent(Node& node, const std::vector<std::int32_t>& children) const;
  void finish_node(Node& node) const;

  TreeOptions opts_;
  GasView source_;  // the view the tree was built from (its particles; identifies targets ==
                    // sources)
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
};

}  // namespace orbita::gravity
