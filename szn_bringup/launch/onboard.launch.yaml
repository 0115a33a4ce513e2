# ROS 2 launch file (YAML format) of the onboard navigation graph: pedestrian_tracker
# (szn_perception), szn_prediction and szn_mpc. In: /mocap/pedestrians (PoseArray),
# /robot/lip_state (the touchdowns), /goal_pose; out: /planner/step_command.
#   ros2 launch szn_bringup onboard.launch.yaml use_sim_time:=true
# The low level that walks the commands also runs on the robot, but is its own launch
# file (szn_lowlevel lowlevel_controller.launch.yaml): it is bound to the robot's joints
# (the simulator's, or the hardware's), while this graph runs the same against the
# simulator, the robot or a recorded bag (szn_bringup/scenes/replay_mocap.yaml replays mocap through
# it with no low level). The scenes of `szn launch` (szn_bringup/scenes/*.yaml) include this file.
launch:
  - arg:
      name: use_sim_time
      default: 'false'
      description: the nodes on the /clock topic's time (true in simulation and replays)
  - arg:
      name: namespace
      default: ''
      description: ROS namespace of the three nodes
  - include:
      file: $(find-pkg-share szn_perception)/launch/pedestrian_tracker.launch.yaml
      arg:
        - name: use_sim_time
          value: $(var use_sim_time)
        - name: namespace
          value: $(var namespace)
  - include:
      file: $(find-pkg-share szn_planner)/launch/szn_prediction.launch.yaml
      arg:
        - name: use_sim_time
          value: $(var use_sim_time)
        - name: namespace
          value: $(var namespace)
  - include:
      file: $(find-pkg-share szn_planner)/launch/szn_mpc.launch.yaml
      arg:
        - name: use_sim_time
          value: $(var use_sim_time)
        - name: namespace
          value: $(var namespace)
