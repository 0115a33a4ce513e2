"""Bringing the stack up: the scenes ``szn launch`` runs (``scenes/``), the onboard launch
files (``launch/``), the shipped bags (``bags/``) and the onboard one-process runner."""
