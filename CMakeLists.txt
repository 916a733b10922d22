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

# Unity builds (CMake's UNITY_BUILD, batches of 8 files): each test program, the command line
# program, the benchmarks and the Python module compile as a few sources instead of one per file,
# which parses and instantiates the headers they share (GoogleTest, CLI11, nlohmann-json, Eigen,
# pybind11) once per batch (ROBUSTNESS.md, "CI time", has the measured saving). The library is
# always compiled file by file, and so is the sanitizer tree (scripts/test_sanitized.sh turns this
# off), so that CI still compiles the library, the fuzzers and the unit tests of its scope each on
# their own includes.
option(SWEEPWATCH_UNITY_BUILD "Compile the tests, the program, the benchmarks and the Python module in unity batches" ON)

option(SWEEPWATCH_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (clang++ only; needs SWEEPWATCH_SANITIZE with address: ROBUSTNESS.md)" OFF)
set(SWEEPWATCH_SANITIZE "" CACHE STRING
    "Sanitizers for the library, program and tests, e.g. address,undefined (clang++ or g++; any UB is fatal): ROBUSTNESS.md")

# The sanitizer build (scripts/test_sanitized.sh): every target of the tree, third-party headers
# included, is compiled and linked with the same sanitizers; undefined behaviour aborts the
# process instead of printing and going on, so any UB fails its test.
if(SWEEPWATCH_SANITIZE)
  add_compile_options(-fsanitize=${SWEEPWATCH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${SWEEPWATCH_SANITIZE})
endif()
if(SWEEPWATCH_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWEEPWATCH_BUILD_FUZZERS needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT SWEEPWATCH_SANITIZE MATCHES "address")
    message(FATAL_ERROR "SWEEPWATCH_BUILD_FUZZERS lives in the sanitizer tree: configure with -DSWEEPWATCH_SANITIZE=address,undefined")
  endif()
  # Coverage instrumentation for libFuzzer in everything the harnesses link; the harnesses alone
  # link libFuzzer's main (fuzz/CMakeLists.txt). Other programs get the counters from the
  # sanitizer runtime and run as usual.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(tsl-robin-map 1.0 REQUIRED)
find_package(urdfdom REQUIRED)
# The live path's DDS transport (src/CMakeLists.txt): Fast DDS and the IDL compiler fastddsgen.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

add_library(sweepwatch_warnings INTERFACE)
target_compile_options(sweepwatch_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

if(SWEEPWATCH_BUILD_APPS AND NOT SWEEPWATCH_BUILD_VIEWER)
  message(FATAL_ERROR "The sweepwatch program serves the viewer and writes reports: SWEEPWATCH_BUILD_APPS needs SWEEPWATCH_BUILD_VIEWER "
                      "(or turn both off to build only the library)")
endif()

add_subdirectory(src)
set(CMAKE_UNITY_BUILD ${SWEEPWATCH_UNITY_BUILD})  # for the targets below, not the library's
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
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
if(SWEEPWATCH_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(fuzz)
endif()

# The installed package is sweepwatch::core; the DDS transport (module dds, Fast DDS and the
# generated types) is the program's and not installed.
install(DIRECTORY include/sweepwatch DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "dds" EXCLUDE)
install(EXPORT sweepwatchTargets NAMESPACE sweepwatch:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sweepwatch)
configure_package_config_file(cmake/sweepwatchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sweepwatchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sweepwatch)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sweepwatchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sweepwatchConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sweepwatchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sweepwatch)
