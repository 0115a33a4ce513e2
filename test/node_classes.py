"""Every node of the graph as a class the workspace tests construct in-process:
{node name: (module, class, parameter overrides that keep construction light)}."""
NODES = {
    'lowlevel_controller': ('szn_lowlevel.lowlevel_node', 'LowLevelController', {}),
    'pedestrian_tracker': ('szn_perception.tracker_node', 'PedestrianTrackerNode', {}),
    'szn_mpc': ('szn_planner.mpc_node', 'MpcNode', {'mode': 'coupled'}),
    'szn_prediction': ('szn_planner.prediction_node', 'PredictionNode', {}),
    'crowd_sim': ('szn_sim.crowd_node', 'CrowdSimNode', {'kind': 'kinematic'}),
    'digit_bridge': ('szn_sim.bridge_node', 'DigitBridge', {'mode': 'realtime'}),
}


def construct(name: str, context, **overrides):
    """The node ``name`` in ``context`` with its light overrides (and ``overrides``)."""
    import importlib

    from rclpy.parameter import Parameter
    module, cls, light = NODES[name]
    return getattr(importlib.import_module(module), cls)(
        context=context, parameter_overrides=[Parameter(k, value=v)
                                              for k, v in {**light, **overrides}.items()])
