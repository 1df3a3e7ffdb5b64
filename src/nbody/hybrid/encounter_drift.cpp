// IAS15 drift of the flagged bodies (encounter_drift.hpp).
#include "encounter_drift.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "collisions.hpp"
#include "ias15/ias15.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::nbody::detail {

void count_ias15_step(long& steps, double t, double h) {
  constexpr long kMaxSteps = 10000;  // a real encounter takes tens to hundreds
  if (++steps > kMaxSteps)
    throw RunError(
        fmt::format("hybrid: the step at t = {:.6g} (dt = {:.3g}) needs more than {} "
                    "IAS15 steps; masses or separations are unphysical",
                    t, h, kMaxSteps));
}

namespace {

// The sub-system: centre at index 0, then the flagged bodies; `of` maps sub index -> internal.
struct SubSystem {
  PointMasses b;
  std::vector<double> m;        // true masses (b.mass holds 0 but for the centre)
  std::vector<std::size_t> of;  // sub index -> internal index of the full state
  std::vector<BodyPair> pairs;  // flagged pairs in sub indices
};

SubSystem make_subsystem(const DemocraticState& s, const std::vector<BodyPair>& pairs) {
  SubSystem sub;
  std::vector<std::size_t> members;
  for (const auto& [i, j] : pairs) {
    members.push_back(i);
    members.push_back(j);
  }
  std::sort(members.begin(), members.end());
  members.erase(std::unique(members.begin(), members.end()), members.end());
  const FlatSystem& sys = s.sys;
  sub.b.add(sys.meta.name[sys.ext[0]], sys.m[0], 0.0, Vec3::Zero(), Vec3::Zero());
  sub.m.push_back(sys.m[0]);
  sub.of.push_back(0);
  for (std::size_t k : members) {
    sub.b.add(sys.meta.name[sys.ext[k]], 0.0, sys.meta.radius[sys.ext[k]], s.Q[k], s.V[k]);
    sub.m.push_back(sys.m[k]);
    sub.of.push_back(k);
  }
  const auto index = [&](std::size_t k) {
    return static_cast<std::size_t>(std::lower_bound(members.begin(), members.end(), k) -
                                    members.begin()) +
           1;
  };
  for (const auto& [i, j] : pairs) sub.pairs.push_back({index(i), index(j)});
  return sub;
}

// After `gone` merged into `keep`: drop it, renumber, and give its pairs to `keep`.
void forget(SubSystem& sub, std::size_t keep, std::size_t gone) {
  sub.of.erase(sub.of.begin() + static_cast<std::ptrdiff_t>(gone));
  std::vector<BodyPair> out;
  for (auto [i, j] : sub.pairs) {
    if (i == gone) i = keep;
    if (j == gone) j = keep;
    if (i > gone) --i;
    if (j > gone) --j;
    if (i != j) out.push_back({std::min(i, j), std::max(i, j)});
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  sub.pairs.swap(out);
}

ExternalForce pair_forces(const SubSystem& sub, double G) {
  return [pairs = sub.pairs, m = sub.m, G](const PointMasses& p, std::vector<Vec3>& acc) {
    for (const auto& [i, j] : pairs) {
      const Vec3 d = p.pos[j] - p.pos[i];
      const double r2 = d.squaredNorm();
      const Vec3 k = (G / (r2 * std::sqrt(r2))) * d;
      acc[i] += m[j] * k;
      acc[j] -= m[i] * k;
    }
  };
}

}  // namespace

std::vector<DriftMerge> drift_encounters(DemocraticState& s, const std::vector<BodyPair>& pairs,
                                         double h, double t_start, const Options& o,
                                         double* dt_hint) {
  SubSystem sub = make_subsystem(s, pairs);
  Options io = o;
  io.integrator = IntegratorKind::ias15;
  io.dt = std::min(*dt_hint, h);
  Ias15 ias(io);
  ias.set_external_force(pair_forces(sub, o.G));
  ias.init(sub.b, 0.0);
  std::vector<DriftMerge> merges;
  long substeps = 0;
  while (ias.time() < h) {
    count_ias15_step(substeps, t_start, h);
    ias.step_toward(h);
    PointMasses now = ias.synchronised();
    bool merged = false;
    for (std::size_t k = 0; k < sub.pairs.size() && !merged; ++k) {
      const auto [i, j] = sub.pairs[k];
      if (!touching(now, i, j, sub.m.data())) continue;
      const std::size_t keep = sub.m[i] >= sub.m[j] ? i : j, gone = keep == i ? j : i;
      const std::size_t keep_int = sub.of[keep], gone_int = sub.of[gone];
      Event e = merge_bodies(now, keep, gone, t_start + ias.time(), &sub.m);
      const std::size_t kept = keep > gone ? keep - 1 : keep;  // index after the removal
      merges.push_back({keep_int, gone_int, sub.m[kept], now.radius[kept], std::move(e)});
      forget(sub, keep, gone);
      merged = true;
    }
    if (merged) {
      const double t = ias.time();
      sub.b = now;
      ias.set_external_force(pair_forces(sub, o.G));
      ias.init(sub.b, t);
    }
  }
  *dt_hint = ias.next_dt();
  // Write back the survivors (the merged-away bodies keep their last state; the caller removes
  // them).
  const PointMasses end = ias.synchronised();
  for (std::size_t k = 1; k < end.size(); ++k) {
    s.Q[sub.of[k]] = end.pos[k];
    s.V[sub.of[k]] = end.vel[k];
  }
  return merges;
}

}  // namespace orbita::nbody::detail
