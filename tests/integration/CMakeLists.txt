# Whole-run tests: run the isph executable on a case, then check the physics of its output with
# check_run.py (which states each tolerance and where it comes from). They need /usr/bin/python3 with numpy, scipy,
# h5py and PyYAML (tools/setup installs them).
find_program(ISPH_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ISPH_PYTHON)
  message(FATAL_ERROR "/usr/bin/python3 not found: install the Debian packages "
                      "'python3-numpy python3-scipy python3-h5py python3-yaml'")
endif()

# isph_run_test(NAME CHECK CASE [ARGS...] CHECK_ARGS ...): run the case into a fresh directory, then check it.
function(isph_run_test name check case)
  cmake_parse_arguments(T "" "" "ARGS;CHECK_ARGS;LABELS" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1
                   ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh $<TARGET_FILE:isph> ${ISPH_PYTHON}
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_run.py ${out} ${check} "${T_CHECK_ARGS}"
                   ${PROJECT_SOURCE_DIR}/${case} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT 900)
endfunction()

# Hydrostatic tank (0.5 m of water at rest, dx = 5 mm) after 1 s: pressure within 1% of rho g (H - y) and the
# particles at rest.
isph_run_test(hydrostatic_isph hydrostatic cases/hydrostatic.yaml
              ARGS --set time.end=1.0 --set time.output_interval=0.25
              CHECK_ARGS 0.5 LABELS validation)

# The 3D hydrostatic tank, coarse (4000 fluid particles): the 3D code path end to end, with the same 0.2% pressure
# tolerance as in 2D.
isph_run_test(hydrostatic_3d_isph hydrostatic cases/hydrostatic_3d.yaml
              ARGS --set time.end=0.3 "--set" "geometry.0.max=[0.2, 0.1, 0.25]" "--set" "geometry.1.max=[0.2, 0.1, 0.2]"
              CHECK_ARGS "0.2" LABELS validation)

# Coarse dam break (dx = 20 mm) to t = 0.6 s: particle count conserved, no particle leaves the tank, every PPE
# solve converged (a diverged solve ends the run with status 1), the front advances monotonically to the wall.
isph_run_test(dam_break_isph_short dam_break cases/dam_break.yaml
              ARGS --set particle_spacing=0.02 --set time.end=0.6 --set time.output_interval=0.02
              CHECK_ARGS "1.61 0.02" LABELS validation)

# An inviscid block falling freely beside a vertical wall (face at x = 0): every column falls at g within 1% and
# no particle goes behind the wall face (walls add no tangential force and push back).
isph_run_test(fall_beside_wall fall tests/integration/fall_beside_wall.yaml CHECK_ARGS "0.0" LABELS validation)

# One particle launched up a 1:8 beach with no fluid around it (tests/integration/slide_on_slope.yaml): it slows at
# g sin(theta) within 2% (the wall pushes along its normal only; before 2026-12-22 it coasted without slowing).
isph_run_test(slide_on_slope slide tests/integration/slide_on_slope.yaml CHECK_ARGS "0.125" LABELS validation)

# The same in 3D (tests/integration/fall_beside_wall_3d.yaml, 384 particles): every column falls at g within 1%, none
# behind the wall face.
isph_run_test(fall_beside_wall_3d fall tests/integration/fall_beside_wall_3d.yaml CHECK_ARGS "0.0" LABELS validation)

# The 3D dam break with an obstacle (cases/dam_break_3d.yaml, SPHERIC Test 2) at dx = 0.04 m (9750 fluid particles) to
# t = 0.55 s, past the surge's impact on the obstacle (p1 wet from 0.46 s, its peak at 0.475 s measured): the
# mechanics, not the benchmark's signals.
# Particle count and ids conserved, no fluid centre more than 0.1 dx through a tank or obstacle face, the water at
# the obstacle (x < 0.9 m), p1 dry before 0.2 s and then above 0.5 rho g H (check_run.py dam_break_3d says why).
isph_run_test(dam_break_3d_coarse dam_break_3d cases/dam_break_3d.yaml
              ARGS --set particle_spacing=0.04 --set time.end=0.55
              CHECK_ARGS "0.5" LABELS validation)

# Particles that leave the domain with domain.outside: delete (tests/integration/jet_delete.yaml): counted, never
# renumbered, walls untouched, and the PPE solver's options kept when its number of unknowns changes.
isph_run_test(deletion deletion tests/integration/jet_delete.yaml ARGS -ppe_ksp_view LABELS robustness)

# The same with the weakly compressible scheme.
isph_run_test(dam_break_wcsph_short dam_break cases/dam_break.yaml
              ARGS --set particle_spacing=0.02 --set time.end=0.6 --set time.output_interval=0.02 --set scheme=wcsph
              CHECK_ARGS "1.61 0.02" LABELS validation)

# And with Riemann-SPH.
isph_run_test(dam_break_riemann_short dam_break cases/dam_break.yaml
              ARGS --set particle_spacing=0.02 --set time.end=0.6 --set time.output_interval=0.02 --set scheme=riemann
              CHECK_ARGS "1.61 0.02" LABELS validation)

# Riemann-SPH in the still tank (dx = 20 mm, 2 s, 0.5 m deep and, for speed, 0.3 m wide): a weakly compressible
# scheme settles at the discrete equilibrium of its uncorrected pressure gradient, 2.7% above hydrostatic at the bottom
# (check_run.py hydrostatic_wc says why). With the low-dissipation limiter (the default) the lattice rearranges at a
# few per cent of sqrt(g H) (the check: below 0.1 sqrt(g H), no bulk motion); with the full Roe dissipation (limiter
# none) the water stays still to the ISPH tolerance, 1e-3 sqrt(g H).
set(isph_narrow_tank --set particle_spacing=0.02 --set time.end=2 --set time.output_interval=0.5
    "--set" "geometry.0.max=[0.3, 0.7]" "--set" "geometry.1.max=[0.3, 0.5]"
    "--set" "probes=[{name: bottom, position: [0.15, 0.0]}]")
isph_run_test(hydrostatic_riemann hydrostatic_wc cases/hydrostatic.yaml
              ARGS --set scheme=riemann ${isph_narrow_tank} CHECK_ARGS "0.5 0.1" LABELS validation)
isph_run_test(hydrostatic_riemann_dissipative hydrostatic_wc cases/hydrostatic.yaml
              ARGS --set scheme=riemann --set riemann.limiter=none ${isph_narrow_tank} CHECK_ARGS "0.5 1e-3"
              LABELS validation)

# `isph compare` on the coarse dam break (dx = 20 mm) to 0.6 s (the surge reaches the probes at about 0.45 s): the
# three schemes, metrics.json with every metric finite, the plots and the table, the temporal metric on signals of
# known noise, the Riemann front against ISPH's and WCSPH's, and the claims of docs/compare.md (check_compare.py).
add_test(NAME compare_dam_break_short
         COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1
                 ${CMAKE_CURRENT_SOURCE_DIR}/compare_and_check.sh $<TARGET_FILE:isph> ${ISPH_PYTHON}
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_compare.py ${CMAKE_CURRENT_BINARY_DIR}/compare_dam_break_short
                 ${PROJECT_SOURCE_DIR}/cases/dam_break.yaml --set particle_spacing=0.02 --set time.end=0.6
                 --set time.output_interval=0.02)
set_tests_properties(compare_dam_break_short PROPERTIES LABELS compare TIMEOUT 600)

# Nothing lost (docs/usage.md): restart equivalence, SIGTERM checkpoint, frames readable after SIGKILL.
foreach(check restart sigterm sigkill)
  add_test(NAME robustness_${check}
           COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1
                   ${CMAKE_CURRENT_SOURCE_DIR}/robustness.sh ${check} $<TARGET_FILE:isph> ${ISPH_PYTHON}
                   ${CMAKE_CURRENT_BINARY_DIR}/robustness_${check} ${PROJECT_SOURCE_DIR}/cases/dam_break.yaml)
  set_tests_properties(robustness_${check} PROPERTIES LABELS robustness TIMEOUT 600)
endforeach()

# ---------------------------------------------------------------------------------------------------------------
# Fast versions of the validation cases (docs/validation.md, which tools/validate writes from the full runs). The
# checks are in check_validation.py, which uses the measures of tools/validation/ and states every tolerance and
# where it comes from.

# isph_validation_test(NAME CHECK CASE [ARGS isph args...] [CHECK_ARGS "space separated"]): run the case into a
# fresh directory, then `check_validation.py CHECK OUT_DIR CHECK_ARGS...`.
function(isph_validation_test name check case)
  cmake_parse_arguments(T "" "CHECK_ARGS" "ARGS" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1
                   ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.sh $<TARGET_FILE:isph> ${ISPH_PYTHON}
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_validation.py ${out} ${check} "${T_CHECK_ARGS}"
                   ${PROJECT_SOURCE_DIR}/${case} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS validation TIMEOUT 300)
endfunction()

# Poiseuille and Couette at the case files' resolution dx = L/40 with the default kernel (Wendland C2), short: the
# transient profiles of Morris et al. (t = 0.0225, 0.045, 0.1125 s) within 0.5% of the series solution, the
# ISPH-core issue's target for the default kernel (the validation issue asked for 1%). Measured 2026-12-22: 0.33,
# 0.24, 0.20% (Poiseuille), 0.17, 0.11, 0.06% (Couette); the Laplacian without its lattice factor (c = 0.963,
# docs/theory.md) made the steady Poiseuille profile 4.05% off.
isph_validation_test(poiseuille_transient channel cases/poiseuille.yaml
                     ARGS --set time.end=0.1125 CHECK_ARGS "poiseuille 0.005 0.0225 0.045 0.1125")
isph_validation_test(couette_transient channel cases/couette.yaml
                     ARGS --set time.end=0.1125 CHECK_ARGS "couette 0.005 0.0225 0.045 0.1125")

# The steady state (t = 1 s) on a coarse lattice, dx = L/20, with the same 1% tolerance: the layout of the case
# files scaled to dx (tools/validation/channel.py, resolution_overrides(20): period 10 dx, plates 3 layers).
set(isph_channel_l20 --set particle_spacing=5e-05 "--set" "domain.max=[0.0005, 1.5e-3]"
    "--set" "geometry.0.min=[0.0, -0.00015]" "--set" "geometry.0.max=[0.0005, 0.0]"
    "--set" "geometry.1.min=[0.0, 0.001]" "--set" "geometry.1.max=[0.0005, 0.00115]"
    "--set" "geometry.2.max=[0.0005, 0.001]")
isph_validation_test(poiseuille_steady_coarse channel cases/poiseuille.yaml
                     ARGS ${isph_channel_l20} CHECK_ARGS "poiseuille 0.01 1.0")
isph_validation_test(couette_steady_coarse channel cases/couette.yaml
                     ARGS ${isph_channel_l20} CHECK_ARGS "couette 0.01 1.0")

# Standing wave at twice the case's spacing (dx = 0.02 m, 5000 particles) for three linear periods: the period at
# the wall gauge within 2% of second-order theory (the validation issue's tolerance) and the interior mean kernel sum
# within 0.5% of its start (the ISPH-core issue's target; measured +0.06%).
isph_validation_test(standing_wave_coarse standing_wave cases/standing_wave.yaml
                     ARGS --set particle_spacing=0.02 --set time.end=3.5)

# Hydrostatic tank for the full 10 s at the case's dx = 5 mm and depth 0.5 m, but 0.2 m wide instead of 1 m: pressure
# within 0.2% of rho g (eta - y) (the ISPH-core issue; the old first-order offset, 0.87%, fails it), max speed below
# 1e-3 sqrt(g H), mean drift below 0.1 dx (the validation issue's tolerances).
isph_validation_test(hydrostatic_10s_narrow hydrostatic cases/hydrostatic.yaml
                     ARGS --set time.end=10 --set time.output_interval=1
                          "--set" "geometry.0.max=[0.2, 0.7]" "--set" "geometry.1.max=[0.2, 0.5]"
                          "--set" "probes=[{name: bottom, position: [0.1, 0.0]}]"
                     CHECK_ARGS "0.5")

# The periodic progressive wave of the validation (cases/progressive_wave.yaml, dx = 1/60 m, 12 s, 20 s on one
# core) with the density-invariance source in the surface band (`pressure_solver.surface_band: compression`): its
# mean level over the last period stays within 0.1 dx of the still depth (the volume is constant and a periodic box
# has no set-down). With the default `none` the surface layer compacts and the level sinks 0.33 dx (measured; the
# known defect that `compression` removes, docs/theory.md). The run and two round-off members (the PPE tolerance
# 1.5% and 3% looser), whose mean decides: one run's last period scatters by 0.04 dx (check_validation.py).
foreach(k 1 2)
  math(EXPR permille "1000 + 15 * ${k}")
  isph_run_test(progressive_wave_level_r${k} schema cases/progressive_wave.yaml
                ARGS --set pressure_solver.surface_band=compression --set pressure_solver.rtol=${permille}e-11
                LABELS validation)
  set_tests_properties(progressive_wave_level_r${k} PROPERTIES FIXTURES_SETUP progressive_wave_members)
endforeach()
isph_validation_test(progressive_wave_level progressive_level cases/progressive_wave.yaml
                     ARGS --set pressure_solver.surface_band=compression
                     CHECK_ARGS "${CMAKE_CURRENT_BINARY_DIR}/progressive_wave_level_r1 ${CMAKE_CURRENT_BINARY_DIR}/progressive_wave_level_r2")
set_tests_properties(progressive_wave_level PROPERTIES FIXTURES_REQUIRED progressive_wave_members)

# The standing wave in 3D (tests/integration/standing_wave_3d.yaml: the same tank, depth and initial surface,
# uniform across a slice 6 dx wide between side walls) at dx = 0.02 m (50 particles per depth, as
# standing_wave_coarse) for three linear periods: the same check and 2% tolerance as standing_wave_coarse (the
# period at the wall gauge against second-order theory). Measured (build of 2026-12-17, three periods, frames every
# 0.1 s): 3D +0.99% at dx = 0.02 m on one process (+0.64% on two) and +2.11% at dx = 0.04 m, 2D -1.30% and +1.86%
# at the same two spacings, so at dx = 0.04 m (25 particles per depth, where this test used to run, disabled) the
# 2% tolerance measured the resolution in 2D as much as in 3D. 7.2 minutes on one process, the longest test (ctest
# -j2 runs all the others beside it in about the same time).
isph_validation_test(standing_wave_3d standing_wave tests/integration/standing_wave_3d.yaml)
set_tests_properties(standing_wave_3d PROPERTIES TIMEOUT 1800)

include(${CMAKE_CURRENT_SOURCE_DIR}/waves.cmake)

# Hostile input (docs/usage.md, "Limits"): every class of the hostile-input issue refused with exit status 2, a short
# message, in seconds and a few hundred megabytes (the inputs are generated by the script).
add_test(NAME hostile_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile_input.sh $<TARGET_FILE:isph> ${CMAKE_CURRENT_BINARY_DIR}/hostile_input)
set_tests_properties(hostile_input PROPERTIES LABELS robustness TIMEOUT 300)

# Nothing lost: a refused run (case error, command-line error, PETSc option error, memory estimate; isph run and
# isph compare) leaves an earlier run's output directory byte for byte as it was.
add_test(NAME refused_keeps_output
         COMMAND ${CMAKE_COMMAND} -E env OMP_NUM_THREADS=1
                 ${CMAKE_CURRENT_SOURCE_DIR}/refused_keeps_output.sh $<TARGET_FILE:isph>
                 ${CMAKE_CURRENT_BINARY_DIR}/refused_keeps_output)
set_tests_properties(refused_keeps_output PROPERTIES LABELS robustness TIMEOUT 300)

include(${CMAKE_CURRENT_SOURCE_DIR}/parallel.cmake)
