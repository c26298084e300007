#include "solvers/ppe_assembly.hpp"

#include <algorithm>
#include <numeric>

#include "boundary/wall_boundary.hpp"
#include "operators/lattice_sums.hpp"
#include "operators/sph_operators.hpp"
#include "solvers/floating_sets.hpp"

namespace isph {

namespace {

/// Whether owned or ghost particle j has a fluid neighbour (j's rows only exist for owned particles; a ghost
/// takes its source's row through the halo).
template <int Dim>
bool has_fluid_neighbour(const ParticleSystem<Dim>& s, std::size_t w) {
  const auto& p = s.particles;
  for (auto k = s.neighbours().begin(w); k < s.neighbours().end(w); ++k)
    if (is_fluid(p.kind[s.neighbours().index[k]])) return true;
  return false;
}

/// Sort the entries [begin, end) of a row by column and sum entries of the same column (a particle and its own
/// periodic image in a short periodic box are both neighbours). Returns the new end. Insertion sort: a row has
/// 20-60 entries that come nearly in order (neighbours by cell, rows numbered in particle order, which is by cell).
PetscInt sort_row(PetscInt begin, PetscInt end, std::vector<PetscInt>& col, std::vector<PetscScalar>& val) {
  for (PetscInt k = begin + 1; k < end; ++k) {
    const PetscInt c = col[k];
    const PetscScalar v = val[k];
    PetscInt m = k;
    for (; m > begin && col[m - 1] > c; --m) {
      col[m] = col[m - 1];
      val[m] = val[m - 1];
    }
    col[m] = c;
    val[m] = v;
  }
  PetscInt last = begin;
  for (PetscInt k = begin + 1; k < end; ++k) {
    if (col[k] == col[last]) {
      val[last] += val[k];
    } else {
      ++last;
      col[last] = col[k];
      val[last] = val[k];
    }
  }
  return end > begin ? last + 1 : begin;
}

/// hypre's layout (ParCSR diagonal block): each row's diagonal entry moved to the front, the columns before it
/// shifted one place up, so the rest stays in increasing order.
void move_diagonals_first(PpeSystem& sys) {
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    const PetscInt begin = sys.row_ptr[r];
    PetscInt k = begin;
    while (k < sys.row_ptr[r + 1] && sys.col[k] != sys.row_start + r) ++k;
    ISPH_VERIFY(k < sys.row_ptr[r + 1], "row " << sys.row_start + r << " has no diagonal entry");
    const PetscScalar diagonal = sys.val[k];
    for (; k > begin; --k) {
      sys.col[k] = sys.col[k - 1];
      sys.val[k] = sys.val[k - 1];
    }
    sys.col[begin] = sys.row_start + r;
    sys.val[begin] = diagonal;
  }
}

}  // namespace

PetscInt PpeSystem::diagonal(PetscInt r) const {
  if (diagonal_first) {
    ISPH_VERIFY(row_ptr[r] < row_ptr[r + 1] && col[row_ptr[r]] == row_start + r,
                "row " << row_start + r << " does not start with its diagonal entry");
    return row_ptr[r];
  }
  const auto first = col.begin() + row_ptr[r], last = col.begin() + row_ptr[r + 1];
  const auto at = std::lower_bound(first, last, row_start + r);
  ISPH_VERIFY(at != last && *at == row_start + r, "row " << row_start + r << " has no diagonal entry");
  return static_cast<PetscInt>(at - col.begin());
}

template <int Dim>
double lattice_row_scale(const Kernel<Dim>& kernel, double dx) {
  return lattice_laplacian_diagonal(kernel, dx);
}

template <int Dim>
void number_ppe_rows(const ParticleSystem<Dim>& s, PpeSystem& sys) {
  const auto& p = s.particles;
  const std::size_t n = s.n_owned();
  const auto ni = static_cast<std::int64_t>(n);
  std::vector<char> wet(n, 0);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) wet[i] = is_wall(p.kind[i]) && has_fluid_neighbour(s, i);
  // The wall rows of the last numbering stay while they are the same particles and hold every wet wall; decided
  // over all processes, so that a new set anywhere renumbers everywhere and the solver sees it (`numbering`).
  bool keep = sys.reorder_at_numbering == s.reorder_count() && sys.wall_row.size() == n;
  if (keep)
    for (std::size_t i = 0; i < n && keep; ++i) keep = !wet[i] || sys.wall_row[i];
  keep = !s.comm.any(!keep);
  if (keep) {
    // Rows and their global numbers are those of the last call; only ghosts' rows need refreshing (below).
    for (PetscInt r = 0; r < sys.n_local; ++r) sys.row_of[sys.particle[r]] = sys.row_start + r;
    s.halo().update(sys.row_of, n);
    return;
  }
  // A new set: the wet walls and their wall neighbours, a margin of one support into the wall within which the
  // fluid can move for several steps before the set must change.
  sys.wall_row.assign(n, 0);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < ni; ++i) {
    if (!is_wall(p.kind[i])) continue;
    bool near = wet[i];
    for (auto k = s.neighbours().begin(i); k < s.neighbours().end(i) && !near; ++k) {
      const std::int32_t j = s.neighbours().index[k];
      near = j < ni && wet[j];
    }
    sys.wall_row[i] = near;
  }
  sys.particle.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(p.kind[i])) sys.particle.push_back(static_cast<std::int32_t>(i));
  for (std::size_t i = 0; i < n; ++i)
    if (sys.wall_row[i]) sys.particle.push_back(static_cast<std::int32_t>(i));
  sys.n_local = static_cast<PetscInt>(sys.particle.size());
  sys.row_start = static_cast<PetscInt>(s.comm.exclusive_scan(sys.n_local));
  sys.n_global = static_cast<PetscInt>(s.comm.sum(static_cast<std::int64_t>(sys.n_local)));
  sys.reorder_at_numbering = s.reorder_count();
  ++sys.numbering;
  sys.row_of.assign(n, -1);
  for (PetscInt r = 0; r < sys.n_local; ++r) sys.row_of[sys.particle[r]] = sys.row_start + r;
  // A ghost's unknown is its source's row.
  s.halo().update(sys.row_of, n);
}

template <int Dim>
void assemble_ppe(const ParticleSystem<Dim>& s, const PpeInput<Dim>& in, double dt, PpeSystem& sys) {
  const auto& p = s.particles;
  const auto& nb = s.neighbours();
  const PetscInt n_rows = sys.n_local;
  const double eta2 = laplacian_eta2(s.kernel.h());
  const double rho0 = s.rho0;
  const double wall_scale = lattice_row_scale(s.kernel, s.dx);
  const Vec<Dim> hydrostatic = rho0 * s.gravity;
  // A row's unknown is a Dirichlet value when the particle is a fluid particle on the free surface.
  const auto is_surface = [&](std::int32_t j) { return is_fluid(p.kind[j]) && p.free_surface[j]; };
  const auto is_unknown = [&](std::int32_t j) { return !is_surface(j) && sys.row_of[j] >= 0; };
  ISPH_VERIFY(in.wall_motion && in.wall_motion->acceleration.size() >= s.n_owned() &&
                  in.wall_motion->normal.size() >= s.n_owned(),
              "the PPE assembly needs the wall motion of every owned particle");
  const WallMotion<Dim>& wall = *in.wall_motion;

  // Pass 1: row lengths (the diagonal plus one entry per unknown neighbour; fluid neighbours only for walls).
  sys.row_ptr.assign(n_rows + 1, 0);
#pragma omp parallel for schedule(static)
  for (PetscInt r = 0; r < n_rows; ++r) {
    const std::int32_t i = sys.particle[r];
    PetscInt count = 1;
    if (!is_surface(i))
      for (auto k = nb.begin(i); k < nb.end(i); ++k) {
        const std::int32_t j = nb.index[k];
        count += is_unknown(j) && (is_fluid(p.kind[i]) || is_fluid(p.kind[j]));
      }
    sys.row_ptr[r + 1] = count;
  }
  for (PetscInt r = 0; r < n_rows; ++r) sys.row_ptr[r + 1] += sys.row_ptr[r];
  sys.col.resize(sys.row_ptr[n_rows]);
  sys.val.resize(sys.row_ptr[n_rows]);
  sys.rhs.resize(n_rows);
  // Rows that are Dirichlet rows or hold a Dirichlet neighbour: they fix the pressure level of their set.
  std::vector<char> anchored(n_rows, 0);

  // Pass 2: values, then each row sorted by column (row_end: where it ends after duplicates were summed).
  std::vector<PetscInt> row_end(n_rows);
#pragma omp parallel for schedule(static)
  for (PetscInt r = 0; r < n_rows; ++r) {
    const std::int32_t i = sys.particle[r];
    const Vec<Dim> xi = p.position[i];
    PetscInt at = sys.row_ptr[r];
    const PetscInt diag_at = at++;
    double diag = 0.0, b = 0.0;
    if (is_wall(p.kind[i])) {
      // Adami's extrapolation (eq. 27) as an equation: p_w = sum_f a_wf (p_f + rho0 (g - a_w) . (r_w - r_f)).
      double weight = 0.0;
      for (auto k = nb.begin(i); k < nb.end(i); ++k)
        if (is_fluid(p.kind[nb.index[k]])) weight += s.kernel.value((xi - p.position[nb.index[k]]).norm());
      diag = wall_scale;
      // A wall row without fluid neighbours (kept in the set, docs above number_ppe_rows) is p = 0: its own
      // Dirichlet value, which no fluid particle reads.
      if (!(weight > 0.0)) anchored[r] = 1;
      for (auto k = nb.begin(i); k < nb.end(i); ++k) {
        const std::int32_t f = nb.index[k];
        if (!is_fluid(p.kind[f])) continue;
        const double a = wall_scale * s.kernel.value((xi - p.position[f]).norm()) / weight;
        const Vec<Dim> gradient =
            wall_pressure_gradient(rho0, s.gravity, wall.acceleration[i], wall.normal[i], p.pressure_gradient[f]);
        b += a * gradient.dot(xi - p.position[f]);
        if (is_surface(f)) {
          b += a * in.dirichlet[f];
          anchored[r] = 1;
        } else {
          sys.col[at] = sys.row_of[f];
          sys.val[at] = -a;
          ++at;
        }
      }
    } else {
      const bool surface = is_surface(i);
      double div_u = 0.0;
      Vec<Dim> first_moment = Vec<Dim>::Zero();
      for (auto k = nb.begin(i); k < nb.end(i); ++k) {
        const std::int32_t j = nb.index[k];
        const PairGeometry<Dim> pair(s.kernel, xi, p.position[j]);
        const double vj = s.volume(j);
        const double w = -2.0 * in.laplacian_scale * vj * pair.laplacian_factor(eta2);
        diag += w;
        if (surface) continue;
        div_u += vj * (in.u_star[j] - in.u_star[i]).dot(pair.grad);
        first_moment += w * pair.r_ij;
        if (is_unknown(j)) {
          sys.col[at] = sys.row_of[j];
          sys.val[at] = -w;
          ++at;
        } else {
          b += w * in.dirichlet[j];  // a surface neighbour's known pressure
          anchored[r] = 1;
        }
      }
      // A particle with no neighbour is always a surface particle; keep its row well scaled anyway.
      if (!(diag > 0.0)) diag = 1.0;
      // Interior rows: divergence source (1-9), the consistency term m_i . G for supports cut by the surface,
      // and the density-invariance source. Surface rows: the Dirichlet value.
      b = surface ? diag * in.dirichlet[i] : b - (rho0 / dt) * div_u + first_moment.dot(hydrostatic) + in.source[i];
      if (surface) anchored[r] = 1;
    }
    sys.col[diag_at] = sys.row_of[i];
    sys.val[diag_at] = diag;
    sys.rhs[r] = b;
    row_end[r] = sort_row(sys.row_ptr[r], sys.row_ptr[r + 1], sys.col, sys.val);
  }
  // Close the gaps that summed duplicates left (periodic boxes shorter than two supports only).
  PetscInt to = 0;
  for (PetscInt r = 0; r < n_rows; ++r) {
    const PetscInt from = sys.row_ptr[r];
    if (to != from)
      for (PetscInt k = from; k < row_end[r]; ++k) {
        sys.col[to + k - from] = sys.col[k];
        sys.val[to + k - from] = sys.val[k];
      }
    sys.row_ptr[r] = to;
    to += row_end[r] - from;
  }
  sys.row_ptr[n_rows] = to;
  sys.col.resize(to);
  sys.val.resize(to);
  if (sys.diagonal_first) move_diagonals_first(sys);

  // Connected sets of rows without a Dirichlet row, over all ranks: remove their mean source, pin their first row.
  pin_floating_sets(s, anchored, sys);
}

template void number_ppe_rows<2>(const ParticleSystem<2>&, PpeSystem&);
template void number_ppe_rows<3>(const ParticleSystem<3>&, PpeSystem&);
template void assemble_ppe<2>(const ParticleSystem<2>&, const PpeInput<2>&, double, PpeSystem&);
template void assemble_ppe<3>(const ParticleSystem<3>&, const PpeInput<3>&, double, PpeSystem&);
template double lattice_row_scale<2>(const Kernel<2>&, double);
template double lattice_row_scale<3>(const Kernel<3>&, double);

}  // namespace isph
