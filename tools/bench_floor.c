/* bench_floor: the cost floor for the ISPH pressure solve (used by tools/bench).
 *
 * Solves the 2D 5-point Laplacian with exactly N unknowns on a grid of rows of m = ceil(sqrt(N)) points (the
 * last row possibly shorter; homogeneous Dirichlet boundary all round, matrix scaled to 4 on the diagonal and -1
 * off it), or with -dim 3 the 3D 7-point Laplacian on planes of m x m points, m = ceil(cbrt(N)) (the last plane
 * possibly partial; 6 on the diagonal), with the solver isph uses by default
 * for its pressure Poisson equation: PETSc KSPCG preconditioned by hypre BoomerAMG (PCHYPRE), built with the
 * same PETSc. The right-hand side is random (uniform in [-1, 1], fixed seed; -rhs smooth gives
 * sin(pi x) sin(pi y) instead), the initial guess is zero, and the relative tolerance is isph's default
 * pressure_solver.rtol = 1e-8 (absolute tolerance 1e-50, i.e. inactive), all overridable by the usual
 * -ksp_* / -pc_* options, e.g. -ksp_rtol 1e-6 or -pc_hypre_boomeramg_strong_threshold 0.5.
 *
 * For each of at least -repeat R solves (default 3), continued until -min_seconds T (default 0) of setup + solve
 * time have been spent (at most 200 solves), a fresh KSP is created and
 *   setup  = KSPSetUp (this runs PCSetUp, i.e. the BoomerAMG setup: coarsening, interpolation, Galerkin products)
 *   solve  = KSPSolve (the CG iterations with one V-cycle per iteration)
 * are timed with MPI_Wtime. The medians over the repeats are reported (setup, solve and setup + solve each), and
 * the fastest repeat too ("fastest_seconds").
 *
 * Output: one JSON object on stdout, e.g.
 *   {"n_unknowns": 160000, "grid": 400, "nnz": 798400, "iterations": 5, "rtol": 1e-08, ...,
 * "seconds_per_unknown": 9.5e-07, ...}
 *
 * Usage: bench_floor -n N [-dim 2|3] [-repeat R] [-min_seconds T] [-rhs random|smooth] [-floor_ksp_view] [-ksp_* ...]
 * [-pc_* ...]
 */
#include <math.h>
#include <petscksp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int compare_double(const void* a, const void* b) {
  const double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

int main(int argc, char** argv) {
  PetscCall(PetscInitialize(&argc, &argv, NULL,
                            "bench_floor: KSPCG + hypre BoomerAMG on a 2D 5-point or 3D 7-point Laplacian "
                            "(see the file header)\n"));
  PetscInt n_target = 10000, repeat = 3, dim = 2;
  PetscReal min_seconds = 0.0;
  char rhs_kind[32] = "random";
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-n", &n_target, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-dim", &dim, NULL));
  PetscCall(PetscOptionsGetInt(NULL, NULL, "-repeat", &repeat, NULL));
  if (dim != 2 && dim != 3) SETERRQ(PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-dim must be 2 or 3");
  PetscCall(PetscOptionsGetReal(NULL, NULL, "-min_seconds", &min_seconds, NULL));
  PetscCall(PetscOptionsGetString(NULL, NULL, "-rhs", rhs_kind, sizeof rhs_kind, NULL));
  if (repeat < 1) repeat = 1;
  /* Exactly N unknowns: rows of m = ceil(sqrt(N)) grid points, the last row possibly shorter (2D), or planes of
   * m x m points, m = ceil(cbrt(N)), the last plane possibly partial (3D). */
  const PetscInt n = n_target > 8 ? n_target : 8;
  const PetscInt m = dim == 2 ? (PetscInt)ceil(sqrt((double)n) - 1e-9) : (PetscInt)ceil(cbrt((double)n) - 1e-9);
  const double hx = 1.0 / (double)(m + 1);
  const PetscInt stencil = 2 * dim + 1;

  /* Assemble the matrix: row r = i + m j (+ m^2 k in 3D); 2 dim on the diagonal, -1 for each neighbour inside the
   * grid (a neighbour index at or past n is outside the partial last row or plane). */
  double t0 = MPI_Wtime();
  Mat a;
  PetscCall(MatCreate(PETSC_COMM_WORLD, &a));
  PetscCall(MatSetSizes(a, PETSC_DECIDE, PETSC_DECIDE, n, n));
  PetscCall(MatSetType(a, MATAIJ));
  PetscCall(MatSeqAIJSetPreallocation(a, stencil, NULL));
  PetscCall(MatMPIAIJSetPreallocation(a, stencil, NULL, 2 * (dim - 1), NULL));
  PetscCall(MatSetFromOptions(a));
  PetscInt lo, hi;
  PetscCall(MatGetOwnershipRange(a, &lo, &hi));
  for (PetscInt r = lo; r < hi; ++r) {
    const PetscInt i = r % m, j = (r / m) % m, l = r / (m * m);
    PetscInt cols[7];
    PetscScalar vals[7];
    PetscInt k = 0;
    if (dim == 3 && l > 0) cols[k] = r - m * m, vals[k++] = -1.0;
    if (j > 0 || (dim == 2 && l > 0)) cols[k] = r - m, vals[k++] = -1.0;
    if (i > 0) cols[k] = r - 1, vals[k++] = -1.0;
    cols[k] = r, vals[k++] = 2.0 * dim;
    if (i < m - 1 && r + 1 < n) cols[k] = r + 1, vals[k++] = -1.0;
    if ((dim == 2 || j < m - 1) && r + m < n) cols[k] = r + m, vals[k++] = -1.0;
    if (dim == 3 && r + m * m < n) cols[k] = r + m * m, vals[k++] = -1.0;
    PetscCall(MatSetValues(a, 1, &r, k, cols, vals, INSERT_VALUES));
  }
  PetscCall(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY));
  PetscCall(MatSetOption(a, MAT_SYMMETRIC, PETSC_TRUE));
  const double t_assemble = MPI_Wtime() - t0;
  MatInfo info;
  PetscCall(MatGetInfo(a, MAT_GLOBAL_SUM, &info));

  Vec b, x;
  PetscCall(MatCreateVecs(a, &x, &b));
  if (!strcmp(rhs_kind, "smooth")) {
    PetscScalar* bb;
    PetscCall(VecGetArray(b, &bb));
    for (PetscInt r = lo; r < hi; ++r) {
      const PetscInt i = r % m, j = dim == 2 ? r / m : (r / m) % m, l = r / (m * m);
      bb[r - lo] =
          hx * hx * sin(M_PI * (i + 1) * hx) * sin(M_PI * (j + 1) * hx) * (dim == 3 ? sin(M_PI * (l + 1) * hx) : 1.0);
    }
    PetscCall(VecRestoreArray(b, &bb));
  } else {
    PetscRandom rnd;
    PetscCall(PetscRandomCreate(PETSC_COMM_WORLD, &rnd));
    PetscCall(PetscRandomSetInterval(rnd, -1.0, 1.0));
    PetscCall(PetscRandomSetSeed(rnd, 20240601));
    PetscCall(PetscRandomSeed(rnd));
    PetscCall(VecSetRandom(b, rnd));
    PetscCall(PetscRandomDestroy(&rnd));
  }

  /* At least `repeat` solves, and more (up to max_repeat) until min_seconds of setup + solve have been spent. */
  const PetscInt max_repeat = repeat > 200 ? repeat : 200;
  double *setup = malloc(sizeof(double) * max_repeat), *solve = malloc(sizeof(double) * max_repeat),
         *total = malloc(sizeof(double) * max_repeat);
  double spent = 0.0;
  PetscInt best = 0, iterations = 0;
  PetscReal rtol = 0, atol = 0, residual = 0;
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  char ksp_name[64] = "", pc_name[64] = "";
  PetscInt done = 0;
  for (PetscInt k = 0; k < max_repeat && (k < repeat || spent < min_seconds); ++k) {
    KSP ksp;
    PC pc;
    PetscCall(KSPCreate(PETSC_COMM_WORLD, &ksp));
    PetscCall(KSPSetOperators(ksp, a, a));
    PetscCall(KSPSetType(ksp, KSPCG));
    PetscCall(KSPGetPC(ksp, &pc));
    PetscCall(PCSetType(pc, PCHYPRE));
    PetscCall(PCHYPRESetType(pc, "boomeramg"));
    /* isph's defaults (pressure_solver.rtol, .atol, .max_iterations); -ksp_rtol etc. override them. */
    PetscCall(KSPSetTolerances(ksp, 1e-8, 1e-50, PETSC_DEFAULT, 1000));
    PetscCall(KSPSetInitialGuessNonzero(ksp, PETSC_FALSE));
    PetscCall(KSPSetFromOptions(ksp));
    PetscCall(VecSet(x, 0.0));
    PetscCall(MPI_Barrier(PETSC_COMM_WORLD));
    t0 = MPI_Wtime();
    PetscCall(KSPSetUp(ksp));
    const double t1 = MPI_Wtime();
    PetscCall(KSPSolve(ksp, b, x));
    const double t2 = MPI_Wtime();
    setup[k] = t1 - t0;
    solve[k] = t2 - t1;
    total[k] = t2 - t0;
    spent += total[k];
    done = k + 1;
    if (total[k] < total[best]) best = k;
    PetscCall(KSPGetIterationNumber(ksp, &iterations));
    PetscCall(KSPGetConvergedReason(ksp, &reason));
    PetscCall(KSPGetResidualNorm(ksp, &residual));
    PetscCall(KSPGetTolerances(ksp, &rtol, &atol, NULL, NULL));
    KSPType kt;
    PCType pt;
    PetscCall(KSPGetType(ksp, &kt));
    PetscCall(PCGetType(pc, &pt));
    snprintf(ksp_name, sizeof ksp_name, "%s", kt);
    snprintf(pc_name, sizeof pc_name, "%s", pt);
    if (k == 0) PetscCall(KSPViewFromOptions(ksp, NULL, "-floor_ksp_view"));
    PetscCall(KSPDestroy(&ksp));
  }
  const double best_total = total[best];
  qsort(setup, done, sizeof(double), compare_double);
  qsort(solve, done, sizeof(double), compare_double);
  qsort(total, done, sizeof(double), compare_double);
  const double median_setup = setup[done / 2], median_solve = solve[done / 2], median_total = total[done / 2];

  PetscMPIInt size;
  PetscCall(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "{\"n_unknowns\": %" PetscInt_FMT ", \"dim\": %" PetscInt_FMT ", \"grid\": %" PetscInt_FMT
                        ", \"nnz\": %.0f, "
                        "\"ksp\": \"%s\", \"pc\": \"%s\", \"rhs\": \"%s\", \"rtol\": %g, \"atol\": %g, "
                        "\"iterations\": %" PetscInt_FMT ", \"converged_reason\": \"%s\", \"residual\": %.6g, "
                        "\"repeats\": %" PetscInt_FMT ", \"assemble_seconds\": %.6g, \"setup_seconds\": %.6g, "
                        "\"solve_seconds\": %.6g, \"seconds\": %.6g, \"fastest_seconds\": %.6g, "
                        "\"seconds_per_unknown\": %.6g, \"setup_seconds_per_unknown\": %.6g, "
                        "\"solve_seconds_per_unknown\": %.6g, \"n_processes\": %d}\n",
                        n, dim, m, info.nz_used, ksp_name, pc_name, rhs_kind, (double)rtol, (double)atol, iterations,
                        KSPConvergedReasons[reason], (double)residual, done, t_assemble, median_setup, median_solve,
                        median_total, best_total, median_total / n, median_setup / n, median_solve / n, (int)size));
  free(setup);
  free(solve);
  free(total);
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&b));
  PetscCall(MatDestroy(&a));
  PetscCall(PetscFinalize());
  return reason < 0 ? 1 : 0;
}
