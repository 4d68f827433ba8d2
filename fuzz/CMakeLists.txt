# libFuzzer targets, one per mesh reader: fuzz_obj, fuzz_ply, fuzz_off, fuzz_stl.
# Configure with clang (CXX=clang++) and -DMESHQ_BUILD_FUZZERS=ON; fuzz/run_fuzzers.sh does both.
# The readers are compiled again here with coverage instrumentation and AddressSanitizer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MESHQ_BUILD_FUZZERS needs clang (libFuzzer); configure with CXX=clang++")
endif()

file(GLOB MESHQ_FUZZ_IO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/*.cpp)
# meshio.cpp and rich_surface_mesh_data.cpp build meshes and geometries; the fuzzers exercise the
# parsers only.
list(FILTER MESHQ_FUZZ_IO_SOURCES EXCLUDE REGEX "/(meshio|rich_surface_mesh_data)\\.cpp$")
# What the readers use outside src/io: fresh (pooled, huge-page advised) buffers and the
# polygon-soup checks shared with mesh construction.
list(APPEND MESHQ_FUZZ_IO_SOURCES
  ${PROJECT_SOURCE_DIR}/src/utilities/fresh_buffer.cpp
  ${PROJECT_SOURCE_DIR}/src/utilities/memory_advice.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/polygon_source.cpp)

set(MESHQ_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
add_library(meshq_io_fuzz STATIC ${MESHQ_FUZZ_IO_SOURCES})
target_include_directories(meshq_io_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
target_compile_options(meshq_io_fuzz PRIVATE ${MESHQ_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_compile_features(meshq_io_fuzz PUBLIC cxx_std_17)
target_link_libraries(meshq_io_fuzz PUBLIC OpenMP::OpenMP_CXX)
meshq_target_warnings(meshq_io_fuzz)

foreach(format obj ply off stl)
  add_executable(fuzz_${format} fuzz_${format}.cpp)
  target_compile_options(fuzz_${format} PRIVATE ${MESHQ_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${format} PRIVATE meshq_io_fuzz)
  meshq_target_warnings(fuzz_${format})
endforeach()
