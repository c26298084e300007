#include "solvers/ppe_assembly.hpp"

#include "operators/sph_operators.hpp"

namespace isph {

template <int Dim>
void number_ppe_rows(const ParticleSystem<Dim>& s, PpeSystem& sys) {
  const auto& p = s.particles;
  const std::size_t n = s.n_owned();
  sys.particle.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(p.kind[i])) sys.particle.push_back(static_cast<std::int32_t>(i));
  sys.n_local = static_cast<PetscInt>(sys.particle.size());
  sys.row_start = static_cast<PetscInt>(s.comm.exclusive_scan(sys.n_local));
  sys.n_global = static_cast<PetscInt>(s.comm.sum(static_cast<std::int64_t>(sys.n_local)));
  sys.ordering = s.reorder_count();
  sys.row_of.assign(n, -1);
  for (PetscInt r = 0; r < sys.n_local; ++r) sys.row_of[sys.particle[r]] = sys.row_start + r;
  // A ghost's unknown is its source's row.
  s.halo().update(sys.row_of, n);
}

template <int Dim>
void assemble_ppe(const ParticleSystem<Dim>& s, const std::vector<Vec<Dim>>& u_star,
                  const std::vector<Vec<Dim>>& wall_gradient, double dt, PpeSystem& sys) {
  const auto& p = s.particles;
  const auto& nb = s.neighbours();
  const PetscInt n_rows = sys.n_local;
  const double eta2 = laplacian_eta2(s.kernel.h());
  const double rho0 = s.rho0;
  const Vec<Dim> hydrostatic = rho0 * s.gravity;
  auto is_surface = [&](std::int32_t j) { return is_fluid(p.kind[j]) && p.free_surface[j]; };

  // Pass 1: row lengths (the diagonal plus one entry per interior fluid neighbour).
  sys.row_ptr.assign(n_rows + 1, 0);
#pragma omp parallel for schedule(static)
  for (PetscInt r = 0; r < n_rows; ++r) {
    const std::int32_t i = sys.particle[r];
    PetscInt count = 1;
    if (!is_surface(i))
      for (auto k = nb.begin(i); k < nb.end(i); ++k) {
        const std::int32_t j = nb.index[k];
        count += is_fluid(p.kind[j]) && !is_surface(j);
      }
    sys.row_ptr[r + 1] = count;
  }
  for (PetscInt r = 0; r < n_rows; ++r) sys.row_ptr[r + 1] += sys.row_ptr[r];
  std::int64_t n_surface_rows = 0;
  for (PetscInt r = 0; r < n_rows; ++r) n_surface_rows += is_surface(sys.particle[r]);
  sys.has_dirichlet = s.comm.sum(n_surface_rows) > 0;
  sys.col.resize(sys.row_ptr[n_rows]);
  sys.val.resize(sys.row_ptr[n_rows]);
  sys.rhs.resize(n_rows);

  // Pass 2: values.
#pragma omp parallel for schedule(static)
  for (PetscInt r = 0; r < n_rows; ++r) {
    const std::int32_t i = sys.particle[r];
    const Vec<Dim> xi = p.position[i];
    const bool surface = is_surface(i);
    PetscInt w_at = sys.row_ptr[r];
    const PetscInt diag_at = w_at++;
    double diag = 0.0, div_u = 0.0, b = 0.0;
    Vec<Dim> first_moment = Vec<Dim>::Zero();
    for (auto k = nb.begin(i); k < nb.end(i); ++k) {
      const std::int32_t j = nb.index[k];
      const PairGeometry<Dim> pair(s.kernel, xi, p.position[j]);
      const double vj = s.volume(j);
      const double w = -2.0 * vj * pair.laplacian_factor(eta2);
      if (is_fluid(p.kind[j])) diag += w;
      if (surface) continue;
      div_u += vj * (u_star[j] - u_star[i]).dot(pair.grad);
      first_moment += w * pair.r_ij;
      if (is_wall(p.kind[j])) {
        // Neumann ghost p_j = p_i + Gw_i . (r_j - r_i): known up to p_i, which cancels in p_i - p_j.
        b -= w * wall_gradient[i].dot(pair.r_ij);
      } else if (!is_surface(j)) {
        sys.col[w_at] = sys.row_of[j];
        sys.val[w_at] = -w;
        ++w_at;
      }
      // (a surface neighbour has p_s = 0: nothing moves to the right-hand side)
    }
    // A particle with no fluid neighbour is always a surface particle; keep its row well scaled anyway.
    if (!(diag > 0.0)) diag = 1.0;
    sys.col[diag_at] = sys.row_of[i];
    sys.val[diag_at] = diag;
    // Interior rows: divergence source (1-9) and the consistency term m_i . G for supports cut by the surface.
    sys.rhs[r] = surface ? 0.0 : b - (rho0 / dt) * div_u + first_moment.dot(hydrostatic);
  }
}

template void number_ppe_rows<2>(const ParticleSystem<2>&, PpeSystem&);
template void number_ppe_rows<3>(const ParticleSystem<3>&, PpeSystem&);
template void assemble_ppe<2>(const ParticleSystem<2>&, const std::vector<Vec<2>>&, const std::vector<Vec<2>>&, double,
                              PpeSystem&);
template void assemble_ppe<3>(const ParticleSystem<3>&, const std::vector<Vec<3>>&, const std::vector<Vec<3>>&, double,
                              PpeSystem&);

}  // namespace isph
