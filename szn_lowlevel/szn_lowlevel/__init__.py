"""Low-level walking control: ALIP foot placement and passivity-based full-body control."""
