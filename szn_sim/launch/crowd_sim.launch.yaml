# ROS 2 launch file (YAML format) of the crowd_sim node: simulated pedestrians published
# like mocap on /mocap/pedestrians (its scene: crowd_sim.yaml's scenario parameter).
#   ros2 launch szn_sim crowd_sim.launch.yaml use_sim_time:=true
# world.launch.yaml and the scenes of `szn launch` (szn_bringup/scenes/*.yaml)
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
      description: ROS namespace of the node (its parameter file is keyed /**/crowd_sim)
  - node:
      pkg: szn_sim
      exec: crowd_sim
      name: crowd_sim
      namespace: $(var namespace)
      output: screen
      param:
        - from: $(find-pkg-share szn_sim)/config/crowd_sim.yaml
        - name: use_sim_time
          value: $(var use_sim_time)
