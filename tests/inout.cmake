# Inflow and outflow (docs/model.md, "Inflow and outflow"): the uniform stream of
# cases/channel_inout.opts, started from rest, L = 0.24 m at U = 0.5 m/s (L/U = 0.48 s).
set(INOUT_CASE -options_file ${PROJECT_SOURCE_DIR}/cases/channel_inout.opts -sph_output_interval 0)
set(INOUT_CHECK ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_inout.py --length 0.24 --velocity 0.5 --tol 0.02 --skip 2 --ids)
# 3 flow-through times on 1 and on 3 ranks (the first two are the start-up, left out: with
# Wendland C2 at h = 1.4 dp the outflow of the second is still 1 to 3 layers of particles off,
# 4 to 12 %): the mean fluid volume of the last within 2 % of the initial, as many particles
# removed as injected, every particle accounted for, new ids unique and never reused.
# The counts also in the progress lines (one a second here) and the summary.
add_test(NAME inout_channel_np1 COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/expect.py
  --regex "ETA [0-9.]+ s  injected [0-9]+  removed by outlets [0-9]+" --regex "inflow and outflow: [0-9]+ particles injected, [0-9]+ removed; fluid particles 1176 -> [0-9]+"
  -- ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 1 $<TARGET_FILE:sph> ${INOUT_CASE} -ts_max_time 1.44 -sph_output_dir inout_np1 -sph_monitor 1 ${SPH_OPTS})
set_tests_properties(inout_channel_np1 PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}")
sph_mpi_test(inout_channel_np3 3 $<TARGET_FILE:sph> ${INOUT_CASE} -ts_max_time 1.44 -sph_output_dir inout_np3)
set_tests_properties(inout_channel_np3 PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}")
set_tests_properties(inout_channel_np1 PROPERTIES FIXTURES_SETUP inout_np1)
set_tests_properties(inout_channel_np3 PROPERTIES FIXTURES_SETUP inout_np3)
add_test(NAME inout_balance_np1 COMMAND ${INOUT_CHECK} inout_np1 --t-end 1.44)
add_test(NAME inout_balance_np3 COMMAND ${INOUT_CHECK} inout_np3 --t-end 1.44)
set_tests_properties(inout_balance_np1 PROPERTIES FIXTURES_REQUIRED inout_np1)
set_tests_properties(inout_balance_np3 PROPERTIES FIXTURES_REQUIRED inout_np3)

# A restart on another rank count continues the injections: the same particles, ids, state and
# inout.csv as the run done in one go (300 steps: injections in both halves).
add_test(NAME inout_restart_np3_to_np2 COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.py equal --np 3 --np-restart 2 --steps 300 --dir inout_restart
  -- ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:sph> ${INOUT_CASE} -sph_output_interval 0.02 ${SPH_OPTS})
set_tests_properties(inout_restart_np3_to_np2 PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}" PROCESSORS 3)
# The same under the Verlet scheme: a new buffer particle starts its history from its own state.
add_test(NAME inout_restart_verlet_np3_to_np2 COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.py equal --np 3 --np-restart 2 --steps 300 --dir inout_restart_verlet
  -- ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:sph> ${INOUT_CASE} -sph_output_interval 0.02 -ts_type sphverlet ${SPH_OPTS})
set_tests_properties(inout_restart_verlet_np3_to_np2 PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}" PROCESSORS 3)

# Bad set-ups stop with an error that names the inlet or outlet, the option and the value.
function(sph_inout_error name regex)
  add_test(NAME inout_error_${name} COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/expect.py --error --regex ${regex}
    -- ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 1 $<TARGET_FILE:sph> ${INOUT_CASE} ${ARGN} ${SPH_OPTS})
  set_tests_properties(inout_error_${name} PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}")
endfunction()
sph_inout_error(backwards "inlet in: -in_velocity points along -x, but only 0[.]? m of the domain lie downstream of its inflow plane x = -0.03.*backwards" -in_velocity -0.5,0,0)
sph_inout_error(oblique "inlet in: -in_velocity .0.5, 0.1, 0[.]?. must be along x, y or z" -in_velocity 0.5,0.1,0)
sph_inout_error(outside "inlet in: its box .-0.05, 0[.]?. along x is not inside -sph_domain .-0.03, 0.3." -in_box -0.05,0,0,0,0.07,0.07)
sph_inout_error(thin_buffer "inlet in: its buffer is 2 lattice layers .0.02 m. deep along x, less than the kernel support 0.028 m" -in_box -0.02,0,0,0,0.07,0.07)
sph_inout_error(periodic_flow "inlet in: its flow is along x, a periodic direction" -sph_periodic xyz)
sph_inout_error(periodic_span "inlet in: -in_box spans .0[.]?, 0.03. along y, a periodic direction: it must span the whole period .0[.]?, 0.07." -in_box -0.03,0,0,0,0.03,0.07)
sph_inout_error(fluid_in_buffer "inlet in: 49 particles of the case's objects lie in its box" -water_box -0.01,0,0,0.24,0.07,0.07 -sph_domain -0.04,0,0,0.3,0.07,0.07 -in_box -0.04,0,0,0,0.07,0.07)
sph_inout_error(missing_box "object in2: -in2_box is required" -sph_inlets in,in2)
sph_inout_error(name_taken "-sph_outlets: the name water is already taken" -sph_outlets water)
sph_inout_error(outlet_outside "outlet out: its box .* lies entirely outside -sph_domain" -out_box 0.4,0,0,0.5,0.07,0.07)
sph_inout_error(outlet_thin "outlet out: -out_box is 0.02 m thick along x, less than the kernel support plus dp, 0.038 m" -out_box 0.24,0,0,0.26,0.07,0.07)
sph_inout_error(outlet_overlaps "outlet out overlaps inlet in" -out_box -0.06,0,0,0.0,0.07,0.07 -sph_domain -0.06,0,0,0.3,0.07,0.07)
