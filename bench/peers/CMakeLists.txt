# The peer benchmark programs (docs/BENCHMARKS.md, "Peers"): meshq_bench's cases, where the peer has
# the operation, against libigl, pmp-library, CGAL and OpenMesh. Each program is built only when
# its option names the peer; none is by default. Nothing of the peers is part of this repository
# (bench/peers/README.md says how to get and build them outside it). The peers' headers are
# included as SYSTEM, so MESHQ_WERROR applies to this directory's code only.
#
#   MESHQ_BENCH_AGAINST_LIBIGL=<libigl include dir>   libigl_bench (header-only libigl + Debian's Eigen)
#   MESHQ_BENCH_AGAINST_PMP=<pmp install prefix>      pmp_bench (built with PMP_SCALAR_TYPE=64; the prefix
#                                                     also holds the Eigen headers pmp was built with)
#   MESHQ_BENCH_WITH_CGAL=ON                          cgal_bench (find_package(CGAL), Debian's libcgal-dev)
#   MESHQ_BENCH_WITH_OPENMESH=ON                      openmesh_bench (find_package(OpenMesh), libopenmesh-dev)
#
# With any of them, meshq_peer_bench too: meshq timed the way the peer programs time the peers (from
# positions, one thread), and the check values bench/peers/check_peers.py compares the peers' with.

set(MESHQ_BENCH_AGAINST_LIBIGL "" CACHE PATH "libigl's include directory: build bench/peers/libigl_bench")
set(MESHQ_BENCH_AGAINST_PMP "" CACHE PATH "pmp-library install prefix (64-bit scalars): build bench/peers/pmp_bench")
option(MESHQ_BENCH_WITH_CGAL "Build bench/peers/cgal_bench against CGAL (find_package)" OFF)
option(MESHQ_BENCH_WITH_OPENMESH "Build bench/peers/openmesh_bench against OpenMesh (find_package)" OFF)

if(NOT MESHQ_BENCH_AGAINST_LIBIGL AND NOT MESHQ_BENCH_AGAINST_PMP AND NOT MESHQ_BENCH_WITH_CGAL
   AND NOT MESHQ_BENCH_WITH_OPENMESH)
  return()
endif()

# The frame the programs share: the bare OBJ soup reader and case registration; no geometry library.
add_library(meshq_peer_harness STATIC peer_harness.cpp ../plain_mesh_files.cpp)
target_include_directories(meshq_peer_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(meshq_peer_harness PUBLIC cxx_std_17)
target_link_libraries(meshq_peer_harness PUBLIC benchmark::benchmark)
meshq_target_warnings(meshq_peer_harness)

function(meshq_peer_program target)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE meshq_peer_harness)
  meshq_target_warnings(${target})
endfunction()

meshq_peer_program(meshq_peer_bench)
target_link_libraries(meshq_peer_bench PRIVATE meshq)

if(MESHQ_BENCH_AGAINST_LIBIGL)
  find_path(MESHQ_LIBIGL_INCLUDE_DIR igl/cotmatrix.h HINTS "${MESHQ_BENCH_AGAINST_LIBIGL}" NO_DEFAULT_PATH)
  if(NOT MESHQ_LIBIGL_INCLUDE_DIR)
    message(FATAL_ERROR "MESHQ_BENCH_AGAINST_LIBIGL='${MESHQ_BENCH_AGAINST_LIBIGL}' has no igl/cotmatrix.h")
  endif()
  message(STATUS "Benchmarks against libigl: ${MESHQ_LIBIGL_INCLUDE_DIR}")
  meshq_peer_program(libigl_bench)
  target_include_directories(libigl_bench SYSTEM PRIVATE ${MESHQ_LIBIGL_INCLUDE_DIR})
  target_link_libraries(libigl_bench PRIVATE Eigen3::Eigen)
endif()

if(MESHQ_BENCH_AGAINST_PMP)
  find_path(MESHQ_PMP_INCLUDE_DIR pmp/surface_mesh.h HINTS "${MESHQ_BENCH_AGAINST_PMP}" PATH_SUFFIXES include
            NO_DEFAULT_PATH)
  find_library(MESHQ_PMP_LIBRARY pmp HINTS "${MESHQ_BENCH_AGAINST_PMP}" PATH_SUFFIXES lib NO_DEFAULT_PATH)
  if(NOT MESHQ_PMP_INCLUDE_DIR OR NOT MESHQ_PMP_LIBRARY OR NOT EXISTS "${MESHQ_PMP_INCLUDE_DIR}/Eigen/Core")
    message(FATAL_ERROR "MESHQ_BENCH_AGAINST_PMP='${MESHQ_BENCH_AGAINST_PMP}' needs include/pmp/surface_mesh.h, "
                        "lib/libpmp and include/Eigen (the Eigen pmp was built with; bench/peers/README.md)")
  endif()
  message(STATUS "Benchmarks against pmp-library: ${MESHQ_PMP_LIBRARY}")
  meshq_peer_program(pmp_bench)
  # pmp's headers need C++20 and its Eigen (not Debian's); its scalar type must match its build.
  target_compile_features(pmp_bench PRIVATE cxx_std_20)
  target_compile_definitions(pmp_bench PRIVATE PMP_SCALAR_TYPE_64)
  target_include_directories(pmp_bench SYSTEM PRIVATE ${MESHQ_PMP_INCLUDE_DIR})
  target_link_libraries(pmp_bench PRIVATE ${MESHQ_PMP_LIBRARY})
  set_target_properties(pmp_bench PROPERTIES BUILD_RPATH "${MESHQ_BENCH_AGAINST_PMP}/lib")
endif()

if(MESHQ_BENCH_WITH_CGAL)
  find_package(CGAL REQUIRED)
  message(STATUS "Benchmarks against CGAL ${CGAL_VERSION}")
  meshq_peer_program(cgal_bench)
  target_link_libraries(cgal_bench PRIVATE CGAL::CGAL)
endif()

if(MESHQ_BENCH_WITH_OPENMESH)
  find_package(OpenMesh CONFIG REQUIRED) # CONFIG: CGAL puts a FindOpenMesh.cmake of its own on the module path
  message(STATUS "Benchmarks against OpenMesh")
  meshq_peer_program(openmesh_bench)
  target_link_libraries(openmesh_bench PRIVATE OpenMeshCore)
  # GCC 12 reports OpenMesh's deliberately uninitialised default vectors (PropertyT::push_back) as
  # maybe-uninitialized from inside libstdc++, past the SYSTEM include; the warning is not this code's.
  target_compile_options(openmesh_bench PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
