<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>szn_sim</name>
  <version>0.1.0</version>
  <description>
    Simulation: reactive pedestrian crowds (social force, ORCA, dataset replay) and the MuJoCo Digit-like robot bridge.
  </description>
  <maintainer email="maintainers@szn-mpc.dev">SZN-MPC maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <!-- ros2 launch of the YAML launch files in share/<pkg>/launch (apt installs) -->
  <exec_depend>ros2launch</exec_depend>
  <exec_depend>szn_msgs</exec_depend>
  <exec_depend>szn_util</exec_depend>
  <exec_depend>szn_description</exec_depend>
  <exec_depend>szn_planner</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <!-- pip only (pinned in requirements.txt): pysocialforce (numba), pyrvo, mujoco -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
