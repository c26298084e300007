# isph: incompressible SPH for free-surface water waves, on PETSc + hypre.
#
# Every dependency is a Debian 12 package; when one is missing, configuration stops with a message that names
# the package to install (tools/setup installs them all).
cmake_minimum_required(VERSION 3.18)
project(isph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ---------------------------------------------------------------------------------------------------------------
# Dependencies
# ---------------------------------------------------------------------------------------------------------------
find_package(PkgConfig)
if(NOT PKG_CONFIG_FOUND)
  message(FATAL_ERROR "pkg-config not found: install the Debian package 'pkg-config'")
endif()

macro(isph_require_pkgconfig var module package)
  pkg_check_modules(${var} QUIET IMPORTED_TARGET ${module})
  if(NOT ${var}_FOUND)
    message(FATAL_ERROR "${module} not found through pkg-config: install the Debian package '${package}'")
  endif()
endmacro()

macro(isph_require_config name package)
  find_package(${name} CONFIG QUIET ${ARGN})
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "${name} (CMake config) not found: install the Debian package '${package}'")
  endif()
endmacro()

find_package(MPI QUIET COMPONENTS C CXX)
if(NOT MPI_FOUND)
  message(FATAL_ERROR "MPI not found: install the Debian packages 'openmpi-bin' and 'libopenmpi-dev'")
endif()

isph_require_pkgconfig(PETSC PETSc petsc-dev)
if(PETSC_VERSION VERSION_LESS 3.18)
  message(FATAL_ERROR "PETSc ${PETSC_VERSION} found, 3.18 or newer needed: install the Debian package 'petsc-dev'")
endif()
# PETSc must have been configured with hypre: BoomerAMG is the default PPE preconditioner.
find_file(ISPH_PETSCCONF petscconf.h PATHS ${PETSC_INCLUDE_DIRS} NO_DEFAULT_PATH)
if(NOT ISPH_PETSCCONF)
  message(FATAL_ERROR "petscconf.h not found in ${PETSC_INCLUDE_DIRS}: reinstall the Debian package 'petsc-dev'")
endif()
file(STRINGS ${ISPH_PETSCCONF} ISPH_PETSC_HYPRE REGEX "define PETSC_HAVE_HYPRE 1")
if(NOT ISPH_PETSC_HYPRE)
  message(FATAL_ERROR "PETSc at ${ISPH_PETSCCONF} was built without hypre: install the Debian packages "
                      "'petsc-dev' and 'libhypre-dev'")
endif()

# hypre itself (PETSc's link line does not export it): -ppe_assembly hypre lends the assembled rows to a hypre
# ParCSR matrix (solvers/pressure_solver.cpp).
find_path(ISPH_HYPRE_INCLUDE_DIR _hypre_parcsr_mv.h PATH_SUFFIXES hypre)
find_library(ISPH_HYPRE_LIBRARY HYPRE)
if(NOT ISPH_HYPRE_INCLUDE_DIR OR NOT ISPH_HYPRE_LIBRARY)
  message(FATAL_ERROR "hypre's headers or library not found: install the Debian package 'libhypre-dev'")
endif()
add_library(isph_hypre INTERFACE)
target_include_directories(isph_hypre SYSTEM INTERFACE ${ISPH_HYPRE_INCLUDE_DIR})
target_link_libraries(isph_hypre INTERFACE ${ISPH_HYPRE_LIBRARY})

isph_require_pkgconfig(HDF5 hdf5-openmpi libhdf5-openmpi-dev)
isph_require_config(yaml-cpp libyaml-cpp-dev)
isph_require_config(Eigen3 libeigen3-dev)
isph_require_config(nlohmann_json nlohmann-json3-dev)
isph_require_config(CLI11 libcli11-dev)

# PETSc, HDF5 and Eigen headers are not ours: include them as system headers so -Wall -Wextra stays about our code.
foreach(tgt PkgConfig::PETSC PkgConfig::HDF5)
  get_target_property(dirs ${tgt} INTERFACE_INCLUDE_DIRECTORIES)
  set_target_properties(${tgt} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${dirs}")
endforeach()

find_package(OpenMP QUIET COMPONENTS CXX)

# ---------------------------------------------------------------------------------------------------------------
# The library: src/ (particles, kernels, neighbours, geometry, boundaries, free surface, I/O) and solvers/
# (time-integration schemes, the PETSc pressure solver and the run driver); the executable: app/.
# ---------------------------------------------------------------------------------------------------------------
add_compile_options(-Wall -Wextra)

# Fuzzing build (tools/fuzz): clang with libFuzzer instrumentation and sanitizers over the whole library.
option(ISPH_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(ISPH_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ISPH_BUILD_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ (Debian package 'clang')")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

configure_file(src/version.hpp.in ${CMAKE_BINARY_DIR}/generated/isph/version.hpp @ONLY)

# Layers, bottom to top: src/ (the library) <- solvers/ (schemes, pressure solver, the run driver) <- app/ (the
# command line). Nothing includes from a layer above it (the ctest `layering` checks).
file(GLOB ISPH_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*/*.cpp ${CMAKE_SOURCE_DIR}/solvers/*.cpp)
add_library(isph_lib STATIC ${ISPH_SRC})
target_include_directories(isph_lib PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}
                                           ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(isph_lib PUBLIC PkgConfig::PETSC isph_hypre PkgConfig::HDF5 MPI::MPI_CXX MPI::MPI_C
                                      yaml-cpp Eigen3::Eigen nlohmann_json::nlohmann_json)
if(OpenMP_CXX_FOUND)
  target_link_libraries(isph_lib PUBLIC OpenMP::OpenMP_CXX)
endif()

file(GLOB ISPH_APP_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
add_executable(isph ${ISPH_APP_SRC})
target_link_libraries(isph PRIVATE isph_lib CLI11::CLI11)
target_compile_definitions(isph PRIVATE ISPH_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")

# ---------------------------------------------------------------------------------------------------------------
# Tests (Catch2 v2) and tools
# ---------------------------------------------------------------------------------------------------------------
option(ISPH_BUILD_TESTS "Build the test suite" ON)
if(ISPH_BUILD_TESTS)
  isph_require_config(Catch2 catch2)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(tools)
if(ISPH_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
