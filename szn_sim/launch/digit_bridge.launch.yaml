# ROS 2 launch file (YAML format) of the digit_bridge node: the MuJoCo Digit-like robot,
# joint commands in, joint states, odometry and (it is the simulation's clock) /clock out.
#   ros2 launch szn_sim digit_bridge.launch.yaml mode:=realtime viewer:=true
# world.launch.yaml and the scenes of `szn launch` (szn_bringup/scenes/*.yaml)
# include this file: it is the one description of how the node is started
# (szn_cli/szn_cli/launch/ros_format.py reads it for szn launch).
launch:
  - arg:
      name: namespace
      default: ''
      description: ROS namespace of the node (its parameter file is keyed /**/digit_bridge)
  - arg:
      name: mode
      default: lockstep
      description: lockstep (waits for every joint command, deterministic) or realtime
  - arg:
      name: viewer
      default: 'false'
      description: open the MuJoCo viewer (needs a display)
  - node:
      pkg: szn_sim
      exec: digit_bridge
      name: digit_bridge
      namespace: $(var namespace)
      output: screen
      param:
        - from: $(find-pkg-share szn_sim)/config/digit_bridge.yaml
        # the bridge publishes the simulated time, so it runs on the wall clock itself
        - name: use_sim_time
          value: false
        - name: mode
          value: $(var mode)
        - name: viewer
          value: $(var viewer)
        - name: publish_clock
          value: true
