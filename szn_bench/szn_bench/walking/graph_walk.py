"""Graph-mode walking runs: the ``digit_bridge`` (lockstep) and ``lowlevel_controller`` nodes
in one process, with a stand-in planner node that answers each ``LipState`` with the
condition's next ``StepCommand``. Ground truth (falls, saturation) is read from the
bridge's simulator; everything the controller sees travels over ROS topics."""
from __future__ import annotations

import itertools
import math
import os
import time
from typing import Callable

import numpy as np

from szn_bench.walking.walk_test import FALL_COM_HEIGHT, FALL_TILT, Condition, Record, tilt

_RUNS = itertools.count()
RESPONSE_TIMEOUT = 30.0    # wall seconds without a touchdown before a run is abandoned [s]


def run_condition_graph(cond: Condition, params=None,
                        on_step: Callable[[int], None] | None = None,
                        extra_parameters: dict | None = None) -> Record:
    """Walk one condition through the node graph (lockstep, deterministic).

    ``params`` is accepted for symmetry with the in-process runner and must be None: the
    controller node reads its parameters from ROS."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter import Parameter
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from geometry_msgs.msg import Vector3Stamped

    from szn_lowlevel.lowlevel_node import LowLevelController
    from szn_msgs.msg import Footstep, LipState, StepCommand as StepCommandMsg
    from szn_sim.bridge_node import DigitBridge

    if params is not None:
        raise ValueError('graph mode takes the controller parameters from ROS')
    reliable = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    command_qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)
    rec = Record(cond.name, mode='graph')
    context = rclpy.Context()
    rclpy.init(context=context)
    nodes = []
    try:
        # the stand-in planner below is the node whose commands the low level executes
        overrides = [Parameter(k, value=v) for k, v in
                     {'planner_node': 'walk_test_planner', **(extra_parameters or {})}.items()]
        # a namespace of our own: other graphs on this host must not cross-talk with ours
        ns = f'/walk_test_{os.getpid()}_{next(_RUNS)}'
        bridge = DigitBridge(context=context, namespace=ns,
                             parameter_overrides=[Parameter('mode', value='lockstep'),
                                                  Parameter('publish_clock', value=False)])
        controller = LowLevelController(context=context, namespace=ns,
                                        parameter_overrides=overrides)
        io = rclpy.create_node('walk_test_planner', context=context, namespace=ns)
        nodes = [bridge, controller, io]
        cmd_pub = io.create_publisher(StepCommandMsg, 'planner/step_command', command_qos)
        push_pub = io.create_publisher(Vector3Stamped, 'sim/push', 10)
        feet: dict[int, Footstep] = {}
        state = {'theta': 0.0, 'since': 0, 'turn': -1, 'last_cmd': None, 'push_at': None,
                 'done': False, 'k': -1}

        def send(k: int, lip: LipState | None) -> None:
            c = cond.command(k)
            msg = StepCommandMsg(step_index=k, sagittal_velocity=float(c.sagittal_velocity),
                                 lateral_velocity=float(c.lateral_velocity),
                                 heading_change=float(c.heading_change), step_duration=0.4,
                                 step_width=0.4)
            if lip is not None:
                msg.header.stamp = lip.header.stamp
                msg.lip_state_stamp = lip.header.stamp
                msg.stance_foot = 1 - lip.stance_foot
            msg.header.frame_id = 'world'
            cmd_pub.publish(msg)

        def on_foot(msg: Footstep) -> None:
            feet[msg.step_index] = msg

        def on_lip(msg: LipState) -> None:
            k = msg.step_index
            state['k'] = k
            send(k + 1, msg)         # latched at the next touchdown, for step k + 1
            if k == 0:
                return
            prev = cond.command(k - 1)
            state['theta'] += prev.heading_change
            last = state['last_cmd']
            if last is None or (prev.sagittal_velocity, prev.lateral_velocity) != last:
                state['since'] = 0
            state['last_cmd'] = (prev.sagittal_velocity, prev.lateral_velocity)
            if prev.heading_change != 0.0 and state['turn'] < 0:
                state['turn'] = 0
            t = msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec
            rec.touchdown_t.append(t)
            rec.velocity.append(msg.sagittal_velocity)
            rec.velocity_cmd.append(prev.sagittal_velocity)
            rec.lateral_velocity.append(msg.lateral_velocity)
            rec.lateral_velocity_cmd.append(prev.lateral_velocity)
            rec.heading_change_cmd.append(prev.heading_change)
            rec.heading.append(msg.heading)
            rec.heading_ref.append(math.remainder(state['theta'], 2 * math.pi))
            rec.com.append([msg.x, msg.y, float('nan')])
            f = feet.get(k)
            rec.foot.append([f.position.x, f.position.y, f.yaw, f.side] if f is not None
                            else [float('nan')] * 4)
            rec.contact_delay.append(float('nan'))
            rec.changed.append(state['since'])
            rec.turning_since.append(state['turn'])
            state['since'] += 1
            if state['turn'] >= 0:
                state['turn'] += 1
            if cond.push is not None and k == cond.push[0]:
                state['push_at'] = t + 0.2
            if on_step is not None:
                on_step(k)
            if k >= cond.steps:
                state['done'] = True

        # the footstep is published just before the LipState of the same touchdown
        io.create_subscription(Footstep, 'robot/footsteps', on_foot, reliable)
        io.create_subscription(LipState, 'robot/lip_state', on_lip, reliable)
        executor = SingleThreadedExecutor(context=context)
        for n in nodes:
            executor.add_node(n)
        send(0, None)
        t_wall = time.perf_counter()
        last_progress, last_k = time.monotonic(), -1
        while not state['done']:
            executor.spin_once(timeout_sec=0.05)
            sim = bridge.sim
            if state['push_at'] is not None and sim.data.time >= state['push_at']:
                c, s = math.cos(state['theta']), math.sin(state['theta'])
                px, py = cond.push[1]
                push = Vector3Stamped()
                push.header.frame_id = 'world'
                push.vector.x, push.vector.y = c * px - s * py, s * px + c * py
                push_pub.publish(push)
                rec.push_step = cond.push[0]
                state['push_at'] = None
            com, _ = sim.com()
            roll, pitch = tilt(sim.state())
            if com[2] < FALL_COM_HEIGHT or abs(roll) > FALL_TILT or abs(pitch) > FALL_TILT:
                rec.fell, rec.fall_time = True, float(sim.data.time)
                break
            if state['k'] != last_k:
                last_k, last_progress = state['k'], time.monotonic()
            elif time.monotonic() - last_progress > RESPONSE_TIMEOUT:
                raise TimeoutError(f'{cond.name}: no touchdown for {RESPONSE_TIMEOUT:.0f} s')
        rec.wall_time = time.perf_counter() - t_wall
        rec.sim_time = float(bridge.sim.data.time)
        rec.saturation_fraction = bridge.sim.saturated_ticks / max(bridge.sim.ticks, 1)
        executor.shutdown()
    finally:
        for n in nodes:
            n.destroy_node()
        rclpy.try_shutdown(context=context)
    return rec


def touchdown_array(rec: Record) -> np.ndarray:
    """Touchdown times [s] of a record (for tests)."""
    return np.asarray(rec.touchdown_t, float)
