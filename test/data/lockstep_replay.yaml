# Two runs of this lockstep scene must give identical trajectories (test/test_e2e_lockstep.py):
# the e2e graph (MuJoCo robot in lockstep, ORCA crowd that sees the robot) with five
# pedestrians, two of them walking at the robot.
extends: e2e_launch.yaml
description: lockstep replay test, 3 m to the goal past five pedestrians, ORCA crowd
scenario: lockstep_walkers.yaml
duration: 12.0
