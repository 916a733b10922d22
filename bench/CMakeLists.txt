find_package(benchmark REQUIRED)

add_executable(sweepwatch_bench pipeline_bench.cpp)
target_link_libraries(sweepwatch_bench PRIVATE sweepwatch::core benchmark::benchmark sweepwatch_warnings)
target_compile_definitions(sweepwatch_bench PRIVATE SWEEPWATCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                                   SWEEPWATCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
add_custom_target(bench DEPENDS sweepwatch_bench
  COMMAND sweepwatch_bench --benchmark_counters_tabular=true
  COMMENT "Running the sweepwatch benchmarks")
