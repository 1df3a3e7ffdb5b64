// Tree walk. Targets are processed in groups (tree nodes of at most group_size particles, Barnes
// 1990, J. Comput. Phys. 87, 161): one interaction list is built per group against the group's
// bounding box, then evaluated for each of its particles, so the walk cost is shared and the
// evaluation loops vectorise.
//
// Opening criterion for source node N and target group G (box B_G, largest h in G: h_G):
//   accept N as a multipole  iff  dist(com_N, B_G) > r_crit = l_N / theta + delta_N      (1)
//                            and  dist(B_N, B_G) > support * max(h_N, h_G)             (2)
// (1) is the geometric Barnes-Hut test with Barnes' (1994) offset term delta_N = |com - centre|;
// measured from the nearest point of B_G it holds for every target in G. (2) is the safety term:
// a node overlapping the group (distance 0), or within kernel reach of any pair, is always opened,
// so every kernel-softened pair is summed particle by particle and accepted nodes are exactly
// Newtonian. An opened leaf within reach of (2) goes to the "near" list (kernel pairs checked),
// other opened leaves to the "far" list (pure Newtonian).
// With a target mask (GasOutput::active) only groups holding an active target build lists, and
// only active targets are evaluated; the source tree always holds every particle.
#include <algorithm>
#include <cmath>

#include "box_distance.hpp"
#include "dispatch.hpp"
#include "interact.hpp"
#include "orbita/gravity/tree.hpp"

namespace orbita::gravity {
namespace {

constexpr std::size_t kMinParallelGroups = 8;

struct Lists {
  detail::SourceList far, near;
  detail::NodeList nodes;
  detail::Scratch scratch;  // of kernel_pairs
};

// Builds the interaction lists of target group `g` against the source tree.
void build_lists(const Tree& src, const Node& g, double support, Lists& L) {
  L.far.clear(), L.near.clear(), L.nodes.clear();
  const auto& nodes = src.nodes();
  const auto nn = static_cast<std::int32_t>(nodes.size());
  for (std::int32_t i = 0; i < nn;) {
    const Node& s = nodes[i];
    const double reach = support * std::max(s.hmax, g.hmax);
    const bool near = detail::box_box_dist2(s.lo, s.hi, g.lo, g.hi) <= reach * reach;
    if (!near && detail::point_box_dist2(s.com, g.lo, g.hi) > s.rcrit * s.rcrit) {
      L.nodes.append(s.com, s.mass, s.quad);
      i = s.next;
    } else if (s.leaf) {
      const GasView& v = src.sources();
      (near ? L.near : L.far).append(v.x, v.y, v.z, v.m, v.h, v.zeta, s.begin, s.end, src.order());
      i = s.next;
    } else {
      ++i;
    }
  }
}

template <class S>
void walk(const S& soft, const Tree& src, const Tree& tgt, const GasOutput& out) {
  const TreeOptions& o = src.options();
  std::vector<std::int32_t> groups = tgt.groups();
  if (out.active) {
    // Individual time steps: a group without active targets costs nothing.
    std::size_t kept = 0;
    for (const std::int32_t gi : groups) {
      const Node& g = tgt.nodes()[gi];
      bool any = false;
      for (std::uint32_t k = g.begin; k < g.end && !any; ++k) any = out.wants(tgt.original(k));
      if (any) groups[kept++] = gi;
    }
    groups.resize(kept);
  }
  const bool grad_h = o.grad_h && src.has_zeta() && tgt.has_zeta();
  const Want want{out.phi != nullptr, grad_h};
  const double G = o.G;
  // A few groups (a substep with few active particles) are not worth a parallel region.
#pragma omp parallel if (groups.size() > kMinParallelGroups)
  {
    Lists L;
#pragma omp for schedule(dynamic, 4)
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
      const Node& g = tgt.nodes()[groups[gi]];
      build_lists(src, g, soft.support, L);
      for (std::uint32_t k = g.begin; k < g.end; ++k) {
        const std::uint32_t i = tgt.original(k);
        if (!out.wants(i)) continue;
        const detail::Target t{tgt.x(k), tgt.y(k), tgt.z(k), tgt.h(k), grad_h ? tgt.zeta(k) : 0.0};
        detail::Accum acc;
        detail::newton_pairs(L.far, t, soft.support, acc);
        if (soft.support > 0) {
          L.scratch.fit(L.near.n);
          detail::newton_pairs(L.near, t, soft.support, acc, L.scratch.flag.data());
          detail::kernel_pairs(soft, L.near, t, want, L.scratch, acc);
        } else {
          detail::newton_pairs(L.near, t, soft.support, acc);
        }
        detail::node_terms(L.nodes, t, acc);
        out.ax[i] = G * acc.ax, out.ay[i] = G * acc.ay, out.az[i] = G * acc.az;
        if (out.phi) out.phi[i] = G * acc.phi;
      }
    }
  }
}

bool same_view(const GasView& a, const GasView& b) {
  return a.n == b.n && a.x == b.x && a.y == b.y && a.z == b.z && a.m == b.m && a.h == b.h &&
         a.zeta == b.zeta;
}

}  // namespace

WalkCounts Tree::count_interactions() const {
  WalkCounts c;
  const double support = detail::with_softening(opts_, [](const auto& s) { return s.support; });
  Lists L;
  for (const std::int32_t gi : groups()) {
    const Node& g = nodes_[gi];
    build_lists(*this, g, support, L);
    const double k = g.end - g.begin;
    c.nodes += k * L.nodes.n, c.far += k * L.far.n, c.near += k * L.near.n, c.groups += 1;
  }
  const double n = static_cast<double>(size());
  c.nodes /= n, c.far /= n, c.near /= n;
  return c;
}

void Tree::accelerations(const GasView& targets, const GasOutput& out) const {
  targets.validate("gravity targets");
  out.validate("gravity output");
  if (targets.n == 0) return;
  if (size() == 0) {
    for (std::size_t i = 0; i < targets.n; ++i) {
      if (!out.wants(i)) continue;
      out.ax[i] = out.ay[i] = out.az[i] = 0;
      if (out.phi) out.phi[i] = 0;
    }
    return;
  }
  // The targets are grouped by a tree of their own unless they are the sources.
  const bool same = order_.size() == targets.n && !nodes_.empty() && same_view(targets, source_);
  detail::with_softening(opts_, [&](const auto& soft) {
    if (same) {
      walk(soft, *this, *this, out);
    } else {
      const Tree tgt(targets, opts_);
      walk(soft, *this, tgt, out);
    }
  });
}

}  // namespace orbita::gravity
