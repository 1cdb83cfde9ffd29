"""Cartesian paths and inverse kinematics along them (the paper's "Practical application").

>>> import numpy as np
>>> from screwik import catalog
>>> from screwik.paper import paper_waypoints
>>> from screwik.trajectory import CartesianPath, follow
>>> robot = catalog.load("gsk-rb20")
>>> path = CartesianPath(paper_waypoints())  # Table 3, metres; cubic Bézier through the poses
>>> result = follow(robot, path.sample(55))  # 55 points, nearest by eq. (27)
>>> bool(result.solved.all()), bool(result.branch_change.any())
(True, False)

Modules
-------
``path``
    :class:`CartesianPath` (Bézier / piecewise, quaternion orientation), sampling.
``joint_path``
    :func:`follow`: batched IK of every pose, branch continuity, events per point.
``timing``
    Joint velocities and accelerations for a total time and a time law.
``waypoints``
    Reading waypoint files (CSV, JSON) of x y z rx ry rz rows.
``plotting``
    Pictures (optional matplotlib): joint angles along a path, the arm at the waypoint states.

The paper's pick-and-place task (Table 3) is :mod:`screwik.paper.task`.
"""

from __future__ import annotations

from .joint_path import JointPath, PathEvent, PathEventAt, follow
from .path import CartesianPath, PathSamples, PathShape, Spacing
from .timing import JointRates, TimeLaw, joint_rates
from .waypoints import read_waypoints

__all__ = [
    "CartesianPath",
    "JointPath",
    "JointRates",
    "PathEvent",
    "PathEventAt",
    "PathSamples",
    "PathShape",
    "Spacing",
    "TimeLaw",
    "follow",
    "joint_rates",
    "read_waypoints",
]
