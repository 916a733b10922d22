add_library(sweepwatch_core
  skeleton/joint.cpp
  skeleton/skeleton_frame.cpp
  skeleton/body_profile.cpp
  skeleton/plausibility_filter.cpp
  skeleton/repair.cpp
  skeleton/frame_cleaning.cpp
  skeleton/calibration.cpp
  human/torso_frame.cpp
  human/head_frame.cpp
  human/boundary_curves.cpp
  sweep/swept_volume.cpp
  sweep/curve_set.cpp
  sweep/sweep.cpp
  robot/robot_model.cpp
  robot/urdf_robot.cpp
  robot/joint_trajectory.cpp
  robot/robot_sweep.cpp
  robot/robot_sweep_cache.cpp
  collision/collision_check.cpp
  collision/segment_distance.cpp
  monitor/monitor.cpp
  monitor/scenario.cpp
  monitor/replay.cpp
  sim/ground_truth.cpp
  sim/tracker_simulator.cpp
  eval/evaluation.cpp
  io/ply.cpp
  io/input_error.cpp
  io/recording.cpp
  io/recording_jsonl.cpp
  io/keypoint_json.cpp
  io/bvh.cpp
  io/upper_body_text.cpp
  io/source.cpp
  io/inspection.cpp
)
add_library(sweepwatch::core ALIAS sweepwatch_core)
set_target_properties(sweepwatch_core PROPERTIES EXPORT_NAME core OUTPUT_NAME sweepwatch POSITION_INDEPENDENT_CODE ON)
target_compile_features(sweepwatch_core PUBLIC cxx_std_20)
target_include_directories(sweepwatch_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sweepwatch_core
  PUBLIC Eigen3::Eigen tsl::robin_map
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp urdfdom::urdfdom_model $<BUILD_INTERFACE:sweepwatch_warnings>)

install(TARGETS sweepwatch_core EXPORT sweepwatchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
