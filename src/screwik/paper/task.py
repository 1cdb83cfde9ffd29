"""The paper's pick-and-place task ("Practical application of the NIKA-T") as data and one call.

Six poses of Table 3 (initial position, moving to the workpiece, clamping it, moving to the CNC
machine, avoiding an obstacle, placing it; :data:`~screwik.paper.data.PAPER_TABLE3`, fixed-axis xyz
angles), a Bézier path through them sampled to 55 points, each solved by NIKA-T and the solution
nearest the previous one chosen by eq. (27). The arm starts at its home configuration: pose 1 of
Table 3 is the GSK-RB20's tool pose at zero joints.
"""

from __future__ import annotations

import numpy as np

from .._validation import FloatArray
from ..poses import pose_from_xyz_fixed
from ..trajectory import CartesianPath, JointPath, PathSamples, PathShape, Spacing, follow
from .data import PAPER_ROBOT, PAPER_TABLE3, PAPER_TRAJECTORY_POINTS

__all__ = ["paper_task", "paper_waypoints"]

_MM_PER_M = 1000.0


def paper_waypoints(metres: bool = True) -> FloatArray:
    """The six poses of Table 3 as (6, 4, 4) transforms, in metres (the catalog's unit) or mm.

    ``R = Rz(Rz) · Ry(Ry) · Rx(Rx)`` of the table's fixed-axis angles (checked by computation: pose
    3 of Table 3 is the pose of eq. (23) in this convention, to its printed digits).
    """
    table = np.asarray(PAPER_TABLE3, dtype=np.float64)
    position = table[:, :3] / (_MM_PER_M if metres else 1.0)
    return pose_from_xyz_fixed(position, np.deg2rad(table[:, 3:]))


def paper_task(
    robot: object | None = None,
    *,
    n: int = PAPER_TRAJECTORY_POINTS,
    shape: PathShape = PathShape.CUBIC,
    spacing: Spacing = Spacing.PARAMETER,
) -> tuple[CartesianPath, PathSamples, JointPath]:
    """Run the paper's task: the path through Table 3, its n samples and the joint trajectory.

    Parameters
    ----------
    robot : screwik.Robot, optional
        The GSK-RB20 of the catalog (metres) when not given.
    n : int, default 55
        Path points (the paper's 55).
    shape, spacing
        As :class:`CartesianPath` and :meth:`CartesianPath.sample`.

    Returns
    -------
    path : CartesianPath
    samples : PathSamples
    joints : JointPath
        Started at the home configuration (zero joints), which reaches pose 1.
    """
    if robot is None:
        from .. import catalog

        robot = catalog.load(PAPER_ROBOT)
    path = CartesianPath(paper_waypoints(), shape)
    samples = path.sample(n, spacing=spacing)
    return path, samples, follow(robot, samples, start=np.zeros(6))
