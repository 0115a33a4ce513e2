<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>szn_bench</name>
  <version>0.1.0</version>
  <description>
    Experiment harnesses of the SZN-MPC stack: the navigation benchmark (ROM level and the MuJoCo robot), the walking benchmark and robot-envelope search, the model-error GP fit, the safety metrics, tracker and bag benchmarks.
  </description>
  <maintainer email="maintainers@szn-mpc.dev">SZN-MPC maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>szn_msgs</exec_depend>
  <exec_depend>szn_util</exec_depend>
  <exec_depend>szn_description</exec_depend>
  <exec_depend>szn_perception</exec_depend>
  <exec_depend>szn_planner</exec_depend>
  <exec_depend>szn_lowlevel</exec_depend>
  <exec_depend>szn_sim</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-sklearn</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- mujoco, pysocialforce, pyrvo, scikit-learn and ray (only for the ray option) come from PyPI:
       requirements.txt pins them -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
