# szn_bringup/scenes/replay_mocap.yaml with the three onboard nodes in one process (onboard_process,
# szn_bringup's onboard_process.launch.yaml): the same nodes, names and parameters.
#   szn launch szn_bringup/scenes/replay_mocap_one_process.yaml &
#   szn bag play szn_bringup/bags/mocap_crowd30.mcap --clock --wait-for-subscribers 10 \
#       --topics /mocap/pedestrians /robot/lip_state /goal_pose
# One executor spins the three nodes, so the tracker takes no detection while a solve
# runs (30-70 ms here): the queue of 50 holds them.
# The overrides of replay_mocap.yaml are -p values of the process: each reaches the node
# that declares it (snapshot_wait and mocap_queue_depth the tracker, calibration_coverage
# and input_wait szn_prediction, the other three szn_mpc).
description: tracker + prediction + planner in one process on a recorded mocap bag
use_sim_time: true
include:
  - package://szn_bringup/launch/onboard_process.launch.yaml
set:
  # the bag player publishes the touchdowns: the planner's trusted source of them
  onboard_process: {snapshot_wait: 0.3, mocap_queue_depth: 50, calibration_coverage: 0.0,
                    input_wait: 1.0, time_budget: 10.0, prediction_timeout: 1.0, lowlevel_node: szn_bag_player}
node_options:                    # not restarted: a replay with a crash in it is no replay
  onboard_process: {respawn: false}
