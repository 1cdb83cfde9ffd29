"""The published numbers of Liao et al. (NIKA-T), as constants: a data module.

Liao, Jiang, Zhao, Mei and Yue, "A novel solution of inverse kinematic for 6R robot manipulator
with offset joint based on screw theory". Every constant names where in the paper it comes from
(equation, table, figure or section) and keeps the paper's numbers as printed; where the paper
contradicts itself, the docstring says so rather than correcting the number (two small functions
read Table 2 with its one known typo undone, and say so). ``screwik paper``
(:mod:`screwik.paper.report`) compares the library against these; the tests use them as references.

Lengths are millimetres and angles degrees, as in the paper; times are milliseconds (the paper
prints seconds).
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

#: The catalog name of the paper's robot, the GSK-RB20 of Figure 1 ("Experiment and verification").
PAPER_ROBOT = "gsk-rb20"

#: The joint angles of the paper's numerical example ("Experiment and verification"), degrees:
#: θ1..θ6 = -4.57°, 8.88°, 17.94°, 0°, 61.88°, 37.39°.
PAPER_JOINTS_DEG: tuple[float, ...] = (-4.57, 8.88, 17.94, 0.0, 61.88, 37.39)

#: Eq. (23) of the paper as printed (mm): the pose g_st = T of :data:`PAPER_JOINTS_DEG` by eq. (1),
#: kept as strings so that the printed precision is known (five significant figures, not uniform
#: decimals: "0.022615" vs "-0.6686").
PAPER_EQ23_PRINTED: tuple[tuple[str, ...], ...] = (
    ("0.022615", "0.66846", "0.74341", "1028.2"),
    ("-0.001808", "0.74362", "-0.6686", "-82.182"),
    ("-0.99974", "0.01378", "0.01803", "937.22"),
    ("0", "0", "0", "1"),
)

#: The largest FK round-trip error the paper reports for its eight solutions (mm): eq. (24)
#: e = g_i - g_st, whose largest entry is of order 1e-10 (eq. (25), group 7; the smallest, eq. (26),
#: group 2, is of order 1e-12).
PAPER_FK_ERROR_BOUND_MM = 1e-10

#: Table 3 ("Pose information of six discrete positions") exactly as printed, one row per pose:
#: x, y, z (mm), Rx, Ry, Rz (deg), fixed-axis xyz angles, R = Rz(Rz) · Ry(Ry) · Rx(Rx)
#: (:mod:`screwik.poses`). Strings, so that the printed precision is known (Rx of pose 6 has three
#: decimals, Ry of pose 3 one). Pose 3 is the pose of eq. (23) except for its z: 937.32 here,
#: 937.22 in eq. (23); FK of :data:`PAPER_JOINTS_DEG` with the parameters of "Experiment and
#: verification" gives 937.221, so the typo is likely Table 3's.
PAPER_TABLE3_PRINTED: tuple[tuple[str, ...], ...] = (
    ("1052.00", "0.00", "1427.00", "0", "0", "0"),
    ("1040.18", "-40.79", "1277.50", "18.695", "44.35", "-2.29"),
    ("1028.15", "-82.18", "937.32", "37.39", "88.7", "-4.57"),
    ("660.04", "378.39", "1050.51", "78.50", "59.13", "-63.05"),
    ("400.00", "719.74", "986.59", "119.62", "29.57", "-121.52"),
    ("139.96", "1214.14", "904.87", "160.727", "0", "-180"),
)

#: :data:`PAPER_TABLE3_PRINTED` as numbers: x, y, z (mm), Rx, Ry, Rz (deg) of poses 1 to 6.
PAPER_TABLE3: tuple[tuple[float, ...], ...] = tuple(
    tuple(float(s) for s in row) for row in PAPER_TABLE3_PRINTED
)

#: What each pose of Table 3 is, in order ("Practical application of the NIKA-T", the paragraph
#: after Table 3; drawn in Figure 9).
PAPER_TABLE3_STATES: tuple[str, ...] = (
    "initial position",
    "moving to workpiece",
    "clamping workpiece",
    "moving to CNC machine",
    "avoiding obstacles",
    "placing workpiece",
)

#: Table 3, pose 3 ("clamping workpiece"): x, y, z (mm), Rx, Ry, Rz (deg).
PAPER_TABLE3_POSE3: tuple[float, ...] = PAPER_TABLE3[2]

#: The number of points of the pick-and-place trajectory, interpolated through the six poses of
#: Table 3 with a Bezier curve ("Practical application of the NIKA-T"). The paper does not print
#: the points themselves, only their count.
PAPER_TRAJECTORY_POINTS = 55

#: The columns of Table 2 ("Inverse kinematic solution precision of the proposed four
#: approaches"), as printed: the real angle, then each method's value and its error.
PAPER_TABLE2_COLUMNS: tuple[str, ...] = (
    "Real angle (°)", "NIKA-T", "Error", "G-PK", "Error", "DQ", "Error", "DH", "Error",
)  # fmt: skip

#: Table 2 exactly as printed, one row per joint θ1..θ6 (degrees, five decimals): each method's
#: "first group" solution of the pose of eq. (23), beside the real angle of
#: :data:`PAPER_JOINTS_DEG`. Strings, so that the printed digits are kept. Known typo: the DH
#: columns of rows 4 and 5 are swapped (θ4 is printed 61.88023 and θ5 0.00000, against real
#: angles 0 and 61.88; :data:`PAPER_TABLE2_DH_SWAPPED_ROWS`); kept as printed here. The DH error
#: of θ4's row, 0.00023, is that of 61.88023 against 61.88: the error columns were swapped with it.
PAPER_TABLE2_PRINTED: tuple[tuple[str, ...], ...] = (
    ("-4.57", "-4.57000", "0", "-4.57000", "0", "-4.57000", "0", "-4.57000", "0"),
    ("8.88", "8.88000", "0", "8.88000", "0", "8.88000", "0", "8.88007", "0.00007"),
    ("17.94", "17.94000", "0", "17.94000", "0", "17.94000", "0", "17.93970", "0.00030"),
    ("0", "0.00000", "0", "0.00000", "0", "0.00000", "0", "61.88023", "0.00023"),
    ("61.88", "61.88000", "0", "61.88000", "0", "61.88000", "0", "0.00000", "0"),
    ("37.39", "37.39000", "0", "37.39000", "0", "37.39000", "0", "37.39000", "0"),
)

#: The rows (0-based, θ4 and θ5) of Table 2 whose DH columns are printed swapped (the DH column
#: reads 61.88° for θ4 = 0° and 0° for θ5 = 61.88°).
PAPER_TABLE2_DH_SWAPPED_ROWS: tuple[int, int] = (3, 4)

#: The methods of Table 2, in its column order, each with its value and error column indices.
PAPER_TABLE2_METHODS: tuple[str, ...] = ("NIKA-T", "G-PK", "DQ", "DH")


def _table2_column(method: str, first: int) -> tuple[float, ...]:
    """Column ``first + 2 k`` of Table 2 for the k-th method, DH rows 4 and 5 un-swapped."""
    if method not in PAPER_TABLE2_METHODS:
        known = ", ".join(PAPER_TABLE2_METHODS)
        raise ValueError(f"Table 2 has no method {method!r}; it has {known}")
    column = first + 2 * PAPER_TABLE2_METHODS.index(method)
    values = [float(row[column]) for row in PAPER_TABLE2_PRINTED]
    if method == "DH":
        a, b = PAPER_TABLE2_DH_SWAPPED_ROWS
        values[a], values[b] = values[b], values[a]
    return tuple(values)


def paper_table2_angles(method: str) -> tuple[float, ...]:
    """The six angles (deg) Table 2 prints for ``method``, with the DH rows 4 and 5 un-swapped.

    The paper's typo is corrected here and only here (:data:`PAPER_TABLE2_PRINTED` keeps it), so
    that a comparison reads joint by joint.

    Raises
    ------
    ValueError
        If ``method`` is not one of :data:`PAPER_TABLE2_METHODS`.
    """
    return _table2_column(method, 1)


def paper_table2_errors(method: str) -> tuple[float, ...]:
    """The six errors (deg) Table 2 prints for ``method``, DH rows 4 and 5 un-swapped."""
    return _table2_column(method, 2)


#: Forward-kinematics time per method (ms), "Experiment and verification" and Figure 8: printed as
#: "0.00096 s, 0.00096 s, 0.00064 s, and 0.00012 s, respectively" without naming the methods in
#: that sentence; read in the order of Table 2's columns (NIKA-T, G-PK, DQ, DH).
PAPER_FK_TIME_MS: Mapping[str, float] = MappingProxyType(
    {"NIKA-T": 0.96, "G-PK": 0.96, "DQ": 0.64, "DH": 0.12}
)

#: Inverse-kinematics time per method (ms), "Experiment and verification" and Figure 8: NIKA-T
#: 0.003010 s, G-PK 0.06705 s, DQ 0.01064 s, DH 0.36898 s. The paper calls NIKA-T's time "reduced
#: by 99.2%, 95.5%, and 71.1%" against DH, G-PK and DQ; its own times give 99.2%, 95.5% and 71.7%.
PAPER_IK_TIME_MS: Mapping[str, float] = MappingProxyType(
    {"NIKA-T": 3.010, "G-PK": 67.05, "DQ": 10.64, "DH": 368.98}
)

#: NIKA-T's time for the IK of all :data:`PAPER_TRAJECTORY_POINTS` trajectory points (ms),
#: printed as 0.16602 s ("Practical application of the NIKA-T", after Figure 9).
PAPER_TRAJECTORY_IK_TIME_MS = 166.02

#: The machine of all the paper's timings, Table 1 ("Running environment"): CPU, memory, operating
#: system, software. The text file of the paper reads the clock as "I.8 GHz", i.e. 1.8 GHz.
PAPER_TIMING_PLATFORM: Mapping[str, str] = MappingProxyType(
    {
        "cpu": "Intel Core i5-3337U 1.8 GHz",
        "memory": "4.00 GB",
        "os": "Windows 7",
        "software": "MATLAB R2015a",
    }
)

__all__ = [
    "PAPER_EQ23_PRINTED",
    "PAPER_FK_ERROR_BOUND_MM",
    "PAPER_FK_TIME_MS",
    "PAPER_IK_TIME_MS",
    "PAPER_JOINTS_DEG",
    "PAPER_ROBOT",
    "PAPER_TABLE2_COLUMNS",
    "PAPER_TABLE2_DH_SWAPPED_ROWS",
    "PAPER_TABLE2_METHODS",
    "PAPER_TABLE2_PRINTED",
    "PAPER_TABLE3",
    "PAPER_TABLE3_POSE3",
    "PAPER_TABLE3_PRINTED",
    "PAPER_TABLE3_STATES",
    "PAPER_TIMING_PLATFORM",
    "PAPER_TRAJECTORY_IK_TIME_MS",
    "PAPER_TRAJECTORY_POINTS",
    "paper_table2_angles",
    "paper_table2_errors",
]
