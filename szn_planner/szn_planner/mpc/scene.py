"""What one solve is given and what it returns (world frame, metres, radians, seconds)."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..networks import szn


@dataclass(frozen=True)
class EgoState:
    """LIP state x_q at a contact switch (szn_planner.lip)."""

    x: float
    y: float
    v: float          # sagittal CoM velocity in the heading frame [m/s]
    theta: float      # heading, counter-clockwise from world +x [rad]
    vl: float = 0.0   # lateral CoM velocity to the left, beyond the periodic sway [m/s]

    def as_array(self) -> np.ndarray:
        return np.array([self.x, self.y, self.v, self.theta, self.vl], dtype=np.float64)

    def is_finite(self) -> bool:
        return bool(np.all(np.isfinite(self.as_array())))


@dataclass
class Pedestrians:
    """The pedestrians of a solve: observed histories and PPN's predictions.

    ``history`` (K, 8, 2) is used by the coupled planner (PPN inside the NLP) and gives
    the positions at the instant the plan starts (its last row; the planner's present
    rows keep the robot from walking into a pedestrian already near it there);
    ``centers`` (K, 7, 2), ``generators`` (K, 7, 2, 4) and ``endpoints`` (K, 2) are the
    prediction the decoupled and DCBF planners use. Zonotope q is PPN's set for the
    pedestrian's motion over step q + 1 of the horizon (trained to contain its positions
    at both ends, centered half a step after the start, see
    :func:`szn_planner.networks.szn.touchdown_centers`); the planner checks the robot's
    CoM at the end and in the middle of step q + 1 against it. Checking instead against the
    set moved to the touchdown position raised PPN's step-1 coverage from 77 % to 94 %
    but kept the same safe-episode rate (``tools/prediction_coverage.py``; the
    half-step-later set is nearer a pedestrian walking at the robot).
    """

    ids: np.ndarray
    history: np.ndarray
    centers: np.ndarray
    generators: np.ndarray
    endpoints: np.ndarray
    # how many walking steps the plan starts after the last observed history row: the
    # last ``lead`` rows of ``history`` are predictions :meth:`advanced` appended, which
    # the non-reactive sets (szn_planner.nonreactive) do not extrapolate from
    lead: int = 0

    @classmethod
    def empty(cls) -> 'Pedestrians':
        return cls(np.zeros(0, np.int64), np.zeros((0, 8, 2)), np.zeros((0, szn.N_ZONO, 2)),
                   np.zeros((0, szn.N_ZONO, 2, szn.N_GEN)), np.zeros((0, 2)))

    @classmethod
    def from_predictions(cls, predictions, histories: dict) -> 'Pedestrians':
        """From :class:`szn_planner.prediction.Prediction` objects and the (8, 2)
        world-frame histories of the same track ids."""
        if not predictions:
            return cls.empty()
        return cls(np.array([p.track_id for p in predictions], np.int64),
                   np.stack([np.asarray(histories[p.track_id])[-8:] for p in predictions]),
                   np.stack([p.centers for p in predictions]),
                   np.stack([p.generators for p in predictions]),
                   np.stack([p.endpoint for p in predictions]))

    def advanced(self) -> 'Pedestrians':
        """The same prediction seen one walking step later: zonotope i + 1 becomes
        zonotope i (the last one repeats) and the first center stands in for the
        position at the end of the coming step (it joins the history)."""
        if not len(self):
            return self
        return Pedestrians(self.ids, np.concatenate([self.history[:, 1:],
                                                     self.centers[:, :1]], 1),
                           np.concatenate([self.centers[:, 1:], self.centers[:, -1:]], 1),
                           np.concatenate([self.generators[:, 1:],
                                           self.generators[:, -1:]], 1),
                           self.endpoints, self.lead + 1)

    def __len__(self) -> int:
        return len(self.ids)

    @property
    def positions(self) -> np.ndarray:
        return self.history[:, -1]

    def validate(self) -> None:
        k = len(self.ids)
        # PPN's N_GEN generators per set, or more after an online calibration
        n_gen = self.generators.shape[-1] if self.generators.ndim == 4 else 0
        shapes = {'history': (k, 8, 2), 'centers': (k, szn.N_ZONO, 2),
                  'generators': (k, szn.N_ZONO, 2, max(n_gen, szn.N_GEN)), 'endpoints': (k, 2)}
        for name, shape in shapes.items():
            arr = getattr(self, name)
            if arr.shape != shape:
                raise ValueError(f'pedestrians.{name} has shape {arr.shape}, expected {shape}')
            if not np.all(np.isfinite(arr)):
                raise ValueError(f'pedestrians.{name} is not finite')
        if not 0 <= self.lead <= 6:
            raise ValueError(f'pedestrians.lead must be 0..6 steps, not {self.lead}')


@dataclass
class Plan:
    """A solve's outcome. ``states`` (N+1, 5) start at the current state; ``controls``
    (N, 3) are (u_f, u_dtheta, u_l) (szn_planner.lip); the first control is the step to
    command."""

    states: np.ndarray
    controls: np.ndarray
    status: int
    fallback: int
    message: str = ''
    solve_time: float = 0.0           # [s]
    iterations: int = 0
    cost_terms: dict[str, float] = field(default_factory=dict)
    social_centers: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    social_generators: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 0)))
    ego_generators: np.ndarray = field(default_factory=lambda: np.zeros((0, 2, 0)))
    pedestrians_considered: int = 0
    min_clearance: float = float('inf')   # CoM waypoints to predicted centers [m]
    # largest violation of a soft row (later steps' collision rows, the reach rows) [m]
    soft_violation: float = 0.0
    # the braking branch after the first step (mpc.braking): states (M + 1, 5) from
    # x_1 and controls (M, 3), until at rest (M = 0: at rest after the first step)
    braking_states: np.ndarray = field(default_factory=lambda: np.zeros((0, 5)))
    braking_controls: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))

    @property
    def next_lateral_velocity(self) -> float:
        """vl_{q+1}: what StepCommand.lateral_velocity carries [m/s]."""
        return float(self.states[1, 4])

    @property
    def next_velocity(self) -> float:
        """v_{q+1}: what StepCommand.sagittal_velocity carries [m/s]."""
        return float(self.states[1, 2])

    @property
    def heading_change(self) -> float:
        return float(self.controls[0, 1])

    @property
    def cost(self) -> float:
        return float(sum(self.cost_terms.values()))


# The values of szn_msgs/PlannerStatus (the node test checks that they agree).
STATUS_OK, STATUS_INFEASIBLE, STATUS_TIMEOUT, STATUS_SOLVER_ERROR = 0, 1, 2, 3
STATUS_UNSAFE_SOLUTION, STATUS_INVALID_INPUT, STATUS_NO_GOAL, STATUS_GOAL_REACHED = 4, 5, 6, 7
FALLBACK_NONE, FALLBACK_SHIFTED_PLAN, FALLBACK_STOP, FALLBACK_LEAST_VIOLATION = 0, 1, 2, 3
FALLBACK_EVADE = 4
