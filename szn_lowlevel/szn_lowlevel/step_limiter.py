"""step_limiter: bounds how fast the StepCommands handed to the low level may change.

The step planner's LIP model lets the CoM velocity jump by ~0.7 m/s in one step together
with the largest heading change (15 deg); the MuJoCo robot's ALIP controller is walk-tested
with speed ramps of 0.2 m/s per step and turns of up to 0.2 rad per step. An earlier low
level fell under the larger jumps in the paper scene (v 0 -> 0.86 m/s with 0.26 rad
turns: a fall after 3 s); the current one walks them, but the limited commands keep the
walk inside the tested envelope (and gave larger clearances in the paper scene). This
node sits between the two (``planner/step_command_raw`` ->
``planner/step_command``) and limits each command relative to the previous one it sent:
``|v - v_prev| <= max_velocity_change``, ``|dtheta| <= max_heading_change``. Everything
else (stamps, step index, stance) passes unchanged; a non-finite command is dropped.
"""
from __future__ import annotations

import math

import rclpy
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

from szn_msgs.msg import StepCommand

COMMAND_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)


def limit(v: float, dtheta: float, v_prev: float, max_dv: float,
          max_dtheta: float) -> tuple[float, float]:
    """The command (v [m/s], dtheta [rad]) moved into the allowed band around v_prev."""
    v = min(max(v, v_prev - max_dv), v_prev + max_dv)
    return v, min(max(dtheta, -max_dtheta), max_dtheta)


class StepLimiter(Node):
    """Rate limiter of StepCommands (see the module docstring)."""

    def __init__(self, **kwargs) -> None:
        super().__init__('step_limiter', **kwargs)
        p = self._declare
        self.max_dv = p('max_velocity_change', 0.2, 'largest change of the commanded '
                        'sagittal velocity from one command to the next [m/s]')
        self.max_dtheta = p('max_heading_change', 0.2, 'largest commanded heading change '
                            'per step [rad]')
        self.reset_after = p('reset_after', 2.0, 'without commands for this long, ramp up '
                             'from standing again (v_prev = 0) [s]')
        self._v_prev = 0.0
        self._last: float | None = None
        self.pub = self.create_publisher(StepCommand, 'planner/step_command', COMMAND_QOS)
        self.create_subscription(StepCommand, 'planner/step_command_raw', self._on_command,
                                 COMMAND_QOS)

    def _declare(self, name: str, default, description: str):
        return self.declare_parameter(
            name, default, ParameterDescriptor(description=description)).value

    def _on_command(self, msg: StepCommand) -> None:
        if not (math.isfinite(msg.sagittal_velocity) and math.isfinite(msg.heading_change)):
            self.get_logger().warn('dropping a non-finite StepCommand', throttle_duration_sec=2.0)
            return
        now = self.get_clock().now().nanoseconds * 1e-9
        if self._last is not None and now - self._last > self.reset_after:
            self._v_prev = 0.0
        self._last = now
        v, dtheta = limit(msg.sagittal_velocity, msg.heading_change, self._v_prev,
                          self.max_dv, self.max_dtheta)
        self._v_prev = v
        msg.sagittal_velocity, msg.heading_change = v, dtheta
        self.pub.publish(msg)


def main(args=None) -> None:
    rclpy.init(args=args)
    node = None
    try:
        node = StepLimiter()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
