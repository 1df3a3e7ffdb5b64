// The MPI world as an orbita::par::Comm (OpenMPI; MPI_THREAD_FUNNELED: only the main thread
// calls MPI, OpenMP threads work between the calls).
#include <mpi.h>

#include <cstdlib>
#include <string>

#include "orbita/core/errors.hpp"
#include "orbita/parallel/world.hpp"

namespace orbita::par {

namespace {

class MpiComm final : public Comm {
 public:
  MpiComm() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiComm() override { MPI_Finalize(); }
  MpiComm(const MpiComm&) = delete;
  MpiComm& operator=(const MpiComm&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void min(std::span<double> v) const override { reduce(v, MPI_MIN); }
  void max(std::span<double> v) const override { reduce(v, MPI_MAX); }
  void sum_exact(std::span<double> v) const override { reduce(v, MPI_SUM); }

  void allgather(std::span<const double> mine, std::vector<double>& all,
                 std::vector<int>& counts) const override {
    int n = static_cast<int>(mine.size());
    counts.assign(static_cast<std::size_t>(size_), 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::vector<int> displ(counts.size(), 0);
    std::size_t total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      displ[r] = static_cast<int>(total);
      total += static_cast<std::size_t>(counts[r]);
    }
    all.resize(total);
    MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displ.data(), MPI_DOUBLE,
                   MPI_COMM_WORLD);
  }

  void gather(std::span<const double> mine, std::vector<double>& all,
              std::vector<int>& counts) const override {
    int n = static_cast<int>(mine.size());
    counts.assign(rank_ == 0 ? static_cast<std::size_t>(size_) : 0, 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::vector<int> displ(counts.size(), 0);
    std::size_t total = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      displ[r] = static_cast<int>(total);
      total += static_cast<std::size_t>(counts[r]);
    }
    all.assign(total, 0.0);
    MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displ.data(), MPI_DOUBLE, 0,
                MPI_COMM_WORLD);
  }

  void broadcast(std::span<double> v) const override {
    MPI_Bcast(v.data(), static_cast<int>(v.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  }

  void exchange(const std::vector<std::vector<double>>& send,
                std::vector<std::vector<double>>& recv) const override {
    const auto p = static_cast<std::size_t>(size_);
    std::vector<int> scount(p), rcount(p), sdispl(p), rdispl(p);
    std::size_t stotal = 0;
    for (std::size_t r = 0; r < p; ++r) {
      scount[r] = static_cast<int>(send[r].size());
      sdispl[r] = static_cast<int>(stotal);
      stotal += send[r].size();
    }
    MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, MPI_COMM_WORLD);
    std::size_t rtotal = 0;
    for (std::size_t r = 0; r < p; ++r) {
      rdispl[r] = static_cast<int>(rtotal);
      rtotal += static_cast<std::size_t>(rcount[r]);
    }
    std::vector<double> sbuf(stotal), rbuf(rtotal);
    for (std::size_t r = 0; r < p; ++r)
      std::copy(send[r].begin(), send[r].end(), sbuf.begin() + sdispl[r]);
    MPI_Alltoallv(sbuf.data(), scount.data(), sdispl.data(), MPI_DOUBLE, rbuf.data(), rcount.data(),
                  rdispl.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    recv.assign(p, {});
    for (std::size_t r = 0; r < p; ++r)
      recv[r].assign(rbuf.begin() + rdispl[r], rbuf.begin() + rdispl[r] + rcount[r]);
  }

  [[noreturn]] void abort(int code) const override {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
  }

 private:
  void reduce(std::span<double> v, MPI_Op op) const {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, op,
                  MPI_COMM_WORLD);
  }

  int rank_ = 0, size_ = 1;
};

}  // namespace

bool built_with_mpi() {
  return true;
}

std::shared_ptr<const Comm> world_comm() {
  if (!launched_by_mpi()) return serial_comm();
  return std::make_shared<MpiComm>();
}

}  // namespace orbita::par
