# ROS 2 launch file (YAML format) of the simulated world: the MuJoCo robot (digit_bridge,
# the graph's /clock) and the crowd (crowd_sim, pedestrians as mocap on /mocap/pedestrians).
# The robot's side runs beside it: szn_lowlevel lowlevel_controller.launch.yaml and
# szn_bringup onboard.launch.yaml, all with use_sim_time:=true.
#   ros2 launch szn_sim world.launch.yaml
# The crowd's scene is crowd_sim.yaml's (the paper's open space); the scenes of
# `szn launch` (szn_bringup/scenes/*.yaml) include this file and set their own.
launch:
  - arg:
      name: use_sim_time
      default: 'true'
      description: the crowd on the bridge's /clock (the bridge itself is the clock)
  - arg:
      name: namespace
      default: ''
      description: ROS namespace of both nodes
  - arg:
      name: mode
      default: lockstep
      description: the bridge's mode, lockstep (deterministic) or realtime
  - arg:
      name: viewer
      default: 'false'
      description: open the MuJoCo viewer (needs a display)
  - include:
      file: $(find-pkg-share szn_sim)/launch/digit_bridge.launch.yaml
      arg:
        - name: namespace
          value: $(var namespace)
        - name: mode
          value: $(var mode)
        - name: viewer
          value: $(var viewer)
  - include:
      file: $(find-pkg-share szn_sim)/launch/crowd_sim.launch.yaml
      arg:
        - name: use_sim_time
          value: $(var use_sim_time)
        - name: namespace
          value: $(var namespace)
