#pragma once
// The PETSc side of the pressure Poisson equation: a KSP with options prefix `ppe_`, by default GMRES
// preconditioned on the right by hypre BoomerAMG (the assembled matrix is a non-symmetric M-matrix, see
// ppe_assembly.hpp and docs/theory.md). Defaults are set in code and KSPSetFromOptions() is called last, so every
// -ppe_ksp_* and -ppe_pc_* option on the command line wins.
//
// The matrix is rebuilt every step (particles move, so its pattern changes) with global row numbers on
// PETSC_COMM_WORLD. By default (-ppe_assembly hypre) it is a hypre ParCSR matrix lent the assembled system's own
// arrays (rows with the diagonal first, hypre's layout; on several processes a split into the diagonal and
// off-diagonal blocks) and wrapped as a PETSc MATHYPRE: the matrix is held once, since PCHYPRE uses such a matrix
// as it is instead of converting an AIJ matrix into its own copy at every setup, and a reused BoomerAMG hierarchy
// smooths with this step's matrix on its finest level rather than with the copy it was built from (27% fewer
// iterations on the dam break: docs/parallel.md). For comparison the matrix can instead be a PETSc AIJ matrix made
// on the sorted rows (arrays: no copy on one process), filled row by row into an exactly preallocated matrix
// (rows) or from coordinates (coo).
// The previous step's pressure is the initial guess. A solve that does not converge is an error.
//
// The BoomerAMG hierarchy is reused for up to `pressure_solver.reuse_preconditioner` solves and rebuilt at the
// events needs_setup() lists; why that is safe and what it saves is in docs/theory.md ("The ISPH step", item 3).
#include <petscksp.h>

#include <cstdint>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "solvers/ppe_assembly.hpp"

struct hypre_ParCSRMatrix_struct;  // hypre's ParCSR matrix (_hypre_parcsr_mv.h), used by pressure_solver.cpp only

namespace isph {

struct PpeSolveResult {
  PetscInt iterations = 0;
  PetscReal residual = 0.0;
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
};

/// Name of a KSP convergence reason (e.g. DIVERGED_ITS).
std::string converged_reason_name(KSPConvergedReason reason);

/// Whether any -ppe_ option is in PETSc's options database (the command line).
bool ppe_options_given();

class PressureSolver {
 public:
  /// Applies the case's settings and then the -ppe_ options, and sets the KSP up once on a small system, so that
  /// every option PETSc rejects, and every tolerance outside the range of the case key it overrides
  /// (-ppe_ksp_rtol -1), is refused here with an InputError naming the option: before a run touches its output.
  /// `dimension` picks the BoomerAMG defaults measured for 2D or 3D PPEs (configure).
  PressureSolver(MPI_Comm comm, const Case::PressureSolver& options, int dimension = 2);
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  /// Solve A p = b. `p` holds the initial guess on entry (one value per local row) and the solution on exit.
  /// The result's reason is negative when the solve diverged; the caller decides what that means.
  PpeSolveResult solve(const PpeSystem& sys, std::vector<PetscScalar>& p);

  /// Rebuild the preconditioner at the next solve.
  void invalidate_preconditioner() { set_up_ = false; }

  /// "cg+hypre" etc., after options were applied.
  std::string description() const;

  /// The row layout solve() expects (PpeSystem::diagonal_first): hypre's, diagonal first, for -ppe_assembly hypre.
  bool diagonal_first() const { return assembly_ == Assembly::hypre; }

 private:
  /// Destroy the KSP (if any) and make a new one with the case's settings and the -ppe_ options.
  void new_ksp();
  void configure(const Case::PressureSolver& options, int dimension);
  void set_up_on_small_system();
  void build_matrix(const PpeSystem& sys);
  void build_matrix_coo(const PpeSystem& sys);
  void build_matrix_from_arrays(const PpeSystem& sys);
  void build_matrix_hypre(const PpeSystem& sys);
  /// Several processes: sys's rows split into the diagonal block (local columns) and the rest (global columns).
  void split_rows(const PpeSystem& sys);
  /// Free the ParCSR matrix of -ppe_assembly hypre, after taking back the arrays it was lent.
  void destroy_parcsr();
  void resize_vectors(const PpeSystem& sys);
  /// ISPH_VERIFY the sizes and column range of what is handed to PETSc.
  void check_system(const PpeSystem& sys, const std::vector<PetscScalar>& p) const;
  /// Whether this solve must rebuild the preconditioner: at the first solve, when the number of unknowns changes,
  /// after a reorder (the row order changed), after `reuse_preconditioner` solves, after a frame
  /// (invalidate_preconditioner), or when the last solve took more than 1.5 x + 2 the iterations of the first
  /// solve after the last rebuild (the matrix drifted too far from the one the hierarchy was built for).
  bool needs_setup(const PpeSystem& sys) const;

  MPI_Comm comm_;
  Case::PressureSolver options_;
  int dimension_;
  KSP ksp_ = nullptr;
  ::Mat a_ = nullptr;  // PETSc types, not isph::Mat/Vec
  ::Vec b_ = nullptr, x_ = nullptr;
  PetscInt n_local_ = -1, n_global_ = -1;
  int reuse_steps_;  ///< pressure_solver.reuse_preconditioner
  enum class Assembly { arrays, rows, coo, hypre };
  Assembly assembly_ = Assembly::hypre;  ///< -ppe_assembly
  std::vector<PetscInt> coo_rows_, coo_cols_;
  /// Several processes, -ppe_assembly arrays: the rows split into this process's diagonal block (local column
  /// numbers) and the rest (global), which the matrix is made on.
  std::vector<PetscInt> diag_ptr_, diag_col_, off_ptr_, off_col_;
  std::vector<PetscScalar> diag_val_, off_val_;
  /// -ppe_assembly hypre: the ParCSR matrix a_ wraps (one per set of unknowns, lent the arrays every step), the
  /// off-diagonal block's columns as positions in col_map_ (its global columns, increasing), and n + 1 zeros for
  /// an empty off-diagonal block.
  hypre_ParCSRMatrix_struct* parcsr_ = nullptr;
  std::vector<PetscInt> off_local_col_, col_map_, zeros_;
  bool set_up_ = false;                   ///< a hierarchy exists for the current unknowns
  std::int64_t numbering_at_setup_ = -1;  ///< PpeSystem::numbering when the hierarchy was built
  int solves_since_setup_ = 0;
  PetscInt iterations_after_setup_ = 0, last_iterations_ = 0;
};

}  // namespace isph
