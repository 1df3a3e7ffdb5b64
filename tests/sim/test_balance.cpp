// The shares of the domain decomposition (src/sim/distributed/balance.hpp, decomposition.hpp):
// [parallel] balance = "work" keeps them equal; "measured" gives each rank the share of its
// measured speed once the imbalance that the current shares predict passes the threshold. Seen
// from rank 0 of a scripted communicator that returns the other ranks' figures.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "distributed/balance.hpp"
#include "distributed/decomposition.hpp"

namespace orbita::sim::dist {
namespace {

// Rank 0 of `others.size() / 2 + 1` ranks: allgather appends the other ranks' (pairs, seconds).
class ScriptedComm final : public par::Comm {
 public:
  explicit ScriptedComm(std::vector<double> others) : others_(std::move(others)) {}
  int rank() const override { return 0; }
  int size() const override { return 1 + static_cast<int>(others_.size() / 2); }
  void min(std::span<double>) const override {}
  void max(std::span<double>) const override {}
  void sum_exact(std::span<double>) const override {}
  void allgather(std::span<const double> mine, std::vector<double>& all,
                 std::vector<int>& counts) const override {
    all.assign(mine.begin(), mine.end());
    all.insert(all.end(), others_.begin(), others_.end());
    counts.assign(static_cast<std::size_t>(size()), static_cast<int>(mine.size()));
  }
  void gather(std::span<const double> mine, std::vector<double>& all,
              std::vector<int>& counts) const override {
    allgather(mine, all, counts);
  }
  void broadcast(std::span<double>) const override {}
  void exchange(const std::vector<std::vector<double>>& send,
                std::vector<std::vector<double>>& recv) const override {
    recv = send;
  }
  [[noreturn]] void abort(int) const override { std::abort(); }

 private:
  std::vector<double> others_;
};

ParallelOptions measured(double threshold = 0.05) {
  ParallelOptions o;
  o.balance = Balance::measured;
  o.rebalance_threshold = threshold;
  return o;
}

TEST(Balance, WorkKeepsEqualShares) {
  Balancer b{ParallelOptions{}};
  b.update(ScriptedComm({1e6, 2.0}), 1e6, 1.0);  // rank 1 half as fast
  EXPECT_TRUE(b.shares().empty());
  EXPECT_EQ(b.rebalances(), 0);
}

TEST(Balance, MeasuredSharesFollowTheSpeeds) {
  Balancer b{measured()};
  // Rank 0: 1e6 pairs in 1 s, rank 1 in 1.25 s. Equal shares predict times 0.5 and 0.625:
  // 0.625 / 0.5625 - 1 = 0.111 above 0.05, so the shares become 1 : 0.8.
  b.update(ScriptedComm({1e6, 1.25}), 1e6, 1.0);
  ASSERT_EQ(b.shares().size(), 2u);
  EXPECT_NEAR(b.predicted_imbalance(), 0.625 / 0.5625 - 1, 1e-12);
  EXPECT_NEAR(b.shares()[0], 1 / 1.8, 1e-12);
  EXPECT_NEAR(b.shares()[1], 0.8 / 1.8, 1e-12);
  EXPECT_EQ(b.rebalances(), 1);
  // Measured again from the new cut (this rank's totals then: 1e6 pairs, 1 s): at the speeds
  // the shares were made for, the predicted imbalance is nil and the cut stays.
  b.update(ScriptedComm({0.8e6, 1.0}), 2e6, 2.0);
  EXPECT_NEAR(b.predicted_imbalance(), 0.0, 1e-12);
  EXPECT_EQ(b.rebalances(), 1);
}

TEST(Balance, SmallImbalanceOrTooLittleTimeKeepsTheCut) {
  Balancer b{measured(0.05)};
  b.update(ScriptedComm({1e6, 1.08}), 1e6, 1.0);  // 0.54 / 0.52 - 1 = 0.038
  EXPECT_NEAR(b.predicted_imbalance(), 0.54 / 0.52 - 1, 1e-12);
  EXPECT_TRUE(b.shares().empty());
  b.update(ScriptedComm({1e3, 0.01}), 1e3, 0.001);  // below the 0.05 s a speed needs
  EXPECT_TRUE(b.shares().empty());
  EXPECT_EQ(b.rebalances(), 0);
}

TEST(Balance, OwnersCutTheWeightAtTheShares) {
  // 1000 particles along x, replicated (no reductions), 2 ranks: shares 0.3 and 0.7.
  const ScriptedComm comm({0.0, 0.0});
  sph::GasState s;
  s.resize(1000);
  for (std::size_t i = 0; i < s.size(); ++i) s.x[i] = (static_cast<double>(i) + 0.5) / 1000;
  sph::Box box;
  const MortonFrame f = morton_frame(s, box, 1, comm, true);
  auto first_share = [&](const std::vector<double>& shares) {
    const std::vector<int> owner = owners(s, f, comm, true, false, shares);
    int on_rank0 = 0;
    for (std::size_t i = 0; i < owner.size(); ++i) {
      on_rank0 += owner[i] == 0;
      if (i > 0) {
        EXPECT_GE(owner[i], owner[i - 1]);  // a range of keys per rank
      }
    }
    return on_rank0;
  };
  EXPECT_EQ(first_share({}), 500);
  // Buckets of 2^16 over the extent hold 0 or 1 particle: the cut is exact to one particle.
  EXPECT_NEAR(first_share({0.3, 0.7}), 300, 1);
}

}  // namespace
}  // namespace orbita::sim::dist
