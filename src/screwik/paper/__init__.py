"""The reproduction of Liao et al. 2020 (NIKA-T): the paper's numbers, its comparison methods, its
task, and the report ``screwik paper`` prints.

Liao, Jiang, Zhao, Mei and Yue, "A novel solution of inverse kinematic for 6R robot manipulator
with offset joint based on screw theory", IJARS 2020, doi:10.1177/1729881420925645. The method
itself is the library's (:mod:`screwik.solvers.offset_wrist`, reached through ``robot.ik``); what
is here only checks it against the paper. The library does not import this package: ``import
screwik`` leaves it unloaded, and of the command line only ``screwik paper`` and
``screwik trajectory --paper`` load it, when they run.

>>> from screwik.paper import PAPER_JOINTS_DEG, paper_waypoints
>>> PAPER_JOINTS_DEG
(-4.57, 8.88, 17.94, 0.0, 61.88, 37.39)
>>> paper_waypoints().shape  # Table 3's six poses, metres
(6, 4, 4)

Modules
-------
``data``
    The published numbers as constants (eq. (23), Tables 1-3, Figure 8's times), each naming
    where in the paper it comes from.
``baselines``
    The three comparison methods of Table 2 and Figure 8 (D-H, dual quaternions, G-PK) rebuilt
    from their papers, a numerical Levenberg–Marquardt baseline, and ``baselines.compare``, which
    runs them beside NIKA-T.
``task``
    The pick-and-place task ("Practical application of the NIKA-T"): Table 3's poses, the path
    through them and its joint trajectory.
``report``, ``report_trajectory``
    The sections of the ``screwik paper`` report (:data:`PAPER_SECTIONS`) and
    :func:`print_report`; the command's options are read in :mod:`screwik.cli`.
``figure8``
    Figure 8 (time per method) beside this machine's timings, as a PNG (``--plot``).
"""

from __future__ import annotations

from .baselines import DHMethod, DHModel, DualQuaternionMethod, GeometricPK, NumericalIK
from .data import (
    PAPER_EQ23_PRINTED,
    PAPER_FK_ERROR_BOUND_MM,
    PAPER_FK_TIME_MS,
    PAPER_IK_TIME_MS,
    PAPER_JOINTS_DEG,
    PAPER_ROBOT,
    PAPER_TABLE2_COLUMNS,
    PAPER_TABLE2_DH_SWAPPED_ROWS,
    PAPER_TABLE2_METHODS,
    PAPER_TABLE2_PRINTED,
    PAPER_TABLE3,
    PAPER_TABLE3_POSE3,
    PAPER_TABLE3_PRINTED,
    PAPER_TABLE3_STATES,
    PAPER_TIMING_PLATFORM,
    PAPER_TRAJECTORY_IK_TIME_MS,
    PAPER_TRAJECTORY_POINTS,
    paper_table2_angles,
    paper_table2_errors,
)
from .figure8 import figure8_png
from .report import PAPER_SECTIONS, PaperContext, Section, paper_context, print_report
from .task import paper_task, paper_waypoints

__all__ = [
    "PAPER_EQ23_PRINTED",
    "PAPER_FK_ERROR_BOUND_MM",
    "PAPER_FK_TIME_MS",
    "PAPER_IK_TIME_MS",
    "PAPER_JOINTS_DEG",
    "PAPER_ROBOT",
    "PAPER_SECTIONS",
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
    "DHMethod",
    "DHModel",
    "DualQuaternionMethod",
    "GeometricPK",
    "NumericalIK",
    "PaperContext",
    "Section",
    "figure8_png",
    "paper_context",
    "paper_table2_angles",
    "paper_table2_errors",
    "paper_task",
    "paper_waypoints",
    "print_report",
]
