# ROS 2 launch file (YAML format) of the szn_mpc node: the SZN-MPC step planner, one
# StepCommand per touchdown toward /goal_pose.
#   ros2 launch szn_planner szn_mpc.launch.yaml use_sim_time:=true
# onboard.launch.yaml and the scenes of `szn launch` (szn_bringup/scenes/*.yaml)
# include this file: it is the one description of how the node is started
# (szn_cli/szn_cli/launch/ros_format.py reads it for szn launch).
launch:
  - arg:
      name: use_sim_time
      default: 'false'
      description: the node on the /clock topic's time (true in simulation and replays)
  - arg:
      name: namespace
      default: ''
      description: ROS namespace of the node (its parameter file is keyed /**/szn_mpc)
  - node:
      pkg: szn_planner
      exec: szn_mpc
      name: szn_mpc
      namespace: $(var namespace)
      output: screen
      # back 1 s after a crash (szn launch doubles the delay after quick failures)
      respawn: 'true'                 # text: the front end reads respawn as a string
      respawn_delay: 1.0
      param:
        - from: $(find-pkg-share szn_planner)/config/szn_mpc.yaml
        - name: use_sim_time
          value: $(var use_sim_time)
