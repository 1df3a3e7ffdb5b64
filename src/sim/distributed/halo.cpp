// Halo exchange (halo.hpp).
#include "halo.hpp"

#include <algorithm>
#include <cmath>

#include "particle_rows.hpp"

namespace orbita::sim::dist {

namespace {

constexpr int kLevel = 3;
constexpr std::size_t kBoxDoubles = 7;  // lo[3], hi[3], reach

// Gap between [a0, a1] and [b0, b1] along a (periodic: the nearest image).
double axis_gap(double a0, double a1, double b0, double b1, const sph::Box& box, int a) {
  auto gap = [&](double s) { return std::max({b0 - (a1 + s), (a0 + s) - b1, 0.0}); };
  double g = gap(0);
  if (box.periodic[a]) g = std::min({g, gap(box.length(a)), gap(-box.length(a))});
  return g;
}

double box_distance(const double* lo, const double* hi, const double* b, const sph::Box& box) {
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double g = axis_gap(lo[a], hi[a], b[a], b[3 + a], box, a);
    d2 += g * g;
  }
  return std::sqrt(d2);
}

std::vector<std::vector<double>*> refreshed_arrays(sph::GasState& s) {
  std::vector<std::vector<double>*> a{&s.h, &s.rho, &s.omega, &s.P, &s.cs, &s.u};
  if (!s.zeta.empty()) a.push_back(&s.zeta);
  if (!s.alpha.empty()) a.push_back(&s.alpha);
  return a;
}

struct CellBox {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  double hmax = 0;
  bool used = false;
};

}  // namespace

std::size_t Halo::copies_sent() const {
  std::size_t n = 0;
  for (const auto& l : send_list_) n += l.size();
  return n;
}

void Halo::attach(sph::GasState& s, const par::Comm& comm, const sph::Box& box,
                  const MortonFrame& f, double R, double factor, bool active_only) {
  frame_ = f;
  factor_ = factor;
  const std::size_t n = s.size(), ncell = std::size_t{1} << (kLevel * f.dim);
  const int me = comm.rank(), p = comm.size();
  // This rank's cells: over all its particles (cb, what it may send) and over those evaluated
  // now (wanted, the boxes it asks the others to fill).
  active_only_ = active_only && s.active.size() == n &&
                 std::find(s.active.begin(), s.active.end(), 0) != s.active.end();
  std::vector<std::uint32_t> cell(n);
  std::vector<CellBox> cb(ncell), active_cb(active_only_ ? ncell : 0);
  const double* x[3] = {s.x.data(), s.y.data(), s.z.data()};
  auto add = [&x](CellBox& c, std::size_t i, double h) {
    c.used = true;
    c.hmax = std::max(c.hmax, h);
    for (int a = 0; a < 3; ++a)
      c.lo[a] = std::min(c.lo[a], x[a][i]), c.hi[a] = std::max(c.hi[a], x[a][i]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = static_cast<std::uint32_t>(f.cell(f.key(s.x[i], s.y[i], s.z[i]), kLevel));
    add(cb[cell[i]], i, s.h[i]);
    if (active_only_ && s.active[i]) add(active_cb[cell[i]], i, s.h[i]);
  }
  const std::vector<CellBox>& wanted = active_only_ ? active_cb : cb;
  cell_hmax_.assign(ncell, 0.0);
  std::vector<double> mine;
  for (std::size_t c = 0; c < ncell; ++c) {
    if (!wanted[c].used) continue;
    cell_hmax_[c] = wanted[c].hmax;
    mine.insert(mine.end(), wanted[c].lo, wanted[c].lo + 3);
    mine.insert(mine.end(), wanted[c].hi, wanted[c].hi + 3);
    mine.push_back(factor * R * wanted[c].hmax);
  }
  std::vector<double> all;
  std::vector<int> counts;
  comm.allgather(mine, all, counts);
  std::vector<int> box_rank;
  for (int r = 0; r < p; ++r)
    for (int k = 0; k < counts[static_cast<std::size_t>(r)] / static_cast<int>(kBoxDoubles); ++k)
      box_rank.push_back(r);
  // Per own cell, the other ranks' boxes within reach of it (in rank order).
  std::vector<std::vector<std::uint32_t>> near(ncell);
  for (std::size_t c = 0; c < ncell; ++c) {
    if (!cb[c].used) continue;
    const double reach_c = factor * R * cb[c].hmax;
    for (std::size_t b = 0; b < box_rank.size(); ++b) {
      if (box_rank[b] == me) continue;
      const double* B = &all[b * kBoxDoubles];
      if (box_distance(cb[c].lo, cb[c].hi, B, box) < std::max(B[6], reach_c))
        near[c].push_back(static_cast<std::uint32_t>(b));
    }
  }
  // The particles each rank needs, in this rank's order.
  send_list_.assign(static_cast<std::size_t>(p), {});
  std::vector<std::vector<double>> send(static_cast<std::size_t>(p));
  s.halo.assign(n, sph::GasState::kHaloNone);
  n_sent_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& nb = near[cell[i]];
    if (nb.empty()) continue;
    const double reach_c = factor * R * cb[cell[i]].hmax;
    const double pt[3] = {s.x[i], s.y[i], s.z[i]};
    int last = -1;
    for (std::uint32_t b : nb) {
      const int r = box_rank[b];
      if (r == last) continue;
      const double* B = &all[b * kBoxDoubles];
      if (box_distance(pt, pt, B, box) >= std::max(B[6], reach_c)) continue;
      last = r;
      if (s.halo[i] == sph::GasState::kHaloNone) s.halo[i] = static_cast<std::uint32_t>(n_sent_++);
      send_list_[static_cast<std::size_t>(r)].push_back(s.halo[i]);
      append_row(s, i, false, send[static_cast<std::size_t>(r)]);
    }
  }
  std::vector<std::vector<double>> recv;
  comm.exchange(send, recv);
  recv_begin_.assign(static_cast<std::size_t>(p), 0);
  std::size_t g = 0;
  for (int r = 0; r < p; ++r) {
    recv_begin_[static_cast<std::size_t>(r)] = g;
    const std::size_t n0 = s.size();
    append_particles(s, recv[static_cast<std::size_t>(r)], false);
    for (std::size_t k = n0; k < s.size(); ++k) {
      s.halo[k] = sph::GasState::kHaloGhost | static_cast<std::uint32_t>(g++);
      s.active[k] = 0;
    }
  }
  n_ghosts_ = g;
}

bool Halo::covers(const sph::GasState& s, const par::Comm& comm) const {
  bool ok = true;
  for (std::size_t i = 0; i < s.size() && ok; ++i) {
    if (s.is_ghost(i) || (active_only_ && !s.active[i])) continue;  // their h did not change
    const auto c = frame_.cell(frame_.key(s.x[i], s.y[i], s.z[i]), kLevel);
    ok = s.h[i] <= factor_ * cell_hmax_[c];
  }
  return !comm.any(!ok);
}

void Halo::locate(const sph::GasState& s, std::vector<std::uint32_t>& own_at,
                  std::vector<std::uint32_t>& ghost_at) const {
  own_at.assign(n_sent_, 0);
  ghost_at.assign(n_ghosts_, 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::uint32_t v = s.halo[i];
    if (v == sph::GasState::kHaloNone) continue;
    if (v & sph::GasState::kHaloGhost)
      ghost_at[v & ~sph::GasState::kHaloGhost] = static_cast<std::uint32_t>(i);
    else
      own_at[v] = static_cast<std::uint32_t>(i);
  }
}

void Halo::refresh(sph::GasState& s, const par::Comm& comm) const {
  refresh(s, comm, refreshed_arrays(s));
}

void Halo::return_min(const sph::GasState& s, const par::Comm& comm, std::vector<double>& v) const {
  const std::size_t p = send_list_.size();
  std::vector<std::uint32_t> own_at, ghost_at;
  locate(s, own_at, ghost_at);
  std::vector<std::vector<double>> send(p), recv;
  for (std::size_t r = 0; r < p; ++r) {
    const std::size_t end = r + 1 < p ? recv_begin_[r + 1] : n_ghosts_;
    for (std::size_t g = recv_begin_[r]; g < end; ++g) send[r].push_back(v[ghost_at[g]]);
  }
  comm.exchange(send, recv);
  for (std::size_t r = 0; r < p; ++r)
    for (std::size_t k = 0; k < recv[r].size(); ++k) {
      double& mine = v[own_at[send_list_[r][k]]];
      mine = std::min(mine, recv[r][k]);
    }
}

void Halo::refresh(sph::GasState& s, const par::Comm& comm,
                   const std::vector<std::vector<double>*>& arrays) const {
  const std::size_t p = send_list_.size();
  std::vector<std::uint32_t> own_at, ghost_at;
  locate(s, own_at, ghost_at);
  std::vector<std::vector<double>> send(p), recv;
  for (std::size_t r = 0; r < p; ++r)
    for (std::uint32_t k : send_list_[r])
      for (const auto* a : arrays) send[r].push_back((*a)[own_at[k]]);
  comm.exchange(send, recv);
  const std::size_t w = arrays.size();
  for (std::size_t r = 0; r < p; ++r) {
    const std::size_t m = recv[r].size() / w;
    for (std::size_t k = 0; k < m; ++k) {
      const std::uint32_t i = ghost_at[recv_begin_[r] + k];
      for (std::size_t f = 0; f < w; ++f) (*arrays[f])[i] = recv[r][k * w + f];
    }
  }
}

void Halo::detach(sph::GasState& s, std::vector<double>* v) const {
  std::vector<std::uint8_t> keep(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) keep[i] = s.is_ghost(i) ? 0 : 1;
  if (v) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < v->size(); ++i)
      if (keep[i]) (*v)[w++] = (*v)[i];
    v->resize(w);
  }
  compact(s, keep);
  s.halo.clear();
  s.halo.shrink_to_fit();
}

}  // namespace orbita::sim::dist
