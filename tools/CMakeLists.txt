# tools
#
# bench_floor (tools/bench_floor.c): the cost floor that tools/bench compares the ISPH step with, PETSc KSPCG +
# hypre BoomerAMG on a 2D 5-point Laplacian, built against the same PETSc as isph. It is built with the rest
# (build/tools/bench_floor) and is not a test; see docs/benchmarks.md.
add_executable(bench_floor bench_floor.c)
target_link_libraries(bench_floor PRIVATE PkgConfig::PETSC MPI::MPI_C m)
