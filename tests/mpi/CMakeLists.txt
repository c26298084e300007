# Tests of the domain decomposition, run under mpirun at 1, 2 and 4 ranks (more ranks than this machine's cores with
# --oversubscribe). OMPI_ALLOW_RUN_AS_ROOT lets CI run them as root in a container.
#
# isph_mpi_test(NAME COMMAND...): register NAME_<n> for n = 1, 2, 4, running COMMAND under `mpirun -np n`.
set(ISPH_MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1)
set(ISPH_MPIRUN ${CMAKE_COMMAND} -E env ${ISPH_MPI_ENV} ${MPIEXEC_EXECUTABLE} --oversubscribe -np)

add_executable(test_decomposition test_decomposition.cpp)
target_link_libraries(test_decomposition PRIVATE isph_test_main isph_lib Catch2::Catch2)
foreach(n 1 2 4)
  add_test(NAME mpi_decomposition_${n} COMMAND ${ISPH_MPIRUN} ${n} $<TARGET_FILE:test_decomposition>)
  set_tests_properties(mpi_decomposition_${n} PROPERTIES LABELS mpi TIMEOUT 300 PROCESSORS ${n})
endforeach()
