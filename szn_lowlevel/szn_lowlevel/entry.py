"""The console entry points of szn_lowlevel's nodes: each installs the stop handlers
(:mod:`szn_util.stop`) before it imports its node's module, so that a Ctrl-C at any moment
of the start, imports included, ends the process at once with exit code 0."""
from szn_util.stop import node_entry

lowlevel_controller = node_entry('szn_lowlevel.lowlevel_node', 'lowlevel_controller')
