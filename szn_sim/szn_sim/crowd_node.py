"""crowd_sim: a benchmark crowd published like a motion-capture system.

Steps a :mod:`szn_sim.crowd` crowd (social force, ORCA or the UNIV replay) in fixed
``crowd_dt`` increments of the node's clock, so that with ``use_sim_time`` (the bridge's
/clock in lockstep, or a bag's) the crowd advances by simulated time, not wall time.
Publishes the pedestrians as an anonymous ``geometry_msgs/PoseArray`` on
``mocap/pedestrians`` at ``rate`` with Gaussian noise, per-pedestrian and whole-frame
dropout, stamped with the time of the crowd state; the noise, the dropouts and the
shuffling are live parameters (fault injection in a running graph). In visible mode the
pedestrians react to the robot pose from ``robot/odom`` (nav_msgs/Odometry); in invisible
mode (and always for a replay) they ignore it.
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from geometry_msgs.msg import Pose, PoseArray
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from rclpy.time import Time

from szn_util.node_main import spin_node
from szn_util.node_parameters import NodeParameters
from szn_util.parameters import Param

from .crowd import CROWD_KINDS, load_scenario, make_crowd
from .crowd.scene import placement_warnings


def yaw_of(q) -> float:
    """Heading [rad] of a geometry_msgs/Quaternion (rotation about world z)."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


CROWD_PARAMETERS = (
    Param('kind', 'social_force', 'crowd model', choices=tuple(CROWD_KINDS)),
    Param('scenario', 'paper_open_space', 'scenario YAML: a path, or the name of one in '
          'szn_sim/config/scenarios'),
    Param('n_pedestrians', 30, 'pedestrians of a random scene (a scripted scenario brings '
          'its own)', (0, 10000)),
    Param('robot_visible', True, 'pedestrians react to the robot (replay: never)'),
    Param('seed', 0, 'seed of the crowd, the robot start (if sampled) and the noise',
          (0, 2 ** 31 - 1)),
    Param('robot_start', [math.nan, math.nan], 'robot start [x, y] for the spawn clearance '
          "[m]; NaN: the scenario's, or sampled from seed"),
    Param('rate', 20.0, 'PoseArray publish rate [Hz] (of the node clock)', (0.1, 1000.0)),
    Param('crowd_dt', 0.05, 'crowd step [s] of the node clock', (1e-3, 1.0)),
    Param('position_noise', 0.01, 'std of the Gaussian noise on each published position [m]',
          (0.0, 10.0), live=True),
    Param('detection_dropout', 0.0, 'probability that a pedestrian is missing from a '
          'message', (0.0, 1.0), live=True),
    Param('frame_dropout', 0.0, 'probability that a whole message is not sent', (0.0, 1.0),
          live=True),
    Param('shuffle', True, 'publish the pedestrians in random order (anonymous detections)',
          live=True),
    Param('frame_id', 'world', 'frame of the published poses'),
    Param('max_catch_up', 1.0, 'a clock jump longer than this [s] is skipped, not simulated',
          (1e-3, 1e6)),
    Param('data_dir', '', 'ETH/UCY folder for replay; empty: $SZN_DATA_DIR, else the shared '
          'datasets'),
)


class CrowdSimNode(Node):
    """Thin ROS wrapper around :func:`szn_sim.crowd.make_crowd`."""

    def __init__(self, **kwargs) -> None:
        super().__init__('crowd_sim', **kwargs)
        self.params = NodeParameters(self, CROWD_PARAMETERS)
        v = self.params.values
        kind, scenario, n = v['kind'], v['scenario'], v['n_pedestrians']
        visible, seed, start, rate = v['robot_visible'], v['seed'], v['robot_start'], v['rate']
        self.crowd_dt = v['crowd_dt']
        self.frame_id = v['frame_id']
        self.max_catch_up = v['max_catch_up']
        data_dir = v['data_dir']
        scene = load_scenario(scenario)
        if len(start) != 2:
            raise ValueError(f'parameter robot_start must be [x, y], got {list(start)}')
        if all(math.isfinite(v) for v in start):
            scene = replace(scene, robot_start=(float(start[0]), float(start[1])))
        for warning in placement_warnings(scene):
            self.get_logger().warning(f'scenario {scene.name!r}: {warning}')
        if kind == 'replay' and visible:
            self.get_logger().warn('replay is non-reactive: the robot is invisible to it')
            visible = False
        if scene.scripted and n not in (0, len(scene.pedestrians)):
            self.get_logger().info(f'scenario {scene.name!r} scripts its '
                                   f'{len(scene.pedestrians)} pedestrians: n_pedestrians '
                                   f'{n} does not apply')
        params = {'data_dir': data_dir or None} if kind == 'replay' else {}
        self.crowd = make_crowd(kind, None if scene.scripted else n,
                                np.random.default_rng(seed), scene, visible, **params)
        self.noise_rng = np.random.default_rng([seed, 1])  # independent of the crowd's
        self._robot: tuple[np.ndarray, np.ndarray] | None = None
        self._t: float | None = None  # node-clock time of the crowd state [s]
        self.pub = self.create_publisher(PoseArray, 'mocap/pedestrians', qos_profile_sensor_data)
        self.create_subscription(Odometry, 'robot/odom', self._on_odom, qos_profile_sensor_data)
        self.create_timer(1.0 / rate, self._tick)
        self.get_logger().info(
            f'{kind} crowd of {len(self.crowd.ids)} in {scene.name!r}, robot '
            f'{"visible" if visible else "invisible"}, start {self.crowd.scene.robot_start}, '
            f'goal {scene.robot_goal}')

    # the live detection faults, as of the last published frame
    @property
    def noise(self) -> float:
        return self.params['position_noise']

    @property
    def dropout(self) -> float:
        return self.params['detection_dropout']

    @property
    def frame_dropout(self) -> float:
        return self.params['frame_dropout']

    @property
    def shuffle(self) -> bool:
        return self.params['shuffle']

    def _on_odom(self, msg: Odometry) -> None:
        pose, twist = msg.pose.pose, msg.twist.twist
        p = np.array([pose.position.x, pose.position.y])
        v = np.array([twist.linear.x, twist.linear.y])
        if not (np.all(np.isfinite(p)) and np.all(np.isfinite(v))):
            self.get_logger().warn('ignoring an Odometry with a non-finite pose or twist',
                                   throttle_duration_sec=5.0)
            return
        if msg.child_frame_id not in ('', self.frame_id):
            # nav_msgs/Odometry gives the twist in the child (body) frame: rotate to world.
            c, s = math.cos(yaw_of(pose.orientation)), math.sin(yaw_of(pose.orientation))
            v = np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])
        self._robot = (p, v)

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _tick(self) -> None:
        self.params.take()                 # live noise and dropout, from this frame on
        now = self._now()
        if self._t is None:
            self._t = now
        elif now < self._t - self.crowd_dt:
            self.get_logger().warn(f'the clock went back {self._t - now:.2f} s: holding the '
                                   'crowd and restarting its clock', throttle_duration_sec=5.0)
            self._t = now
        elif now - self._t > self.max_catch_up:
            self.get_logger().warn(f'the clock jumped {now - self._t:.2f} s: skipping ahead',
                                   throttle_duration_sec=5.0)
            self._t = now - self.max_catch_up
        robot = self._robot
        while now - self._t >= self.crowd_dt - 1e-9:
            if robot is None:
                self.crowd.step(self.crowd_dt)
            else:
                self.crowd.step(self.crowd_dt, robot[0], robot[1])
                robot = (robot[0] + self.crowd_dt * robot[1], robot[1])
            self._t += self.crowd_dt
        if self.noise_rng.random() < self.frame_dropout:
            return
        self.pub.publish(self.measurement())

    def measurement(self) -> PoseArray:
        """The current crowd as a noisy, anonymous PoseArray stamped with its time."""
        pos, vel = self.crowd.positions, self.crowd.velocities
        keep = self.noise_rng.random(len(pos)) >= self.dropout
        pos = pos[keep] + self.noise_rng.normal(0.0, self.noise, size=(int(keep.sum()), 2))
        vel = vel[keep]
        order = self.noise_rng.permutation(len(pos)) if self.shuffle else np.arange(len(pos))
        msg = PoseArray()
        msg.header.frame_id = self.frame_id
        msg.header.stamp = Time(nanoseconds=int(round(self._t * 1e9))).to_msg()
        for i in order:
            pose = Pose()
            pose.position.x, pose.position.y = float(pos[i, 0]), float(pos[i, 1])
            yaw = math.atan2(vel[i, 1], vel[i, 0]) if np.hypot(*vel[i]) > 0.05 else 0.0
            pose.orientation.z, pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            msg.poses.append(pose)
        return msg


def main(args=None) -> None:
    spin_node(CrowdSimNode, 'crowd_sim', args)
