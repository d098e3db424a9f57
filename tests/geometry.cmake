# Geometry objects and prescribed motion (included by tests/CMakeLists.txt).
add_executable(test_geometry test_geometry.cpp)
target_link_libraries(test_geometry PRIVATE sphcore)

# Shapes against their volumes, overlaps, bed files, the default dam break: on 1 and 3 ranks.
foreach(np 1 3)
  foreach(case shapes shapes2d overlap bedfile default)
    sph_mpi_test(geometry_${case}_np${np} ${np} $<TARGET_FILE:test_geometry> -test_case ${case})
  endforeach()
endforeach()
sph_mpi_test(motion_laws 1 $<TARGET_FILE:test_geometry> -test_case motion)

# Bad geometry input: sph stops before any work, naming the object and the value.
# sph_geometry_error(NAME REGEX OPTIONS...)
function(sph_geometry_error name regex)
  add_test(NAME geometry_error_${name} COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/expect.py --error --regex ${regex}
    -- ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 1 $<TARGET_FILE:sph> ${ARGN} ${SPH_OPTS})
  set_tests_properties(geometry_error_${name} PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}")
endfunction()
set(GEO_D ${CMAKE_CURRENT_BINARY_DIR})
file(WRITE ${GEO_D}/bed_short_row.txt "# nx ny x0 y0 dx dy\n3 2 0 0 0.1 0.1\n0 0 0\n0 0\n")
file(WRITE ${GEO_D}/bed_not_a_number.txt "3 2 0 0 0.1 0.1\n0 0 0\n0 x1 0\n")
file(WRITE ${GEO_D}/bed_nx1.txt "1 2 0 0 0.1 0.1\n0\n0\n")
file(WRITE ${GEO_D}/bed_2d_two_rows.txt "3 2 0 0 0.1 0.1\n0 0 0\n0 0 0\n")
set(WATER -sph_dp 0.01 -water_shape box -water_kind fluid -water_box 0,0,0.1,0.1,0.1,0.2)
set(BED ${WATER} -sph_objects water,bed -bed_shape bathymetry -bed_profile file)
sph_geometry_error(unknown_shape "object ball: unknown -ball_shape cone" ${WATER} -sph_objects water,ball -ball_shape cone)
sph_geometry_error(unknown_kind "object ball: unknown -ball_kind sand" ${WATER} -sph_objects water,ball -ball_shape sphere -ball_kind sand)
sph_geometry_error(negative_radius "object ball: -ball_radius -0.1 must be positive" ${WATER} -sph_objects water,ball -ball_shape sphere -ball_kind wall -ball_center 0,0,0 -ball_radius -0.1)
sph_geometry_error(missing_box "object lid: -lid_box is required" ${WATER} -sph_objects water,lid -lid_shape box -lid_kind wall)
sph_geometry_error(zero_axis "object pipe: -pipe_axis is a direction and must not be zero" ${WATER} -sph_objects water,pipe -pipe_shape cylinder -pipe_kind wall -pipe_center 0,0,0 -pipe_axis 0,0,0 -pipe_radius 0.1 -pipe_length 0.1)
sph_geometry_error(bed_unreadable "object bed: cannot read bathymetry file no_such_bed.txt" ${BED} -bed_file no_such_bed.txt)
sph_geometry_error(bed_count "object bed: bathymetry file .*bed_short_row.txt line 4: row 1 has 2 heights, expected nx = 3" ${BED} -bed_file ${GEO_D}/bed_short_row.txt)
sph_geometry_error(bed_not_a_number "object bed: bathymetry file .*bed_not_a_number.txt line 3: 'x1' is not a number" ${BED} -bed_file ${GEO_D}/bed_not_a_number.txt)
sph_geometry_error(bed_nx "object bed: bathymetry file .*bed_nx1.txt line 1: nx 1 must be an integer of at least 2" ${BED} -bed_file ${GEO_D}/bed_nx1.txt)
sph_geometry_error(fluid_carved "object water makes no particles: walls take 1000 of its 1000 lattice sites" ${WATER} -sph_objects water,rock -rock_shape box -rock_kind wall -rock_box 0,0,0,0.2,0.2,0.3)
sph_geometry_error(no_fluid "the case has no fluid" -sph_objects rock -rock_shape box -rock_kind wall -rock_box 0,0,0,0.2,0.2,0.3)
sph_geometry_error(bad_motion "object paddle: -paddle_period 0.? must be positive" ${WATER} -sph_objects water,paddle -paddle_shape box -paddle_kind wall -paddle_box 0.2,0,0,0.22,0.1,0.2 -paddle_motion sine -paddle_direction 1,0,0 -paddle_amplitude 0.01 -paddle_period 0)
# An object outside -sph_domain: GeometryCheckDomain, called as SimReadOptions orders it.
set(FAR ${WATER} -sph_objects water,far -far_shape sphere -far_kind wall -far_center 1,1,1 -far_radius 0.1)
add_test(NAME geometry_error_outside_domain COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/expect.py --error --regex "object far lies entirely outside -sph_domain"
  -- ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 1 $<TARGET_FILE:test_geometry> -test_case domain ${FAR} -sph_domain -0.1,-0.1,-0.1,0.3,0.3,0.3 ${SPH_OPTS})
add_test(NAME geometry_inside_domain COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/expect.py --regex "every object lies inside -sph_domain"
  -- ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 1 $<TARGET_FILE:test_geometry> -test_case domain ${FAR} -sph_domain -0.1,-0.1,-0.1,1.2,1.2,1.2 ${SPH_OPTS})
set_tests_properties(geometry_error_outside_domain geometry_inside_domain PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}")
# In 2D a bed file is one row along x.
sph_geometry_error(bed_2d_two_rows "ny must be 1 with -sph_dim 2" -sph_dim 2 -sph_dp 0.01 -sph_objects water,bed -water_shape box -water_kind fluid -water_box 0,0.1,0.1,0.2 -bed_shape bathymetry -bed_profile file -bed_file ${GEO_D}/bed_2d_two_rows.txt)

# Geometry from CAD files (tests/test_mesh.cpp): the STL files, written by tools/make_stl.py, in
# units of 1e-4 m (integers, exact in STL's single precision).
add_executable(test_mesh test_mesh.cpp)
target_link_libraries(test_mesh PRIVATE sphcore)
set(MAKE_STL ${SPH_PYTHON} ${PROJECT_SOURCE_DIR}/tools/make_stl.py)
execute_process(COMMAND ${MAKE_STL} box 30,20,10,2047,1033,1521 ${GEO_D}/mesh_box.stl COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${MAKE_STL} box 30,20,10,2047,1033,1521 ${GEO_D}/mesh_box_binary.stl --binary COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${MAKE_STL} box 0,0,0,2000,1000,1600 ${GEO_D}/mesh_ties.stl COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${MAKE_STL} box 0,0,0,2,1,1.5 ${GEO_D}/mesh_unit.stl COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${MAKE_STL} sphere 0.1,0.1,0.1,0.087 ${GEO_D}/mesh_sphere.stl --level 3 --binary COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${MAKE_STL} sheet 0,0,3000,1000,503 ${GEO_D}/mesh_sheet.stl COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${MAKE_STL} box 30,-5000,10,2047,5000,1521 ${GEO_D}/mesh_box2d.stl COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${MAKE_STL} box 0,-5000,0,2000,5000,1600 ${GEO_D}/mesh_ties2d.stl COMMAND_ERROR_IS_FATAL ANY)
foreach(case box sphere sheet section)
  sph_mpi_test(geometry_mesh_${case} 1 $<TARGET_FILE:test_mesh> -test_case ${case} -test_mesh_dir ${GEO_D})
endforeach()
# Real models no one here wrote: Debian's assimp-testmodels (tools/install-deps installs it).
set(ASSIMP_MODELS /usr/share/assimp/models CACHE PATH "assimp-testmodels' folder, for the mesh tests")
foreach(np 1 3)
  sph_mpi_test(geometry_mesh_model_np${np} ${np} $<TARGET_FILE:test_mesh> -test_case model -test_models ${ASSIMP_MODELS})
endforeach()
# The obstacle case with its column read from cases/obstacle_mm.stl equals the box run bitwise
# (particles, ids, positions, velocities, densities and the column's force), at dp = 0.02 m, the
# water moved against the column so that its wall particles and their ghost nodes take part.
set(OBSTACLE_CASE ${PROJECT_SOURCE_DIR}/cases/dam_break_obstacle.opts)
add_test(NAME geometry_mesh_obstacle_bitwise COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.py same --np 2 --steps 50 --dir mesh_obstacle
  "--replace=${OBSTACLE_CASE}=${PROJECT_SOURCE_DIR}/cases/dam_break_mesh.opts -obstacle_file ${PROJECT_SOURCE_DIR}/cases/obstacle_mm.stl"
  -- ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:sph> -options_file ${OBSTACLE_CASE} -sph_dp 0.02 -water_box 0.5,0.2,0,0.88,0.4,0.3
  -sph_output_interval 0.004 -sph_probe_interval 0.001 -obstacle_force true -sph_monitor 0 ${SPH_OPTS})
set_tests_properties(geometry_mesh_obstacle_bitwise PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}" PROCESSORS 2)
# A floating body read from a file (a box in mm, like the obstacle's) moves as the floating box
# object does, bitwise, over 40 steps of the small dam break on 2 ranks.
execute_process(COMMAND ${MAKE_STL} box 250,0,80,290,20,120 ${GEO_D}/mesh_float_mm.stl COMMAND_ERROR_IS_FATAL ANY)
file(WRITE ${GEO_D}/mesh_float_box.opts "-box_shape box\n-box_box 0.25,0,0.08,0.29,0.02,0.12\n")
file(WRITE ${GEO_D}/mesh_float_mesh.opts "-box_shape mesh\n-box_file ${GEO_D}/mesh_float_mm.stl\n-box_scale 0.001\n")
add_test(NAME geometry_mesh_floating_bitwise COMMAND ${SPH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.py same --np 2 --steps 40 --dir mesh_floating
  --replace=${GEO_D}/mesh_float_box.opts=${GEO_D}/mesh_float_mesh.opts
  -- ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:sph> -sph_dp 0.00714375 -sph_objects tank,column,box -tank_shape box -tank_kind wall -tank_hollow true
  -tank_box 0,0,0,0.3429,0.02286,0.142875 -column_shape box -column_kind fluid -column_box 0,0,0,0.2,0.02286,0.06
  -options_file ${GEO_D}/mesh_float_box.opts -box_kind wall -box_motion floating -box_density 500 -sph_output_interval 0.002 -sph_monitor 0 ${SPH_OPTS})
set_tests_properties(geometry_mesh_floating_bitwise PROPERTIES ENVIRONMENT "${SPH_TEST_ENV}" PROCESSORS 2)
