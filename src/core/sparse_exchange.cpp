#include "core/sparse_exchange.hpp"

#include <petscsys.h>

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/error.hpp"

namespace isph {

SparsePattern transpose_pattern(const Communicator& comm, const SparsePattern& sends) {
  ISPH_VERIFY(sends.ranks.size() == sends.counts.size(), sends.ranks.size()
                                                             << " ranks and " << sends.counts.size() << " counts");
  std::vector<PetscMPIInt> to(sends.ranks.begin(), sends.ranks.end());
  PetscMPIInt n_from = 0;
  PetscMPIInt* from = nullptr;
  std::int64_t* from_counts = nullptr;
  ISPH_PETSC(PetscCommBuildTwoSided(comm.comm(), 1, MPI_INT64_T, static_cast<PetscMPIInt>(to.size()), to.data(),
                                    sends.counts.data(), &n_from, &from, &from_counts));
  // PETSc returns the senders in the order their messages arrived: sort them, so that everything built from the
  // pattern (the order of ghosts, of migrated particles) is deterministic.
  std::vector<int> order(static_cast<std::size_t>(n_from));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return from[a] < from[b]; });
  SparsePattern out;
  for (const int k : order) {
    out.ranks.push_back(from[k]);
    out.counts.push_back(from_counts[k]);
  }
  ISPH_PETSC(PetscFree(from));
  ISPH_PETSC(PetscFree(from_counts));
  return out;
}

void exchange(const Communicator& comm, int tag, const std::vector<Message>& sends,
              const std::vector<Message>& receives) {
  std::vector<MPI_Request> requests;
  requests.reserve(sends.size() + receives.size());
  const auto count = [](const Message& m) {
    ISPH_VERIFY(m.bytes <= static_cast<std::size_t>(std::numeric_limits<int>::max()),
                "a message of " << m.bytes << " bytes to or from rank " << m.rank);
    return static_cast<int>(m.bytes);
  };
  for (const Message& m : receives) {
    requests.emplace_back();
    MPI_Irecv(m.data, count(m), MPI_BYTE, m.rank, tag, comm.comm(), &requests.back());
  }
  for (const Message& m : sends) {
    requests.emplace_back();
    MPI_Isend(m.data, count(m), MPI_BYTE, m.rank, tag, comm.comm(), &requests.back());
  }
  const int status = MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  ISPH_VERIFY(status == MPI_SUCCESS, "MPI_Waitall returned " << status);
}

}  // namespace isph
