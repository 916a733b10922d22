find_package(benchmark REQUIRED)
# The peers of the comparison (Debian 12: libfcl-dev 0.7, liboctomap-dev, libnanoflann-dev).
find_package(fcl 0.7 REQUIRED)
find_package(octomap REQUIRED)
find_package(nanoflann REQUIRED)

add_executable(sweepwatch_bench pipeline_bench.cpp peer_bench.cpp soak_bench.cpp live_bench.cpp datagram_bench.cpp)
target_link_libraries(sweepwatch_bench PRIVATE sweepwatch::core sweepwatch::dds benchmark::benchmark fcl ${OCTOMAP_LIBRARIES} nanoflann::nanoflann
                                               sweepwatch_warnings)
if(SWEEPWATCH_BUILD_VIEWER)
  target_sources(sweepwatch_bench PRIVATE viewer_bench.cpp)
  target_link_libraries(sweepwatch_bench PRIVATE sweepwatch::viewer PkgConfig::HTTPLIB)
endif()
target_include_directories(sweepwatch_bench SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(sweepwatch_bench PRIVATE SWEEPWATCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                                   SWEEPWATCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
add_custom_target(bench DEPENDS sweepwatch_bench
  COMMAND sweepwatch_bench --benchmark_counters_tabular=true
  COMMENT "Running the sweepwatch benchmarks")

# The benchmark program runs (timings are not judged: speed lives in BENCHMARKS.md).
if(SWEEPWATCH_BUILD_TESTS)
  add_test(NAME bench.smoke COMMAND sweepwatch_bench --benchmark_filter=^BM_FilterAndRepair$|^BM_BoundaryCurves$ --benchmark_min_time=0.01)
endif()

# The prediction-error table of EVALUATION.md ("Prediction error"): `sweepwatch_prediction_error`.
add_executable(sweepwatch_prediction_error prediction_error.cpp)
target_link_libraries(sweepwatch_prediction_error PRIVATE sweepwatch::core sweepwatch_warnings)
target_compile_definitions(sweepwatch_prediction_error PRIVATE SWEEPWATCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
