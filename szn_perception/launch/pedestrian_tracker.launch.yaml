# ROS 2 launch file (YAML format) of the pedestrian_tracker node: anonymous mocap detections
# to one PedestrianTrackArray per walking step.
#   ros2 launch szn_perception pedestrian_tracker.launch.yaml use_sim_time:=true
# onboard.launch.yaml (szn_bringup) and the scenes of `szn launch` (szn_bringup/scenes/*.yaml)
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
      description: ROS namespace of the node (its parameter file is keyed /**/pedestrian_tracker)
  - node:
      pkg: szn_perception
      exec: pedestrian_tracker
      name: pedestrian_tracker
      namespace: $(var namespace)
      output: screen
      # back 1 s after a crash (szn launch doubles the delay after quick failures)
      respawn: 'true'                 # text: the front end reads respawn as a string
      respawn_delay: 1.0
      param:
        - from: $(find-pkg-share szn_perception)/config/pedestrian_tracker.yaml
        - name: use_sim_time
          value: $(var use_sim_time)
