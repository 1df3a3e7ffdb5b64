// The sources of self-gravity on several ranks (self_gravity.hpp): replicated or essential.
#include <fmt/format.h>

#include <algorithm>

#include "orbita/gravity/essential.hpp"
#include "self_gravity.hpp"

namespace orbita::sim {

namespace {
constexpr std::size_t kBoxDoubles = 6;     // lo[3], hi[3]
constexpr std::size_t kSourceDoubles = 6;  // x, y, z, m, h, zeta
constexpr std::size_t kBoxesPerRank = 256;
}  // namespace

gravity::GasView SelfGravity::gathered_sources(const sph::GasState& gas,
                                               const std::vector<double>* zeta) const {
  std::vector<int> counts;
  comm_->allgather(gas.x, sx_, counts);
  comm_->allgather(gas.y, sy_, counts);
  comm_->allgather(gas.z, sz_, counts);
  comm_->allgather(gas.m, sm_, counts);
  comm_->allgather(gas.h, sh_, counts);
  if (zeta) comm_->allgather(*zeta, szeta_, counts);
  offset_ = 0;
  for (int r = 0; r < comm_->rank(); ++r) offset_ += static_cast<std::size_t>(counts[r]);
  coll_offset_ = sm_.size();
  if (with_collisionless()) {  // the same on every rank: appended after all the gas
    const CollisionlessParticles& p = coll_->p;
    sx_.insert(sx_.end(), p.x.begin(), p.x.end());
    sy_.insert(sy_.end(), p.y.begin(), p.y.end());
    sz_.insert(sz_.end(), p.z.begin(), p.z.end());
    sm_.insert(sm_.end(), p.m.begin(), p.m.end());
    sh_.insert(sh_.end(), p.eps.begin(), p.eps.end());
    if (zeta) szeta_.resize(sm_.size(), 0.0);  // no grad-h term for fixed softenings
  }
  return gravity::GasView::of(sx_, sy_, sz_, sm_, sh_, zeta ? &szeta_ : nullptr);
}

// Every rank publishes the boxes of its targets (allgather), walks its own tree against each
// other rank's boxes, and sends each its essential set (one exchange).
gravity::GasView SelfGravity::essential_sources(const sph::GasState& gas,
                                                const std::vector<double>* zeta,
                                                const std::uint8_t* active) const {
  const std::size_t n = gas.size();
  const gravity::GasView own = gravity::GasView::of(gas.x, gas.y, gas.z, gas.m, gas.h, zeta);
  const gravity::Tree tree(own, opt_.tree);
  const std::size_t per_box =
      std::max(static_cast<std::size_t>(opt_.tree.group_size), n / kBoxesPerRank);
  std::vector<double> mine;
  for (const gravity::TargetBox& b : gravity::target_boxes(tree, active, per_box)) {
    mine.insert(mine.end(), b.lo, b.lo + 3);
    mine.insert(mine.end(), b.hi, b.hi + 3);
  }
  std::vector<double> all;
  std::vector<int> counts;
  comm_->allgather(mine, all, counts);
  const std::size_t all_particles = comm_->sum(static_cast<std::uint64_t>(n));
  const std::size_t p = static_cast<std::size_t>(comm_->size());
  const double support = gravity::softening_support(opt_.tree);
  std::vector<std::vector<double>> send(p), recv;
  std::size_t begin = 0;
  for (std::size_t r = 0; r < p; ++r) {
    const std::size_t nb = static_cast<std::size_t>(counts[r]) / kBoxDoubles;
    if (static_cast<int>(r) != comm_->rank()) {
      std::vector<gravity::TargetBox> boxes(nb);
      for (std::size_t k = 0; k < nb; ++k) {
        const double* b = &all[begin + k * kBoxDoubles];
        std::copy(b, b + 3, boxes[k].lo);
        std::copy(b + 3, b + 6, boxes[k].hi);
      }
      gravity::EssentialSet set;
      gravity::essential_set(tree, boxes, opt_.tree.theta, support, set);
      auto& out = send[r];
      out.reserve(set.size() * kSourceDoubles);
      for (std::size_t k = 0; k < set.size(); ++k)
        out.insert(out.end(), {set.x[k], set.y[k], set.z[k], set.m[k], set.h[k], set.zeta[k]});
    }
    begin += static_cast<std::size_t>(counts[r]);
  }
  comm_->exchange(send, recv);
  sx_.assign(gas.x.begin(), gas.x.end());
  sy_.assign(gas.y.begin(), gas.y.end());
  sz_.assign(gas.z.begin(), gas.z.end());
  sm_.assign(gas.m.begin(), gas.m.end());
  sh_.assign(gas.h.begin(), gas.h.end());
  if (zeta) szeta_.assign(zeta->begin(), zeta->end());
  std::vector<double>* into[kSourceDoubles] = {&sx_, &sy_, &sz_, &sm_, &sh_, &szeta_};
  for (std::size_t r = 0; r < p; ++r)
    for (std::size_t k = 0; k + kSourceDoubles <= recv[r].size(); k += kSourceDoubles)
      for (std::size_t f = 0; f < kSourceDoubles; ++f)
        if (f + 1 < kSourceDoubles || zeta) into[f]->push_back(recv[r][k + f]);
  imports_.evaluations += 1;
  imports_.sources += static_cast<double>(sm_.size() - n);
  imports_.others += static_cast<double>(all_particles - n);
  offset_ = 0;
  coll_offset_ = sm_.size();
  return gravity::GasView::of(sx_, sy_, sz_, sm_, sh_, zeta ? &szeta_ : nullptr);
}

std::string SelfGravity::ranks_summary() const {
  if (!distributed() || opt_.across_ranks != RankTree::essential) return {};
  double v[3] = {imports_.evaluations, imports_.sources, imports_.others};
  comm_->sum_exact(v);
  return fmt::format(
      "self-gravity from locally essential sets: {:.0f} sources imported per rank and "
      "tree build (mean), {:.3f} of the other ranks' particles",
      v[1] / std::max(v[0], 1.0), v[1] / std::max(v[2], 1.0));
}

}  // namespace orbita::sim
