// Morton frame, key buckets and the ranks' ranges (decomposition.hpp).
#include "decomposition.hpp"

#include <algorithm>
#include <cmath>

namespace orbita::sim::dist {

namespace {
constexpr int kBucketBits = 16;
}

MortonFrame morton_frame(const sph::GasState& s, const sph::Box& box, int dim,
                         const par::Comm& comm, bool replicated) {
  MortonFrame f;
  f.dim = dim;
  const std::vector<double>* x[3] = {&s.x, &s.y, &s.z};
  double ext[6];  // -lo, hi per axis: one max reduction
  for (int a = 0; a < 3; ++a) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (!s.is_ghost(i)) lo = std::min(lo, (*x[a])[i]), hi = std::max(hi, (*x[a])[i]);
    ext[2 * a] = -lo, ext[2 * a + 1] = hi;
  }
  if (!replicated) comm.max(ext);
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a]) {
      f.lo[a] = box.lo[a], f.span[a] = box.length(a);
      continue;
    }
    const double lo = -ext[2 * a], hi = ext[2 * a + 1];
    f.lo[a] = std::isfinite(lo) ? lo : 0.0;
    const double span = std::isfinite(hi - lo) ? hi - lo : 0.0;
    // A little wider than the extent, so that the highest particle has a cell below the top.
    f.span[a] = span > 0 ? span * (1 + 1e-9) : 1.0;
  }
  return f;
}

namespace {

// Evaluations per longest step: 2^k for a step between 2^-k and 2^-(k-1) of the longest,
// at most 2^30 (1 without finite steps).
std::vector<double> step_weights(const sph::GasState& s, const par::Comm& comm, bool replicated) {
  double longest = 0;
  for (double d : s.dt_stable)
    if (std::isfinite(d) && d > 0) longest = std::max(longest, d);
  if (!replicated) longest = comm.max(longest);
  std::vector<double> w(s.size(), 1.0);
  if (!(longest > 0) || s.dt_stable.size() != s.size()) return w;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double d = s.dt_stable[i];
    if (!(std::isfinite(d) && d > 0)) continue;
    const int k = std::clamp(static_cast<int>(std::ceil(std::log2(longest / d) - 1e-12)), 0, 30);
    w[i] = std::ldexp(1.0, k);
  }
  return w;
}

}  // namespace

std::vector<int> owners(const sph::GasState& s, const MortonFrame& f, const par::Comm& comm,
                        bool replicated, bool by_cost, const std::vector<double>& shares) {
  const std::size_t nb = std::size_t{1} << kBucketBits;
  const int shift = f.total_bits() - kBucketBits;
  std::vector<std::uint32_t> bucket(s.size());
  std::vector<double> count(nb, 0.0);
  const std::vector<double> w =
      by_cost ? step_weights(s, comm, replicated) : std::vector<double>(s.size(), 1.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    bucket[i] = static_cast<std::uint32_t>(f.key(s.x[i], s.y[i], s.z[i]) >> shift);
    count[bucket[i]] += w[i];
  }
  if (!replicated) comm.sum_exact(count);
  double total = 0;
  for (double c : count) total += c;
  // Bucket b goes to the rank whose share holds its middle particle.
  const int p = comm.size();
  const bool equal = shares.size() != static_cast<std::size_t>(p);
  std::vector<double> upper(static_cast<std::size_t>(p), INFINITY);  // each share ends here
  double cumulative = 0;
  for (int r = 0; !equal && r + 1 < p; ++r)
    upper[static_cast<std::size_t>(r)] =
        (cumulative += shares[static_cast<std::size_t>(r)]) * total;
  std::vector<int> rank_of(nb, 0);
  double before = 0;
  int r = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const double mid = before + 0.5 * count[b];
    if (equal) {
      rank_of[b] = total > 0 ? std::min(p - 1, static_cast<int>(p * mid / total)) : 0;
    } else {
      while (mid >= upper[static_cast<std::size_t>(r)]) ++r;
      rank_of[b] = r;
    }
    before += count[b];
  }
  std::vector<int> owner(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) owner[i] = rank_of[bucket[i]];
  return owner;
}

}  // namespace orbita::sim::dist
