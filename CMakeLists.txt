cmake_minimum_required(VERSION 3.16)
project(meshq VERSION 0.1.0 LANGUAGES CXX)

# The C++ standard is a usage requirement of meshq::meshq (target_compile_features below), so
# consumers of the installed package get C++17 without setting it. Standard C++, no GNU dialect.
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MESHQ_BUILD_TESTS "Build the test suite" ON)
option(MESHQ_BUILD_BENCHMARKS "Build the benchmark suite (needs Google Benchmark)" OFF)
option(MESHQ_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(MESHQ_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(MESHQ_WERROR "Treat compiler warnings as errors in meshq's own targets" OFF)

# The warnings every target of this project (library, CLI, tests, examples, benchmarks, fuzzers)
# compiles with; GCC and clang both accept them. Applied per target, never to consumers.
set(MESHQ_WARNING_FLAGS -Wall -Wextra -Wshadow -Wpedantic $<$<BOOL:${MESHQ_WERROR}>:-Werror>)
function(meshq_target_warnings target)
  target_compile_options(${target} PRIVATE ${MESHQ_WARNING_FLAGS})
endfunction()

if(MESHQ_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# OpenMP parallelises the per-element kernels; see docs/DESIGN.md for the choice.
find_package(OpenMP REQUIRED COMPONENTS CXX)

# ---- The library: every .cpp under src/ except the command-line tool.
file(GLOB_RECURSE MESHQ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER MESHQ_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(meshq ${MESHQ_SOURCES})
add_library(meshq::meshq ALIAS meshq)
target_include_directories(meshq
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_features(meshq PUBLIC cxx_std_17)
target_link_libraries(meshq PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
# glibc's vector math library (libmvec, part of libc6-dev on x86-64) evaluates atan2, atan, sin and
# cos several lanes at a time: src/utilities/vector_math.h. Without it the scalar functions are used.
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LIBRARIES mvec)
check_cxx_source_compiles([[
#include <immintrin.h>
extern "C" __m128d _ZGVbN2vv_atan2(__m128d, __m128d);
int main() { __m128d v = _ZGVbN2vv_atan2(_mm_set1_pd(1.), _mm_set1_pd(1.)); return _mm_cvtsd_f64(v) > 0. ? 0 : 1; }
]] MESHQ_HAVE_LIBMVEC)
unset(CMAKE_REQUIRED_LIBRARIES)
if(MESHQ_HAVE_LIBMVEC)
  target_compile_definitions(meshq PRIVATE MESHQ_HAVE_LIBMVEC)
  target_link_libraries(meshq PUBLIC mvec)
endif()
# -fno-math-errno: meshq never reads errno, and without it GCC cannot vectorise a loop that calls
# sqrt (it must keep the scalar call that sets errno); the results are the same, IEEE sqrt either way.
target_compile_options(meshq PRIVATE -fno-math-errno)
meshq_target_warnings(meshq)
# Sparse direct solvers (numerical/linear_solvers.h): SuiteSparse's CHOLMOD, UMFPACK and SPQR when found
# (Debian: libsuitesparse-dev, which ships no CMake config, hence find_path/find_library), Eigen's sparse
# solvers otherwise. AUTO uses SuiteSparse when all its parts are found, ON requires it, OFF never uses it.
# It is linked privately: the public headers never include SuiteSparse. See docs/DESIGN.md.
set(MESHQ_USE_SUITESPARSE AUTO CACHE STRING "Use SuiteSparse for the sparse solvers: AUTO, ON or OFF")
set_property(CACHE MESHQ_USE_SUITESPARSE PROPERTY STRINGS AUTO ON OFF)
set(MESHQ_HAVE_SUITESPARSE OFF)
if(NOT MESHQ_USE_SUITESPARSE STREQUAL "OFF")
  find_path(MESHQ_SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  set(MESHQ_SUITESPARSE_LIBRARIES "")
  set(suitesparse_missing "")
  foreach(component spqr umfpack cholmod suitesparseconfig)
    find_library(MESHQ_SUITESPARSE_${component}_LIBRARY ${component})
    if(MESHQ_SUITESPARSE_${component}_LIBRARY)
      list(APPEND MESHQ_SUITESPARSE_LIBRARIES ${MESHQ_SUITESPARSE_${component}_LIBRARY})
    else()
      list(APPEND suitesparse_missing ${component})
    endif()
  endforeach()
  if(NOT MESHQ_SUITESPARSE_INCLUDE_DIR OR NOT EXISTS "${MESHQ_SUITESPARSE_INCLUDE_DIR}/SuiteSparseQR.hpp"
     OR NOT EXISTS "${MESHQ_SUITESPARSE_INCLUDE_DIR}/umfpack.h")
    list(APPEND suitesparse_missing "headers (cholmod.h, umfpack.h, SuiteSparseQR.hpp)")
  endif()
  if(suitesparse_missing STREQUAL "")
    set(MESHQ_HAVE_SUITESPARSE ON)
  elseif(MESHQ_USE_SUITESPARSE STREQUAL "ON")
    message(FATAL_ERROR "MESHQ_USE_SUITESPARSE=ON but SuiteSparse is incomplete, missing: ${suitesparse_missing} "
                        "(Debian: apt-get install libsuitesparse-dev)")
  endif()
endif()
if(MESHQ_HAVE_SUITESPARSE)
  message(STATUS "Sparse solvers: SuiteSparse (CHOLMOD, UMFPACK, SPQR) in ${MESHQ_SUITESPARSE_INCLUDE_DIR}")
  # Only the two files that use it see the definition, so the rest of the library's objects do not change.
  set_source_files_properties(src/numerical/linear_solvers.cpp src/numerical/solver_backend_suitesparse.cpp
    PROPERTIES COMPILE_DEFINITIONS MESHQ_HAVE_SUITESPARSE INCLUDE_DIRECTORIES ${MESHQ_SUITESPARSE_INCLUDE_DIR})
  target_link_libraries(meshq PRIVATE ${MESHQ_SUITESPARSE_LIBRARIES})
else()
  message(STATUS "Sparse solvers: Eigen (SimplicialLLT, SparseLU, SparseQR); SuiteSparse not used")
endif()
set_target_properties(meshq PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ---- Command-line tool and examples.
file(GLOB MESHQ_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
if(MESHQ_CLI_SOURCES)
  # CLI11 parses the command line, libpng writes pictures, nlohmann-json writes .json summaries
  # (Debian: libcli11-dev, libpng-dev, nlohmann-json3-dev); see docs/CLI.md.
  find_package(CLI11 CONFIG REQUIRED)
  find_package(PNG REQUIRED)
  find_package(nlohmann_json 3 CONFIG REQUIRED)
  find_package(Threads REQUIRED)
  add_executable(meshq_cli ${MESHQ_CLI_SOURCES})
  set_target_properties(meshq_cli PROPERTIES OUTPUT_NAME meshq)
  # Only the public headers, as for any program built on the installed package.
  target_compile_definitions(meshq_cli PRIVATE MESHQ_VERSION="${PROJECT_VERSION}")
  meshq_target_warnings(meshq_cli)
  target_link_libraries(meshq_cli PRIVATE meshq CLI11::CLI11 PNG::PNG nlohmann_json::nlohmann_json Threads::Threads)
  install(TARGETS meshq_cli RUNTIME DESTINATION bin)
endif()
add_subdirectory(examples)

# ---- Install + package config: find_package(meshq CONFIG REQUIRED) then link meshq::meshq.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS meshq EXPORT meshqTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT meshqTargets NAMESPACE meshq:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshq)
configure_package_config_file(cmake/meshqConfig.cmake.in ${PROJECT_BINARY_DIR}/meshqConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshq)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/meshqConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/meshqConfig.cmake ${PROJECT_BINARY_DIR}/meshqConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshq)

if(MESHQ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(python) # the Python package: MESHQ_BUILD_PYTHON=AUTO/ON/OFF, see python/CMakeLists.txt
if(MESHQ_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MESHQ_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
