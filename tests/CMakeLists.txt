find_package(GTest REQUIRED)
include(GoogleTest)

# sweepwatch_test(NAME source...) — one GoogleTest executable, each test registered with ctest.
function(sweepwatch_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sweepwatch::core GTest::gtest_main sweepwatch_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE SWEEPWATCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

sweepwatch_test(test_core
  core/text_reader_test.cpp
  core/yaml_reader_test.cpp)
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the private headers "core/…"
target_link_libraries(test_core PRIVATE yaml-cpp)
sweepwatch_test(test_skeleton
  skeleton/joint_test.cpp
  skeleton/plausibility_filter_test.cpp
  skeleton/repair_test.cpp
  skeleton/calibration_test.cpp
  skeleton/body_profile_test.cpp
  skeleton/torso_frame_test.cpp)
sweepwatch_test(test_io
  io/bvh_test.cpp
  io/recording_jsonl_test.cpp
  io/keypoint_json_test.cpp
  io/upper_body_text_test.cpp
  io/source_test.cpp)
sweepwatch_test(test_human
  human/boundary_curves_test.cpp)
sweepwatch_test(test_robot
  robot/robot_model_test.cpp
  robot/robot_sweep_test.cpp)
sweepwatch_test(test_prediction
  prediction/constant_velocity_predictor_test.cpp
  prediction/hidden_joint_carry_test.cpp)
sweepwatch_test(test_monitor
  monitor/monitor_test.cpp)
target_compile_definitions(test_monitor PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sweepwatch_test(test_scenario
  scenario/golden_events_test.cpp)
target_link_libraries(test_scenario PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_scenario PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sweepwatch_test(test_sim
  sim/tracker_simulator_test.cpp)
target_compile_definitions(test_sim PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sweepwatch_test(test_alloc
  alloc/counting_new.cpp
  alloc/hot_path_alloc_test.cpp)
if(SWEEPWATCH_BUILD_VIEWER)
  target_sources(test_alloc PRIVATE alloc/live_feed_alloc_test.cpp)
  target_link_libraries(test_alloc PRIVATE sweepwatch::viewer)
  target_compile_definitions(test_alloc PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
sweepwatch_test(test_sweep
  sweep/sweep_test.cpp
  collision/collision_check_test.cpp)

if(SWEEPWATCH_BUILD_VIEWER)
  sweepwatch_test(test_viewer viewer/viewer_test.cpp)
  target_link_libraries(test_viewer PRIVATE sweepwatch::viewer nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)
  target_compile_definitions(test_viewer PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(SWEEPWATCH_BUILD_APPS)
  add_test(NAME cli.inspect_real_clip COMMAND sweepwatch inspect ${PROJECT_SOURCE_DIR}/data/mocap/cmu/07_01.bvh)
  set_tests_properties(cli.inspect_real_clip PROPERTIES PASS_REGULAR_EXPRESSION "frames: +316 over 2.625 s")
  add_test(NAME cli.bad_input_names_file_and_line
           COMMAND sweepwatch inspect ${CMAKE_CURRENT_SOURCE_DIR}/data/truncated.jsonl)
  set_tests_properties(cli.bad_input_names_file_and_line PROPERTIES
    PASS_REGULAR_EXPRESSION "error: .*truncated.jsonl:3: not valid JSON")
  add_test(NAME cli.text_format_requires_rate
           COMMAND sweepwatch inspect ${PROJECT_SOURCE_DIR}/data/skeleton/openpose_realsense_assembly/Task1/Human1/trial1.txt)
  set_tests_properties(cli.text_format_requires_rate PROPERTIES PASS_REGULAR_EXPRESSION "rate: .*--rate HZ")
endif()

# Every include between modules points down their one-way order (docs/DESIGN.md, "Modules"); the
# second test proves the check fails on a tree that breaks it.
add_test(NAME structure.module_order
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_module_order.cmake)
add_test(NAME structure.module_order_catches_an_upward_include
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/module_order_violation
          -P ${PROJECT_SOURCE_DIR}/cmake/check_module_order.cmake)
set_tests_properties(structure.module_order_catches_an_upward_include PROPERTIES
  PASS_REGULAR_EXPRESSION "src/core/bad.cpp \\(core\\): \"sweepwatch/viewer/live_feed.hpp\" points up to viewer")

# Builds a tiny consumer against the installed package: find_package(sweepwatch) + sweepwatch::core.
add_test(NAME package.find_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSWEEPWATCH_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)

# The viewer in a real browser: headless Chromium (Debian) driven by playwright-core (npm).
# Screenshots and the reports it opens are left in test-output/viewer.
if(SWEEPWATCH_BUILD_APPS AND SWEEPWATCH_BUILD_VIEWER)
  find_program(NODE_EXECUTABLE node REQUIRED)
  find_program(CHROMIUM_EXECUTABLE chromium)
  if(NOT CHROMIUM_EXECUTABLE)
    message(FATAL_ERROR "chromium not found: scripts/setup.sh installs it (Debian package chromium) for the viewer's browser test")
  endif()
  add_test(NAME viewer.browser
    COMMAND ${NODE_EXECUTABLE} --test --test-reporter=spec test/viewer.test.mjs
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/web)
  set_tests_properties(viewer.browser PROPERTIES
    TIMEOUT 400
    RUN_SERIAL TRUE
    ENVIRONMENT "SWEEPWATCH_BIN=$<TARGET_FILE:sweepwatch>;SWEEPWATCH_SCENARIOS=${PROJECT_SOURCE_DIR}/scenarios;SWEEPWATCH_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output/viewer;CHROMIUM=${CHROMIUM_EXECUTABLE}")
endif()
