"""`szn` subcommands contributed by szn_planner."""
