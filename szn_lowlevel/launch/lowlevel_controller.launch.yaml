# ROS 2 launch file (YAML format) of the lowlevel_controller node, onboard the robot: ALIP
# foot placement and joint control that walk each StepCommand.
#   ros2 launch szn_lowlevel lowlevel_controller.launch.yaml use_sim_time:=true
# The scenes of `szn launch` (szn_bringup/scenes/*.yaml), which start the
# robot side with onboard.launch.yaml (szn_bringup) beside it,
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
      description: ROS namespace of the node (its parameter file is keyed /**/lowlevel_controller)
  - node:
      pkg: szn_lowlevel
      exec: lowlevel_controller
      name: lowlevel_controller
      namespace: $(var namespace)
      output: screen
      param:
        - from: $(find-pkg-share szn_lowlevel)/config/lowlevel_controller.yaml
        - name: use_sim_time
          value: $(var use_sim_time)
