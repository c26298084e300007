# Test suite (Catch2 v2, registered with CTest).
#
# One executable per test file. Every executable links the shared runner tests/test_main.cpp (compiled once, as the
# object library isph_test_main), which initialises PETSc (and so MPI) around the Catch2 session.
#
# Adding a test file:
#
#   isph_add_test(<name> SOURCES <files...> [LABELS <labels...>] [ARGS <catch args...>]
#                 [TIMEOUT <seconds>] [ENVIRONMENT <VAR=value...>] [NO_TEST_MAIN])
#
#     builds executable <name> from SOURCES (relative to this directory) and registers it as the CTest test <name>.
#     ARGS are passed to the executable (e.g. a Catch2 tag filter such as "~[convergence]"). LABELS default to
#     "unit". NO_TEST_MAIN leaves out the PETSc/Catch2 runner, for a file that defines its own main().
#
#   isph_register_test(<ctest name> TARGET <executable> [LABELS ...] [ARGS ...] [TIMEOUT ...] [ENVIRONMENT ...])
#
#     registers one more CTest run of an existing test executable, for example its test cases with another tag
#     under another label.
#
# Labels: "unit" (fast checks of one component), "convergence" (observed orders of accuracy). Select with
# `ctest -L unit` or `ctest -L convergence`.

add_library(isph_test_main OBJECT test_main.cpp)
target_link_libraries(isph_test_main PUBLIC isph_lib Catch2::Catch2)

# Default CTest timeout for one test executable (seconds); the whole suite is meant to finish well under a minute.
set(ISPH_TEST_TIMEOUT 60 CACHE STRING "Default timeout of one isph test executable, in seconds")

function(isph_register_test test_name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TARGET;TIMEOUT" "LABELS;ARGS;ENVIRONMENT")
  if(NOT arg_TARGET)
    message(FATAL_ERROR "isph_register_test(${test_name}): TARGET is required")
  endif()
  if(NOT arg_LABELS)
    set(arg_LABELS unit)
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT ${ISPH_TEST_TIMEOUT})
  endif()
  add_test(NAME ${test_name} COMMAND ${arg_TARGET} ${arg_ARGS} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${test_name} PROPERTIES LABELS "${arg_LABELS}" TIMEOUT ${arg_TIMEOUT})
  if(arg_ENVIRONMENT)
    set_tests_properties(${test_name} PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
  endif()
endfunction()

function(isph_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_TEST_MAIN" "TIMEOUT" "SOURCES;LABELS;ARGS;ENVIRONMENT")
  if(NOT arg_SOURCES)
    message(FATAL_ERROR "isph_add_test(${name}): SOURCES is required")
  endif()
  add_executable(${name} ${arg_SOURCES})
  if(arg_NO_TEST_MAIN)
    target_link_libraries(${name} PRIVATE isph_lib Catch2::Catch2)
  else()
    target_link_libraries(${name} PRIVATE isph_test_main isph_lib Catch2::Catch2)
  endif()
  set(forward)
  foreach(key LABELS ARGS ENVIRONMENT)
    if(arg_${key})
      list(APPEND forward ${key} ${arg_${key}})
    endif()
  endforeach()
  if(arg_TIMEOUT)
    list(APPEND forward TIMEOUT ${arg_TIMEOUT})
  endif()
  isph_register_test(${name} TARGET ${name} ${forward})
endfunction()

isph_add_test(test_kernels SOURCES test_kernels.cpp LABELS unit)
isph_add_test(test_neighbours SOURCES test_neighbours.cpp LABELS unit)
# The operator tests hold both exactness checks (unit) and observed orders of accuracy (convergence): one
# executable, two CTest runs split by Catch2 tag.
isph_add_test(test_operators SOURCES test_operators.cpp LABELS unit ARGS "~[convergence]")
isph_register_test(test_operators_convergence TARGET test_operators LABELS convergence ARGS "[convergence]")
isph_add_test(test_ppe_matrix SOURCES test_ppe_matrix.cpp LABELS unit)
isph_add_test(test_free_surface SOURCES test_free_surface.cpp LABELS unit)
isph_add_test(test_shifting SOURCES test_shifting.cpp LABELS unit)
isph_add_test(test_wave_gauges SOURCES test_wave_gauges.cpp LABELS unit)
isph_add_test(test_case_reader SOURCES test_case_reader.cpp LABELS unit)
isph_add_test(test_case_keys SOURCES test_case_keys.cpp LABELS unit)
isph_add_test(test_time_step SOURCES test_time_step.cpp LABELS unit)
isph_add_test(test_run_state SOURCES test_run_state.cpp LABELS unit)
target_compile_definitions(test_case_keys PRIVATE ISPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
isph_add_test(test_motion SOURCES test_motion.cpp LABELS unit)
isph_add_test(test_isph_stages SOURCES test_isph_stages.cpp LABELS unit)
isph_add_test(test_equation_of_state SOURCES test_equation_of_state.cpp LABELS unit)
# Riemann-SPH: the pair solver against the exact Riemann solution (unit) and the conservation properties of the
# scheme on an isolated patch; the energy balance is an observed order under dt refinement ([convergence]).
# One OpenMP thread: the patch has 400 particles, and on a shared machine threads only wait for each other.
isph_add_test(test_riemann SOURCES test_riemann.cpp LABELS unit ARGS "~[convergence]" ENVIRONMENT OMP_NUM_THREADS=1)
isph_register_test(test_riemann_convergence TARGET test_riemann LABELS convergence ARGS "[convergence]"
                   ENVIRONMENT OMP_NUM_THREADS=1)

# The C++ style of .clang-format (tools/format applies it): CI fails on a file that drifts from it.
find_program(ISPH_CLANG_FORMAT clang-format)
if(ISPH_CLANG_FORMAT)
  add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/tools/format --check)
  set_tests_properties(format_check PROPERTIES LABELS style TIMEOUT 120)
endif()

# The include graph follows the layers src/ <- solvers/ <- app/, and no two directories include each other
# (tools/check_layers).
find_program(ISPH_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME layering COMMAND ${ISPH_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/check_layers)
set_tests_properties(layering PROPERTIES LABELS style TIMEOUT 60)

# docs/case-files.md lists the declared case-file keys exactly as src/case/case_keys.cpp declares them.
add_test(NAME case_keys_doc COMMAND ${ISPH_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/case_keys_doc --check
                                    --case-keys $<TARGET_FILE:case_keys>)
set_tests_properties(case_keys_doc PROPERTIES LABELS style TIMEOUT 60)

# Test directories with their own CMakeLists.txt (e.g. cli/, integration/) are added here with add_subdirectory();
# they may define their own registration helpers and labels.
add_subdirectory(cli)
add_subdirectory(integration)
add_subdirectory(mpi)
