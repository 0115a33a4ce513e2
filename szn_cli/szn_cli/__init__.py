"""The `szn` command line of the SZN-MPC bipedal social navigation stack."""
