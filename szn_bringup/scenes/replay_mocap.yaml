# The onboard perception + prediction + planner on a recorded mocap bag (no robot, no
# crowd): the bag supplies the pedestrian detections, the touchdowns (LipState) and the
# goal, and its clock (`szn bag play --clock`) is the graph's time.
#   szn launch szn_bringup/scenes/replay_mocap.yaml &
#   szn bag play szn_bringup/bags/mocap_crowd30.mcap --clock --wait-for-subscribers 10 \
#       --topics /mocap/pedestrians /robot/lip_state /goal_pose
# Replays are deterministic: the tracker queues up to 50 mocap messages (0.5 s of the
# bag's 100 Hz) while it is busy (with the sensor-data profile's 5, a 50 ms stall of the
# process on a loaded machine lost one whole frame, every track moved by up to 1e-4 m and
# 0.03 m/s, and one replay in about ten passed a person otherwise from there on); it
# snapshots at the bag's touchdowns and waits up
# to 0.3 s (steady clock) for the detection that follows each (well inside the planner's
# 1 s wait for the prediction: in a mocap silence every snapshot waits the whole 0.3 s,
# and the prediction and the solve come after it); the prediction waits up to 1 s for
# the touchdown's LipState and the plan made at the touchdown before (without the wait,
# a planner slower than one step on a loaded machine would leave the prediction
# conditioned on an older plan); the planner waits for the track snapshot of each
# prediction (szn_mpc does by default: two replays on a loaded machine, one of which took
# a prediction without its tracks, passed a person on opposite sides), waits up to 1 s of
# bag time for each touchdown's prediction and has a 10 s solve budget (wall time; the
# robot's 0.2 s would make a loaded machine's replay differ); and the prediction's
# online set calibration is off (its quantiles remember the last ~10 steps' misses, so
# any small difference between two runs persists: with it on, the two replays of the e2e
# test differed by ~1e-3 m/s from the 40th step on when the whole suite ran, not when
# the test ran alone).
description: tracker + prediction + planner on a recorded mocap bag (sim time from the bag)
use_sim_time: true
include:
  - package://szn_bringup/launch/onboard.launch.yaml        # tracker, prediction, planner
set:
  pedestrian_tracker: {snapshot_wait: 0.3, mocap_queue_depth: 50}
  szn_prediction: {calibration_coverage: 0.0, input_wait: 1.0}
  # the bag player publishes the touchdowns: the planner's trusted source of them
  szn_mpc: {time_budget: 10.0, prediction_timeout: 1.0, lowlevel_node: szn_bag_player}
node_options:                    # not restarted: a replay with a crash in it is no replay
  pedestrian_tracker: {respawn: false}
  szn_prediction: {respawn: false}
  szn_mpc: {respawn: false}
