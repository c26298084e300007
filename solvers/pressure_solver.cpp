#include "solvers/pressure_solver.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace isph {

std::string converged_reason_name(KSPConvergedReason reason) { return KSPConvergedReasons[reason]; }

PressureSolver::PressureSolver(MPI_Comm comm, const Case::PressureSolver& options)
    : comm_(comm), reuse_steps_(options.reuse_preconditioner) {
  ISPH_PETSC(KSPCreate(comm_, &ksp_));
  ISPH_PETSC(KSPSetOptionsPrefix(ksp_, "ppe_"));
  // The wall rows make the matrix non-symmetric (ppe_assembly.hpp): GMRES, preconditioned on the right so that
  // the residual it tests against rtol is the true residual ||b - A p||, whatever the preconditioner (and however
  // stale a reused hierarchy is).
  ISPH_PETSC(KSPSetType(ksp_, KSPGMRES));
  ISPH_PETSC(KSPSetPCSide(ksp_, PC_RIGHT));
  PC pc;
  ISPH_PETSC(KSPGetPC(ksp_, &pc));
  ISPH_PETSC(PCSetType(pc, PCHYPRE));
  ISPH_PETSC(PCHYPRESetType(pc, "boomeramg"));
  ISPH_PETSC(KSPSetTolerances(ksp_, options.rtol, options.atol, PETSC_DEFAULT, options.max_iterations));
  // The previous step's pressure is a good first guess: it differs from the new one by O(dt).
  ISPH_PETSC(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
  // BoomerAMG defaults, chosen by measurement (docs/benchmarks.md, "Levers"): HMIS coarsening with ext+i
  // interpolation truncated to 4 entries per row. On the PPE's ~20-nonzero rows this has a lower operator
  // complexity than hypre's Falgout + classical default, so both the setup and every V-cycle are cheaper, with no
  // more iterations. PCHYPRE takes these only from the options database; each is set only if the user did not
  // give it, and withdrawn again below when the user chose another preconditioner.
  const char* amg_defaults[][2] = {{"-ppe_pc_hypre_boomeramg_coarsen_type", "HMIS"},
                                   {"-ppe_pc_hypre_boomeramg_interp_type", "ext+i"},
                                   {"-ppe_pc_hypre_boomeramg_P_max", "4"}};
  std::vector<std::string> injected;
  for (const auto& [name, value] : amg_defaults) {
    PetscBool given = PETSC_FALSE;
    ISPH_PETSC(PetscOptionsHasName(nullptr, nullptr, name, &given));
    if (given) continue;
    ISPH_PETSC(PetscOptionsSetValue(nullptr, name, value));
    injected.emplace_back(name);
  }
  // Last, so that -ppe_ksp_type, -ppe_pc_type, -ppe_pc_hypre_boomeramg_* and the rest override the defaults.
  ISPH_PETSC(KSPSetFromOptions(ksp_));
  PCType pc_type = nullptr;
  ISPH_PETSC(PCGetType(pc, &pc_type));
  const char* hypre_type = nullptr;
  if (pc_type && std::string(pc_type) == PCHYPRE) ISPH_PETSC(PCHYPREGetType(pc, &hypre_type));
  if (!hypre_type || std::string(hypre_type) != "boomeramg")
    for (const auto& name : injected) ISPH_PETSC(PetscOptionsClearValue(nullptr, name.c_str()));
  // -ppe_assembly rows|coo: how the matrix is handed to PETSc (docs/benchmarks.md measures both).
  char assembly[16] = "rows";
  PetscBool set = PETSC_FALSE;
  ISPH_PETSC(PetscOptionsGetString(nullptr, "ppe_", "-assembly", assembly, sizeof assembly, &set));
  const std::string a(assembly);
  if (a != "rows" && a != "coo") throw InputError("-ppe_assembly: expected 'rows' or 'coo', got '" + a + "'");
  use_coo_ = a == "coo";
}

PressureSolver::~PressureSolver() {
  // Destructors must not throw: errors while freeing are ignored.
  if (x_) (void)VecDestroy(&x_);
  if (b_) (void)VecDestroy(&b_);
  if (a_) (void)MatDestroy(&a_);
  if (ksp_) (void)KSPDestroy(&ksp_);
}

void PressureSolver::resize_vectors(const PpeSystem& sys) {
  if (sys.n_local == n_local_ && sys.n_global == n_global_) return;
  // The set of unknowns changed size (walls got wet or dry): the KSP and its preconditioner start afresh, keeping
  // their type and options.
  if (n_global_ >= 0) {
    ISPH_PETSC(KSPReset(ksp_));
    // KSPReset also drops what KSPSetFromOptions attached (viewers such as -ppe_ksp_view): apply it again.
    ISPH_PETSC(KSPSetFromOptions(ksp_));
  }
  set_up_ = false;
  if (x_) ISPH_PETSC(VecDestroy(&x_));
  if (b_) ISPH_PETSC(VecDestroy(&b_));
  ISPH_PETSC(VecCreateMPI(comm_, sys.n_local, sys.n_global, &b_));
  ISPH_PETSC(VecDuplicate(b_, &x_));
  n_local_ = sys.n_local;
  n_global_ = sys.n_global;
}

void PressureSolver::build_matrix_coo(const PpeSystem& sys) {
  // COO assembly (MatSetPreallocationCOO + MatSetValuesCOO): PETSc sorts the (row, column) pairs once per pattern
  // and then scatters values without searching; duplicates (a particle and its periodic image) are summed. The
  // pattern changes every step, so both calls are made every step.
  if (a_) ISPH_PETSC(MatDestroy(&a_));
  ISPH_PETSC(MatCreate(comm_, &a_));
  ISPH_PETSC(MatSetSizes(a_, sys.n_local, sys.n_local, sys.n_global, sys.n_global));
  ISPH_PETSC(MatSetType(a_, MATAIJ));
  coo_rows_.resize(sys.col.size());
  for (PetscInt r = 0; r < sys.n_local; ++r)
    std::fill(coo_rows_.begin() + sys.row_ptr[r], coo_rows_.begin() + sys.row_ptr[r + 1], sys.row_start + r);
  coo_cols_.assign(sys.col.begin(), sys.col.end());  // PETSc may modify the index arrays it is given
  ISPH_PETSC(MatSetPreallocationCOO(a_, static_cast<PetscCount>(coo_rows_.size()), coo_rows_.data(), coo_cols_.data()));
  ISPH_PETSC(MatSetValuesCOO(a_, sys.val.data(), INSERT_VALUES));
}

void PressureSolver::build_matrix(const PpeSystem& sys) {
  if (use_coo_) {
    build_matrix_coo(sys);
    return;
  }
  if (a_) ISPH_PETSC(MatDestroy(&a_));
  // Exact preallocation: count each row's columns inside and outside this process's diagonal block.
  std::vector<PetscInt> d_nnz(sys.n_local), o_nnz(sys.n_local);
  const PetscInt lo = sys.row_start, hi = sys.row_start + sys.n_local;
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    PetscInt d = 0, o = 0;
    for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k) (sys.col[k] >= lo && sys.col[k] < hi ? d : o)++;
    d_nnz[r] = std::min(d, sys.n_local);
    o_nnz[r] = std::min(o, sys.n_global - sys.n_local);
  }
  ISPH_PETSC(MatCreate(comm_, &a_));
  ISPH_PETSC(MatSetSizes(a_, sys.n_local, sys.n_local, sys.n_global, sys.n_global));
  ISPH_PETSC(MatSetType(a_, MATAIJ));
  ISPH_PETSC(MatSeqAIJSetPreallocation(a_, 0, d_nnz.data()));
  ISPH_PETSC(MatMPIAIJSetPreallocation(a_, 0, d_nnz.data(), 0, o_nnz.data()));
  // A mistake in the counts above must show up as an error, not as a silent slow re-allocation.
  ISPH_PETSC(MatSetOption(a_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    const PetscInt row = sys.row_start + r;
    const PetscInt n = sys.row_ptr[r + 1] - sys.row_ptr[r];
    // ADD_VALUES: with a short periodic box a particle and its own periodic image can both be neighbours.
    ISPH_PETSC(
        MatSetValues(a_, 1, &row, n, sys.col.data() + sys.row_ptr[r], sys.val.data() + sys.row_ptr[r], ADD_VALUES));
  }
  ISPH_PETSC(MatAssemblyBegin(a_, MAT_FINAL_ASSEMBLY));
  ISPH_PETSC(MatAssemblyEnd(a_, MAT_FINAL_ASSEMBLY));
}

void PressureSolver::check_system(const PpeSystem& sys, const std::vector<PetscScalar>& p) const {
  // What PETSc is handed must be consistent: a wrong size or column here would write outside PETSc's arrays.
  ISPH_VERIFY(sys.n_local >= 0 && sys.n_local <= sys.n_global && sys.row_start + sys.n_local <= sys.n_global,
              "rows [" << sys.row_start << ", " << sys.row_start + sys.n_local << ") of " << sys.n_global);
  const auto n = static_cast<std::size_t>(sys.n_local);
  ISPH_VERIFY(sys.row_ptr.size() == n + 1 && sys.rhs.size() == n && p.size() == n,
              sys.row_ptr.size() << " row offsets, " << sys.rhs.size() << " right-hand sides and " << p.size()
                                 << " unknowns for " << n << " rows");
  ISPH_VERIFY(sys.col.size() == static_cast<std::size_t>(sys.row_ptr[n]) && sys.val.size() == sys.col.size(),
              sys.col.size() << " columns and " << sys.val.size() << " values for " << sys.row_ptr[n] << " entries");
  for (const PetscInt c : sys.col) ISPH_VERIFY(c >= 0 && c < sys.n_global, "column " << c << " of " << sys.n_global);
}

bool PressureSolver::needs_setup(const PpeSystem& sys) const {
  if (!set_up_ || sys.ordering != ordering_at_setup_ || solves_since_setup_ >= reuse_steps_) return true;
  // 1.5 x + 2: a margin above the step-to-step scatter of the count (one or two iterations) that still catches a
  // hierarchy that has clearly gone stale.
  return 2 * last_iterations_ > 3 * iterations_after_setup_ + 4;
}

PpeSolveResult PressureSolver::solve(const PpeSystem& sys, std::vector<PetscScalar>& p) {
  check_system(sys, p);
  resize_vectors(sys);
  bool setup = needs_setup(sys);
  build_matrix(sys);
  PetscScalar* data = nullptr;
  ISPH_PETSC(VecGetArray(b_, &data));
  std::copy(sys.rhs.begin(), sys.rhs.end(), data);
  ISPH_PETSC(VecRestoreArray(b_, &data));
  const auto load_guess = [&] {
    ISPH_PETSC(VecGetArray(x_, &data));
    std::copy(p.begin(), p.end(), data);
    ISPH_PETSC(VecRestoreArray(x_, &data));
  };
  load_guess();

  ISPH_PETSC(KSPSetOperators(ksp_, a_, a_));
  ISPH_PETSC(KSPSetReusePreconditioner(ksp_, setup ? PETSC_FALSE : PETSC_TRUE));
  ISPH_PETSC(KSPSolve(ksp_, b_, x_));

  PpeSolveResult result;
  ISPH_PETSC(KSPGetConvergedReason(ksp_, &result.reason));
  if (result.reason < 0 && !setup) {
    // A stale hierarchy must never be the reason a run stops: rebuild it and solve again from the same guess.
    setup = true;
    load_guess();
    ISPH_PETSC(KSPSetReusePreconditioner(ksp_, PETSC_FALSE));
    ISPH_PETSC(KSPSolve(ksp_, b_, x_));
    ISPH_PETSC(KSPGetConvergedReason(ksp_, &result.reason));
  }
  ISPH_PETSC(KSPGetIterationNumber(ksp_, &result.iterations));
  ISPH_PETSC(KSPGetResidualNorm(ksp_, &result.residual));
  if (setup) {
    set_up_ = true;
    ordering_at_setup_ = sys.ordering;
    solves_since_setup_ = 0;
    iterations_after_setup_ = result.iterations;
  }
  ++solves_since_setup_;
  last_iterations_ = result.iterations;
  const PetscScalar* x = nullptr;
  ISPH_PETSC(VecGetArrayRead(x_, &x));
  std::copy(x, x + sys.n_local, p.begin());
  ISPH_PETSC(VecRestoreArrayRead(x_, &x));
  return result;
}

std::string PressureSolver::description() const {
  KSPType ksp_type = nullptr;
  PCType pc_type = nullptr;
  PC pc;
  if (KSPGetType(ksp_, &ksp_type) || KSPGetPC(ksp_, &pc) || PCGetType(pc, &pc_type)) return "unknown";
  std::string d = std::string(ksp_type ? ksp_type : "?") + "+" + (pc_type ? pc_type : "?");
  if (pc_type && std::string(pc_type) == PCHYPRE) {
    const char* hypre_type = nullptr;
    if (!PCHYPREGetType(pc, &hypre_type) && hypre_type) d += "(" + std::string(hypre_type) + ")";
  }
  return d;
}

}  // namespace isph
