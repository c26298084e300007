#pragma once
// Point-to-point exchanges with a few neighbouring ranks, the communication pattern of a particle code: a rank
// sends to the ranks whose pieces of space border its own, and receives from them, but does not know in advance
// who will send to it. `transpose_pattern` finds that out with PETSc's PetscCommBuildTwoSided (by default the
// non-blocking consensus of Hoefler, Siebert & Lumsdaine 2010, whose cost grows with the number of neighbours, not
// with the number of ranks); `exchange` then moves the bytes with non-blocking sends and receives.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/communicator.hpp"

namespace isph {

/// Who sends to whom: the ranks of one side of an exchange and the number of items for each.
struct SparsePattern {
  std::vector<int> ranks;
  std::vector<std::int64_t> counts;
};

/// Given the ranks this process sends to (never itself) and the item count for each, the ranks that send to this
/// process and their counts, sorted by rank. Collective.
SparsePattern transpose_pattern(const Communicator& comm, const SparsePattern& sends);

/// One message of an exchange: a peer rank and a byte range (to send from or to receive into).
struct Message {
  int rank = 0;
  void* data = nullptr;
  std::size_t bytes = 0;
};

/// Post every receive, then every send, and wait for all of them. `tag` keeps concurrent exchanges apart.
void exchange(const Communicator& comm, int tag, const std::vector<Message>& sends,
              const std::vector<Message>& receives);

}  // namespace isph
