<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>szn_planner</name>
  <version>0.1.0</version>
  <description>
    SZN-MPC planning: the Social Zonotope Network (PPN and ESN, one forward pass for torch,
    numpy and CasADi), its training and evaluation on ETH/UCY, zonotope geometry, the
    shipped trained weights, and the prediction node.
  </description>
  <maintainer email="maintainers@szn-mpc.dev">SZN-MPC maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <!-- ros2 launch of the YAML launch files in share/<pkg>/launch (apt installs) -->
  <exec_depend>ros2launch</exec_depend>
  <exec_depend>szn_msgs</exec_depend>
  <exec_depend>action_msgs</exec_depend>
  <exec_depend>szn_util</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-threadpoolctl</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>

  <exec_depend>szn_description</exec_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
