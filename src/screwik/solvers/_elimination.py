"""The elimination of the general 6R: one trigonometric equation det M(θ) = 0 in one joint angle.

After Raghavan and Roth (1993) and Manocha and Canny (1994), written for screw coordinates.

Let the loop be E0 E1 E2 E3 E4 E5 = G (E_i = exp(ξ̂_i θ_i), the joints of an *arrangement* of the
arm, see :func:`arrange`). The line of joint 5 is not moved by E5, so one point p and the
direction l of that line satisfy

    E2 E3 E4 (p, l) = E1⁻¹ E0⁻¹ G (p, l).

The 14 quantities F = [p, l, p·p, p·l, p × l, (p·p) l − 2 (p·l) p] of a line (relative to a fixed
origin) change under one rotation about a fixed axis by a map that is *linear* in (cos θ, sin θ, 1)
(the Raghavan–Roth property; it holds because a rigid motion acts affinely on these 14 numbers and
a rotation about an axis through the origin keeps them degree one). So both sides are multilinear:
the left in (c, s, 1) of θ2, θ3, θ4 (27 coefficient vectors), the right in those of θ0, θ1
(9 vectors). The coefficients are found exactly by evaluating the motion at the three angles
0, 2π/3, 4π/3 per joint and inverting the 3 × 3 trigonometric interpolation.

1. The 8 monomials of θ0, θ1 (c0 c1, c0 s1, c0, s0 c1, s0 s1, s0, c1, s1) enter 14 equations
   through a 14 × 8 matrix B: the 6 rows of the left null space of B (Householder QR) give 6
   equations free of θ0, θ1, linear in (c, s, 1) of each of θ2, θ3, θ4.
2. One of those three joints is the *variable* θ; the other two enter through the half-angle
   tangents X, Y (times (1 + X²)(1 + Y²)): 6 equations in the 9 monomials X^j Y^k (j, k ≤ 2);
   with their multiples by X, 12 equations in 12 monomials X^j Y^k (j ≤ 3, k ≤ 2):
   M(θ) v = 0, M(θ) = cos θ M_c + sin θ M_s + M_1 (12 × 12).
3. det M(θ) is a trigonometric polynomial of degree 8 (the degree-24 polynomial of the textbook
   in tan(θ/2) with its spurious factor (1 + tan²(θ/2))⁴ divided out): at most 16 roots, the 16
   solutions of the 6R. It is sampled at 17 angles and interpolated exactly (a real DFT).
4. Its roots are found by ``_core/roots.h`` (all of them, as the roots of a
   degree-16 polynomial in z = e^{iθ}); the real ones lie on the unit circle.
5. At each root the null vector of M(θ) (LU with complete pivoting) gives X and Y, hence the other
   two joints; a two-dimensional null space (two solutions with the same θ) is split into its
   rank-one members. θ0, θ1 follow from B (least squares on the 14 equations) and θ5 from the
   remaining rotation about axis 5.

There is no eigenproblem: θ = π is an ordinary point of the circle (no infinite eigenvalue),
and the spurious roots at tan(θ/2) = ±i never appear.

The elimination is C: ``src/screwik/_core/elimination.h``, the kernel of
:mod:`screwik.solvers.general`. This module holds only its tables, NumPy constants that
``setup.py`` writes into ``_core/elimination_tables.h`` exactly (it runs this file, which must
import nothing but NumPy): the interpolation at the nodes 0, 2π/3, 4π/3 and the real DFT of the
17 determinant samples.
"""

from __future__ import annotations

import numpy as np

__all__ = ["DFT_COS", "DFT_SIN", "NODE_COS", "NODE_SIN", "N_DEGREE", "N_NODES", "VINV"]

N_DEGREE = 8  # trigonometric degree of det M(θ)
N_NODES = 2 * N_DEGREE + 1  # samples that determine it

_NODE = 2.0 * np.pi / 3.0 * np.arange(3)
NODE_COS = np.cos(_NODE)
NODE_SIN = np.sin(_NODE)
# Trigonometric interpolation at 0, 2π/3, 4π/3: (c, s, 1) coefficients = VINV @ samples.
VINV = np.linalg.inv(np.stack([NODE_COS, NODE_SIN, np.ones(3)], axis=1))
_DET_THETA = 2.0 * np.pi * np.arange(N_NODES) / N_NODES
DFT_COS = np.cos(np.outer(np.arange(N_DEGREE + 1), _DET_THETA))  # (9, 17)
DFT_SIN = np.sin(np.outer(np.arange(N_DEGREE + 1), _DET_THETA))
