# A separate project that uses an installed meshq: find_package + meshq::meshq, nothing else
# (no C++ standard either: meshq::meshq requires C++17 itself).
cmake_minimum_required(VERSION 3.16)
project(meshq_consumer LANGUAGES CXX)
find_package(meshq CONFIG REQUIRED)
add_executable(seed_example ${SEED_EXAMPLE_SOURCE})
target_link_libraries(seed_example PRIVATE meshq::meshq)
