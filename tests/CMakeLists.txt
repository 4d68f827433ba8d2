find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary; every tests/*_test.cpp is part of it.
file(GLOB MESHQ_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(meshq_tests ${MESHQ_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/reference_dump.cpp)
# OpenMP too: tests include internal headers whose inline loops carry OpenMP pragmas, and those
# must compile as they do in the library (one definition, the parallel path under test).
target_link_libraries(meshq_tests PRIVATE meshq GTest::gtest GTest::gtest_main OpenMP::OpenMP_CXX)
meshq_target_warnings(meshq_tests)
# GCC 12 false positive: `if (c) EXPECT_EQ(...);` is unambiguous (gtest's macros block the else).
target_compile_options(meshq_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-dangling-else>)
target_include_directories(meshq_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
# Real meshes live beside the repository; tests that need them skip when they are absent.
target_compile_definitions(meshq_tests PRIVATE
  MESHQ_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/meshes"
  MESHQ_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# The command-line tool's tests (cli_*_test.cpp) run the built binary and decode its PNG output.
if(TARGET meshq_cli)
  find_package(PNG REQUIRED)
  find_package(nlohmann_json 3 CONFIG REQUIRED)
  add_dependencies(meshq_tests meshq_cli)
  target_compile_definitions(meshq_tests PRIVATE MESHQ_CLI_PATH="$<TARGET_FILE:meshq_cli>")
  target_link_libraries(meshq_tests PRIVATE PNG::PNG nlohmann_json::nlohmann_json)
endif()
gtest_discover_tests(meshq_tests DISCOVERY_TIMEOUT 60)

# The C++ side of python/tests/test_memory.py (the memory every quantity adds).
add_executable(meshq_memory_probe ${CMAKE_CURRENT_SOURCE_DIR}/tools/memory_probe.cpp)
target_link_libraries(meshq_memory_probe PRIVATE meshq)
meshq_target_warnings(meshq_memory_probe)

# The installed package works for a separate CMake project (find_package(meshq) + meshq::meshq).
# Not in sanitizer builds: an instrumented library cannot link into the plain consumer project.
if(NOT MESHQ_SANITIZE)
add_test(NAME PackageConsumer.SeedExampleBuildsAgainstInstalledPackage
  COMMAND ${CMAKE_COMMAND}
    -DMESHQ_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer
    -DSEED_EXAMPLE_SOURCE=${PROJECT_SOURCE_DIR}/examples/seed_example.cpp
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer_work
    -DSHARED_MESH_DIR=${PROJECT_SOURCE_DIR}/../shared/meshes
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package_consumer/run_consumer_test.cmake)
endif()
