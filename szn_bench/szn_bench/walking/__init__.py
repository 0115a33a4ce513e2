"""The walking benchmark of the Digit-like robot: the ALIP + passivity low level in MuJoCo
(in-process and as the two nodes), the robot-envelope search, fall margins and the
model-error GP fitted from walking runs."""
