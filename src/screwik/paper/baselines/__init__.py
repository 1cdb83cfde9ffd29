"""The paper's comparison methods, as reference implementations, and a numerical baseline.

Liao et al. compare NIKA-T (:mod:`screwik.solvers.offset_wrist`) with three published methods on
the GSK-RB20 ("Experiment and verification", Table 2, Figure 8). Each is rebuilt here from what
is known of its paper (each module says what was followed and where it departs), in plain Python
and NumPy, one pose at a time — clarity over speed:

========================  ==========================================  ==========================
method (the paper's name)  module                                      forward kinematics
========================  ==========================================  ==========================
DH, ref. [18]              :mod:`.dh` (:class:`DHMethod`)              D-H link-matrix product
G-PK, ref. [22]            :mod:`.gpk` (:class:`GeometricPK`)          POE (as NIKA-T)
DQ, ref. [25]              :mod:`.dual_quaternion`                     dual-quaternion product
                           (:class:`DualQuaternionMethod`)
numerical                  :mod:`.numerical` (:class:`NumericalIK`)    POE
========================  ==========================================  ==========================

The closed-form ones solve the offset-wrist family (:attr:`screwik.Family.OFFSET_WRIST`) and
return all the solutions they find as :class:`~screwik.solutions.IKSolutions` (K = 8; slot
``4 i + 2 j + k`` holds root i of θ1, root j of θ3 and wrist solution k, each method numbering its
roots its own way, so a slot need not hold the same branch as NIKA-T's). The numerical one (damped
least squares / Levenberg–Marquardt on the POE forward kinematics, from a seed) returns one
solution per pose (K = 1). Every method has the interface of screwik's solvers — built from a
:class:`~screwik.Robot`, ``n_solutions``, ``solve(T, seed)`` — plus its own ``fk(q)``.
:mod:`.compare` runs them side by side (``screwik paper``).
"""

from __future__ import annotations

from .dh import DHMethod
from .dh_frames import DHModel
from .dual_quaternion import DualQuaternionMethod
from .gpk import GeometricPK
from .numerical import NumericalIK

#: The paper's three comparison methods, by the paper's names, in the order of its Table 2.
PAPER_METHODS = {"G-PK": GeometricPK, "DQ": DualQuaternionMethod, "DH": DHMethod}

__all__ = [
    "PAPER_METHODS",
    "DHMethod",
    "DHModel",
    "DualQuaternionMethod",
    "GeometricPK",
    "NumericalIK",
]
