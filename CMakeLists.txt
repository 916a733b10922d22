cmake_minimum_required(VERSION 3.25)
project(sweepwatch VERSION 0.1.0 DESCRIPTION "Predictive spatio-temporal collision watchdog for human-robot collaboration" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWEEPWATCH_BUILD_APPS "Build the sweepwatch command line program" ON)
option(SWEEPWATCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SWEEPWATCH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SWEEPWATCH_BUILD_VIEWER "Build the web viewer and HTML run reports (needs web/node_modules: scripts/setup.sh)" ON)
option(SWEEPWATCH_BUILD_PYTHON "Build the Python module `sweepwatch` (pybind11, NumPy: scripts/setup.sh)" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(tsl-robin-map 1.0 REQUIRED)
find_package(urdfdom REQUIRED)

add_library(sweepwatch_warnings INTERFACE)
target_compile_options(sweepwatch_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(SWEEPWATCH_BUILD_APPS AND NOT SWEEPWATCH_BUILD_VIEWER)
  message(FATAL_ERROR "The sweepwatch program serves the viewer and writes reports: SWEEPWATCH_BUILD_APPS needs SWEEPWATCH_BUILD_VIEWER "
                      "(or turn both off to build only the library)")
endif()

add_subdirectory(src)
if(SWEEPWATCH_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(SWEEPWATCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWEEPWATCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SWEEPWATCH_BUILD_PYTHON)
  add_subdirectory(python)
endif()

install(DIRECTORY include/sweepwatch DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT sweepwatchTargets NAMESPACE sweepwatch:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sweepwatch)
configure_package_config_file(cmake/sweepwatchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sweepwatchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sweepwatch)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sweepwatchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sweepwatchConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sweepwatchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sweepwatch)
