#include "solvers/pressure_solver.hpp"

#include <_hypre_parcsr_mv.h>
#include <petsc/private/petscimpl.h>  // PetscObjectStateIncrease(): the documented call after changing a matrix's
                                      // arrays behind PETSc's back (it is declared only in this header)
#include <petscmathypre.h>

#include <algorithm>
#include <cctype>
#include <iterator>
#include <sstream>
#include <type_traits>

#include "case/case_keys.hpp"
#include "core/error.hpp"
#include "core/text.hpp"

namespace isph {

std::string converged_reason_name(KSPConvergedReason reason) { return KSPConvergedReasons[reason]; }

namespace {

/// While alive, PETSc errors are recorded instead of printed: PETSc's own trace is some forty lines per error,
/// while what a user needs from an option error is its one-line message (the first, PETSC_ERROR_INITIAL, one).
class QuietPetscErrors {
 public:
  QuietPetscErrors() { pushed_ = PetscPushErrorHandler(&QuietPetscErrors::record, this) == 0; }
  ~QuietPetscErrors() {
    if (pushed_) (void)PetscPopErrorHandler();
  }
  QuietPetscErrors(const QuietPetscErrors&) = delete;
  QuietPetscErrors& operator=(const QuietPetscErrors&) = delete;
  const std::string& message() const { return message_; }

 private:
  static PetscErrorCode record(MPI_Comm, int, const char*, const char*, PetscErrorCode code, PetscErrorType type,
                               const char* text, void* self) {
    auto* quiet = static_cast<QuietPetscErrors*>(self);
    if (type == PETSC_ERROR_INITIAL && quiet->message_.empty()) {
      const char* generic = nullptr;
      (void)PetscErrorMessage(code, &generic, nullptr);
      quiet->message_ = text && *text ? text : (generic ? generic : "unknown error");
    }
    return code;
  }
  std::string message_;
  bool pushed_ = false;
};

/// The -ppe_ options on the command line (PETSc's options database), as "-name value" pairs.
std::vector<std::pair<std::string, std::string>> ppe_options() {
  std::vector<std::pair<std::string, std::string>> found;
  char* all = nullptr;
  if (PetscOptionsGetAll(nullptr, &all) || !all) return found;
  std::istringstream words(all);
  (void)PetscFree(all);
  std::vector<std::string> tokens{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    if (tokens[k].rfind("-ppe_", 0) != 0) continue;
    const bool has_value =
        k + 1 < tokens.size() && (tokens[k + 1][0] != '-' || std::isdigit(tokens[k + 1][1]) || tokens[k + 1][1] == '.');
    found.emplace_back(tokens[k], has_value ? tokens[k + 1] : "");
  }
  return found;
}

/// A PETSc option error as a command-line error: the option, and PETSc's own message kept short. PETSc's message
/// names the value, not the option (e.g. "Input string abc has no numeric value"), so the option is the one whose
/// value the message mentions, or else one given without a value.
[[noreturn]] void refuse_options(const std::string& petsc_message) {
  const auto given = ppe_options();
  std::string culprit;
  for (const auto& [name, value] : given)
    if (!value.empty() && petsc_message.find(value) != std::string::npos) culprit = name + " " + value;
  if (culprit.empty())
    for (const auto& [name, value] : given)
      if (value.empty() && culprit.empty()) culprit = name + " (given without a value)";
  // Otherwise (an error that the set-up finds, e.g. -ppe_pc_type fieldsplit): the one -ppe_ option, or all of them.
  if (culprit.empty() && given.size() == 1) culprit = given[0].first + " " + given[0].second;
  if (culprit.empty()) {
    culprit = "error (one of";
    for (const auto& [name, value] : given) culprit += " " + name + (value.empty() ? "" : " " + value);
    culprit += ")";
  }
  throw InputError("PETSc option " + shown(culprit, 120) + ": PETSc says: " + shown(petsc_message, 160) +
                   " (docs/usage.md lists the -ppe_ options)");
}

/// A value PETSc accepts but that would make every solve fail or run away: refused like an out-of-range case key,
/// with the range of the case key it overrides.
void check_tolerances(KSP ksp) {
  PetscReal rtol = 0.0, atol = 0.0, dtol = 0.0;
  PetscInt max_it = 0;
  ISPH_PETSC(KSPGetTolerances(ksp, &rtol, &atol, &dtol, &max_it));
  const auto range = [](const char* key) { return declared_range(std::string("pressure_solver.") + key); };
  const auto refuse = [](const std::string& option, double value, const std::string& expected) {
    std::ostringstream v;
    v << value;
    throw InputError("PETSc option " + option + " " + v.str() + ": expected " + expected);
  };
  const auto integer = [](double v) { return std::to_string(static_cast<long long>(v)); };
  const auto [rtol_lo, rtol_hi] = range("rtol");
  if (!(rtol >= rtol_lo && rtol <= rtol_hi)) {
    std::ostringstream r;
    r << "a value in [" << rtol_lo << ", " << rtol_hi << "], the range of pressure_solver.rtol";
    refuse("-ppe_ksp_rtol", rtol, r.str());
  }
  if (!(atol >= 0.0)) refuse("-ppe_ksp_atol", atol, "a value >= 0, as pressure_solver.atol");
  // The run stops at the first diverged solve; a divergence tolerance below 1 would call a solve diverged as soon
  // as its residual is not below the initial one.
  if (!(dtol >= 1.0)) refuse("-ppe_ksp_divtol", dtol, "a value >= 1 (the residual growth that counts as divergence)");
  const auto [it_lo, it_hi] = range("max_iterations");
  if (!(max_it >= it_lo && max_it <= it_hi)) {
    std::ostringstream r;
    r << "an integer in [" << integer(it_lo) << ", " << integer(it_hi)
      << "], the range of pressure_solver.max_iterations";
    refuse("-ppe_ksp_max_it", static_cast<double>(max_it), r.str());
  }
}

}  // namespace

bool ppe_options_given() { return !ppe_options().empty(); }

PressureSolver::PressureSolver(MPI_Comm comm, const Case::PressureSolver& options, int dimension)
    : comm_(comm), options_(options), dimension_(dimension), reuse_steps_(options.reuse_preconditioner) {
  // Every option is applied and the KSP set up on a small matrix now, while the run can still be refused without
  // having touched its output directory: a bad option is a bad command line (exit status 2).
  std::string error;
  {
    QuietPetscErrors quiet;
    try {
      new_ksp();
      set_up_on_small_system();
    } catch (const PetscFailure&) {
      error = quiet.message().empty() ? "unknown error" : quiet.message();
    }
  }
  if (!error.empty()) refuse_options(error);
  check_tolerances(ksp_);
}

void PressureSolver::new_ksp() {
  // A new KSP rather than KSPReset(): KSPReset does not clear every preconditioner's inner solvers (GAMG keeps its
  // coarse solver's sizes and then refuses the next matrix: "Cannot change local size of Amat after use"), and it
  // drops what KSPSetFromOptions attached (viewers such as -ppe_ksp_view).
  if (ksp_) ISPH_PETSC(KSPDestroy(&ksp_));
  ISPH_PETSC(KSPCreate(comm_, &ksp_));
  configure(options_, dimension_);
}

void PressureSolver::configure(const Case::PressureSolver& options, int dimension) {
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
  // more iterations. The smoother is hybrid Gauss-Seidel forward on the way down and backward on the way up
  // (PETSc's PCHYPRE default is the symmetric sweep both ways, which CG needs and GMRES does not): half the
  // smoothing work per V-cycle, 0.78 x the solve per step in 2D and 0.77 x in 3D. In 3D one level of aggressive
  // coarsening on top: the 3D rows (about 60 nonzeros) make the first coarse levels dense, and with it the solve
  // per step is 0.56 x the default's (0.65 x in 2D, not taken there, where its iterations grow by half). PCHYPRE
  // takes these only from the options database; each is set only if the user did not give it, and withdrawn
  // again below when the user chose another preconditioner.
  std::vector<std::pair<const char*, const char*>> amg_defaults = {{"-ppe_pc_hypre_boomeramg_coarsen_type", "HMIS"},
                                                                   {"-ppe_pc_hypre_boomeramg_interp_type", "ext+i"},
                                                                   {"-ppe_pc_hypre_boomeramg_P_max", "4"}};
  // A user who asks for CG needs a symmetric preconditioner: then PETSc's symmetric smoother stays.
  char ksp_type[64] = "";
  PetscBool ksp_given = PETSC_FALSE;
  ISPH_PETSC(PetscOptionsGetString(nullptr, nullptr, "-ppe_ksp_type", ksp_type, sizeof ksp_type, &ksp_given));
  if (!ksp_given || std::string(ksp_type) != KSPCG) {
    amg_defaults.emplace_back("-ppe_pc_hypre_boomeramg_relax_type_down", "SOR/Jacobi");
    amg_defaults.emplace_back("-ppe_pc_hypre_boomeramg_relax_type_up", "backward-SOR/Jacobi");
  }
  if (dimension == 3) amg_defaults.emplace_back("-ppe_pc_hypre_boomeramg_agg_nl", "1");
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
  // -ppe_assembly hypre|arrays|rows|coo: how the matrix is handed to PETSc (docs/parallel.md and
  // docs/benchmarks.md measure them).
  char assembly[16] = "hypre";
  PetscBool set = PETSC_FALSE;
  ISPH_PETSC(PetscOptionsGetString(nullptr, "ppe_", "-assembly", assembly, sizeof assembly, &set));
  const std::string a(assembly);
  if (a == "arrays")
    assembly_ = Assembly::arrays;
  else if (a == "rows")
    assembly_ = Assembly::rows;
  else if (a == "coo")
    assembly_ = Assembly::coo;
  else if (a == "hypre")
    assembly_ = Assembly::hypre;
  else
    throw InputError("PETSc option -ppe_assembly " + shown(a) + ": expected arrays, rows, coo or hypre");
  // hypre and arrays lend isph's arrays, which the next assembly overwrites. PCHYPRE is safe with both: it uses
  // the current MATHYPRE matrix or a copy of an AIJ one. Other preconditioners (GAMG, Jacobi, LU, ...) keep the
  // matrix they were built with, and GAMG's smoothers apply it while the preconditioner is reused: they need a
  // matrix that owns its values, filled row by row (rows, the default for them) or from coordinates (coo).
  const bool pc_hypre = pc_type && std::string(pc_type) == PCHYPRE;
  if (!pc_hypre && !set) assembly_ = Assembly::rows;
  if (!pc_hypre && (assembly_ == Assembly::hypre || assembly_ == Assembly::arrays))
    throw InputError("PETSc option -ppe_assembly " + a + ": needs -ppe_pc_type hypre (with -ppe_pc_type " +
                     shown(std::string(pc_type ? pc_type : "?")) + " use rows or coo)");
}

void PressureSolver::set_up_on_small_system() {
  // Some options are only acted on when the preconditioner is built (a factorisation package, a field split,
  // hypre's own parameter checks): build it once for the 1D Laplacian on a few rows, then start again with a new
  // KSP with the same options (as after a change of size, resize_vectors()).
  const PetscInt n = 8;
  ::Mat a = nullptr;
  ISPH_PETSC(MatCreate(comm_, &a));
  PetscMPIInt rank = 0;
  MPI_Comm_rank(comm_, &rank);
  const PetscInt local = rank == 0 ? n : 0;
  ISPH_PETSC(MatSetSizes(a, local, local, n, n));
  ISPH_PETSC(MatSetType(a, MATAIJ));
  ISPH_PETSC(MatSetUp(a));
  for (PetscInt r = 0; r < local; ++r) {
    const PetscInt cols[3] = {r - 1, r, r + 1};
    const PetscScalar vals[3] = {-1.0, 2.0, -1.0};
    for (int k = 0; k < 3; ++k)
      if (cols[k] >= 0 && cols[k] < n) ISPH_PETSC(MatSetValue(a, r, cols[k], vals[k], INSERT_VALUES));
  }
  ISPH_PETSC(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY));
  ISPH_PETSC(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY));
  ISPH_PETSC(MatSetOption(a, MAT_SYMMETRIC, PETSC_TRUE));
  struct Destroy {
    ::Mat& m;
    ~Destroy() { (void)MatDestroy(&m); }
  } destroy{a};
  ISPH_PETSC(KSPSetOperators(ksp_, a, a));
  ISPH_PETSC(KSPSetUp(ksp_));
  new_ksp();
}

PressureSolver::~PressureSolver() {
  // Destructors must not throw: errors while freeing are ignored. The KSP first: it references the matrix, which
  // (-ppe_assembly hypre) must go before the ParCSR matrix it wraps.
  if (ksp_) (void)KSPDestroy(&ksp_);
  if (x_) (void)VecDestroy(&x_);
  if (b_) (void)VecDestroy(&b_);
  if (a_) (void)MatDestroy(&a_);
  destroy_parcsr();
}

void PressureSolver::destroy_parcsr() {
  if (!parcsr_) return;
  // The arrays belong to isph (the assembled system or this solver): hypre must not free them. (hypre frees a
  // CSR block's row offsets whatever its data-owner flag says.)
  for (hypre_CSRMatrix* block : {hypre_ParCSRMatrixDiag(parcsr_), hypre_ParCSRMatrixOffd(parcsr_)}) {
    hypre_CSRMatrixI(block) = nullptr;
    hypre_CSRMatrixJ(block) = nullptr;
    hypre_CSRMatrixData(block) = nullptr;
  }
  hypre_ParCSRMatrixColMapOffd(parcsr_) = nullptr;
  (void)hypre_ParCSRMatrixDestroy(parcsr_);
  parcsr_ = nullptr;
}

void PressureSolver::resize_vectors(const PpeSystem& sys) {
  // Decided together: with several processes the local row counts change at a migration while the global count
  // stays, and every call below is collective.
  int changed = sys.n_local != n_local_ || sys.n_global != n_global_;
  MPI_Allreduce(MPI_IN_PLACE, &changed, 1, MPI_INT, MPI_LOR, comm_);
  if (!changed) return;
  // The set of unknowns changed size (walls got wet or dry) or moved between processes: the KSP and its
  // preconditioner start afresh, keeping their type and options.
  if (n_global_ >= 0) new_ksp();
  set_up_ = false;
  if (a_) ISPH_PETSC(MatDestroy(&a_));
  destroy_parcsr();
  if (x_) ISPH_PETSC(VecDestroy(&x_));
  if (b_) ISPH_PETSC(VecDestroy(&b_));
  ISPH_PETSC(VecCreateMPI(comm_, sys.n_local, sys.n_global, &b_));
  ISPH_PETSC(VecDuplicate(b_, &x_));
  n_local_ = sys.n_local;
  n_global_ = sys.n_global;
}

void PressureSolver::build_matrix_coo(const PpeSystem& sys) {
  // COO assembly (MatSetPreallocationCOO + MatSetValuesCOO): PETSc sorts the (row, column) pairs once per pattern
  // and then scatters values without searching. The pattern changes every step, so both calls are made every step.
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

void PressureSolver::build_matrix_from_arrays(const PpeSystem& sys) {
  // The assembled rows are already PETSc's AIJ layout (sorted columns, no repeats: ppe_assembly.hpp). On one
  // process the matrix is made on isph's own arrays, without a copy: the matrix held once less at the peak of a
  // step, the BoomerAMG setup (docs/parallel.md, memory), and no per-entry search as MatSetValues() makes. On
  // several, PETSc's MPIAIJ keeps the columns of this process's diagonal block (local numbers) apart from the
  // rest (global numbers, which its assembly compresses in place): the rows are split into those two here, and
  // PETSc uses the split arrays, again without a copy of its own. The arrays must outlive the matrix; the
  // previous step's matrix, which the KSP still references until KSPSetOperators(), is never applied after its
  // arrays were overwritten by the next assembly.
  if (a_) ISPH_PETSC(MatDestroy(&a_));
  // PETSc takes non-const pointers; it does not write to the arrays of a sequential matrix.
  auto* row_ptr = const_cast<PetscInt*>(sys.row_ptr.data());
  auto* col = const_cast<PetscInt*>(sys.col.data());
  auto* val = const_cast<PetscScalar*>(sys.val.data());
  PetscMPIInt size = 1;
  MPI_Comm_size(comm_, &size);
  if (size == 1) {
    ISPH_PETSC(MatCreateSeqAIJWithArrays(comm_, sys.n_local, sys.n_local, row_ptr, col, val, &a_));
    return;
  }
  split_rows(sys);
  ISPH_PETSC(MatCreateMPIAIJWithSplitArrays(comm_, sys.n_local, sys.n_local, sys.n_global, sys.n_global,
                                            diag_ptr_.data(), diag_col_.data(), diag_val_.data(), off_ptr_.data(),
                                            off_col_.data(), off_val_.data(), &a_));
}

void PressureSolver::split_rows(const PpeSystem& sys) {
  const PetscInt lo = sys.row_start, hi = sys.row_start + sys.n_local;
  diag_ptr_.assign(1, 0);
  off_ptr_.assign(1, 0);
  diag_col_.clear();
  diag_val_.clear();
  off_col_.clear();
  off_val_.clear();
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k) {
      if (sys.col[k] >= lo && sys.col[k] < hi) {
        diag_col_.push_back(sys.col[k] - lo);
        diag_val_.push_back(sys.val[k]);
      } else {
        off_col_.push_back(sys.col[k]);
        off_val_.push_back(sys.val[k]);
      }
    }
    diag_ptr_.push_back(static_cast<PetscInt>(diag_col_.size()));
    off_ptr_.push_back(static_cast<PetscInt>(off_col_.size()));
  }
}

void PressureSolver::build_matrix_hypre(const PpeSystem& sys) {
  // isph's arrays are lent to hypre as they are: the index and value types must be hypre's.
  static_assert(std::is_same_v<PetscInt, HYPRE_Int> && std::is_same_v<PetscInt, HYPRE_BigInt> &&
                    std::is_same_v<PetscScalar, HYPRE_Complex>,
                "-ppe_assembly hypre lends PETSc's index and value arrays to hypre: their types must agree");
  ISPH_VERIFY(sys.diagonal_first, "-ppe_assembly hypre needs the rows with their diagonal first");
  const auto n = static_cast<std::size_t>(sys.n_local);
  PetscMPIInt size = 1;
  MPI_Comm_size(comm_, &size);
  // The blocks as hypre stores them: the diagonal block with local column numbers and each row's diagonal first
  // (BoomerAMG's smoothers read it there), the off-diagonal block with positions in col_map (increasing global
  // columns). On one process the diagonal block is the assembled system itself (global = local numbers).
  PetscInt *diag_i = nullptr, *diag_j = nullptr, *offd_i = nullptr, *offd_j = nullptr, *col_map = nullptr;
  PetscScalar *diag_data = nullptr, *offd_data = nullptr;
  PetscInt n_col_map = 0;
  if (zeros_.size() != n + 1) zeros_.assign(n + 1, 0);  // once per set of unknowns, not every step
  if (size == 1) {
    diag_i = const_cast<PetscInt*>(sys.row_ptr.data());  // hypre only reads a matrix it is handed
    diag_j = const_cast<PetscInt*>(sys.col.data());
    diag_data = const_cast<PetscScalar*>(sys.val.data());
    offd_i = zeros_.data();
  } else {
    split_rows(sys);  // keeps each row's order: the diagonal, on this process, stays first in its block
    col_map_.assign(off_col_.begin(), off_col_.end());
    std::sort(col_map_.begin(), col_map_.end());
    col_map_.erase(std::unique(col_map_.begin(), col_map_.end()), col_map_.end());
    off_local_col_.resize(off_col_.size());
    for (std::size_t k = 0; k < off_col_.size(); ++k)
      off_local_col_[k] =
          static_cast<PetscInt>(std::lower_bound(col_map_.begin(), col_map_.end(), off_col_[k]) - col_map_.begin());
    diag_i = diag_ptr_.data();
    diag_j = diag_col_.data();
    diag_data = diag_val_.data();
    offd_i = off_ptr_.data();
    offd_j = off_local_col_.data();
    offd_data = off_val_.data();
    col_map = col_map_.data();
    n_col_map = static_cast<PetscInt>(col_map_.size());
  }
  const auto lend = [&](PetscInt* di, PetscInt* dj, PetscScalar* dv, PetscInt* oi, PetscInt* oj, PetscScalar* ov,
                        PetscInt* map, PetscInt n_map) {
    hypre_CSRMatrix* diag = hypre_ParCSRMatrixDiag(parcsr_);
    hypre_CSRMatrix* offd = hypre_ParCSRMatrixOffd(parcsr_);
    for (hypre_CSRMatrix* block : {diag, offd}) {
      // A row-compression index computed for the previous pattern would be wrong for this one.
      hypre_TFree(hypre_CSRMatrixRownnz(block), HYPRE_MEMORY_HOST);
      hypre_CSRMatrixRownnz(block) = nullptr;
      hypre_CSRMatrixNumRownnz(block) = sys.n_local;
      hypre_CSRMatrixOwnsData(block) = 0;
    }
    hypre_CSRMatrixI(diag) = di;
    hypre_CSRMatrixJ(diag) = dj;
    hypre_CSRMatrixData(diag) = dv;
    hypre_CSRMatrixNumNonzeros(diag) = di[n];
    hypre_CSRMatrixI(offd) = oi;
    hypre_CSRMatrixJ(offd) = oj;
    hypre_CSRMatrixData(offd) = ov;
    hypre_CSRMatrixNumNonzeros(offd) = oi[n];
    hypre_CSRMatrixNumCols(offd) = n_map;
    hypre_ParCSRMatrixColMapOffd(parcsr_) = map;
    // Transposes, made lazily by some hypre operations, were of the previous matrix.
    for (hypre_CSRMatrix** transpose : {&hypre_ParCSRMatrixDiagT(parcsr_), &hypre_ParCSRMatrixOffdT(parcsr_)})
      if (*transpose) {
        hypre_CSRMatrixDestroy(*transpose);
        *transpose = nullptr;
      }
    // The communication pattern of a product is built from col_map at the first product and kept: rebuild it.
    if (hypre_ParCSRMatrixCommPkg(parcsr_)) {
      hypre_MatvecCommPkgDestroy(hypre_ParCSRMatrixCommPkg(parcsr_));
      hypre_ParCSRMatrixCommPkg(parcsr_) = nullptr;
    }
    if (hypre_ParCSRMatrixCommPkgT(parcsr_)) {
      hypre_MatvecCommPkgDestroy(hypre_ParCSRMatrixCommPkgT(parcsr_));
      hypre_ParCSRMatrixCommPkgT(parcsr_) = nullptr;
    }
  };
  if (!parcsr_) {
    // One ParCSR matrix and one PETSc matrix around it while the unknowns stay the same (resize_vectors() frees
    // both): BoomerAMG keeps a pointer to the matrix it was set up with, so a reused hierarchy's finest level is
    // always this step's matrix, never one whose arrays were overwritten. PETSc wraps it while it is empty (no
    // entries), so that its assembly has nothing to do; the arrays are lent after.
    HYPRE_BigInt starts[2] = {sys.row_start, sys.row_start + sys.n_local};
    parcsr_ = hypre_ParCSRMatrixCreate(comm_, sys.n_global, sys.n_global, starts, starts, 0, 0, 0);
    ISPH_VERIFY(parcsr_, "hypre could not create a ParCSR matrix of " << sys.n_global << " rows");
    lend(zeros_.data(), nullptr, nullptr, zeros_.data(), nullptr, nullptr, nullptr, 0);
    ISPH_PETSC(MatCreateFromParCSR(parcsr_, MATHYPRE, PETSC_USE_POINTER, &a_));
  }
  lend(diag_i, diag_j, diag_data, offd_i, offd_j, offd_data, col_map, n_col_map);
  ISPH_VERIFY(hypre_ParCSRMatrixSetNumNonzeros(parcsr_) == 0, "hypre could not count the matrix's entries");
  // The matrix changed behind PETSc's back: say so, or the preconditioner set-up would think it unchanged.
  ISPH_PETSC(PetscObjectStateIncrease(reinterpret_cast<PetscObject>(a_)));
}

void PressureSolver::build_matrix(const PpeSystem& sys) {
  if (assembly_ == Assembly::hypre) {
    build_matrix_hypre(sys);
    return;
  }
  if (assembly_ == Assembly::coo) {
    build_matrix_coo(sys);
    return;
  }
  if (assembly_ == Assembly::arrays) {
    build_matrix_from_arrays(sys);
    return;
  }
  // Exact preallocation: count each row's columns inside and outside this process's diagonal block.
  std::vector<PetscInt> d_nnz(sys.n_local), o_nnz(sys.n_local);
  const PetscInt lo = sys.row_start, hi = sys.row_start + sys.n_local;
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    PetscInt d = 0, o = 0;
    for (PetscInt k = sys.row_ptr[r]; k < sys.row_ptr[r + 1]; ++k) (sys.col[k] >= lo && sys.col[k] < hi ? d : o)++;
    d_nnz[r] = std::min(d, sys.n_local);
    o_nnz[r] = std::min(o, sys.n_global - sys.n_local);
  }
  // One matrix object for as long as the size stays (resize_vectors destroys it): preallocating it again frees the
  // previous step's arrays before allocating the new ones. A new object per step would hold two matrices at once
  // while the KSP still references the old one (docs/benchmarks.md, memory).
  if (!a_) {
    ISPH_PETSC(MatCreate(comm_, &a_));
    ISPH_PETSC(MatSetSizes(a_, sys.n_local, sys.n_local, sys.n_global, sys.n_global));
    ISPH_PETSC(MatSetType(a_, MATAIJ));
  }
  ISPH_PETSC(MatXAIJSetPreallocation(a_, 1, d_nnz.data(), o_nnz.data(), nullptr, nullptr));
  // A mistake in the counts above must show up as an error, not as a silent slow re-allocation.
  ISPH_PETSC(MatSetOption(a_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  for (PetscInt r = 0; r < sys.n_local; ++r) {
    const PetscInt row = sys.row_start + r;
    const PetscInt n = sys.row_ptr[r + 1] - sys.row_ptr[r];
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
  if (!set_up_ || sys.numbering != numbering_at_setup_ || solves_since_setup_ >= reuse_steps_) return true;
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
    numbering_at_setup_ = sys.numbering;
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
