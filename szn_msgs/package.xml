<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>szn_msgs</name>
  <version>0.1.0</version>
  <description>
    Interfaces of the SZN-MPC bipedal social navigation stack: 2-D zonotopes and their
    sequences, pedestrian tracks and predictions, the step-to-step LIP state, step
    commands, footstep plans, planner status and joint commands; the NavigateToGoal
    action.
  </description>
  <maintainer email="maintainers@szn-mpc.dev">SZN-MPC maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>action_msgs</depend>

  <exec_depend>rosidl_default_runtime</exec_depend>

  <test_depend>ament_cmake_pytest</test_depend>
  <test_depend>rclpy</test_depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
