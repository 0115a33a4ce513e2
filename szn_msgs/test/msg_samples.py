"""One populated, non-default instance of every szn_msgs message, shared by the
publisher process and the receiving test so both sides agree on the expected values."""
from builtin_interfaces.msg import Duration, Time
from geometry_msgs.msg import Point, Vector3
from std_msgs.msg import Header

from szn_msgs import msg as m


def _header(sec: int) -> Header:
    return Header(stamp=Time(sec=sec, nanosec=400_000_000), frame_id='world')


def _zonotope(cx: float, cy: float) -> m.Zonotope:
    return m.Zonotope(center=[cx, cy], generators=[0.3, 0.0, 0.0, 0.2, 0.05, -0.05, 0.0, 0.0])


def samples() -> dict[str, object]:
    """Return {message type name: instance} for every message of the package."""
    seq = m.ZonotopeSequence(header=_header(11), agent_id=7, step_duration=0.4,
                             zonotopes=[_zonotope(1.0, 2.0), _zonotope(1.4, 2.1)])
    track = m.PedestrianTrack(
        id=42, position=Point(x=3.5, y=-1.25), velocity=Vector3(x=1.1, y=-0.2),
        history=[Point(x=3.5 - 0.44 * i, y=-1.25) for i in reversed(range(8))],
        history_valid=[False, True, True, True, True, True, True, True],
        last_seen=Time(sec=12, nanosec=390_000_000))
    return {
        'Zonotope': _zonotope(-0.5, 6.25),
        'ZonotopeSequence': seq,
        'PedestrianTrack': track,
        'PedestrianTrackArray': m.PedestrianTrackArray(
            header=_header(12), step_duration=0.4, sensory_radius=4.0,
            latest_detection_stamp=Time(sec=12, nanosec=390_000_000), dropped_detections=98,
            nearest_dropped_distance=16.2, tracks=[track, track]),
        'PedestrianPredictionArray': m.PedestrianPredictionArray(
            header=_header(12), tracks_stamp=Time(sec=12, nanosec=400_000_000),
            latest_detection_stamp=Time(sec=12, nanosec=390_000_000),
            dropped_detections=98, nearest_dropped_distance=16.2, conditioned_step_index=30,
            ego_next_step=[0.31, 0.02], ego_next_step_valid=True,
            predictions=[seq]),
        'LipState': m.LipState(header=_header(13), x=1.5, y=-2.0, sagittal_velocity=0.62,
                               heading=0.35, step_index=31,
                               stance_foot=m.LipState.STANCE_RIGHT),
        'StepCommand': m.StepCommand(header=_header(13), step_index=32, sagittal_velocity=0.7,
                                     heading_change=-0.12, step_duration=0.4, step_width=0.4,
                                     stance_foot=m.StepCommand.STANCE_LEFT,
                                     lip_state_stamp=Time(sec=13, nanosec=400_000_000),
                                     detection_stamp=Time(sec=13, nanosec=390_000_000),
                                     braking_sagittal_velocity=[0.5, 0.3, 0.1, 0.0],
                                     braking_lateral_velocity=[0.05, 0.0, 0.0, 0.0],
                                     braking_heading_change=[0.0] * 4),
        'Footstep': m.Footstep(step_index=33, position=Point(x=2.0, y=-1.8, z=0.01), yaw=0.3,
                               side=m.Footstep.SIDE_RIGHT,
                               time_from_start=Duration(sec=0, nanosec=800_000_000)),
        'FootstepPlan': m.FootstepPlan(
            header=_header(13), first_step_index=32, step_duration=0.4,
            footsteps=[m.Footstep(step_index=32 + i, side=i % 2,
                                  position=Point(x=0.3 * i, y=0.2 - 0.4 * (i % 2)))
                       for i in range(4)],
            com_waypoints=[Point(x=0.3 * i, y=0.01 * i) for i in range(5)],
            com_headings=[0.0, 0.05, 0.1, 0.15, 0.2],
            com_sagittal_velocities=[0.6, 0.65, 0.7, 0.7, 0.7]),
        'PlannerStatus': m.PlannerStatus(
            header=_header(14), step_index=32, mode='decoupled',
            status=m.PlannerStatus.STATUS_TIMEOUT, fallback=m.PlannerStatus.FALLBACK_SHIFTED_PLAN,
            message='solve exceeded 0.2 s', solve_time=0.215, iterations=17, cost=3.25,
            cost_term_names=['terminal', 'social'], cost_term_values=[2.5, 0.75],
            min_pedestrian_clearance=float('inf'), pedestrians_considered=30),
        'JointCommand': m.JointCommand(
            header=_header(15), tick=123456, name=['left_hip_roll', 'left_knee'],
            effort=[1.5, -20.0], position=[0.05, -0.9], velocity=[0.0, 0.1],
            kp=[200.0, 300.0], kd=[5.0, 8.0]),
        'LowLevelStatus': m.LowLevelStatus(
            header=_header(16), state=m.LowLevelStatus.STATE_FALLEN,
            command=m.LowLevelStatus.COMMAND_CLAMPED, message='base 0.31 m below 0.55 m',
            step_index=41, base_height=0.31, tilt=1.2, clamped_commands=3,
            refused_commands=1),
    }
