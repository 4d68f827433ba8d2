# Benchmark suite (configure with -DMESHQ_BUILD_BENCHMARKS=ON). See docs/BENCHMARKS.md.
#
# The same sources build twice: meshq_bench against meshq, and, when
# MESHQ_BENCH_AGAINST_GEOMETRY_CENTRAL names a geometry-central installation prefix (or is ON,
# searching CMAKE_PREFIX_PATH), gc_bench against geometry-central's static library and headers.
# Code that exists only in meshq (thread control, the bare-array baselines in bare/) is compiled
# with MESHQ_BENCH_MESHQ defined. Nothing of geometry-central is part of this repository.

find_package(benchmark REQUIRED)
find_package(PNG REQUIRED)

set(MESHQ_BENCH_AGAINST_GEOMETRY_CENTRAL "" CACHE STRING
    "geometry-central install prefix (or ON to search CMAKE_PREFIX_PATH): also build gc_bench and gc_bench_memory")

set(BENCH_MESH_DIRS
  MESHQ_BENCH_GENERATED_MESH_DIR="${PROJECT_BINARY_DIR}/tmp/bench-meshes"
  MESHQ_BENCH_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes")
set(BENCH_COMMON_SOURCES bench_main.cpp bench_cases.cpp bench_meshes.cpp plain_mesh_files.cpp quantity_cases.cpp
  solver_cases.cpp mutation_cases.cpp robust_cases.cpp)
set(BENCH_MEMORY_SOURCES memory_probe.cpp plain_mesh_files.cpp quantity_cases.cpp)
file(GLOB BENCH_BARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bare/*.cpp)

# ---- Against meshq.
add_executable(meshq_bench ${BENCH_COMMON_SOURCES} ${BENCH_BARE_SOURCES} machine_ceiling.cpp)
add_executable(meshq_bench_memory ${BENCH_MEMORY_SOURCES})
foreach(target meshq_bench meshq_bench_memory)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE MESHQ_BENCH_MESHQ ${BENCH_MESH_DIRS})
  target_link_libraries(${target} PRIVATE meshq)
  meshq_target_warnings(${target})
endforeach()
target_link_libraries(meshq_bench PRIVATE benchmark::benchmark OpenMP::OpenMP_CXX)
# The bare CHOLMOD baseline (bare/bare_solvers.cpp) calls SuiteSparse itself.
if(MESHQ_HAVE_SUITESPARSE)
  target_compile_definitions(meshq_bench PRIVATE MESHQ_BENCH_HAVE_SUITESPARSE)
  target_include_directories(meshq_bench SYSTEM PRIVATE ${MESHQ_SUITESPARSE_INCLUDE_DIR})
  target_link_libraries(meshq_bench PRIVATE ${MESHQ_SUITESPARSE_LIBRARIES})
endif()

# ---- Against geometry-central, from the same sources minus the meshq-only ones.
if(MESHQ_BENCH_AGAINST_GEOMETRY_CENTRAL)
  set(gc_hints "")
  if(IS_DIRECTORY "${MESHQ_BENCH_AGAINST_GEOMETRY_CENTRAL}")
    set(gc_hints HINTS "${MESHQ_BENCH_AGAINST_GEOMETRY_CENTRAL}")
  endif()
  find_path(GEOMETRY_CENTRAL_INCLUDE_DIR geometrycentral/surface/surface_mesh.h ${gc_hints} PATH_SUFFIXES include
            NO_DEFAULT_PATH)
  find_path(GEOMETRY_CENTRAL_INCLUDE_DIR geometrycentral/surface/surface_mesh.h PATH_SUFFIXES include)
  find_library(GEOMETRY_CENTRAL_LIBRARY geometry-central ${gc_hints} PATH_SUFFIXES lib NO_DEFAULT_PATH)
  find_library(GEOMETRY_CENTRAL_LIBRARY geometry-central PATH_SUFFIXES lib)
  if(NOT GEOMETRY_CENTRAL_INCLUDE_DIR OR NOT GEOMETRY_CENTRAL_LIBRARY)
    message(FATAL_ERROR "geometry-central not found under '${MESHQ_BENCH_AGAINST_GEOMETRY_CENTRAL}' or CMAKE_PREFIX_PATH")
  endif()
  message(STATUS "Benchmarks against geometry-central: ${GEOMETRY_CENTRAL_LIBRARY}")
  find_package(Threads REQUIRED)

  add_executable(gc_bench ${BENCH_COMMON_SOURCES})
  add_executable(gc_bench_memory ${BENCH_MEMORY_SOURCES})
  foreach(target gc_bench gc_bench_memory)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_include_directories(${target} SYSTEM PRIVATE ${GEOMETRY_CENTRAL_INCLUDE_DIR})
    target_compile_features(${target} PRIVATE cxx_std_17)
    target_compile_definitions(${target} PRIVATE ${BENCH_MESH_DIRS})
    target_link_libraries(${target} PRIVATE ${GEOMETRY_CENTRAL_LIBRARY} Eigen3::Eigen Threads::Threads)
  endforeach()
  target_link_libraries(gc_bench PRIVATE benchmark::benchmark)
endif()

# ---- Parallel loops under the OpenMP wait policies (docs/BENCHMARKS.md, "OpenMP on a busy machine").
add_executable(meshq_bench_wait wait_policy_probe.cpp)
target_link_libraries(meshq_bench_wait PRIVATE meshq)
meshq_target_warnings(meshq_bench_wait)

# ---- The scaling plot (PNG via libpng), drawn from run_benchmarks.py's CSV.
add_executable(meshq_bench_plot plot_scaling.cpp)
target_compile_features(meshq_bench_plot PRIVATE cxx_std_17)
target_link_libraries(meshq_bench_plot PRIVATE PNG::PNG)
meshq_target_warnings(meshq_bench_plot)

# ---- The cold pass as a user meets it (bench/cold_pass.py): one binary per library from the same
# source, and its floor (allocate and write the same result bytes, nothing else).
add_executable(meshq_cold_pass cold_pass.cpp)
target_include_directories(meshq_cold_pass PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(meshq_cold_pass PRIVATE MESHQ_BENCH_MESHQ)
target_link_libraries(meshq_cold_pass PRIVATE meshq)
meshq_target_warnings(meshq_cold_pass)
add_executable(meshq_cold_pass_floor cold_pass_floor.cpp)
target_link_libraries(meshq_cold_pass_floor PRIVATE meshq OpenMP::OpenMP_CXX)
meshq_target_warnings(meshq_cold_pass_floor)
if(MESHQ_BENCH_AGAINST_GEOMETRY_CENTRAL)
  add_executable(gc_cold_pass cold_pass.cpp)
  target_include_directories(gc_cold_pass PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(gc_cold_pass SYSTEM PRIVATE ${GEOMETRY_CENTRAL_INCLUDE_DIR})
  target_compile_features(gc_cold_pass PRIVATE cxx_std_17)
  target_link_libraries(gc_cold_pass PRIVATE ${GEOMETRY_CENTRAL_LIBRARY} Eigen3::Eigen Threads::Threads)
endif()

# ---- The peers (libigl, pmp-library, CGAL, OpenMesh), each only when its option names it.
add_subdirectory(peers)
