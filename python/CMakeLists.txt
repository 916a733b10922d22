# The Python bindings (issue 17): the `sweepwatch` extension module over sweepwatch::core, built
# with Debian's pybind11 for Debian's Python (which has NumPy), tested by python3 -m unittest under
# ctest, installed where that Python finds it. docs/DESIGN.md, "Python bindings".

# Debian's interpreter, not whatever python3 comes first on PATH (a pyenv one lacks NumPy).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the bindings are built and tested for")
endif()
set(python_components Interpreter Development.Module NumPy)
if(SWEEPWATCH_BUILD_TESTS)
  list(APPEND python_components Development.Embed)  # the allocation test embeds the interpreter
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS ${python_components})
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: without pybind11's link-time optimisation (a serial LTO link of minutes here, for a
# module whose per-frame cost is the library's); stripped in release builds as pybind11 would.
pybind11_add_module(sweepwatch_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/convert.cpp
  src/frames.cpp
  src/stages.cpp
  src/robot.cpp
  src/event.cpp
  src/monitor.cpp
  src/eval.cpp)
set_target_properties(sweepwatch_python PROPERTIES
  OUTPUT_NAME sweepwatch
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})  # build/python: PYTHONPATH=build/python
target_compile_definitions(sweepwatch_python PRIVATE SWEEPWATCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(sweepwatch_python PRIVATE sweepwatch::core sweepwatch_warnings)
if(CMAKE_BUILD_TYPE MATCHES "^(Release|MinSizeRel)$")
  pybind11_strip(sweepwatch_python)
endif()

# Where Debian's Python finds a module under the install prefix: its deb_system scheme
# (lib/python3/dist-packages), else the posix_prefix one (lib/python3.X/site-packages).
if(NOT DEFINED SWEEPWATCH_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import os, sysconfig; s = 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else 'posix_prefix'; print(os.path.relpath(sysconfig.get_path('platlib', s, vars={'base': '/P', 'platbase': '/P'}), '/P'))"
    OUTPUT_VARIABLE python_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
  if(rc OR python_dir STREQUAL "")
    set(python_dir lib/python3/dist-packages)
  endif()
  set(SWEEPWATCH_PYTHON_INSTALL_DIR ${python_dir} CACHE STRING "Install folder of the Python module, relative to the prefix")
endif()
install(TARGETS sweepwatch_python LIBRARY DESTINATION ${SWEEPWATCH_PYTHON_INSTALL_DIR})
message(STATUS "sweepwatch Python module: ${Python3_EXECUTABLE} (${Python3_VERSION}), installs to <prefix>/${SWEEPWATCH_PYTHON_INSTALL_DIR}")

if(SWEEPWATCH_BUILD_TESTS)
  set(python_env "PYTHONPATH=$<TARGET_FILE_DIR:sweepwatch_python>" "SWEEPWATCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                 "PYTHONDONTWRITEBYTECODE=1")
  if(SWEEPWATCH_BUILD_APPS)
    list(APPEND python_env "SWEEPWATCH_CLI=$<TARGET_FILE:sweepwatch>")
  endif()
  add_test(NAME python.unittest
    COMMAND ${Python3_EXECUTABLE} -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}/tests -p "test_*.py")
  set_tests_properties(python.unittest PROPERTIES ENVIRONMENT "${python_env}" TIMEOUT 900)
  # Monitor.process from Python allocates nothing on the C++ heap: the module imported into an
  # embedded interpreter, every operator new counted (the counter of tests/alloc).
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_python_alloc tests/process_alloc_test.cpp ${PROJECT_SOURCE_DIR}/tests/alloc/counting_new.cpp)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/alloc/counting_new.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)  # as in tests/
  target_include_directories(test_python_alloc PRIVATE ${PROJECT_SOURCE_DIR}/tests/alloc)
  target_link_libraries(test_python_alloc PRIVATE pybind11::embed GTest::gtest_main)
  target_compile_definitions(test_python_alloc PRIVATE
    SWEEPWATCH_PYTHON_MODULE_DIR="$<TARGET_FILE_DIR:sweepwatch_python>" SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(test_python_alloc PROPERTIES ENABLE_EXPORTS ON)  # the module's operator new binds to the counter
  add_dependencies(test_python_alloc sweepwatch_python)
  gtest_discover_tests(test_python_alloc DISCOVERY_TIMEOUT 60)
  # The installed module, imported from a scratch prefix through PYTHONPATH.
  add_test(NAME python.installed_module
    COMMAND ${CMAKE_COMMAND} -DSWEEPWATCH_BINARY_DIR=${PROJECT_BINARY_DIR} -DPYTHON=${Python3_EXECUTABLE}
            -DMODULE_DIR=${SWEEPWATCH_PYTHON_INSTALL_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
            -DDATA_DIR=${PROJECT_SOURCE_DIR}/data
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_installed.cmake)
endif()
