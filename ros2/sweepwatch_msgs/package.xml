<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>sweepwatch_msgs</name>
  <version>0.1.0</version>
  <description>
    The messages of sweepwatch's live cell (ROS 2 Humble): skeleton frames in, verdicts out. The
    same types as sweepwatch's own IDL (idl/sweepwatch_msgs/msg/*_.idl), so a ROS 2 node built
    with this package talks to `sweepwatch watch`, `play` and `listen` over DDS.
  </description>
  <maintainer email="sweepwatch@example.org">sweepwatch</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>std_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
