# tools
#
# bench_floor (tools/bench_floor.c): the cost floor that tools/bench compares the ISPH step with, PETSc KSPCG +
# hypre BoomerAMG on a 2D 5-point Laplacian, built against the same PETSc as isph. It is built with the rest
# (build/tools/bench_floor) and is not a test; see docs/benchmarks.md.
add_executable(bench_floor bench_floor.c)
target_link_libraries(bench_floor PRIVATE PkgConfig::PETSC MPI::MPI_C m)

# case_keys (tools/case_keys.cpp): prints the declared case-file keys as the tables of docs/case-files.md;
# tools/case_keys_doc writes them into the page, and the ctest case_keys_doc checks that the page is current.
add_executable(case_keys case_keys.cpp)
target_link_libraries(case_keys PRIVATE isph_lib)
