# The seed's opening example, compiled unchanged (apart from the std::tie typo the spec fixes).
file(GLOB MESHQ_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${MESHQ_EXAMPLE_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE meshq)
  meshq_target_warnings(${name})
endforeach()
# The seed's text stays as written: it reads a face area into a variable only to show the access.
target_compile_options(seed_example PRIVATE -Wno-unused-but-set-variable)
