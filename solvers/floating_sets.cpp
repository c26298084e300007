#include "solvers/floating_sets.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace isph {

namespace {

/// Union-find over local rows; the smallest row represents its set.
class RowSets {
 public:
  explicit RowSets(PetscInt n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  PetscInt find(PetscInt r) {
    while (parent_[r] != r) r = parent_[r] = parent_[parent_[r]];
    return r;
  }
  void join(PetscInt a, PetscInt b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<PetscInt> parent_;
};

/// A floating set's partial sums on one rank, gathered from all ranks by label.
struct SetSum {
  PetscInt label;
  double source;
  double fluid_rows;
};

constexpr PetscInt anchored_label = -1;

}  // namespace

template <int Dim>
void pin_floating_sets(const ParticleSystem<Dim>& s, const std::vector<char>& anchored, PpeSystem& sys) {
  const auto& p = s.particles;
  const PetscInt n_rows = sys.n_local, lo = sys.row_start, hi = sys.row_start + sys.n_local;
  RowSets sets(n_rows);
  for (PetscInt r = 0; r < n_rows; ++r)
    for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k)
      if (sys.col[k] >= lo && sys.col[k] < hi) sets.join(r, sys.col[k] - lo);

  // Labels of the local sets, by root: -1 when anchored, else the smallest global row of the set.
  std::vector<PetscInt> label(n_rows, std::numeric_limits<PetscInt>::max());
  for (PetscInt r = 0; r < n_rows; ++r) {
    const PetscInt root = sets.find(r);
    label[root] = std::min(label[root], anchored[r] ? anchored_label : lo + r);
  }

  if (s.comm.size() > 1) {
    // Couplings to rows of other ranks: (local row, ghost particle holding that row).
    std::unordered_map<PetscInt, std::int32_t> ghost_of_row;
    const std::size_t n = s.n_owned();
    for (std::size_t g = n; g < p.size(); ++g)
      if (sys.row_of[g] >= 0 && (sys.row_of[g] < lo || sys.row_of[g] >= hi))
        ghost_of_row.emplace(sys.row_of[g], static_cast<std::int32_t>(g));
    std::vector<std::pair<PetscInt, std::int32_t>> remote;
    for (PetscInt r = 0; r < n_rows; ++r)
      for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k)
        if (sys.col[k] < lo || sys.col[k] >= hi) remote.emplace_back(r, ghost_of_row.at(sys.col[k]));
    // Propagate the smallest label along the couplings until it is the same on every row of a global set.
    std::vector<PetscInt> particle_label(n, std::numeric_limits<PetscInt>::max());
    while (true) {
      for (PetscInt r = 0; r < n_rows; ++r) particle_label[sys.particle[r]] = label[sets.find(r)];
      s.halo().update(particle_label, n);
      bool changed = false;
      for (const auto& [r, g] : remote) {
        const PetscInt root = sets.find(r);
        if (particle_label[g] < label[root]) {
          label[root] = particle_label[g];
          changed = true;
        }
      }
      if (!s.comm.any(changed)) break;
    }
  }

  // Remove the mean source of each floating set's fluid rows: its equations are compatible only if its sources
  // balance, and the discrete divergence of u* sums to the boundary flux only up to round-off and particle
  // disorder. (The left null vector of the symmetric fluid-fluid block is the constant.) Pinning a row below would
  // otherwise collect the whole imbalance into that one particle.
  std::vector<SetSum> local;
  {
    std::unordered_map<PetscInt, std::size_t> at;
    for (PetscInt r = 0; r < n_rows; ++r) {
      const PetscInt l = label[sets.find(r)];
      if (l == anchored_label || !is_fluid(p.kind[sys.particle[r]])) continue;
      auto [it, inserted] = at.emplace(l, local.size());
      if (inserted) local.push_back({l, 0.0, 0.0});
      local[it->second].source += sys.rhs[r];
      local[it->second].fluid_rows += 1.0;
    }
  }
  std::unordered_map<PetscInt, SetSum> total;
  for (const SetSum& part : s.comm.size() > 1 ? s.comm.all_gather(local) : local) {
    auto [it, inserted] = total.emplace(part.label, part);
    if (!inserted) {
      it->second.source += part.source;
      it->second.fluid_rows += part.fluid_rows;
    }
  }
  for (PetscInt r = 0; r < n_rows; ++r) {
    const PetscInt l = label[sets.find(r)];
    if (l == anchored_label || !is_fluid(p.kind[sys.particle[r]])) continue;
    const SetSum& sum = total.at(l);
    sys.rhs[r] -= sum.source / sum.fluid_rows;
  }

  // Pin the first row (the smallest global row) of every floating set: keep only its diagonal.
  sys.n_pinned = 0;
  for (PetscInt r = 0; r < n_rows; ++r) {
    if (label[sets.find(r)] != lo + r) continue;
    const PetscInt d = sys.diagonal(r);
    for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k)
      if (k != d) sys.val[k] = 0.0;
    sys.rhs[r] = sys.val[d] * p.pressure[sys.particle[r]];
    ++sys.n_pinned;
  }
}

template void pin_floating_sets<2>(const ParticleSystem<2>&, const std::vector<char>&, PpeSystem&);
template void pin_floating_sets<3>(const ParticleSystem<3>&, const std::vector<char>&, PpeSystem&);

}  // namespace isph
