"""SZN-MPC planning: the Social Zonotope Network, zonotope geometry and the step planner.

Everything in this package except the ``*_node`` modules is ROS-free.
"""
