"""The console entry points of szn_planner's nodes: each installs the stop handlers
(:mod:`szn_util.stop`) before it imports its node's module, so that a Ctrl-C at any moment
of the start, imports included, ends the process at once with exit code 0."""
from szn_util.stop import node_entry

szn_prediction = node_entry('szn_planner.prediction_node', 'szn_prediction')
szn_mpc = node_entry('szn_planner.mpc_node', 'szn_mpc')
