"""The ROM-level planner benchmark (paper Experiment 2): trials, metrics, figures."""
