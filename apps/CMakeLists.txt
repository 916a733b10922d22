find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)

add_executable(sweepwatch
  sweepwatch.cpp
  # one file per command
  command_inspect.cpp
  command_convert.cpp
  command_calibrate.cpp
  command_sweep_robot.cpp
  command_run.cpp
  command_truth.cpp
  command_demo.cpp
  command_eval.cpp
  command_watch.cpp
  command_play.cpp
  command_listen.cpp
  # shared by several commands
  source_options.cpp
  viewer_options.cpp
  live_view.cpp
  progress.cpp
  stop_signal.cpp
  dds_options.cpp
  verdict_input.cpp)
target_compile_definitions(sweepwatch PRIVATE SWEEPWATCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
target_link_libraries(sweepwatch PRIVATE sweepwatch::core sweepwatch::dds sweepwatch::viewer CLI11::CLI11 spdlog::spdlog sweepwatch_warnings)
install(TARGETS sweepwatch RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
