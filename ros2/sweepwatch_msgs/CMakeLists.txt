# sweepwatch_msgs: a ROS 2 (Humble) interface package. Not part of sweepwatch's own build: copy
# or link this folder into a colcon workspace's src/ and `colcon build --packages-select
# sweepwatch_msgs` there (README "Live cell", "ROS 2").
cmake_minimum_required(VERSION 3.8)
project(sweepwatch_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Joint.msg"
  "msg/SkeletonFrame.msg"
  "msg/Verdict.msg"
  DEPENDENCIES std_msgs)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
