<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>szn_description</name>
  <version>0.1.0</version>
  <description>
    The Digit-like robot description, kept apart from the simulator and the controllers
    that use it: the MuJoCo model (MJCF, installed to share/szn_description/models), the
    joint, site and body names in the stack's joint order, the standing pose and
    RobotState (what the robot's sensors give).
  </description>
  <maintainer email="maintainers@szn-mpc.dev">SZN-MPC maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>python3-numpy</exec_depend>
  <!-- mujoco comes from PyPI: requirements.txt pins it -->

  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_index_python</test_depend>
  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
