# The Python package meshq (docs/PYTHON.md): the pybind11 extension meshq._meshq and the pure-Python
# package around it, staged in ${CMAKE_CURRENT_BINARY_DIR}/meshq so that PYTHONPATH=<build>/python
# imports it, tested by pytest through ctest, installed with `cmake --install`.
#
# MESHQ_BUILD_PYTHON: AUTO (the default) builds the package when Python 3 with NumPy and pybind11's
# CMake package are found and says what is missing otherwise; ON makes them required; OFF skips.
# Debian: pybind11-dev python3-dev python3-numpy (python3-scipy python3-pytest for the tests). The
# interpreter is /usr/bin/python3 when it exists (Debian's, which has NumPy; another python3 may come
# first on PATH); set Python_EXECUTABLE to use another.

set(MESHQ_BUILD_PYTHON AUTO CACHE STRING
    "Build the Python package meshq: AUTO (when pybind11 and NumPy are found), ON, OFF")
set_property(CACHE MESHQ_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(MESHQ_BUILD_PYTHON STREQUAL "OFF")
  return()
endif()
if(MESHQ_SANITIZE)
  # An ASan-instrumented extension cannot load into the uninstrumented interpreter.
  message(STATUS "meshq Python package: not built in a sanitizer build (MESHQ_SANITIZE)")
  return()
endif()
set(meshq_python_required "")
if(MESHQ_BUILD_PYTHON STREQUAL "ON")
  set(meshq_python_required REQUIRED)
endif()

if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the meshq package (has NumPy)")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module NumPy ${meshq_python_required})
if(NOT Python_FOUND)
  message(STATUS "meshq Python package: not built (no Python 3 with NumPy and its headers at "
                 "'${Python_EXECUTABLE}'; Debian: apt-get install python3-dev python3-numpy)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG ${meshq_python_required})
if(NOT pybind11_FOUND)
  message(STATUS "meshq Python package: not built (pybind11's CMake package not found; Debian: apt-get install "
                 "pybind11-dev)")
  return()
endif()
message(STATUS "meshq Python package: building meshq._meshq for ${Python_EXECUTABLE} (Python ${Python_VERSION})")

set(MESHQ_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/meshq)
file(GLOB MESHQ_PYTHON_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(meshq_python MODULE NO_EXTRAS ${MESHQ_PYTHON_BINDING_SOURCES})
set_target_properties(meshq_python PROPERTIES OUTPUT_NAME _meshq LIBRARY_OUTPUT_DIRECTORY ${MESHQ_PYTHON_PACKAGE_DIR})
target_link_libraries(meshq_python PRIVATE meshq)
meshq_target_warnings(meshq_python)

# The pure-Python files next to the extension, copied whenever one of them changes.
file(GLOB MESHQ_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/meshq/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/meshq/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/meshq/py.typed)
set(meshq_python_copies)
foreach(file ${MESHQ_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${MESHQ_PYTHON_PACKAGE_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${MESHQ_PYTHON_PACKAGE_DIR}/${name}
    DEPENDS ${file})
  list(APPEND meshq_python_copies ${MESHQ_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(meshq_python_files ALL DEPENDS ${meshq_python_copies})
add_dependencies(meshq_python meshq_python_files)

# Install into <prefix>/lib/pythonX.Y/{dist,site}-packages: the directory Debian's python3 searches
# under /usr/local (dist-packages), or the upstream layout (site-packages).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sys; print(any(p.endswith('dist-packages') for p in sys.path))"
                OUTPUT_VARIABLE meshq_debian_layout OUTPUT_STRIP_TRAILING_WHITESPACE)
if(meshq_debian_layout STREQUAL "True")
  set(meshq_site dist-packages)
else()
  set(meshq_site site-packages)
endif()
set(MESHQ_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${meshq_site}
    CACHE STRING "Where `cmake --install` puts the meshq package, relative to the prefix")
install(TARGETS meshq_python LIBRARY DESTINATION ${MESHQ_PYTHON_INSTALL_DIR}/meshq)
install(FILES ${MESHQ_PYTHON_FILES} DESTINATION ${MESHQ_PYTHON_INSTALL_DIR}/meshq)

# The pytest suite (python/tests), run by ctest with the staged package and the built CLI.
if(MESHQ_BUILD_TESTS)
  add_test(NAME Python.pytest
    COMMAND ${Python_EXECUTABLE} -m pytest -q -rs ${CMAKE_CURRENT_SOURCE_DIR}/tests
            -p no:cacheprovider)
  set(meshq_python_test_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
      "MESHQ_SHARED_MESH_DIR=${PROJECT_SOURCE_DIR}/../shared/meshes")
  if(TARGET meshq_cli)
    list(APPEND meshq_python_test_env "MESHQ_CLI=$<TARGET_FILE:meshq_cli>")
  endif()
  if(TARGET meshq_memory_probe)
    list(APPEND meshq_python_test_env "MESHQ_MEMORY_PROBE=$<TARGET_FILE:meshq_memory_probe>")
  endif()
  set_tests_properties(Python.pytest PROPERTIES ENVIRONMENT "${meshq_python_test_env}" TIMEOUT 1200)
endif()
