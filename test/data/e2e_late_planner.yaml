# The paper-scene graph in a world that does not wait (issue 23 item 5): the bridge in
# realtime mode, slowed to a quarter of real time: a steady pace this 2-core machine holds
# under load (at 1.0 its 500 Hz timer does not keep up here, so the pace would follow the
# load); the world still never waits for an answer. One person
# walking straight at the robot who ignores it. test/test_e2e_late_planner.py stops the
# planner (SIGSTOP) for 3 s of graph time while the person comes: the low level must
# walk the braking branch of the last command, not that command again.
extends: ../../szn_bringup/scenes/paper_scene.yaml
description: e2e test, realtime world, a person walking at the robot, the planner stopped
goal: {position: [7.0, 0.0], frame_id: world, tolerance: 0.4}
scenario: e2e_late_planner_walkers.yaml
duration: 14.0
set:
  digit_bridge: {mode: realtime, real_time_factor: 0.25}
  lowlevel_controller: {wait_for_step_command: false}
  crowd_sim: {kind: kinematic, robot_start: [0.0, 0.0], robot_visible: false,
              step_on_odometry: false}
  pedestrian_tracker: {snapshot_wait: 0.02}
  szn_prediction: {input_wait: 0.0}
  szn_mpc: {time_budget: 0.3}
