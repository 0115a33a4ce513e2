<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>szn_cli</name>
  <version>0.1.0</version>
  <description>
    The `szn` command line of the SZN-MPC stack: one entry point whose subcommands
    (doctor, train, eval, bench, walk-test, run, launch, bag, plot) are contributed by the
    workspace's packages through the `szn.commands` entry-point group.
  </description>
  <maintainer email="maintainers@szn-mpc.dev">SZN-MPC maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <!-- mcap, mcap-ros2-support, zstandard: pinned in requirements.txt (PyPI) -->
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>szn_msgs</exec_depend>
  <exec_depend>action_msgs</exec_depend>
  <exec_depend>szn_util</exec_depend>

  <exec_depend>szn_planner</exec_depend>
  <exec_depend>szn_bench</exec_depend>
  <test_depend>python3-mcap-ros2-support</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>std_msgs</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
