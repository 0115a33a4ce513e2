"""Pedestrian perception for SZN-MPC: the tracker core and the pedestrian_tracker node."""
