"""pytest configuration shared by this package's tests."""
# Test isolation: this package's tests talk DDS on a ROS domain of their own (colcon tests
# the packages in parallel; no test should ever reach another package's graph or one the
# user runs). Tests that need a domain per test still set their own.
import os
os.environ['ROS_DOMAIN_ID'] = '28'
