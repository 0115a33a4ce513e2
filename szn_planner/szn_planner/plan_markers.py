"""The szn_mpc node's visualization: markers of the published plan and social sets."""
from __future__ import annotations

import numpy as np
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from szn_msgs.msg import FootstepPlan, ZonotopeSequence

from .zonotope_vertices import vertices


def plan_markers(fp: FootstepPlan, social: ZonotopeSequence) -> MarkerArray:
    """RViz / Foxglove markers of a plan: the CoM path, the footsteps and the ego's social
    zonotopes."""
    out = MarkerArray(markers=[Marker(action=Marker.DELETEALL)])
    path = Marker(header=fp.header, ns='com_path', id=0, type=Marker.LINE_STRIP)
    path.scale.x = 0.03
    path.color = ColorRGBA(r=0.1, g=0.4, b=1.0, a=1.0)
    path.pose.orientation.w = 1.0
    path.points = list(fp.com_waypoints)
    feet = Marker(header=fp.header, ns='footsteps', id=1, type=Marker.CUBE_LIST)
    feet.scale.x, feet.scale.y, feet.scale.z = 0.235, 0.08, 0.02
    feet.color = ColorRGBA(r=0.1, g=0.1, b=0.1, a=0.8)
    feet.pose.orientation.w = 1.0
    feet.points = [f.position for f in fp.footsteps]
    out.markers += [path, feet]
    for i, z in enumerate(social.zonotopes):
        m = Marker(header=fp.header, ns='social_zonotopes', id=10 + i,
                   type=Marker.LINE_STRIP)
        m.scale.x = 0.02
        m.color = ColorRGBA(r=0.9, g=0.1, b=0.1, a=1.0 - 0.1 * i)
        m.pose.orientation.w = 1.0
        ring = vertices(np.asarray(z.center), np.asarray(z.generators).reshape(-1, 2).T)
        m.points = [Point(x=float(x), y=float(y)) for x, y in np.vstack([ring, ring[:1]])]
        out.markers.append(m)
    return out
