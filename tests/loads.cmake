# Loads on walls (include/sph/loads.h): the forces of -NAME_force against hydrostatics, on 1 and
# 3 ranks (included by tests/CMakeLists.txt).
# Water at rest in the tank of cases/hydrostatic_force.opts (H = 0.1 m, dp = H/10, a slab 7 dp
# across): the side walls' horizontal force (with their feet) within 1 % of the Tait column's
# W int p dz (rho0 g H^2 W / 2 and 0.33 % for the compression at c0 = 10 sqrt(gH)) and the floor's
# vertical force (with the feet) within 0.5 % of the water's weight g sum m, over
# 0.3 <= t <= 0.4 s; the force records of 1 and 3 ranks equal byte for byte.
foreach(np 1 3)
  sph_validation_run(loads_hydrostatic_run_np${np} ${np} loads_hydrostatic_np${np} -options_file ${SPH_CASES}/hydrostatic_force.opts -sph_output_dir loads_hydrostatic_np${np})
  sph_validation_check(loads_hydrostatic_np${np} loads_hydrostatic_np${np} ${SPH_VALIDATE} hydrostatic-force loads_hydrostatic_np${np} --depth 0.1 --length 0.1 --width 0.07)
endforeach()
foreach(obj floor left right left_foot right_foot)
  sph_validation_check(loads_hydrostatic_ranks_${obj} "loads_hydrostatic_np1;loads_hydrostatic_np3" ${CMAKE_COMMAND} -E compare_files loads_hydrostatic_np1/force_${obj}.csv loads_hydrostatic_np3/force_${obj}.csv)
endforeach()
