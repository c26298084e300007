#pragma once
// The few collective operations the particle code needs, on the communicator PETSc runs on. Every global
// quantity (the time step, particle counts, probe values, stage timings) goes through these, so that no part of
// a step assumes a single process.
#include <mpi.h>

#include <cstdint>
#include <type_traits>
#include <vector>

namespace isph {

class Communicator {
 public:
  explicit Communicator(MPI_Comm comm = MPI_COMM_WORLD) : comm_(comm) {
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
  }

  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  double max(double x) const { return reduce(x, MPI_MAX); }
  double min(double x) const { return reduce(x, MPI_MIN); }
  double sum(double x) const { return reduce(x, MPI_SUM); }
  std::int64_t sum(std::int64_t x) const {
    std::int64_t r = 0;
    MPI_Allreduce(&x, &r, 1, MPI_INT64_T, MPI_SUM, comm_);
    return r;
  }
  std::int64_t max(std::int64_t x) const {
    std::int64_t r = 0;
    MPI_Allreduce(&x, &r, 1, MPI_INT64_T, MPI_MAX, comm_);
    return r;
  }
  bool any(bool x) const { return sum(static_cast<std::int64_t>(x)) > 0; }

  /// Element-wise sum of a vector over all ranks, in place.
  void sum_in_place(std::vector<double>& v) const {
    if (!v.empty()) MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, comm_);
  }

  /// Exclusive prefix sum: the offset of this rank's block in a global numbering.
  std::int64_t exclusive_scan(std::int64_t x) const {
    std::int64_t r = 0;
    MPI_Exscan(&x, &r, 1, MPI_INT64_T, MPI_SUM, comm_);
    return rank_ == 0 ? 0 : r;
  }

  void barrier() const { MPI_Barrier(comm_); }

  /// Every rank's `local` values, concatenated in rank order, on every rank (T trivially copyable).
  template <class T>
  std::vector<T> all_gather(const std::vector<T>& local) const {
    static_assert(std::is_trivially_destructible_v<T>, "gathered as bytes (numbers, fixed-size vectors)");
    const int bytes = static_cast<int>(local.size() * sizeof(T));
    std::vector<int> counts(size_), displacements(size_, 0);
    MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
    for (int r = 1; r < size_; ++r) displacements[r] = displacements[r - 1] + counts[r - 1];
    std::vector<T> all((displacements.back() + counts.back()) / sizeof(T));
    MPI_Allgatherv(local.data(), bytes, MPI_BYTE, all.data(), counts.data(), displacements.data(), MPI_BYTE, comm_);
    return all;
  }

 private:
  double reduce(double x, MPI_Op op) const {
    double r = 0;
    MPI_Allreduce(&x, &r, 1, MPI_DOUBLE, op, comm_);
    return r;
  }

  MPI_Comm comm_;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace isph
