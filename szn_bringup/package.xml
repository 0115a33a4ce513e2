<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>szn_bringup</name>
  <version>0.1.0</version>
  <description>
    Bringing the SZN-MPC stack up: the scenes szn launch runs, the onboard ROS 2 launch files, the shipped bags and the onboard one-process runner.
  </description>
  <maintainer email="maintainers@szn-mpc.dev">SZN-MPC maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <!-- ros2 launch of the YAML launch files in share/<pkg>/launch (apt installs) -->
  <exec_depend>ros2launch</exec_depend>
  <exec_depend>szn_msgs</exec_depend>
  <exec_depend>szn_util</exec_depend>
  <exec_depend>szn_perception</exec_depend>
  <exec_depend>szn_planner</exec_depend>
  <!-- the scenes start the world and the low level from their launch files -->
  <exec_depend>szn_lowlevel</exec_depend>
  <exec_depend>szn_sim</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
