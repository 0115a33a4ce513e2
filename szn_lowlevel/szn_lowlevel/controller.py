"""Walking controller core (ROS-free): ALIP foot placement + passivity-style full-body
control with joint PD around inverse-kinematics targets.

One ``tick(state)`` per control period (500 Hz) returns the joint command that the servo
(the simulator or the bridge, at 2 kHz) holds until the next tick.

Meaning of the commanded velocity (agrees with ``szn_planner.lip`` and
``szn_msgs/StepCommand``): ``StepCommand.sagittal_velocity`` is v_{q+1}, the CoM velocity
along the heading at the touchdown that ends step q, where it is measured and published
in ``LipState``. A foot placed during step q-1 sets the dynamics of step q, so the ALIP
placement during step q-1 already aims at L_y = m H v_{q+1} of step q's command (the
pending one: the planner sends it right after the touchdown that starts step q-1; it is
latched, with its heading change, at the touchdown that starts step q). Without a newer
command the placement holds the current one. An integrator on the touchdown velocity error
(against the velocity each foot was placed for) removes the bias that early touchdowns and
the leg dynamics leave; one on the lateral foot spacing does the same for the step width.

``StepCommand.lateral_velocity`` (vl_{q+1}) is the same on the other axis, beyond the
periodic sway: the lateral momentum target is the sway's ``alip.lateral_momentum`` plus
m H vl of the pending command. The LIP is linear, so a drift superposes on the sway: the
CoM moves k (vl_q + vl_{q+1}) across per step and the foot spacing alternates wide and
narrow by the drift the LIP implies (``alip.drift_spacing``), which is the width
integrator's target, so that it learns only the model's offset. A third integrator, on the
touchdown vl beyond the sway, removes the drift's bias like the sagittal one.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from szn_lowlevel import alip
from szn_lowlevel.kinematics import RobotModel, quat_to_mat, rot_z, yaw_of
from szn_lowlevel.swing import smooth, swing_point
from szn_description.robot import JOINT_NAMES, STANDING_HIP_HEIGHT, RobotState
from szn_util.parameters import param, validate
from szn_util.stance import LEFT, RIGHT


def wrap(angle: float) -> float:
    """Angle wrapped to (-pi, pi]."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def step_width(foot_a, yaw_a: float, foot_b, yaw_b: float) -> float:
    """Lateral spacing [m] of two footprints, across their mean yaw."""
    mean = yaw_a + 0.5 * wrap(yaw_b - yaw_a)
    d = np.asarray(foot_b)[:2] - np.asarray(foot_a)[:2]
    return abs(float(-math.sin(mean) * d[0] + math.cos(mean) * d[1]))


# what the velocity integrator learns of the foot exchange's loss without the
# feed-forward, as a share of the speed (fitted in MuJoCo, 0.8 m/s: 0.297) [-]
LOSS_SHARE = 0.37


@dataclass
class StepCommand:
    """One step's command (see the module docstring for the meaning of the velocities)."""

    sagittal_velocity: float = 0.0   # v_{q+1} [m/s]
    heading_change: float = 0.0      # theta_{q+1} - theta_q [rad]
    lateral_velocity: float = 0.0    # vl_{q+1}, to the left beyond the sway [m/s]

    def is_finite(self) -> bool:
        """Whether every field is a finite number."""
        values = (self.sagittal_velocity, self.heading_change, self.lateral_velocity)
        return all(math.isfinite(v) for v in values)


@dataclass
class Gains:
    """Joint PD gains for one leg, hip roll .. ankle roll [N m/rad], [N m s/rad]."""

    kp: tuple = (1500.0, 600.0, 1500.0, 800.0, 100.0, 50.0)
    kd: tuple = (40.0, 15.0, 40.0, 20.0, 2.0, 1.0)


@dataclass
class ControllerParams:
    """Constants of the walking controller (SI units). The fields declared with
    :func:`~szn_util.parameters.param` are ``lowlevel_controller`` parameters
    (``clearance`` is ``swing_clearance``), checked against their ranges."""

    # the model's CoM height when walking
    com_height: float = param(0.95, 'ALIP H: CoM height [m]', (0.3, 2.0))
    step_duration: float = param(0.4, 'T [s]', (0.1, 2.0))
    step_width: float = param(0.4, 'lateral foot spacing W [m]', (0.05, 1.0))
    clearance: float = param(0.10, 'swing apex above the ground [m]', (0.0, 0.5),
                             name='swing_clearance')
    hip_height: float = STANDING_HIP_HEIGHT   # torso (hip axis) height over the stance foot [m]
    start_duration: float = 0.3       # initial weight shift onto the left foot [s]
    freeze_phase: float = 0.8         # swing target frozen after this fraction of the step [-]
    max_step: float = 0.45            # |sagittal foot offset from the stance foot| bound [m]
    # lateral foot spacing bounds [m]. A side step alternates wide and narrow steps (W +- d)
    # and the model has no foot-foot contacts, so the low bound is geometry: the 0.08 m wide
    # feet keep 0.07 m between their edges (0.03 m with the toe corners of a 0.26 rad yaw
    # difference; the robot itself walked d = 0.3 m side steps at 0.085 m spacing). The
    # high one is reach: at 0.8 m, with the pelvis midway, each foot is 0.28 m outside
    # its hip (hips 0.24 m apart, 0.88 m up): the leg at 97 % of its 0.95 m, the hip roll
    # at 0.31 of its 0.6 rad. A wide step the placement asks for and does not get leaves
    # lateral momentum that the next, narrow step cannot catch either (it would cross the
    # feet): at 0.70 m a turn reversal at 0.7 m/s with the box's side step (the turn's
    # drift, v sin(dtheta), and the side step's add up) asked 0.775 m once and fell three
    # steps later (szn bench --robot-model mujoco --invisible, seed 4).
    lateral_bounds: tuple = (0.15, 0.80)
    # touchdown momentum lost at the foot exchange, as a share of the predicted touchdown
    # velocity along the step's heading: the placement asks for v_cmd + share x
    # v_touchdown, so a commanded jump is tracked in the step it is for (fitted: without it
    # the robot settles at 0.72 v_des and v_{q+1} ~ v_des - 0.3 v_q, and the integrator
    # alone needs 3 steps to relearn that after each jump; with 0.3 it stops from 0.7 m/s
    # in 2 steps within the walk-test targets). The shipped envelope is measured with 0.3
    velocity_feedforward: float = param(
        0.3, 'share of the predicted touchdown velocity the placement adds to the command '
        '(the momentum the foot exchange loses; the shipped envelope is measured with '
        '0.3; 0: the integrator alone) [-]',
        (0.0, 1.0))
    velocity_ki: float = 0.5          # velocity integrator gain per step [-]
    # beyond what the feed-forward leaves of the loss (_velocity_integral_bound) [m/s]
    velocity_integral_limit: float = 0.1
    lateral_ki: float = 0.3           # lateral (side-step) velocity integrator gain per step [-]
    lateral_integral_limit: float = 0.3    # [m/s]
    width_ki: float = 0.3             # step-width integrator gain per step [-]
    width_integral_limit: float = 0.25     # [m]
    width_error_clip: float = 0.03    # per-step width error the integrator sees, bound [m]
    stance_ankle_limit: float = 30.0  # feed-forward torque bound on the stance ankle [N m]
    land_depth: float = 0.0           # swing target ends this far below the ground [m]
    stance: Gains = field(default_factory=Gains)
    swing: Gains = field(default_factory=lambda: Gains(
        kp=(800.0, 300.0, 1000.0, 800.0, 60.0, 30.0), kd=(20.0, 8.0, 25.0, 20.0, 1.5, 0.8)))

    def __post_init__(self) -> None:
        validate(self)


@dataclass
class Touchdown:
    """What happens at a foot-contact switch: the achieved LIP state and the footstep."""

    t: float                 # touchdown time [s]
    step_index: int          # index q of the step that starts here [-]
    stance: int              # stance foot of step q (LEFT / RIGHT) [-]
    com: np.ndarray          # CoM position [m] (world)
    com_vel: np.ndarray      # CoM velocity [m/s] (world)
    velocity: float          # CoM velocity along the ended step's heading, v_q [m/s]
    lateral_velocity: float  # CoM velocity left of it beyond the periodic sway, vl_q [m/s]
    heading: float           # torso heading theta_q [rad]
    foot: np.ndarray         # new stance foot position [m] (world)
    foot_yaw: float          # new stance foot yaw [rad]
    command: StepCommand     # command latched for step q


@dataclass
class JointTargets:
    """A joint command: tau = effort + kp (position - q) + kd (velocity - dq)."""

    effort: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    kp: np.ndarray
    kd: np.ndarray


class WalkingController:
    """ALIP + passivity walking; feed it the robot state at the control rate."""

    def __init__(self, params: ControllerParams | None = None, model_path: str | None = None):
        self.p = params or ControllerParams()
        self.model = RobotModel(model_path)
        self.mass = self.model.mass
        self.pending = StepCommand()
        self.last_targets: JointTargets | None = None
        self.started = False
        self.walking = False
        self.command = StepCommand()   # the command of the current step
        self.step_index = 0
        self.stance = LEFT
        self.theta = 0.0

    # -- interface --------------------------------------------------------------------
    def reset(self, state: RobotState) -> None:
        """Start (again) from a standing state: weight shift, then the first step."""
        self.model.update(state)
        self.t0 = state.t
        self.walking = False
        self.stance = LEFT
        self.step_index = 0
        self.command = StepCommand()
        self.v_integral = 0.0
        self._stance_placed_for: float | None = None   # v the stance foot was placed for
        self._swing_placed_for: float | None = None    # v the swing foot is being placed for
        self.w_integral = 0.0
        self.l_integral = 0.0
        # vl (beyond the sway) each foot was placed for: the previous step's stance foot
        # (so vl at the start of this step), this step's, and the swing foot's
        self._lateral_placed_for = [0.0, 0.0, 0.0]
        R = quat_to_mat(state.base_quat)
        self.theta = yaw_of(R)                     # reference heading theta_q [rad]
        self.q_ik = [state.q[:6].copy(), state.q[6:].copy()]
        self.start_base = state.base_pos.copy()
        self.swing_target = None
        self._target_for: StepCommand | None = None   # the pending command it was placed for
        self.started = True

    @property
    def next_step_index(self) -> int:
        """The step whose command is latched at the next touchdown (step 0 before walking)."""
        return self.step_index + 1 if self.walking else 0

    def placement_frozen(self, t: float) -> bool:
        """Whether at time ``t`` [s] the swing foot's target is frozen: the pending
        command no longer moves the foot that sets the next step's velocity."""
        return self.walking and (t - self.t_step) / self.p.step_duration >= self.p.freeze_phase

    def set_command(self, command: StepCommand) -> None:
        """The command to latch at the next touchdown (invalid values are refused)."""
        if not command.is_finite():
            raise ValueError('step command is not finite')
        self.pending = command

    def tick(self, state: RobotState) -> tuple[JointTargets, Touchdown | None]:
        """One control period: the joint command to hold and the touchdown, if one happened
        (step 0's start, after the initial weight shift, is reported as one too). A command
        set after the touchdown of step q is latched at the next one, for step q + 1."""
        if not self.started:
            self.reset(state)
        self.model.update(state)
        event = None
        if not self.walking:
            if state.t - self.t0 < self.p.start_duration:
                return self._double_support(state), None
            # the first step starts: reported like a touchdown (step 0, left stance)
            self._begin_step(state.t)
            self.walking = True
            event = self._event(state, self.command)
        elif state.t - self.t_step >= self.p.step_duration - 1e-6:   # float time: no extra tick
            event = self._touchdown(state)
        targets = self._single_support(state)
        return targets, event

    # -- phases -----------------------------------------------------------------------
    def _begin_step(self, t: float) -> None:
        self.t_step = t
        self.command = self.pending
        sw = 1 - self.stance
        self.swing_start, R = self.model.foot_pose(sw)
        self.swing_start_yaw = yaw_of(R)
        self.swing_target = None

    def _touchdown(self, state: RobotState) -> Touchdown:
        m = self.model
        self.theta = wrap(self.theta + self.command.heading_change)
        v = m.com_vel()
        # v along the heading of the step that ends here (the stance foot's yaw), as in the
        # planner's LIP: v_{q+1} lives in step q's frame and only then turns with the
        # heading; projecting on the new heading would mix in the lateral sway in turns
        old_foot, R_old = m.foot_pose(self.stance)
        step_yaw = yaw_of(R_old)
        v_along = float(v[0] * math.cos(step_yaw) + v[1] * math.sin(step_yaw))
        v_left = self._beyond_sway(
            float(-v[0] * math.sin(step_yaw) + v[1] * math.cos(step_yaw)), self.stance)
        # integrate against the velocity the stance foot of this step was placed for (no
        # windup from a ramp: that is a change of target, not a model bias)
        vl_prev, vl_placed, vl_next = self._lateral_placed_for
        if self._stance_placed_for is not None:
            err = self._stance_placed_for - v_along
            lim = self._velocity_integral_bound(self._stance_placed_for)
            self.v_integral = float(np.clip(self.v_integral + self.p.velocity_ki * err,
                                            -lim, lim))
            # the side-step drift, likewise against the vl this stance foot was placed for
            # (both without the periodic sway)
            lim = self.p.lateral_integral_limit
            self.l_integral = float(np.clip(
                self.l_integral + self.p.lateral_ki * (vl_placed - v_left), -lim, lim))
        self._stance_placed_for = self._swing_placed_for
        self._lateral_placed_for = [vl_placed, vl_next, vl_next]
        self.stance = 1 - self.stance
        self.step_index += 1
        self._begin_step(state.t)
        foot, R = m.foot_pose(self.stance)
        width = step_width(old_foot, step_yaw, foot, yaw_of(R))
        # a side step moves the landing foot beyond the sway's spacing (wide, then narrow):
        # the spacing the LIP implies for the drift this foot was placed for is the target,
        # so that the width integrator learns only the model's offset
        drift = alip.drift_spacing(vl_prev, vl_placed, vl_next, self.p.step_duration,
                                   self.p.com_height)
        expected = self.p.step_width + (drift if self.stance == LEFT else -drift)
        lim = self.p.width_integral_limit
        # the integrator learns the model's width offset, not the deliberate wide or narrow
        # steps that reject a push: each step's error counts at most width_error_clip
        err_w = float(np.clip(expected - width, -self.p.width_error_clip,
                              self.p.width_error_clip))
        self.w_integral = float(np.clip(self.w_integral + self.p.width_ki * err_w, -lim, lim))
        return self._event(state, self.command, v_along, v_left)

    def _velocity_integral_bound(self, v_placed: float) -> float:
        """The bound [m/s] of the velocity integrator at the speed a foot was placed for:
        the share of the foot exchange's loss the feed-forward leaves (without it the
        integrator learns 0.37 v; with 0.3 it stays within 0.04 m/s at 0.4-0.8 m/s,
        turning and side-stepping) plus ``velocity_integral_limit``. A robot that could
        not follow a jump (held back by a turn or a side step) winds it up no further:
        with the whole 0.5 m/s, an integrator wound up behind a lagging robot carried it to
        1.4 m/s under a 0.8 m/s command and it fell."""
        left = max(LOSS_SHARE - self.p.velocity_feedforward, 0.0)
        return self.p.velocity_integral_limit + left * abs(v_placed)

    def _beyond_sway(self, v_left: float, ended_stance: int) -> float:
        """The lateral touchdown velocity [m/s] minus the periodic sway's at the end of a
        stance on ``ended_stance`` (to the right after a left stance): what a side step
        adds. The sway is the one the placement aimed at, W + the width integral: the
        robot walks its 0.40 m spacing with a sway of 0.333 m/s at touchdowns, nearer that
        one (0.324 m/s) than the nominal W's (0.364 m/s), so vl alternates by +-0.01 m/s
        instead of +-0.04 (0.4 m/s straight)."""
        return v_left - alip.sway_velocity(self.p.step_width + self.w_integral,
                                           self.p.step_duration, self.p.com_height,
                                           ended_stance)

    def _event(self, state: RobotState, command: StepCommand,
               velocity: float | None = None, lateral: float | None = None) -> Touchdown:
        m = self.model
        c, v = m.com(), m.com_vel()
        heading = yaw_of(quat_to_mat(state.base_quat))
        if velocity is None:
            velocity = float(v[0] * math.cos(heading) + v[1] * math.sin(heading))
        if lateral is None:   # step 0: the weight shift ends like a right stance would
            lateral = self._beyond_sway(
                float(-v[0] * math.sin(heading) + v[1] * math.cos(heading)), RIGHT)
        foot, R = m.foot_pose(self.stance)
        return Touchdown(t=state.t, step_index=self.step_index, stance=self.stance, com=c,
                         com_vel=v, velocity=velocity, lateral_velocity=lateral,
                         heading=heading, foot=foot, foot_yaw=yaw_of(R), command=command)

    def _double_support(self, state: RobotState) -> JointTargets:
        """Weight shift toward the left foot, reaching the periodic lateral CoM velocity."""
        p, m = self.p, self.model
        s = (state.t - self.t0) / p.start_duration
        lm = alip.lam(p.com_height)
        v_lat = 0.5 * p.step_width * lm * math.tanh(0.5 * lm * p.step_duration)
        left, _ = m.foot_pose(LEFT)
        right, _ = m.foot_pose(RIGHT)
        y_dir = left[:2] - right[:2]
        y_dir /= np.linalg.norm(y_dir)
        T = p.start_duration
        shift = 0.5 * v_lat * T * s * s
        base = self.start_base.copy()
        base[:2] += shift * y_dir
        base[2] = 0.5 * (left[2] + right[2]) + p.hip_height
        base_vel = np.zeros(3)
        base_vel[:2] = v_lat * s * y_dir
        R_des = rot_z(self.theta)
        q = np.zeros(12)
        dq = np.zeros(12)
        for side in (LEFT, RIGHT):
            foot, Rf = m.foot_pose(side)
            p_rel = R_des.T @ (foot - base)
            R_rel = R_des.T @ rot_z(yaw_of(Rf))
            qs, dqs, _ = m.leg_ik(side, p_rel, R_rel, self.q_ik[side], R_des.T @ -base_vel,
                                  np.zeros(3))
            self.q_ik[side] = qs
            q[6 * side:6 * side + 6], dq[6 * side:6 * side + 6] = qs, dqs
        effort = m.bias[6:].copy()
        c = m.com()
        for side in (LEFT, RIGHT):
            foot, _ = m.foot_pose(side)
            force = 0.5 * self.mass * alip.GRAVITY / max(c[2] - foot[2], 0.3) * (c - foot)
            effort -= m.foot_jacobian(side)[:, 6:].T @ force
        gains = np.array(p.stance.kp * 2), np.array(p.stance.kd * 2)
        return self._finish(effort, q, dq, *gains)

    def _single_support(self, state: RobotState) -> JointTargets:
        p, m = self.p, self.model
        st, sw = self.stance, 1 - self.stance
        t = state.t - self.t_step
        s = min(t / p.step_duration, 1.0)
        cmd = self.command
        theta_next = self.theta + cmd.heading_change
        p_st, R_st = m.foot_pose(st)
        c, vc = m.com(), m.com_vel()
        # the target follows the pending command until the freeze phase; after it, only a
        # new pending command moves it (once: the node decides the step's command there
        # when the planner's answer is late, szn_lowlevel.step_schedule)
        if self.swing_target is None or s < p.freeze_phase or self.pending != self._target_for:
            self.swing_target = self._placement(p_st, c, vc, theta_next, t, sw)
            self._target_for = self.pending
        # swing foot: cosine in the plane, quadratic height, yaw blended to the new heading
        p_sw, dp_sw = swing_point(s, self.swing_start, self.swing_target, p.clearance,
                                  p.land_depth)
        v_sw = dp_sw / p.step_duration
        w, dw = smooth(s)
        dyaw = wrap(theta_next - self.swing_start_yaw)
        yaw_sw = self.swing_start_yaw + w * dyaw
        w_sw = np.array([0.0, 0.0, dyaw * dw / p.step_duration])
        # torso: upright, at hip height over the stance foot, turning with the step
        psi = self.theta + w * cmd.heading_change
        psi_dot = cmd.heading_change * dw / p.step_duration
        R_des = rot_z(psi)
        w_des = np.array([0.0, 0.0, psi_dot])
        base_des = np.array([state.base_pos[0], state.base_pos[1], p_st[2] + p.hip_height])
        base_vel = np.array([state.base_linvel[0], state.base_linvel[1], 0.0])
        R_act = quat_to_mat(state.base_quat)
        w_act = R_act @ state.base_angvel
        q = np.zeros(12)
        dq = np.zeros(12)
        # stance leg: IK toward the desired torso, so its PD rights and lifts the torso
        r = p_st - base_des
        qs, dqs, _ = m.leg_ik(st, R_des.T @ r, R_des.T @ rot_z(yaw_of(R_st)), self.q_ik[st],
                              R_des.T @ (-base_vel - np.cross(w_des, r)), R_des.T @ -w_des)
        self.q_ik[st] = qs
        q[6 * st:6 * st + 6], dq[6 * st:6 * st + 6] = qs, dqs
        # swing leg: IK in the actual torso frame (a tilted torso would otherwise miss)
        r = p_sw - state.base_pos
        qs, dqs, _ = m.leg_ik(sw, R_act.T @ r, R_act.T @ rot_z(yaw_sw), self.q_ik[sw],
                              R_act.T @ (v_sw - state.base_linvel - np.cross(w_act, r)),
                              R_act.T @ (w_sw - w_act))
        self.q_ik[sw] = qs
        q[6 * sw:6 * sw + 6], dq[6 * sw:6 * sw + 6] = qs, dqs
        # feed-forward: bias forces with the LIP contact force (along foot -> CoM) on stance
        force = self.mass * alip.GRAVITY / max(c[2] - p_st[2], 0.3) * (c - p_st)
        effort = m.bias[6:] - m.foot_jacobian(st)[:, 6:].T @ force
        ank = slice(6 * st + 4, 6 * st + 6)
        effort[ank] = np.clip(effort[ank], -p.stance_ankle_limit, p.stance_ankle_limit)
        kp = np.zeros(12)
        kd = np.zeros(12)
        kp[6 * st:6 * st + 6], kd[6 * st:6 * st + 6] = p.stance.kp, p.stance.kd
        kp[6 * sw:6 * sw + 6], kd[6 * sw:6 * sw + 6] = p.swing.kp, p.swing.kd
        return self._finish(effort, q, dq, kp, kd)

    def _placement(self, p_st, c, vc, theta_next, t, sw) -> np.ndarray:
        """ALIP foot placement for the swing foot, world position [m]."""
        p = self.p
        L = alip.contact_momentum(self.model.angmom(), c, vc, p_st, self.mass)
        x_h, L_h = alip.to_heading(theta_next, c - p_st, L)
        tau = max(p.step_duration - t, 0.0)
        x_pred, L_pred = alip.predict(x_h, L_h, tau, self.mass, p.com_height)
        # this foot sets the velocity at the end of the NEXT step, which is what the next
        # step's command asks for: use it as soon as it has arrived (it is latched, for its
        # heading change, only at the touchdown)
        self._swing_placed_for = self.pending.sagittal_velocity
        self._lateral_placed_for[2] = self.pending.lateral_velocity
        # the velocity predicted at this step's touchdown: the foot exchange loses a share
        # of it, which the feed-forward restores, so the integrator learns only what is
        # left and a jump of the command needs no relearning
        # along the heading of this step (its stance foot's, the frame LipState measures v
        # in): in the next step's frame a turn would mix the periodic sway (0.33 m/s) into
        # it, one sign for left turns and the other for right ones
        mh = self.mass * p.com_height
        dth = theta_next - self.theta
        v_td = (math.cos(dth) * L_pred[0] - math.sin(dth) * L_pred[1]) / mh
        v_des = self._swing_placed_for + p.velocity_feedforward * v_td + self.v_integral
        # lateral: the periodic sway (the width integrator corrects its spacing) plus the
        # side step's drift, m H vl (its integrator removes the drift's bias): the LIP is
        # linear, so the two superpose
        vl_des = self.pending.lateral_velocity + self.l_integral
        L_des = np.array([
            mh * v_des,
            alip.lateral_momentum(p.step_width + self.w_integral, p.step_duration, self.mass,
                                  p.com_height, stance=sw)
            + mh * vl_des])
        offset = alip.placement(L_pred, L_des, p.step_duration, self.mass, p.com_height)
        foot_h = x_pred - offset                  # swing foot relative to the stance foot
        foot_h[0] = np.clip(foot_h[0], -p.max_step, p.max_step)
        lo, hi = p.lateral_bounds
        foot_h[1] = np.clip(foot_h[1], lo, hi) if sw == LEFT else np.clip(foot_h[1], -hi, -lo)
        target = np.zeros(3)
        target[:2] = p_st[:2] + alip.heading_frame(theta_next) @ foot_h
        return target

    def _finish(self, effort, q, dq, kp, kd) -> JointTargets:
        targets = JointTargets(effort=effort, position=q, velocity=dq, kp=kp, kd=kd)
        if not all(np.all(np.isfinite(a)) for a in (effort, q, dq)):
            # never send NaN to a robot: fall back to the last good command
            if self.last_targets is None:
                raise FloatingPointError('controller produced a non-finite first command')
            return self.last_targets
        self.last_targets = targets
        return targets


__all__ = ['JOINT_NAMES', 'LEFT', 'RIGHT', 'ControllerParams', 'Gains', 'JointTargets',
           'StepCommand', 'Touchdown', 'WalkingController', 'step_width', 'wrap']
