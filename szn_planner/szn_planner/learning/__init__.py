"""Training and evaluation of the SZN (torch)."""
