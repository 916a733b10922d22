add_library(sweepwatch_core
  # in the module order of cmake/check_module_order.cmake
  core/input_error.cpp
  core/text_reader.cpp
  core/yaml_reader.cpp
  core/number_format.cpp
  core/value_range.cpp
  skeleton/joint.cpp
  skeleton/skeleton_frame.cpp
  skeleton/body_profile.cpp
  skeleton/torso_frame.cpp
  skeleton/plausibility_filter.cpp
  skeleton/repair.cpp
  skeleton/frame_cleaning.cpp
  skeleton/body_continuity.cpp
  skeleton/calibration.cpp
  sweep/swept_volume.cpp
  sweep/curve_set.cpp
  sweep/sweep.cpp
  io/recording.cpp
  io/hierarchy_motion.cpp
  io/json_reader.cpp
  io/recording_jsonl.cpp
  io/keypoint_json.cpp
  io/bvh.cpp
  io/upper_body_text.cpp
  io/source.cpp
  io/inspection.cpp
  io/ply.cpp
  human/head_frame.cpp
  human/boundary_curves.cpp
  robot/robot_model.cpp
  robot/urdf_robot.cpp
  robot/joint_trajectory.cpp
  robot/robot_state.cpp
  robot/schedule_clock.cpp
  robot/schedule_position.cpp
  robot/stopping_profile.cpp
  robot/robot_sweep.cpp
  robot/robot_sweep_cache.cpp
  collision/collision_check.cpp
  collision/segment_distance.cpp
  prediction/prediction_settings.cpp
  prediction/hidden_joint_carry.cpp
  prediction/constant_velocity_predictor.cpp
  prediction/joint_estimator.cpp
  prediction/uncertainty_margin.cpp
  monitor/monitor.cpp
  monitor/reaction.cpp
  monitor/separation.cpp
  monitor/speed_governor.cpp
  monitor/setting_ranges.cpp
  net/udp_endpoint.cpp
  net/udp_socket.cpp
  net/datagram_rejection.cpp
  net/skeleton_datagram.cpp
  net/joint_state_message.cpp
  net/inbound_datagram.cpp
  net/sequence_gate.cpp
  net/verdict_datagram.cpp
  sim/ground_truth.cpp
  sim/tracker_simulator.cpp
  scenario/scenario.cpp
  scenario/timing_summary.cpp
  scenario/replay.cpp
  live/cell.cpp
  live/udp_transport.cpp
  live/cell_watch.cpp
  eval/run_outcome.cpp
  eval/evaluation.cpp
)
add_library(sweepwatch::core ALIAS sweepwatch_core)
set_target_properties(sweepwatch_core PROPERTIES EXPORT_NAME core OUTPUT_NAME sweepwatch POSITION_INDEPENDENT_CODE ON)
target_compile_features(sweepwatch_core PUBLIC cxx_std_20)
target_include_directories(sweepwatch_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the library's private headers: "core/…"

find_package(Threads REQUIRED)  # the robot sweep's tile workers
target_link_libraries(sweepwatch_core
  PUBLIC Eigen3::Eigen tsl::robin_map Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp urdfdom::urdfdom_model $<BUILD_INTERFACE:sweepwatch_warnings>)

install(TARGETS sweepwatch_core EXPORT sweepwatchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The web viewer and run report: not part of the installed package (it links an HTTP server and
# carries the page bundled from web/ by esbuild).
if(SWEEPWATCH_BUILD_VIEWER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
  find_package(Threads REQUIRED)
  set(web_dir ${PROJECT_SOURCE_DIR}/web)
  set(esbuild ${web_dir}/node_modules/.bin/esbuild)
  if(NOT EXISTS ${esbuild} OR NOT EXISTS ${web_dir}/node_modules/three OR NOT EXISTS ${web_dir}/node_modules/uplot)
    message(FATAL_ERROR "The viewer's npm packages are not installed in ${web_dir}/node_modules: run scripts/setup.sh "
                        "(it runs 'npm ci' there), or configure with -DSWEEPWATCH_BUILD_VIEWER=OFF")
  endif()
  set(viewer_script ${CMAKE_CURRENT_BINARY_DIR}/viewer/viewer.js)
  add_custom_command(OUTPUT ${viewer_script}
    COMMAND ${esbuild} src/viewer.js --bundle --minify --format=iife --target=es2020 --loader:.css=text
            --log-level=warning --outfile=${viewer_script}
    WORKING_DIRECTORY ${web_dir}
    DEPENDS ${web_dir}/src/viewer.js ${web_dir}/package-lock.json
    COMMENT "Bundling the viewer (three.js, uPlot) with esbuild"
    VERBATIM)
  add_custom_target(sweepwatch_viewer_bundle DEPENDS ${viewer_script})
  add_library(sweepwatch_viewer STATIC
    viewer/display_cloud.cpp
    viewer/frame_snapshot.cpp
    viewer/live_feed.cpp
    viewer/scene_json.cpp
    viewer/viewer_server.cpp
    viewer/run_report.cpp)
  add_library(sweepwatch::viewer ALIAS sweepwatch_viewer)
  add_dependencies(sweepwatch_viewer sweepwatch_viewer_bundle)
  set_source_files_properties(viewer/viewer_server.cpp PROPERTIES
    OBJECT_DEPENDS "${viewer_script};${web_dir}/index.html")
  target_compile_definitions(sweepwatch_viewer PRIVATE
    SWEEPWATCH_VIEWER_PAGE="${web_dir}/index.html" SWEEPWATCH_VIEWER_SCRIPT="${viewer_script}")
  target_link_libraries(sweepwatch_viewer
    PUBLIC sweepwatch::core Threads::Threads
    PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json sweepwatch_warnings)
endif()
