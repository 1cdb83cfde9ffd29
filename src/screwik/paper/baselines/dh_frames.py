"""Denavit–Hartenberg frames of a POE robot: the standard D-H table that the D-H method needs.

The D-H method (:mod:`screwik.paper.baselines.dh`) works in one coordinate frame per link. screwik's
robots are POE models (axes and points at zero joints, :class:`screwik.Robot`), so the frames are
built from the joint axes by the textbook assignment (Spong, Hutchinson and Vidyasagar, *Robot
Modeling and Control*, §3.2; the converse of :meth:`screwik.Robot.from_dh`):

* z_{i−1} lies along joint i's axis; z_i along joint i+1's;
* o_i is the foot on axis i+1 of the common normal of the two axes, x_i points along that normal
  (from axis i to axis i+1), and when the axes meet x_i = z_{i−1} × z_i;
* parallel axes have no unique normal: the one through o_{i−1} is taken (d_i = 0), and z_i is
  turned to point the same way as z_{i−1} (so α_i = 0, never π);
* then a_i = |o_i − foot on axis i|, d_i = that foot's offset along z_{i−1} from o_{i−1},
  α_i the angle from z_{i−1} to z_i about x_i, and θ-offset_i the angle from x_{i−1} to x_i
  about z_{i−1} at zero joints.

Frame 0 sits on axis 1 at the point nearest the base origin, with x_0 = x_1 (θ-offset_1 = 0);
frame 6 is frame 5 (a_6 = d_6 = α_6 = 0), the whole tool offset going into ``T_frame6_tool``.
The D-H joint variable is θ_i = s_i q_i + offset_i with s_i = ±1 the direction of z_{i−1} along
the robot's axis ω_i (+1 unless an axis was turned to keep α_i = 0). With the link matrix
A_i(θ) = Rz(θ) Tz(d_i) Tx(a_i) Rx(α_i),

    T_base_tool(q) = T_base_frame0 · A_1(θ_1) ⋯ A_6(θ_6) · T_frame6_tool,

which equals the POE forward kinematics for every q (tested). The paper's ref. [8], Wu, Crawford
and Roberts (2017), converts POE to D-H analytically; this module follows the textbook frame
assignment instead, which gives the same table for the arms here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..._validation import as_float_array
from ...tolerances import GEOMETRY_RTOL

if TYPE_CHECKING:
    from ...robot import Robot

__all__ = ["DHModel", "dh_link_matrices"]

FloatArray = NDArray[np.float64]


def dh_link_matrices(
    theta: FloatArray, d: FloatArray, a: FloatArray, alpha: FloatArray
) -> FloatArray:
    """Standard D-H link matrices A(θ) = Rz(θ) Tz(d) Tx(a) Rx(α), multiplied out.

    Parameters
    ----------
    theta : ndarray (..., n)
        Joint angles of the D-H table (radians).
    d, a, alpha : ndarray (n,)
        The table's link offsets, lengths and twists.

    Returns
    -------
    ndarray (..., n, 4, 4)
    """
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(alpha), np.sin(alpha)
    A = np.zeros((*theta.shape, 4, 4))
    A[..., 0, 0] = ct
    A[..., 0, 1] = -st * ca
    A[..., 0, 2] = st * sa
    A[..., 0, 3] = a * ct
    A[..., 1, 0] = st
    A[..., 1, 1] = ct * ca
    A[..., 1, 2] = -ct * sa
    A[..., 1, 3] = a * st
    A[..., 2, 1] = sa
    A[..., 2, 2] = ca
    A[..., 2, 3] = d
    A[..., 3, 3] = 1.0
    return A


def _frame(x: FloatArray, z: FloatArray, origin: FloatArray) -> FloatArray:
    """The pose (4, 4) of the frame with axes x, z × x, z at ``origin``."""
    F = np.eye(4)
    F[:3, 0], F[:3, 1], F[:3, 2], F[:3, 3] = x, np.cross(z, x), z, origin
    return F


def _signed_angle(a: FloatArray, b: FloatArray, axis: FloatArray) -> float:
    """The angle from a to b about ``axis`` (all unit, a and b ⟂ axis)."""
    return math.atan2(float(np.cross(a, b) @ axis), float(a @ b))


@dataclass(frozen=True)
class DHModel:
    """A standard D-H table with base and tool frames, equivalent to a POE robot.

    Attributes
    ----------
    a, alpha, d, theta_offset : ndarray (6,)
        The table: link lengths, twists (radians), offsets, and θ_i at q = 0.
    joint_sign : ndarray (6,)
        s_i = ±1: the D-H angle is θ_i = s_i q_i + theta_offset_i.
    T_base_frame0, T_frame6_tool : ndarray (4, 4)
        Frame 0 in the robot's base frame; the tool in frame 6.
    """

    a: FloatArray
    alpha: FloatArray
    d: FloatArray
    theta_offset: FloatArray
    joint_sign: FloatArray
    T_base_frame0: FloatArray
    T_frame6_tool: FloatArray

    @classmethod
    def from_robot(cls, robot: Robot) -> DHModel:
        """Assign the D-H frames to ``robot``'s axes (module docstring).

        Raises
        ------
        ValueError
            If two consecutive axes are the same line (no D-H frame exists between them).
        """
        tol_len = GEOMETRY_RTOL * robot.length_scale
        axes = np.asarray(robot.axes)
        points = np.asarray(robot.points)
        sign = np.ones(6)
        z = [axes[0].copy()]  # z_{i} for i = 0..5
        # Frame 0: on axis 1, at the point nearest the base origin.
        o = [points[0] - (points[0] @ axes[0]) * axes[0]]
        x: list[FloatArray] = []  # x_1..x_5 (x_0 = x_1 is prepended below)
        a = np.zeros(6)
        d = np.zeros(6)
        alpha = np.zeros(6)
        for i in range(1, 6):  # frame i between axis i (z_{i-1}) and axis i+1
            z_prev, o_prev = z[i - 1], o[i - 1]
            w_next, p_next = axes[i], points[i]
            normal = np.cross(z_prev, w_next)
            if np.linalg.norm(normal) <= GEOMETRY_RTOL:  # parallel: the normal through o_{i-1}
                sign[i] = 1.0 if z_prev @ w_next > 0.0 else -1.0
                z_i = sign[i] * w_next
                foot_prev = o_prev
                foot_next = p_next + ((o_prev - p_next) @ z_i) * z_i
            else:
                z_i = w_next
                gap = p_next - o_prev
                c = float(z_prev @ z_i)
                s_prev = (gap @ z_prev - c * (gap @ z_i)) / (1.0 - c * c)
                s_next = (c * (gap @ z_prev) - gap @ z_i) / (1.0 - c * c)
                foot_prev = o_prev + s_prev * z_prev
                foot_next = p_next + s_next * z_i
            link = foot_next - foot_prev
            a[i - 1] = float(np.linalg.norm(link))
            if a[i - 1] > tol_len:
                x_i = link / a[i - 1]
            else:
                a[i - 1] = 0.0
                if np.linalg.norm(normal) <= GEOMETRY_RTOL:
                    raise ValueError(
                        f"axes {i} and {i + 1} of robot {robot.name or '(unnamed)'} are the same "
                        "line: no Denavit-Hartenberg frame between them"
                    )
                x_i = normal / np.linalg.norm(normal)
            d[i - 1] = float((foot_prev - o_prev) @ z_prev)
            alpha[i - 1] = _signed_angle(z_prev, z_i, x_i)
            z.append(z_i)
            o.append(foot_next)
            x.append(x_i)
        x.insert(0, x[0])  # x_0 = x_1: θ-offset of joint 1 is 0
        x.append(x[-1])  # frame 6 = frame 5
        theta_offset = np.array([_signed_angle(x[i], x[i + 1], z[i]) for i in range(5)] + [0.0])
        F0 = _frame(x[0], z[0], o[0])
        F6 = _frame(x[6], z[5], o[5])
        F6_inverse = np.eye(4)
        F6_inverse[:3, :3] = F6[:3, :3].T
        F6_inverse[:3, 3] = -F6[:3, :3].T @ F6[:3, 3]
        T_frame6_tool = F6_inverse @ np.asarray(robot.home)
        return cls(
            a=a, alpha=alpha, d=d, theta_offset=theta_offset, joint_sign=sign,
            T_base_frame0=F0, T_frame6_tool=T_frame6_tool,
        )  # fmt: skip

    def dh_angles(self, q: FloatArray) -> FloatArray:
        """θ_i = s_i q_i + offset_i, (..., 6)."""
        return self.joint_sign * q + self.theta_offset

    def joints(self, theta: FloatArray) -> FloatArray:
        """The robot's joints q_i = s_i (θ_i − offset_i) of D-H angles θ (..., 6)."""
        return self.joint_sign * (theta - self.theta_offset)

    def fk(self, q: ArrayLike) -> FloatArray:
        """T_base_tool(q) as the D-H product ``T_base_frame0 · A_1 ⋯ A_6 · T_frame6_tool``.

        Parameters
        ----------
        q : array_like (..., 6)
            The robot's joint angles (radians).

        Returns
        -------
        ndarray (..., 4, 4)
        """
        q_arr = as_float_array(q, "q", (6,))
        A = dh_link_matrices(self.dh_angles(q_arr), self.d, self.a, self.alpha)
        T = self.T_base_frame0 @ A[..., 0, :, :]
        for i in range(1, 6):
            T = T @ A[..., i, :, :]
        return T @ self.T_frame6_tool
