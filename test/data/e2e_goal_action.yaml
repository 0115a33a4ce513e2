# The e2e scene without a goal of its own: test/test_e2e_goal_action.py sends its goals
# through the planner's navigate_to_goal action (a refused one, one reached 1.2 m ahead,
# one cancelled on the way) and stops the launcher itself.
extends: e2e_launch.yaml
description: e2e test, goals from an ActionClient
goal: null
duration: 25.0
