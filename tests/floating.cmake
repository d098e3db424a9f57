# Floating bodies (bodies.h, docs/validation.md "Floating bodies"): torque-free rotation against
# Euler's equations, Archimedes' draft, and 1 against 3 ranks and a restart on 2, bitwise.
set(SPH_FLOATING ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_floating.py)

# Torque-free: a box with a given non-diagonal inertia spinning about no principal axis, no
# gravity and no fluid in reach (a drop far away: a case needs fluid), to t = 0.5 s at two steps.
set(SPIN_INERTIA 0.02,0.03,0.04,0.004,-0.003,0.002)
set(SPIN_OMEGA 3,-2,5)
set(SPIN_CASE -sph_dp 0.02 -sph_objects body,drop -body_shape box -body_kind wall -body_box 0,0,0,0.2,0.12,0.08
  -body_motion floating -body_density 700 -body_inertia ${SPIN_INERTIA} -body_initial_omega ${SPIN_OMEGA}
  -drop_shape box -drop_kind fluid -drop_box 1,1,1,1.06,1.06,1.06 -sph_domain -0.1,-0.1,-0.1,1.2,1.2,1.2
  -sph_gravity 0,0,0 -sph_c0 10 -ts_max_time 0.5 -sph_probe_interval 0.005 -sph_output_interval 0)
sph_validation_run(floating_spin_run 1 floating_spin ${SPIN_CASE} -sph_dt 0.0005 -sph_output_dir floating_spin)
sph_validation_run(floating_spin_half_run 1 floating_spin_half ${SPIN_CASE} -sph_dt 0.00025 -sph_output_dir floating_spin_half)
sph_validation_check(floating_spin_check "floating_spin;floating_spin_half" ${SPH_FLOATING} spin floating_spin/body_body.csv floating_spin_half/body_body.csv
  --inertia ${SPIN_INERTIA} --omega ${SPIN_OMEGA})

# A box moving and turning in a 2D tank across the borders of 3 ranks, restarted on 2: the
# straight 1-rank run's state and body_box.csv, bitwise.
set(FLOATING_RESTART -sph_dim 2 -sph_dp 0.01 -sph_objects tank,box,water -tank_shape box -tank_kind wall -tank_hollow true
  -tank_box 0,0,0.6,0.4 -box_shape box -box_kind wall -box_box 0.15,0.2,0.27,0.3 -box_motion floating -box_density 600
  -box_initial_velocity 0.5,-0.2 -box_initial_omega 2 -water_shape box -water_kind fluid -water_box 0,0,0.6,0.25
  -sph_output_interval 0.004 -sph_probe_interval 0.001 ${SPH_OPTS})
add_test(NAME floating_restart_np3_to_np2 COMMAND ${RESTART} equal --np 3 --np-restart 2 --np-straight 1 --dir floating_restart_np3_to_np2
  -- ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:sph> ${FLOATING_RESTART})
set_tests_properties(floating_restart_np3_to_np2 PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}" PROCESSORS 3)
