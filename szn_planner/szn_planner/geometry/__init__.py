"""Zonotope geometry shared by the networks' losses and the planner."""
