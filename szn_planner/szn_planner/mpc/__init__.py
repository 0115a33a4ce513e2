"""The SZN-MPC step planners (decoupled, coupled) and the DCBF-MPC baseline, ROS-free."""
