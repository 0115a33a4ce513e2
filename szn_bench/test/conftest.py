"""pytest configuration shared by this package's tests."""
# Test isolation: this package's tests talk DDS on a ROS domain of their own (colcon tests
# the packages in parallel, and one package's LipStates reached another's planner node;
# nor should a test ever reach a graph the user runs). Tests that need a domain per test
# still set their own.
import os
os.environ['ROS_DOMAIN_ID'] = '29'
