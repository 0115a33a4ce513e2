# ROS 2 launch file (YAML format) of the onboard navigation graph in ONE process: the
# nodes of onboard.launch.yaml (pedestrian_tracker, szn_prediction, szn_mpc; same names,
# parameter files, topics) spun by one executor in the onboard_process executable, which
# saves the CPU that three processes spend on their own (szn_bringup/scenes/README.md,
# "Latency and CPU"). The alternative to onboard.launch.yaml, not an addition to it.
#   ros2 launch szn_bringup onboard_process.launch.yaml use_sim_time:=true
# The node entry has no name: launch would pass -r __node:=NAME, which renames every
# node of a process. A -p value reaches every node that declares it.
launch:
  - arg:
      name: use_sim_time
      default: 'false'
      description: the nodes on the /clock topic's time (true in simulation and replays)
  - arg:
      name: namespace
      default: ''
      description: ROS namespace of the three nodes
  - node:
      pkg: szn_bringup
      exec: onboard_process
      namespace: $(var namespace)
      output: screen
      # back 1 s after a crash (szn launch doubles the delay after quick failures)
      respawn: 'true'                 # text: the front end reads respawn as a string
      respawn_delay: 1.0
      param:
        - from: $(find-pkg-share szn_perception)/config/pedestrian_tracker.yaml
        - from: $(find-pkg-share szn_planner)/config/szn_prediction.yaml
        - from: $(find-pkg-share szn_planner)/config/szn_mpc.yaml
        - name: use_sim_time
          value: $(var use_sim_time)
        # the tracker's best-effort mocap queue holds one walking step (0.4 s at 100 Hz):
        # its messages wait while the planner solves in the same thread (tens of ms, up
        # to the 0.2 s budget), and the default 5 would lose those beyond 50 ms
        - name: mocap_queue_depth
          value: 40
