"""onboard_process: pedestrian_tracker, szn_prediction and szn_mpc in one process.

The same three nodes as their own console scripts start (same classes, names, parameter
files keyed ``/**/<node>``, topics and services: ``ros2 node list`` and ``ros2 param``
see three nodes), spun by one executor (:func:`szn_util.node_main.spin_nodes`). One
process instead of three saves what each process pays on its own: its DDS participant
with its threads, its executor waking for the same /clock, its interpreter.

  ros2 run szn_bringup onboard_process --ros-args \\
      --params-file .../pedestrian_tracker.yaml --params-file .../szn_prediction.yaml \\
      --params-file .../szn_mpc.yaml -p use_sim_time:=true

(``ros2 launch szn_bringup onboard_process.launch.yaml`` passes the installed files.) A
``-p`` value reaches every node of the process that declares it; a value for one node
only goes in a parameter file keyed by that node's name.

The process runs on rclpy's EventsExecutor (:func:`szn_util.node_main.spin_nodes`), which
resumes a waiting coroutine at once, again and again: while a ``navigate_to_goal`` goal
is active, szn_mpc's execute callback waits for its end and the process takes a whole
core (measured: docs/results.md, "Executors"). Send goals on ``goal_pose`` to this
process, or run the three processes (``onboard.launch.yaml``; szn_mpc alone runs on the
SingleThreadedExecutor for this reason).
"""
from __future__ import annotations

from szn_perception.tracker_node import PedestrianTrackerNode
from szn_util.node_main import spin_nodes

from szn_planner.mpc_node import MpcNode
from szn_planner.prediction_node import PredictionNode
from szn_planner.threads import one_blas_thread

# in the order of the data flow; destroyed in reverse
NODES = (PedestrianTrackerNode, PredictionNode, MpcNode)


def main(args=None) -> None:
    one_blas_thread()
    spin_nodes(NODES, 'onboard_process', args)
