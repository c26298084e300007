# Bad input must give a clear message and a non-zero exit status, never a crash (exit status 2: docs/usage.md).
set(runner ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/bad_cases)

function(isph_cli_test name status pattern)
  add_test(NAME cli_${name} COMMAND ${runner} ${status} "${pattern}" $<TARGET_FILE:isph> ${ARGN})
  set_tests_properties(cli_${name} PROPERTIES LABELS cli TIMEOUT 120)
endfunction()

set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
isph_cli_test(unknown_key 2 "unknown_key.yaml:8: unknown key 'unknown_thing'" run ${bad}/unknown_key.yaml --out ${out})
isph_cli_test(wrong_type 2 "wrong_type.yaml:3: key 'particle_spacing': value 'fast' is not a number"
              run ${bad}/wrong_type.yaml --out ${out})
isph_cli_test(negative_spacing 2 "key 'particle_spacing': value -0.01 must be positive"
              run ${bad}/negative_spacing.yaml --out ${out})
isph_cli_test(fluid_outside_tank 2 "fluid_box reaches outside every tank" run ${bad}/fluid_outside_tank.yaml --out ${out})
isph_cli_test(fluid_in_wall 2 "fluid_box overlaps the wall_box" run ${bad}/fluid_in_wall.yaml --out ${out})
isph_cli_test(malformed_yaml 2 "malformed.yaml:5: malformed YAML" run ${bad}/malformed.yaml --out ${out})
isph_cli_test(empty_file 2 "the case file is empty" run ${bad}/empty.yaml --out ${out})
isph_cli_test(missing_file 2 "cannot open the case file" run ${bad}/does_not_exist.yaml --out ${out})
isph_cli_test(bad_override 2 "unknown key 'time.ends'" run ${PROJECT_SOURCE_DIR}/cases/hydrostatic.yaml --out ${out}
              --set time.ends=1)
isph_cli_test(unknown_option 2 "unknown option '--frobnicate'" run ${PROJECT_SOURCE_DIR}/cases/hydrostatic.yaml
              --frobnicate)
isph_cli_test(no_case 2 "needs a case file" run)
isph_cli_test(zero_spacing 2 "zero_spacing.yaml:3: key 'particle_spacing': value 0 must be positive"
              run ${bad}/zero_spacing.yaml --out ${out})
isph_cli_test(huge_number 2 "huge_number.yaml:4: key 'time.end': value '1e999' is out of the range of a double"
              run ${bad}/huge_number.yaml --out ${out})
isph_cli_test(too_many_particles 2 "too_many_particles.yaml:3: key 'particle_spacing': value 1e-06 gives about 4e\\+10 particles"
              run ${bad}/too_many_particles.yaml --out ${out})
isph_cli_test(probe_outside 2 "probe_outside.yaml:9: probe 'p1' at .* is outside the domain"
              run ${bad}/probe_outside.yaml --out ${out})
isph_cli_test(binary_garbage 2 "binary_garbage.yaml(:[0-9]+)?: (malformed YAML|the case file|byte [0-9]+ is not valid UTF-8)"
              run ${bad}/binary_garbage.yaml --out ${out})
isph_cli_test(bad_restart_frame 3 "not_a_frame.h5: cannot open as an HDF5 frame"
              run ${PROJECT_SOURCE_DIR}/cases/hydrostatic.yaml --out ${out} --restart ${bad}/not_a_frame.h5)
isph_cli_test(unwritable_output 3 "the output directory cannot be created or written"
              run ${PROJECT_SOURCE_DIR}/cases/hydrostatic.yaml --out /proc/isph_cannot_write_here)

# Under mpirun a bad case file is reported by rank 0 with the same message and exit status 2 as on one process
# (every rank reads and checks the case before anything is distributed or written).
add_test(NAME cli_mpi_bad_case
         COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                 ${runner} 2 "unknown_key.yaml:8: unknown key 'unknown_thing'"
                 ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:isph> run ${bad}/unknown_key.yaml
                 --out ${out}/mpi_bad_case)
set_tests_properties(cli_mpi_bad_case PROPERTIES LABELS "cli;mpi" TIMEOUT 120)
isph_cli_test(second_case_file 2 "unexpected argument 'second.yaml': isph run takes one case file"
              run ${PROJECT_SOURCE_DIR}/cases/hydrostatic.yaml second.yaml --out ${out})
isph_cli_test(compare_unknown_scheme 2 "--schemes: unknown scheme 'sph' \\(isph, wcsph, riemann, comma-separated\\)"
              compare ${PROJECT_SOURCE_DIR}/cases/hydrostatic.yaml --schemes isph,sph --out ${out})
isph_cli_test(compare_scheme_twice 2 "--schemes: scheme 'wcsph' given twice"
              compare ${PROJECT_SOURCE_DIR}/cases/hydrostatic.yaml --schemes wcsph,riemann,wcsph --out ${out})
isph_cli_test(schemes_on_run 2 "--schemes is an option of isph compare, not of isph run"
              run ${PROJECT_SOURCE_DIR}/cases/hydrostatic.yaml --schemes isph --out ${out})
# A preconditioner other than BoomerAMG runs (isph --help lists gamg): PETSc's GAMG on the dam break for 0.1 s,
# through the PPE's changes of size (walls getting wet: a new KSP each time, pressure_solver.cpp new_ksp()).
isph_cli_test(pc_gamg 0 "t = 0.1000 s \\(100.0%\\)" run ${PROJECT_SOURCE_DIR}/cases/dam_break.yaml --set time.end=0.1
              --out ${out}/pc_gamg -ppe_pc_type gamg)
# ... but not on arrays lent to PETSc, which GAMG's smoothers would apply after the next assembly overwrote them.
isph_cli_test(pc_gamg_arrays 2
              "PETSc option -ppe_assembly arrays: needs -ppe_pc_type hypre \\(with -ppe_pc_type gamg use rows or coo\\)"
              run ${PROJECT_SOURCE_DIR}/cases/dam_break.yaml --out ${out}/pc_gamg_arrays -ppe_pc_type gamg
              -ppe_assembly arrays)
