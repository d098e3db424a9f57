# Validation of the seed's test cases against theory and experiment (docs/validation.md), at CI
# size: each run below takes well under a minute on 1-2 ranks. Each run is a fixture; its check is tools/validate.py (or tests/check_inside.py),
# which prints every number it compares, the reference (a formula or an experiment) and the
# tolerance of GitHub issue 4, and draws the comparison into the run's folder. A criterion in a
# check's --report-only list is a known miss at this size: it is printed as "MISS" but not
# asserted (docs/validation.md says why).
set(SPH_VALIDATE ${SPH_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate.py)
set(SPH_CASES ${PROJECT_SOURCE_DIR}/cases)
# One thread per rank: the machines that run the suite are shared.
set(SPH_VALIDATION_ENV "${SPH_TEST_ENV};OMP_NUM_THREADS=1")

# sph_validation_run(NAME RANKS FIXTURE ARGS...): a run of sph that sets up FIXTURE.
function(sph_validation_run name np fixture)
  add_test(NAME ${name} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_PREFLAGS} $<TARGET_FILE:sph> ${ARGN} -sph_monitor 0 ${SPH_OPTS})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${SPH_VALIDATION_ENV}" PROCESSORS ${np} FIXTURES_SETUP ${fixture})
endfunction()
# sph_validation_check(NAME FIXTURES COMMAND ARGS...): a check of the fixtures' output.
function(sph_validation_check name fixtures)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${fixtures}")
endfunction()

# Free fall: the case file's cube; its centre of mass under the seed's RK2 is exact.
sph_mpi_test(validation_freefall 1 $<TARGET_FILE:test_freefall> -options_file ${SPH_CASES}/free_fall.opts -sph_output_dir validation_freefall -test_dt 1e-4 -test_exact)
set_tests_properties(validation_freefall PROPERTIES ENVIRONMENT "${SPH_VALIDATION_ENV}")

# Crashed cube (RK2 at the CFL step), to t = 0.25 s (impact at 0.11 s): no particle through the
# floor (nor the walls), none lost, and the total energy never more than 1 % of the initial
# potential energy above its start.
sph_validation_run(validation_cube_run 2 validation_cube -options_file ${SPH_CASES}/crashed_cube.opts -ts_max_time 0.25 -sph_output_dir validation_cube)
sph_validation_check(validation_cube_inside validation_cube ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_inside.py validation_cube --box 0,0,0,0.12,0.12,inf --margin 0.0025)
sph_validation_check(validation_cube_energy validation_cube ${SPH_VALIDATE} energy validation_cube --max-growth 0.01 --plot validation_cube/energy.png)

# Still water at dp = H/10, the case as written (the default scheme): settled pressure at five
# depths against rho0 g (H - z) (RMS within 3 % of rho0 g H), rest (largest speed below
# 1e-3 sqrt(gH)), start-up oscillation period at mid depth against 4H/c0 (within 15 %). The
# restart of this case (mdbc walls) is validation_probes_restart.
sph_validation_run(validation_still_run 2 validation_still -options_file ${SPH_CASES}/still_water.opts -sph_dp 0.01 -sph_output_interval 0 -sph_output_dir validation_still)
sph_validation_check(validation_still_check validation_still ${SPH_VALIDATE} still-water validation_still --depth 0.1 --settle 0.8 --plot validation_still/still_water.png)
# The same tank with the seed's scheme: cubic spline at h = 1.2 dp, whose particle lattice is
# unstable under pressure (physics_pair), DBC walls, no density diffusion, the kernel's own
# gradient and masses rho0 dp^3. The columns of particles next to the walls start sliding past
# each other and the water never comes to rest; the side walls soften the column: rest and
# period are known misses, printed, not asserted. In the slab 0.04 m wide that these numbers
# were first measured in (docs/validation.md).
set(SPH_SEED_SCHEME -sph_kernel cubic -sph_hfac 1.2 -sph_boundary dbc -sph_kernel_gradient exact -sph_particle_mass rho0 ${SPH_STILL_SLAB})
sph_validation_run(validation_still_seed_run 2 validation_still_seed -options_file ${SPH_CASES}/still_water.opts -sph_dp 0.01 ${SPH_SEED_SCHEME} -sph_delta_sph none -sph_output_interval 0 -sph_output_dir validation_still_seed)
sph_validation_check(validation_still_seed_check validation_still_seed ${SPH_VALIDATE} still-water validation_still_seed --depth 0.1 --settle 0.8 --report-only speed,period --plot validation_still_seed/still_water.png)
# The seed's scheme with density diffusion (Fourtakas et al.; delta = 0.1), the default scheme
# before issue 16: the pressure noise, the standard deviation of p - rho0 g (H - z) over the
# fluid particles in the snapshot at t = 1 s, must be at least 3 times lower than without
# (issue 8).
sph_validation_run(validation_still_fourtakas_run 2 validation_still_fourtakas -options_file ${SPH_CASES}/still_water.opts -sph_dp 0.01 ${SPH_SEED_SCHEME} -sph_delta_sph fourtakas -sph_output_interval 0 -sph_output_dir validation_still_fourtakas)
sph_validation_check(validation_still_noise "validation_still_seed;validation_still_fourtakas" ${SPH_VALIDATE} pressure-noise validation_still_seed validation_still_fourtakas --depth 0.1 --dp 0.01 --min-ratio 3 --ref-label "no diffusion" --label fourtakas --plot validation_still_fourtakas/pressure_noise.png)
# The default scheme in the same slab, against that former default: issue 16 asks for a pressure
# noise 3 times lower again (the normalised kernel gradient [19] and the masses [20] do it).
sph_validation_run(validation_still_slab_run 2 validation_still_slab -options_file ${SPH_CASES}/still_water.opts -sph_dp 0.01 ${SPH_STILL_SLAB} -sph_output_interval 0 -sph_output_dir validation_still_slab)
sph_validation_check(validation_still_noise_default "validation_still_fourtakas;validation_still_slab" ${SPH_VALIDATE} pressure-noise validation_still_fourtakas validation_still_slab --depth 0.1 --dp 0.01 --min-ratio 3 --ref-label "former default" --label default --plot validation_still_slab/pressure_noise.png)
# The column without side walls (periodic along x and y): hydrostatic pressure, rest and the
# start-up period against 4H/c0 (within 15 %).
sph_validation_run(validation_still_periodic_run 2 validation_still_periodic -options_file ${SPH_CASES}/still_water_periodic.opts -sph_output_dir validation_still_periodic)
sph_validation_check(validation_still_periodic_check validation_still_periodic ${SPH_VALIDATE} still-water validation_still_periodic --depth 0.1 --settle 0.8 --plot validation_still_periodic/still_water.png)

# Gravity waves: the absorbing flume's CI check is its 2D section (dim2.cmake,
# validation_waves_2d); the 3D slab at dp = 0.03 is tools/run_validation.py --size absorbing_coarse waves.

# Central gravity: a cube of water collapses into a ball; its centre of mass stays within dp of
# the centre, no particle goes beyond the cube's corners, energy does not grow.
sph_validation_run(validation_central_run 2 validation_central -options_file ${SPH_CASES}/central_gravity.opts -sph_dp 0.008 -sph_central_rmin 0.0192 -ts_max_time 0.2 -sph_output_interval 0.025 -sph_output_dir validation_central)
sph_validation_check(validation_central_check validation_central ${SPH_VALIDATE} central validation_central --dp 0.008 --G 0.015696 --rmin 0.0192 --plot validation_central/central_gravity.png)

# Dam break at CI resolution with alpha = 0.05 and 0.2 (dambreak_run is the case's alpha = 0.1): the front
# at T = 2.5 must be slower with more viscosity.
foreach(alpha 0.05 0.2)
  sph_validation_run(validation_dambreak_alpha${alpha}_run 2 validation_dambreak_alpha -options_file ${SPH_CASES}/dam_break_ci.opts -sph_alpha ${alpha} -sph_output_interval 0 -sph_checkpoint_final false -sph_output_dir validation_dambreak_alpha${alpha})
endforeach()
sph_validation_check(validation_dambreak_alpha "dambreak;validation_dambreak_alpha" ${SPH_VALIDATE} alpha validation_dambreak_alpha0.05:0.05 dambreak_ci:0.1 validation_dambreak_alpha0.2:0.2 --a 0.05715 --T 2.5 --plot validation_dambreak_alpha0.2/front_alpha.png)
# Mixing tank at dp = 0.02 for 1 s: particles, count and mass conserved; the fluid's angular
# momentum about the stirrer's axis has the stirrer's sign, grows, stays below rigid rotation.
sph_validation_run(validation_mixing_run 2 validation_mixing -options_file ${SPH_CASES}/mixing_tank.opts -sph_dp 0.02 -ts_max_time 1 -sph_output_interval 0.25 -sph_probe_interval 0.01 -sph_energy -sph_energy_lz_axis 0.15,0.15 -sph_output_dir validation_mixing)
sph_validation_check(validation_mixing_check validation_mixing ${SPH_VALIDATE} mixing validation_mixing --omega 4 --ramp 0.5 --axis 0.15,0.15 --plot validation_mixing/mixing.png)

# Probe CSVs across a restart: the rows after the checkpoint are replaced, not duplicated.
add_test(NAME validation_probes_restart COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_probes.py --dir validation_probes --
  ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:sph> -options_file ${SPH_CASES}/still_water.opts -sph_dp 0.01 -sph_output_interval 0 -sph_monitor 0 ${SPH_OPTS})
set_tests_properties(validation_probes_restart PROPERTIES ENVIRONMENT "${SPH_VALIDATION_ENV}" PROCESSORS 2)
