find_package(GTest REQUIRED)
include(GoogleTest)

# sweepwatch_test(NAME [SERIAL] [ASAN_ALSO OPTION] source...) — one GoogleTest executable, each
# test registered with ctest and labelled with the executable's name (`ctest -L test_sweep`; the
# sanitizer job's CI scope uses it). SERIAL: its tests run alone (they share a DDS domain, or time
# processes across network namespaces). ASAN_ALSO: appended to ASAN_OPTIONS in the sanitizer tree
# (a third-party library's own report, ROBUSTNESS.md says which).
function(sweepwatch_test name)
  cmake_parse_arguments(PARSE_ARGV 1 opt "SERIAL" "ASAN_ALSO" "")
  set(properties LABELS ${name})
  if(opt_SERIAL)
    list(APPEND properties RUN_SERIAL TRUE)
  endif()
  if(opt_ASAN_ALSO AND SWEEPWATCH_SANITIZE)
    list(APPEND properties ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::${opt_ASAN_ALSO}")
  endif()
  add_executable(${name} ${opt_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE sweepwatch::core GTest::gtest_main sweepwatch_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE SWEEPWATCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  if(SWEEPWATCH_SANITIZE)
    target_compile_definitions(${name} PRIVATE SWEEPWATCH_TESTS_SANITIZED=1)  # sanitized_scale.hpp
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

sweepwatch_test(test_core
  core/text_reader_test.cpp
  core/yaml_reader_test.cpp
  core/number_format_test.cpp)
target_include_directories(test_core PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the private headers "core/…"
target_link_libraries(test_core PRIVATE yaml-cpp)
sweepwatch_test(test_skeleton
  skeleton/joint_test.cpp
  skeleton/plausibility_filter_test.cpp
  skeleton/wild_joint_drop_test.cpp
  skeleton/repair_test.cpp
  skeleton/calibration_test.cpp
  skeleton/body_profile_test.cpp
  skeleton/torso_frame_test.cpp
  skeleton/body_continuity_test.cpp)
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
  robot/robot_sweep_test.cpp
  robot/robot_state_test.cpp
  robot/schedule_clock_test.cpp
  robot/schedule_position_test.cpp
  robot/tolerance_reach_test.cpp)
sweepwatch_test(test_prediction
  prediction/constant_velocity_predictor_test.cpp
  prediction/hidden_joint_carry_test.cpp
  prediction/unplaced_reach_test.cpp
  prediction/joint_estimator_test.cpp
  prediction/joint_estimator_reference_test.cpp
  prediction/joint_estimator_imm_test.cpp)
sweepwatch_test(test_monitor
  monitor/monitor_test.cpp
  monitor/reaction_test.cpp
  monitor/closed_loop_test.cpp
  monitor/obeying_robot_reach_test.cpp
  monitor/head_clearance_test.cpp
  monitor/estimator_monitor_test.cpp
  monitor/people_monitor_test.cpp)
target_compile_definitions(test_monitor PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sweepwatch_test(test_net
  net/inbound_datagram_test.cpp
  net/sequence_gate_test.cpp
  net/skeleton_datagram_test.cpp
  net/udp_socket_test.cpp
  net/verdict_datagram_test.cpp)
target_compile_definitions(test_net PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # the fuzz seed of a verdict
# The DDS transport: the CDR bytes of the ROS 2-shaped types against bytes worked out by hand,
# and the transport in one process on loopback (DDS domain 151).
# Fast DDS 2.9 deletes its statistics writers through a base of another size (inside
# libfastrtps: RTPSWriter::~RTPSWriter): AddressSanitizer's new-delete-type-mismatch, off for it.
sweepwatch_test(test_dds SERIAL ASAN_ALSO new_delete_type_mismatch=0  # its transport tests share one DDS domain: one at a time
  dds/cdr_bytes_test.cpp
  dds/dds_transport_test.cpp)
target_link_libraries(test_dds PRIVATE sweepwatch::dds)
# The DDS input's sender allow-list, on loopback (DDS domain 159): a process of its own, whose
# participants discovery can still reach (dds/dds_participant.hpp, kDdsParticipantsPerHost).
sweepwatch_test(test_dds_allow_list SERIAL dds/dds_allow_list_test.cpp)
target_link_libraries(test_dds_allow_list PRIVATE sweepwatch::dds)
sweepwatch_test(test_live
  live/cell_test.cpp
  live/cell_watch_test.cpp
  live/robot_place_test.cpp)
target_compile_definitions(test_live PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sweepwatch_test(test_scenario
  scenario/golden_events_test.cpp
  scenario/check_driven_events_test.cpp
  scenario/format_event_test.cpp
  scenario/setting_ranges_test.cpp
  scenario/people_scenario_test.cpp)
target_link_libraries(test_scenario PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_scenario PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sweepwatch_test(test_sim
  sim/tracker_simulator_test.cpp
  sim/ground_truth_test.cpp)
target_compile_definitions(test_sim PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sweepwatch_test(test_eval
  eval/run_outcome_test.cpp
  eval/ground_truth_model_test.cpp
  eval/run_targets_test.cpp
  eval/closework_suite_test.cpp
  eval/dither_approach_test.cpp
  eval/suite_estimator_noise_test.cpp
  eval/suite_plausibility_test.cpp)
target_compile_definitions(test_eval PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sweepwatch_test(test_alloc
  alloc/counting_new.cpp
  alloc/hot_path_alloc_test.cpp
  alloc/estimator_alloc_test.cpp
  alloc/people_alloc_test.cpp)
target_compile_definitions(test_alloc PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The replaced operator new / delete stay a source of their own: in a unity batch with the tests
# they would be inlined into the code whose allocations they count (and GCC warns of a mismatch).
set_source_files_properties(alloc/counting_new.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
if(SWEEPWATCH_BUILD_VIEWER)
  target_sources(test_alloc PRIVATE alloc/live_feed_alloc_test.cpp alloc/cell_view_alloc_test.cpp)
  target_link_libraries(test_alloc PRIVATE sweepwatch::viewer)
endif()
sweepwatch_test(test_sweep
  sweep/sweep_test.cpp
  sweep/check_driven_sweep_test.cpp
  sweep/solid_sweep_test.cpp
  sweep/ball_sweep_test.cpp
  collision/collision_check_test.cpp)

if(SWEEPWATCH_BUILD_VIEWER)
  sweepwatch_test(test_viewer viewer/viewer_test.cpp viewer/people_view_test.cpp)
  target_link_libraries(test_viewer PRIVATE sweepwatch::viewer nlohmann_json::nlohmann_json PkgConfig::HTTPLIB)
  target_compile_definitions(test_viewer PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(SWEEPWATCH_BUILD_APPS)
  # A camera link's delay and loss in user space (no netem qdisc on this kernel): a test helper.
  add_executable(lossy_relay live/lossy_relay.cpp)
  target_link_libraries(lossy_relay PRIVATE sweepwatch::core sweepwatch_warnings)
  # The same delay and loss on every Ethernet frame between two interfaces (AF_PACKET; the netns test).
  add_executable(lossy_wire live/lossy_wire.cpp)
  target_link_libraries(lossy_wire PRIVATE sweepwatch_warnings)
  # The live path end to end over loopback UDP and DDS (play → watch → listen), against `run`.
  sweepwatch_test(test_live_loopback SERIAL live/live_loopback_test.cpp live/dds_loopback_test.cpp)
  target_link_libraries(test_live_loopback PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(test_live_loopback PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SWEEPWATCH_PROGRAM="$<TARGET_FILE:sweepwatch>" SWEEPWATCH_LOSSY_RELAY="$<TARGET_FILE:lossy_relay>")
  add_dependencies(test_live_loopback sweepwatch lossy_relay)
  # watch with its viewer, read over HTTP as the page reads it.
  target_sources(test_live_loopback PRIVATE live/watch_viewer_test.cpp)
  target_link_libraries(test_live_loopback PRIVATE PkgConfig::HTTPLIB)
  # Across hosts: network namespaces and veths the test creates and removes (root; skipped otherwise).
  sweepwatch_test(test_live_netns SERIAL live/netns_test.cpp)
  target_compile_definitions(test_live_netns PRIVATE SWEEPWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                     SWEEPWATCH_PROGRAM="$<TARGET_FILE:sweepwatch>"
                                                     SWEEPWATCH_LOSSY_RELAY="$<TARGET_FILE:lossy_relay>"
                                                     SWEEPWATCH_LOSSY_WIRE="$<TARGET_FILE:lossy_wire>")
  add_dependencies(test_live_netns sweepwatch lossy_relay lossy_wire)
  target_link_libraries(test_live_netns PRIVATE nlohmann_json::nlohmann_json)
  # sweepwatch_cli_test(NAME STATUS OUTPUT_REGEX ARG...): `sweepwatch ARG...` exits with STATUS and
  # prints (on standard output or error) something that matches OUTPUT_REGEX.
  function(sweepwatch_cli_test name status output)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DEXPECT_STATUS=${status} -DEXPECT_OUTPUT=${output}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake -- $<TARGET_FILE:sweepwatch> ${ARGN})
  endfunction()
  set(scenario ${PROJECT_SOURCE_DIR}/scenarios/task3-walks-out-of-the-way-clear.yaml)
  set(missing /nonexistent/sweepwatch-missing)
  sweepwatch_cli_test(cli.inspect_real_clip 0 "frames: +316 over 2.625 s" inspect ${PROJECT_SOURCE_DIR}/data/mocap/cmu/07_01.bvh)
  sweepwatch_cli_test(cli.bad_input_names_file_and_line 2 "error: .*truncated.jsonl:3: column [0-9]+: not valid JSON"
                      inspect ${CMAKE_CURRENT_SOURCE_DIR}/data/truncated.jsonl)
  # Loaders (issue 16): duplicate keys, a cut-short last line, deep nesting exit 2 with file and line.
  sweepwatch_cli_test(cli.duplicate_json_key_exits_2 2 "duplicate_key.jsonl:2: t: column 9: duplicate key"
                      inspect ${CMAKE_CURRENT_SOURCE_DIR}/data/duplicate_key.jsonl)
  sweepwatch_cli_test(cli.duplicate_yaml_key_exits_2 2 "duplicate_monitor.yaml:5: monitor: duplicate key .first at line 3."
                      run ${CMAKE_CURRENT_SOURCE_DIR}/data/duplicate_monitor.yaml)
  sweepwatch_cli_test(cli.cut_last_line_exits_2 2 "cut_last_number.txt:2: last line has no final newline"
                      inspect ${CMAKE_CURRENT_SOURCE_DIR}/data/cut_last_number.txt --rate 30)
  sweepwatch_cli_test(cli.deep_bvh_nesting_exits_2 2 "nested_300.bvh:1026: J256: joints nested deeper than 256 levels"
                      inspect ${CMAKE_CURRENT_SOURCE_DIR}/data/nested_300.bvh)
  # A live cell whose robot_place.tolerance moves the robot farther than its margin (issue 14).
  sweepwatch_cli_test(cli.watch_refuses_a_tolerance_beyond_the_margin 2
                      "tolerance_beyond_margin.cell.yaml:15: robot_place.tolerance: 0.050 rad may move the robot's links up to 0.112 m off its plan"
                      watch ${CMAKE_CURRENT_SOURCE_DIR}/data/tolerance_beyond_margin.cell.yaml)
  # A cell's viewer is refused as the rest of the cell file, and its command-line options as run's.
  sweepwatch_cli_test(cli.watch_refuses_a_viewer_port_out_of_range 2
                      "viewer_port_out_of_range.cell.yaml:16: viewer.port: must lie in"
                      watch ${CMAKE_CURRENT_SOURCE_DIR}/data/viewer_port_out_of_range.cell.yaml)
  sweepwatch_cli_test(cli.watch_viewer_limit_out_of_range_exits_2 2 "--viewer-threads"
                      watch ${PROJECT_SOURCE_DIR}/scenarios/cells/task3-stays-in-the-way.cell.yaml --viewer-threads 1)
  sweepwatch_cli_test(cli.text_format_requires_rate 2 "rate: .*--rate HZ"
                      inspect ${PROJECT_SOURCE_DIR}/data/skeleton/openpose_realsense_assembly/Task1/Human1/trial1.txt)
  # Bad input exits 2 in every command, with a message naming what is wrong.
  sweepwatch_cli_test(cli.run_missing_scenario_exits_2 2 "${missing}.yaml" run ${missing}.yaml)
  sweepwatch_cli_test(cli.truth_missing_scenario_exits_2 2 "${missing}.yaml" truth ${missing}.yaml)
  sweepwatch_cli_test(cli.eval_missing_suite_exits_2 2 "${missing}.yaml" eval ${missing}.yaml)
  # A suite whose last run is refused (its variant's estimator_model, with no estimator to read it)
  # is refused before the first run is computed: no report folder is made (review 12, #8).
  set(refused_output ${CMAKE_CURRENT_BINARY_DIR}/eval_refused_at_load)
  add_test(NAME cli.eval_refuses_a_late_bad_variant_before_any_run
           COMMAND ${CMAKE_COMMAND} -DEXPECT_STATUS=2 "-DEXPECT_OUTPUT=late_bad_variant.suite.yaml:7: trackers.1..estimator_model: "
                   -DEXPECT_ABSENT=${refused_output} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake --
                   $<TARGET_FILE:sweepwatch> eval ${CMAKE_CURRENT_SOURCE_DIR}/data/late_bad_variant.suite.yaml -o ${refused_output})
  sweepwatch_cli_test(cli.demo_missing_folder_exits_2 2 "${missing}" demo --scenarios ${missing})
  sweepwatch_cli_test(cli.inspect_missing_source_exits_2 2 "${missing}.bvh" inspect ${missing}.bvh)
  sweepwatch_cli_test(cli.inspect_missing_profile_exits_2 2 "${missing}.yaml" inspect ${PROJECT_SOURCE_DIR}/data/mocap/cmu/07_01.bvh
                      --profile ${missing}.yaml)
  sweepwatch_cli_test(cli.convert_missing_source_exits_2 2 "${missing}.bvh" convert ${missing}.bvh ${CMAKE_CURRENT_BINARY_DIR}/never.jsonl)
  sweepwatch_cli_test(cli.calibrate_missing_source_exits_2 2 "${missing}.bvh" calibrate ${missing}.bvh -o ${CMAKE_CURRENT_BINARY_DIR}/never.yaml)
  sweepwatch_cli_test(cli.sweep_robot_missing_trajectory_exits_2 2 "${missing}.csv"
                      sweep-robot --trajectory ${missing}.csv -o ${CMAKE_CURRENT_BINARY_DIR}/never.sweep)
  sweepwatch_cli_test(cli.sweep_robot_without_trajectory_exits_2 2 "--trajectory" sweep-robot -o ${CMAKE_CURRENT_BINARY_DIR}/never.sweep)
  sweepwatch_cli_test(cli.run_unwritable_events_exits_2 2 "${missing}/events.jsonl: --events: cannot open for writing"
                      run ${scenario} --events ${missing}/events.jsonl)
  # Argument errors: CLI11's message, exit 2.
  sweepwatch_cli_test(cli.unknown_option_exits_2 2 "--no-such-option" run ${scenario} --no-such-option)
  sweepwatch_cli_test(cli.bad_option_value_exits_2 2 "--viewer-port" run ${scenario} --viewer-port 70000)
  sweepwatch_cli_test(cli.viewer_limit_out_of_range_exits_2 2 "--viewer-read-timeout" run ${scenario} --viewer-read-timeout 0)
  sweepwatch_cli_test(cli.no_command_exits_2 2 "subcommand")
  sweepwatch_cli_test(cli.unknown_command_exits_2 2 "subcommand" frobnicate)
  # --help exits 0 and lists every option; README's usage lists them all too.
  sweepwatch_cli_test(cli.help_exits_0_and_lists_log_level 0 "--log-level" --help)
  sweepwatch_cli_test(cli.calibrate_help_lists_histogram_paths 0 "--histograms-csv.*--histograms-svg" calibrate --help)
  add_test(NAME cli.readme_lists_every_option
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:sweepwatch> -DREADME=${PROJECT_SOURCE_DIR}/README.md
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_lists_every_option.cmake)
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
    -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCONSUMER_SANITIZE=${SWEEPWATCH_SANITIZE}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)

# The viewer in a real browser: headless Chromium (Debian) driven by playwright-core (npm).
# Screenshots and the reports it opens are left in test-output/viewer.
if(SWEEPWATCH_BUILD_APPS AND SWEEPWATCH_BUILD_VIEWER)
  find_program(NODE_EXECUTABLE node REQUIRED)
  find_program(CHROMIUM_EXECUTABLE chromium)
  if(NOT CHROMIUM_EXECUTABLE)
    message(FATAL_ERROR "chromium not found: scripts/setup.sh installs it (Debian package chromium) for the viewer's browser test")
  endif()
  # viewer_browser_test(NAME SCRIPT OUTPUT): node --test web/test/SCRIPT against the program;
  # screenshots and reports in test-output/OUTPUT.
  function(viewer_browser_test name script output)
    add_test(NAME ${name}
      COMMAND ${NODE_EXECUTABLE} --test --test-reporter=spec test/${script}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/web)
    set_tests_properties(${name} PROPERTIES
      TIMEOUT 400
      RUN_SERIAL TRUE
      ENVIRONMENT "SWEEPWATCH_BIN=$<TARGET_FILE:sweepwatch>;SWEEPWATCH_SCENARIOS=${PROJECT_SOURCE_DIR}/scenarios;SWEEPWATCH_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output/${output};CHROMIUM=${CHROMIUM_EXECUTABLE}")
  endfunction()
  viewer_browser_test(viewer.browser viewer.test.mjs viewer)
  # The viewer `watch` serves for a live cell, while `play` sends into it (UDP 17530, 17531).
  viewer_browser_test(viewer.browser_watch watch.test.mjs viewer-watch)
endif()
