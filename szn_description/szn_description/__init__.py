"""The Digit-like robot description: the MJCF model, names, RobotState, standing pose."""
