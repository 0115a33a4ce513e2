"""Simulation for SZN-MPC: reactive pedestrian crowds and the MuJoCo Digit-like robot bridge."""
