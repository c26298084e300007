#pragma once
// The PETSc side of the pressure Poisson equation: a KSP with options prefix `ppe_`, by default GMRES
// preconditioned on the right by hypre BoomerAMG (the assembled matrix is a non-symmetric M-matrix, see
// ppe_assembly.hpp and docs/theory.md). Defaults are set in code and KSPSetFromOptions() is called last, so every
// -ppe_ksp_* and -ppe_pc_* option on the command line wins.
//
// The matrix is rebuilt every step (particles move, so its pattern changes) as a PETSc AIJ matrix on
// PETSC_COMM_WORLD with global row numbers, made on the assembled system's own arrays (-ppe_assembly arrays, the
// default: no copy on one process, a split into the diagonal and off-diagonal blocks on several) or, for
// comparison, filled row by row into an exactly preallocated matrix (rows) or from coordinates (coo).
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

 private:
  void configure(const Case::PressureSolver& options, int dimension);
  void set_up_on_small_system();
  void build_matrix(const PpeSystem& sys);
  void build_matrix_coo(const PpeSystem& sys);
  void build_matrix_from_arrays(const PpeSystem& sys);
  void resize_vectors(const PpeSystem& sys);
  /// ISPH_VERIFY the sizes and column range of what is handed to PETSc.
  void check_system(const PpeSystem& sys, const std::vector<PetscScalar>& p) const;
  /// Whether this solve must rebuild the preconditioner: at the first solve, when the number of unknowns changes,
  /// after a reorder (the row order changed), after `reuse_preconditioner` solves, after a frame
  /// (invalidate_preconditioner), or when the last solve took more than 1.5 x + 2 the iterations of the first
  /// solve after the last rebuild (the matrix drifted too far from the one the hierarchy was built for).
  bool needs_setup(const PpeSystem& sys) const;

  MPI_Comm comm_;
  KSP ksp_ = nullptr;
  ::Mat a_ = nullptr;  // PETSc types, not isph::Mat/Vec
  ::Vec b_ = nullptr, x_ = nullptr;
  PetscInt n_local_ = -1, n_global_ = -1;
  int reuse_steps_;  ///< pressure_solver.reuse_preconditioner
  enum class Assembly { arrays, rows, coo };
  Assembly assembly_ = Assembly::arrays;  ///< -ppe_assembly
  std::vector<PetscInt> coo_rows_, coo_cols_;
  /// Several processes, -ppe_assembly arrays: the rows split into this process's diagonal block (local column
  /// numbers) and the rest (global), which the matrix is made on.
  std::vector<PetscInt> diag_ptr_, diag_col_, off_ptr_, off_col_;
  std::vector<PetscScalar> diag_val_, off_val_;
  bool set_up_ = false;                   ///< a hierarchy exists for the current unknowns
  std::int64_t numbering_at_setup_ = -1;  ///< PpeSystem::numbering when the hierarchy was built
  int solves_since_setup_ = 0;
  PetscInt iterations_after_setup_ = 0, last_iterations_ = 0;
};

}  // namespace isph
