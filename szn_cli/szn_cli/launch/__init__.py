"""`szn launch`: launch files (spec), process supervision, the run monitor and its stats."""
