# Kernels, laminar viscosity and density diffusion (included by tests/CMakeLists.txt).
# test_kernel (every kernel) is registered in tests/CMakeLists.txt.

# The pair physics summed over lattices: viscous Laplacian, delta-SPH in a hydrostatic column
# and of a density bump (tests/test_physics_pair.cpp).
add_executable(test_physics_pair test_physics_pair.cpp)
target_link_libraries(test_physics_pair PRIVATE sphcore)
sph_mpi_test(physics_pair 1 $<TARGET_FILE:test_physics_pair>)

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
  add_test(NAME physics_error_${name} COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/expect.py --fail --regex ${regex}
    -- ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 1 $<TARGET_FILE:sph> ${SMALL_DAM} ${ARGN} ${SPH_OPTS})
  set_tests_properties(physics_error_${name} PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}")
endfunction()
sph_physics_error(negative_nu "-sph_nu -1[.]? must not be negative" -sph_nu -1)
sph_physics_error(negative_delta "-sph_delta -0.1 must not be negative" -sph_delta -0.1)
sph_physics_error(unknown_kernel "Unknown.*-sph_kernel|-sph_kernel.*gaussian" -sph_kernel gaussian)
sph_physics_error(unknown_delta_sph "Unknown.*-sph_delta_sph|-sph_delta_sph.*colagrossi" -sph_delta_sph colagrossi)
