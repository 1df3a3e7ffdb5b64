#pragma once
// The ranks of a run and the few collective operations the distributed gas driver needs. A run
// without MPI has one rank (serial_comm()); `orbita run` under mpirun gets the MPI world
// (src/parallel, built when MPI is found). Every operation is collective: all ranks call it in
// the same order. Sums are taken in rank order on every rank, so that a fixed rank count gives
// identical bits and the result does not depend on MPI's reduction algorithm.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace orbita::par {

class Comm {
 public:
  virtual ~Comm() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool root() const { return rank() == 0; }

  // In place, element by element over the ranks.
  virtual void min(std::span<double> v) const = 0;
  virtual void max(std::span<double> v) const = 0;
  // Element-wise sum of exactly representable values (counts): any order gives the same bits.
  virtual void sum_exact(std::span<double> v) const = 0;
  // Element-wise sum taken in rank order (0, 1, ...) on every rank.
  void sum_ordered(std::span<double> v) const;
  // Every rank's `mine`, concatenated in rank order; counts[r] = rank r's length.
  virtual void allgather(std::span<const double> mine, std::vector<double>& all,
                         std::vector<int>& counts) const = 0;
  // The same to rank 0 only (`all` and `counts` are left empty elsewhere).
  virtual void gather(std::span<const double> mine, std::vector<double>& all,
                      std::vector<int>& counts) const = 0;
  // Rank 0's values to every rank.
  virtual void broadcast(std::span<double> v) const = 0;
  // send[r] goes to rank r; recv[r] is what rank r sent here (send[rank()] is copied).
  virtual void exchange(const std::vector<std::vector<double>>& send,
                        std::vector<std::vector<double>>& recv) const = 0;
  // Ends every rank's process with `code` (a rank that failed cannot leave the others waiting).
  [[noreturn]] virtual void abort(int code) const = 0;

  // Conveniences over the above.
  double min(double v) const;
  double max(double v) const;
  std::uint64_t sum(std::uint64_t v) const;  // exact below 2^53
  bool any(bool v) const;
  bool root_says(bool v) const;  // rank 0's v on every rank
};

// One rank: every collective is the identity.
std::shared_ptr<const Comm> serial_comm();

}  // namespace orbita::par
