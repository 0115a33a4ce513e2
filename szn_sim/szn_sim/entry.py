"""The console entry points of szn_sim's nodes: each installs the stop handlers
(:mod:`szn_util.stop`) before it imports its node's module, so that a Ctrl-C at any moment
of the start, imports included, ends the process at once with exit code 0."""
from szn_util.stop import node_entry

crowd_sim = node_entry('szn_sim.crowd_node', 'crowd_sim')
digit_bridge = node_entry('szn_sim.bridge_node', 'digit_bridge')
