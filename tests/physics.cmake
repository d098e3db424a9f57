# Kernels, laminar viscosity and density diffusion (included by tests/CMakeLists.txt).
# test_kernel (every kernel) is registered in tests/CMakeLists.txt.

# The pair physics summed over lattices: viscous Laplacian, delta-SPH in a hydrostatic column
# and of a density bump, the lattice's stability under pressure (tests/test_physics_pair.cpp).
add_executable(test_physics_pair test_physics_pair.cpp)
target_link_libraries(test_physics_pair PRIVATE sphcore)
sph_mpi_test(physics_pair 1 $<TARGET_FILE:test_physics_pair>)
# The Riemann solver's dissipation, the particle shifting and the loads' pair terms against
# their formulas (tests/test_pair_schemes.cpp).
add_executable(test_pair_schemes test_pair_schemes.cpp)
target_link_libraries(test_pair_schemes PRIVATE sphcore)
sph_mpi_test(physics_pair_schemes 1 $<TARGET_FILE:test_pair_schemes>)

# The new physics in the solver: the RHS and 100 dam-break steps on 2 and 3 ranks equal the
# 1-rank run bitwise, with the quintic spline (support 3h, so the cell grid is built from
# it) and with Wendland C2, each with delta-SPH and the laminar viscosity.
set(PHYS_DAM ${SMALL_DAM})
list(REMOVE_ITEM PHYS_DAM -ts_max_steps 300)
sph_mpi_test(physics_parallel_quintic_np3 3 $<TARGET_FILE:test_parallel> ${PHYS_DAM} -ts_max_steps 100 -test_dir physics_parallel_quintic_np3
  -sph_kernel quintic -sph_hfac 1.0 -sph_delta_sph fourtakas -sph_nu 1e-6)
sph_mpi_test(physics_parallel_wendland_np2 2 $<TARGET_FILE:test_parallel> ${PHYS_DAM} -ts_max_steps 100 -test_dir physics_parallel_wendland_np2
  -sph_kernel wendland -sph_delta_sph molteni -sph_delta 0.1 -sph_nu 1e-6)

# Bad physics options stop the run with a message naming the option.
# sph_physics_error(NAME REGEX OPTIONS...)
function(sph_physics_error name regex)
  add_test(NAME physics_error_${name} COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/expect.py --error --regex ${regex}
    -- ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 1 $<TARGET_FILE:sph> ${SMALL_DAM} ${ARGN} ${SPH_OPTS})
  set_tests_properties(physics_error_${name} PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}")
endfunction()
sph_physics_error(negative_nu "-sph_nu -1[.]? must not be negative" -sph_nu -1)
sph_physics_error(negative_delta "-sph_delta -0.1 must not be negative" -sph_delta -0.1)
sph_physics_error(unknown_kernel "Unknown.*-sph_kernel|-sph_kernel.*gaussian" -sph_kernel gaussian)
sph_physics_error(unknown_delta_sph "Unknown.*-sph_delta_sph|-sph_delta_sph.*colagrossi" -sph_delta_sph colagrossi)

# Periodic boundaries: the RHS and 100 steps of the Couette flow (periodic along x and y, the
# plate moving at 0.01 m/s, 20 dp in 100 steps, across the seam and the ranks; random fluid
# speeds up to 5e-4 m/s) on 2 and 3 ranks split along x (the images cross ranks, the moving
# plate's particles change rank) equal the 1-rank run bitwise.
set(PERIODIC_RUN -options_file ${PROJECT_SOURCE_DIR}/cases/couette.opts -ts_max_steps 100 -sph_output_interval 0 -test_speed 5e-4 -top_velocity 0.01,0,0 -sph_c0 0.1)
sph_mpi_test(physics_parallel_periodic_np2 2 $<TARGET_FILE:test_parallel> ${PERIODIC_RUN} -test_dir physics_parallel_periodic_np2 -da_processors_x 2 -da_processors_y 1 -da_processors_z 1)
# On 3 ranks along x the flume is 24 dp long, so that each rank holds at least 2 cells.
set(COUETTE_LONG -bottom_box 0,0,-1.25e-4,1.2e-3,4e-4,2.5e-5 -top_box 0,0,9.75e-4,1.2e-3,4e-4,1.125e-3 -water_box 0,0,2.5e-5,1.2e-3,4e-4,9.75e-4)
sph_mpi_test(physics_parallel_periodic_np3 3 $<TARGET_FILE:test_parallel> ${PERIODIC_RUN} ${COUETTE_LONG} -test_dir physics_parallel_periodic_np3 -da_processors_x 3 -da_processors_y 1 -da_processors_z 1)

# Laminar viscosity against the analytic channel flows, periodic along the flow, on 1 and 3
# ranks: the steady profile within 2 % of u_max (Poiseuille) or of the plate's speed (Couette)
# at t = 1 s (the transient has decayed to 5e-5 of itself).
foreach(np 1 3)
  sph_mpi_test(physics_poiseuille_run_np${np} ${np} $<TARGET_FILE:sph> -options_file ${PROJECT_SOURCE_DIR}/cases/poiseuille.opts -sph_output_interval 0 -sph_monitor 0 -sph_output_dir poiseuille_np${np})
  set_tests_properties(physics_poiseuille_run_np${np} PROPERTIES FIXTURES_SETUP poiseuille_np${np})
  add_test(NAME physics_poiseuille_np${np} COMMAND ${SPH_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate.py profile poiseuille_np${np} --flow poiseuille --d 1e-3 --dp 5e-5 --nu 1e-6 --F 1e-4 --plot poiseuille_np${np}/profile.png)
  set_tests_properties(physics_poiseuille_np${np} PROPERTIES FIXTURES_REQUIRED poiseuille_np${np})
  sph_mpi_test(physics_couette_run_np${np} ${np} $<TARGET_FILE:sph> -options_file ${PROJECT_SOURCE_DIR}/cases/couette.opts -sph_output_interval 0 -sph_monitor 0 -sph_output_dir couette_np${np})
  set_tests_properties(physics_couette_run_np${np} PROPERTIES FIXTURES_SETUP couette_np${np})
  add_test(NAME physics_couette_np${np} COMMAND ${SPH_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate.py profile couette_np${np} --flow couette --d 1e-3 --dp 5e-5 --U 1e-4 --plot couette_np${np}/profile.png)
  set_tests_properties(physics_couette_np${np} PROPERTIES FIXTURES_REQUIRED couette_np${np})
endforeach()

# The 2D Couette flow of cases/couette_2d.opts by the laminar viscosity (as above); then driven by
# the artificial viscosity alone (alpha = 2, c0 = 0.1 m/s: nu = alpha h c0/8 = 1.75e-6 m^2/s in 2D at h = 1.4 dp,
# the transient gone by t = 1 s) against the wall friction factor [26]: -sph_wall_friction 1
# gives the no-slip line u = U z/d, 0 a plate without shear stress that leaves the water at rest
# (--flow slip: u = 0), each within 2 % of U.
set(COUETTE_2D -options_file ${PROJECT_SOURCE_DIR}/cases/couette_2d.opts -sph_output_interval 0 -sph_monitor 0)
set(COUETTE_2D_AV -sph_nu 0 -sph_alpha 2 -sph_c0 0.1)
foreach(run "laminar;couette;" "friction1;couette;${COUETTE_2D_AV};-sph_wall_friction;1" "friction0;slip;${COUETTE_2D_AV};-sph_wall_friction;0")
  list(POP_FRONT run name flow)
  sph_mpi_test(physics_couette_2d_${name}_run 1 $<TARGET_FILE:sph> ${COUETTE_2D} ${run} -sph_output_dir couette_2d_${name})
  set_tests_properties(physics_couette_2d_${name}_run PROPERTIES FIXTURES_SETUP couette_2d_${name})
  add_test(NAME physics_couette_2d_${name} COMMAND ${SPH_PYTHON} ${PROJECT_SOURCE_DIR}/tools/validate.py profile couette_2d_${name} --flow ${flow} --d 1e-3 --dp 5e-5 --U 1e-4 --plot couette_2d_${name}/profile.png)
  set_tests_properties(physics_couette_2d_${name} PROPERTIES FIXTURES_REQUIRED couette_2d_${name})
endforeach()
# The walls' normals across ranks, threads, a restart and with a turning wall: 1 against 3
# ranks and 2 threads against 1, a restart on 3 ranks against 2 straight, bitwise.
sph_mpi_test(physics_parallel_wall_friction_np3 3 $<TARGET_FILE:test_parallel> ${SMALL_DAM} -sph_wall_friction 0.5 -test_dir physics_parallel_wall_friction_np3)
sph_mpi_test(physics_parallel_wall_friction_threads2_np1 1 $<TARGET_FILE:test_parallel> ${SMALL_DAM} -sph_wall_friction 0.5 -test_threads 2 -test_dir physics_parallel_wall_friction_threads2_np1)
set_tests_properties(physics_parallel_wall_friction_threads2_np1 PROPERTIES PROCESSORS 2)
add_test(NAME physics_restart_wall_friction_np2_to_np3 COMMAND ${RESTART} equal --np 2 --np-restart 3 --dir physics_restart_wall_friction -- ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:sph> ${RESTART_CASE} -sph_wall_friction 0.5)
set_tests_properties(physics_restart_wall_friction_np2_to_np3 PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}")
sph_mpi_test(physics_parallel_wall_friction_stirrer_np3 3 $<TARGET_FILE:test_parallel> ${STIRRER} -sph_wall_friction 0 -test_dir physics_parallel_wall_friction_stirrer_np3)

# Bad periodic setups stop the run with a message naming the option.
sph_physics_error(periodic_letter "-sph_periodic xq: use the letters x, y and z" -sph_periodic xq)
set(COUETTE_NARROW -options_file ${PROJECT_SOURCE_DIR}/cases/couette.opts -bottom_box 0,0,-1.25e-4,2e-4,4e-4,2.5e-5 -top_box 0,0,9.75e-4,2e-4,4e-4,1.125e-3 -water_box 0,0,2.5e-5,2e-4,4e-4,9.75e-4)
sph_physics_error(periodic_short "-sph_periodic x: the period 0.0002 m must be at least twice the halo width" ${COUETTE_NARROW})
sph_physics_error(periodic_fraction "-sph_periodic x: the period 0.00042 m is not a whole number of particle spacings" -options_file ${PROJECT_SOURCE_DIR}/cases/couette.opts -sph_domain 0,0,-2e-4,4.2e-4,4e-4,1.2e-3)

# The Verlet scheme's history of the previous step across the periodic seam and the ranks.
sph_mpi_test(physics_parallel_periodic_verlet_np3 3 $<TARGET_FILE:test_parallel> ${PERIODIC_RUN} ${COUETTE_LONG} -ts_type sphverlet -test_dir physics_parallel_periodic_verlet_np3 -da_processors_x 3 -da_processors_y 1 -da_processors_z 1)
