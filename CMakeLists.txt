cmake_minimum_required(VERSION 3.18)
project(sph LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -march=native -DNDEBUG")
# Before find_package(CGAL): CGAL's config declares BUILD_TESTING off by default.
include(CTest)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc>=3.18)
# Debian's PETSc.pc lacks HDF5's include path (PETSc's headers include hdf5.h).
pkg_check_modules(HDF5MPI IMPORTED_TARGET hdf5-openmpi)
find_package(OpenMP COMPONENTS CXX)
# Geometry from CAD files (src/mesh.cpp): assimp reads the mesh, CGAL (header-only) answers the
# inside and nearest-point queries.
find_package(assimp REQUIRED)
find_package(CGAL REQUIRED)

add_library(sphcore STATIC
  src/errors.cpp src/log.cpp src/space.cpp src/kernel.cpp src/physics.cpp src/state.cpp src/object_options.cpp src/rigid.cpp src/motion.cpp src/floating.cpp
  src/shapes.cpp src/geometry.cpp src/domain.cpp src/neighbours.cpp src/halo.cpp src/boundary.cpp src/bodyforce.cpp
  src/csv.cpp src/gather.cpp src/probes.cpp src/loads.cpp src/bodies.cpp src/inout.cpp src/inout_events.cpp src/output.cpp src/checkpoint.cpp src/monitor.cpp src/verlet.cpp src/rk2.cpp
  src/rhs.cpp src/sim.cpp src/run.cpp)
target_include_directories(sphcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sphcore PUBLIC PkgConfig::PETSC MPI::MPI_CXX)
# CGAL's usage requirements (-frounding-math, which its interval filters need) stay on mesh.cpp:
# an object library of its own, whose objects sphcore holds.
add_library(sphmesh OBJECT src/mesh.cpp)
target_include_directories(sphmesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sphmesh PRIVATE PkgConfig::PETSC MPI::MPI_CXX assimp::assimp CGAL::CGAL)
target_compile_options(sphmesh PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_sources(sphcore PRIVATE $<TARGET_OBJECTS:sphmesh>)
target_link_libraries(sphcore PUBLIC assimp::assimp $<TARGET_PROPERTY:CGAL::CGAL,INTERFACE_LINK_LIBRARIES>)
if(HDF5MPI_FOUND)
  target_link_libraries(sphcore PUBLIC PkgConfig::HDF5MPI)
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(sphcore PUBLIC OpenMP::OpenMP_CXX)
endif()
target_compile_options(sphcore PUBLIC -Wall -Wextra -Wno-unused-parameter)
# The pair loop is an OpenMP simd loop: sqrt() without errno has no branch, so it vectorises;
# without trapping math its selects (kernel pieces, the Fourtakas term's quotient) may be
# computed in every lane, which AVX2 needs (AVX-512 masks them instead). Nothing in sph relies
# on floating-point traps.
target_compile_options(sphcore PUBLIC -fno-math-errno -fno-trapping-math)
if(NOT OpenMP_CXX_FOUND)
  target_compile_options(sphcore PUBLIC -fopenmp-simd)
endif()

add_executable(sph src/main.cpp)
target_link_libraries(sph PRIVATE sphcore)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
