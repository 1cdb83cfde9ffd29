"""Every solution (up to 16) of any 6R arm: elimination to one equation in one joint, all roots.

The paper's closing claim (Liao et al., "Discussion"): for an arm outside the Pieper criterion the
transcendental equations become "a nonlinear equation containing one variable". Here that
equation is det M(θ) = 0 of the Raghavan–Roth elimination (:mod:`screwik.solvers._elimination`):
a trigonometric polynomial of degree 8 in one joint angle θ whose 16 roots are the 16 solutions
of the general 6R. Per pose:

1. the target, the arm and the chosen *arrangement* of the loop (which joint's line is
   eliminated, which joint is θ, the chain reversed or not; chosen once per arm by measurement,
   see :func:`choose_arrangement`) give the 12 × 12 matrix polynomial M(θ);
2. 17 determinants give det M(θ) exactly as a trigonometric polynomial; its 16 complex roots in
   z = e^{iθ} come from the Aberth–Ehrlich iteration (:mod:`screwik.solvers._roots`; no
   eigenproblem, no LAPACK). Roots near the circle that crowd together (det M is flat there and
   its global coefficients resolve them to only ~1e-3) are refitted from exact determinants
   with the other roots divided out (:func:`_refit`); those within
   :data:`~screwik.tolerances.ROOT_CIRCLE_RTOL` of the unit circle are the candidate angles;
3. at each candidate θ the null vector of M(θ) gives two more joints — a two-dimensional null
   space (two solutions sharing θ, as the CRX's pairs share θ5) is split into its two monomial
   members (:func:`screwik.solvers._elimination.rank_one_members`) —, least squares on the
   eliminated equations the next two and the remaining rotation the last;
4. every candidate is polished by damped Newton on the POE forward kinematics
   (:func:`screwik._chain.newton`; crept in to round-off where it converges linearly, into a
   singular solution) and verified: one that reproduces T to
   :data:`~screwik.tolerances.FK_CHECK_RTOL` is a solution; duplicates take one slot
   (:func:`_same_solution`);
5. where the arrangement's result is doubtful — degenerate at this pose (M(θ) singular for every
   θ, as at many symmetric poses), a refit that moved its roots far, a null space of dimension
   three or more, a root on the circle none of whose candidates converged — the next
   arrangement of the arm's list is solved too; where every arrangement doubts (or nothing was
   found), two slightly moved targets are solved and their candidates polished on the target
   itself (the rescue of issue 7).

Slots: K = 16. Solutions fill slots 0, 1, ... ; the rest are NaN and invalid. Slots carry no
branch identity from one pose to the next (a general 6R has no global branch labels); use
:meth:`IKSolutions.nearest` to follow a branch. Where the solutions of a pose form a curve
(self-motion, e.g. axes 1 and 4 aligned), points of it are returned, flagged ``singular``.

Flags: ``singular`` when the smallest pivot (complete pivoting) of the length-normalised space
Jacobian, relative to the largest, is below :data:`~screwik.tolerances.JACOBIAN_SINGULAR_RTOL`.
Out of reach (no exact solution): see :func:`_least_squares` — the closest configurations found,
flagged ``least_squares`` (never an empty result). ``unconverged`` is set only there, on a
minimiser within CANDIDATE_RTOL of the pose that did not reach FK_CHECK_RTOL.
The ``seed`` of the common interface is accepted and checked; no joint is free, so it does not
change the result.
"""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor
from typing import TYPE_CHECKING

import numba
import numpy as np
from numba import njit
from numpy.typing import NDArray

from .. import _vec3 as v3
from .._chain import (
    CHAIN_SIZE,
    cholesky_solve6,
    fk_and_jacobian,
    fk_tuple,
    newton,
    pack_chain,
    pose_residual,
    rotation_error,
)
from .._target import OK, read_target
from ..solutions import LEAST_SQUARES, N_FLAGS, SINGULAR, UNCONVERGED, VALID
from ..tolerances import (
    CANDIDATE_RTOL,
    DUPLICATE_RTOL,
    FK_CHECK_RTOL,
    JACOBIAN_SINGULAR_RTOL,
    ROOT_CIRCLE_RTOL,
)
from . import _elimination as el
from ._base import Kernels, KernelSolver
from ._roots import MAX_DEGREE, aberth, local_roots, trig_to_poly
from ._slots import c_arrays, field_offsets, pack_fields

if TYPE_CHECKING:
    from ..robot import Robot

__all__ = ["ARRANGEMENTS", "Arrangement", "GeneralSolver", "choose_arrangement"]

N_SOLUTIONS = 16
MAX_ARRANGEMENTS = 3  # the arm's list: the best arrangement, then fallbacks

# Layout of the packed parameter vector: the POE chain (robot units) for FK and Newton, then the
# elimination's copy of the arm with lengths / length_scale, then the arrangements.
_FIELDS = (
    ("chain", CHAIN_SIZE), ("w", 18), ("q", 18), ("M_inv", 16), ("inv_scale", 1),
    ("n_arr", 1), ("arr", 3 * MAX_ARRANGEMENTS),
)  # fmt: skip
_OFFSET = field_offsets(_FIELDS)[0]
CHAIN, W, Q, HOME_INV, INV_SCALE, N_ARR, ARR = (_OFFSET[name] for name, _ in _FIELDS)

_NEWTON_ITER = 30  # quadratic from a simple root: ~3 steps; linear into a singular solution
_PATIENCE = 3  # Newton's stall rule (see _chain.newton): a start that does not converge stops
_LM_ITER = 60
_POLISHED = 1e-14  # a pose error below this is round-off (Newton stops there)
_CREEP = 1e-4  # a polish that stopped between _POLISHED and this is continued, slowly
_CREEP_ITER = 60
_N_LS_STARTS = 6  # roots nearest the circle tried when nothing is exact
_N_FIXED_STARTS = 8  # and fixed configurations (joints 1 and 3 turned by multiples of π/2)
_LS_TIE = 0.01  # least-squares minimisers this close (relatively) to the best are returned too
#: Aberth stops moving a root once its correction is below this: a simple root is then exact
#: (cubic convergence), a double one within about this, enough for the null space split.
_ROOT_STEP = 1e-7
#: Roots closer than this in θ are one cluster (a double root computed as a pair, or two
#: solutions sharing θ to within the root accuracy): one candidate angle, null space split.
_CLUSTER = 1e-6
#: Roots within _WIDE of the circle closer than _GROUP_GAP (radians) to each other are refitted
#: from exact determinants; the fit spans the group and _REFIT_MARGIN on either side.
_WIDE = 0.1
_GROUP_GAP = 0.05
_REFIT_MARGIN = 2e-3
#: ... except a pair already within _TIGHT of each other (Aberth's halves of a double root).
_TIGHT = 1e-6
#: A refit that moves a root farther than this (in z) marks the arrangement's result doubtful.
_REFIT_TRUST = 2e-3
#: Second-smallest pivot of M(θ) (complete pivoting) relative to the largest below which the
#: null space may be two-dimensional (two solutions share θ, or are closer in θ than the roots
#: resolve): its rank-one members are tried too. Below _NULL2_SURE it surely is, and the rank-11
#: vector (an arbitrary mix) is not tried.
_NULL2_RTOL = 1e-2
_NULL2_SURE = 1e-5
#: Third-smallest pivot ratio below which the null space is taken as three-dimensional or more
#: (a root of multiplicity ≥ 3 at a symmetric pose): the arrangement's result is doubtful.
_NULL3_RTOL = 1e-3
#: Size of the nudge of the rescue (radians, and × length scale): large enough that the moved
#: target's elimination is well conditioned, small enough for Newton to come back.
_NUDGE = 1e-2
#: Roots of a nudged target within this of the unit circle give candidates (√_NUDGE and more).
_NUDGE_CIRCLE = 0.3
#: Two exact solutions closer than this (radians, every joint) are compared at their midpoint.
_SAME_SPAN = 1e-2
_MIDPOINT_RTOL = 1e-12

_jit = njit(cache=True, nogil=True, error_model="numpy")

# numba compiles a separate copy of a function (and of everything it calls) for each literal
# constant passed to it: zero counts, iteration limits and the stall rule reach the kernels
# through this array instead, as run-time integers.
_RUNTIME = np.array([0, _NEWTON_ITER, _CREEP_ITER, _PATIENCE], dtype=np.int64)


@_jit
def _wrap(angle):
    """angle in (−π, π]."""
    turns = (angle + math.pi) / (2.0 * math.pi)
    shifted = (angle + math.pi) - 2.0 * math.pi * math.floor(turns)
    if shifted <= 0.0:
        shifted += 2.0 * math.pi
    return shifted - math.pi


@_jit
def _is_duplicate(q_out, count, theta, tol):
    for s in range(count):
        far = False
        for j in range(6):
            if abs(_wrap(theta[j] - q_out[s, j])) > tol:
                far = True
                break
        if not far:
            return True
    return False


@_jit
def _pivot_ratio(C, theta, J):
    """Smallest over largest pivot of complete-pivoting LU of the space Jacobian at ``theta``
    with position rows divided by the length scale (J (6, 6) is workspace)."""
    fk_and_jacobian(C, theta, J)
    L = C[CHAIN_SIZE - 1]
    for c in range(6):
        for r in range(3):
            J[r, c] /= L
    top = 0.0
    smallest = np.inf
    for k in range(6):
        br, bc, big = k, k, -1.0
        for r in range(k, 6):
            for c in range(k, 6):
                if abs(J[r, c]) > big:
                    big, br, bc = abs(J[r, c]), r, c
        if k == 0:
            top = big
        smallest = min(smallest, big)
        if big == 0.0:
            break
        for c in range(6):
            J[k, c], J[br, c] = J[br, c], J[k, c]
        for r in range(6):
            J[r, k], J[r, bc] = J[r, bc], J[r, k]
        for r in range(k + 1, 6):
            f = J[r, k] / J[k, k]
            for c in range(k + 1, 6):
                J[r, c] -= f * J[k, c]
    return smallest / top if top > 0.0 else 0.0


@_jit
def _candidates_at(we, qe, Ge, perm, var, Mc, Bqr, beta, const, theta_v, split, A, V, ints,
                   out):  # fmt: skip
    """Joint-order candidates (up to 3) at a candidate angle θ of det M: written to out (3, 6).

    The null vector of M(θ) read as rank 11 and, where two solutions share or nearly share θ
    (``split``, or a second-smallest pivot below :data:`_NULL2_RTOL`), the two rank-one members
    of its null space read as rank 10. V (6, 12) and ints (12,) are workspaces. Returns how many
    candidates and whether the null space looks three-dimensional or more (three or more
    solutions sharing θ, which the split cannot give).
    """
    o1, o2 = (1, 2) if var == 0 else ((0, 2) if var == 1 else (0, 1))
    el.matrix_at(Mc, math.cos(theta_v), math.sin(theta_v), A)
    ratio, ratio3 = el.null_space(A, V[0], V[1:3], ints, V[5])
    n = 1
    if (split or ratio < _NULL2_RTOL) and el.rank_one_members(V[1], V[2], V[3:5]) == 2:
        if ratio < _NULL2_SURE:  # surely rank 10: the rank-11 vector is an arbitrary mix
            V[0, :] = V[3]
            V[1, :] = V[4]
            n = 2
        else:
            V[1, :] = V[3]
            V[2, :] = V[4]
            n = 3
    theta_e = np.empty(6)
    left = np.empty(3)
    rj = np.empty(2)
    for c in range(n):
        tx, ty = el.monomial_angles(V[c])
        left[var] = theta_v
        left[o1] = tx
        left[o2] = ty
        el.right_joints(we, qe, Bqr, beta, const, left, rj)
        theta_e[0], theta_e[1] = rj[0], rj[1]
        theta_e[2], theta_e[3], theta_e[4] = left[0], left[1], left[2]
        theta_e[5] = el.eliminated_joint(we, Ge, theta_e)
        for i in range(6):
            out[c, perm[i]] = theta_e[i]
    return n, ratio3 < _NULL3_RTOL


@_jit
def _write_exact(q_out, flags, slot, theta, singular):
    for j in range(6):
        q_out[slot, j] = _wrap(theta[j])
    flags[VALID, slot] = True
    flags[LEAST_SQUARES, slot] = False
    flags[SINGULAR, slot] = singular
    flags[UNCONVERGED, slot] = False


@_jit
def _write(q_out, flags, slot, theta, least_squares, singular, unconverged):
    for j in range(6):
        q_out[slot, j] = _wrap(theta[j])
    flags[VALID, slot] = True
    flags[LEAST_SQUARES, slot] = least_squares
    flags[SINGULAR, slot] = singular
    flags[UNCONVERGED, slot] = unconverged


@_jit
def _mul4(A, B, out):
    """out = A B for 4 × 4 arrays (no BLAS: numba's matmul would need SciPy)."""
    for r in range(4):
        for c in range(4):
            out[r, c] = (
                A[r, 0] * B[0, c] + A[r, 1] * B[1, c] + A[r, 2] * B[2, c] + A[r, 3] * B[3, c]
            )


@_jit
def _clear(q_out, flags):
    for s in range(N_SOLUTIONS):
        for f in range(N_FLAGS):
            flags[f, s] = False
        for j in range(6):
            q_out[s, j] = np.nan


@_jit
def _loop(P, R_T, p_T, G):
    """G (4, 4) = the normalised loop T M⁻¹ of the target (positions / length scale)."""
    M_inv = P[HOME_INV : HOME_INV + 16].reshape(4, 4)
    Tn = np.empty((4, 4))
    for r in range(3):
        for c in range(3):
            Tn[r, c] = R_T[r][c]
        Tn[r, 3] = p_T[r] * P[INV_SCALE]
        Tn[3, r] = 0.0
    Tn[3, 3] = 1.0
    _mul4(Tn, M_inv, G)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _roots_workspace():
    """Fresh workspaces of :func:`_arrangement_roots`, in its argument order: we, qe (6, 3),
    Ge (4, 4), perm (6,) int, Mc (3, 12, 12), Bqr (14, 8), beta (8,), const (14,), zr, zi
    (MAX_DEGREE,) and info (4,)."""
    return (
        np.empty((6, 3)),
        np.empty((6, 3)),
        np.empty((4, 4)),
        np.empty(6, dtype=np.int64),
        np.empty((3, 12, 12)),
        np.empty((14, 8)),
        np.empty(8),
        np.empty(14),
        np.empty(MAX_DEGREE),
        np.empty(MAX_DEGREE),
        np.empty(4),
    )


@_jit
def _arrangement_roots(P, G, k, we, qe, Ge, perm, Mc, Bqr, beta, const, zr, zi, info):
    """Set up arrangement k of the arm for the normalised loop G; all roots of det M(θ).

    Writes the roots z (real parts zr, imaginary parts zi) and info = (var, half the number of
    roots d, the normalisation of det, the determinant margin). Returns the number of roots:
    0 when M(θ) is singular for every θ (a degenerate arrangement, or a pose where the
    elimination degenerates).
    """
    w = P[W : W + 18].reshape(6, 3)
    q = P[Q : Q + 18].reshape(6, 3)
    base = ARR + 3 * k
    reverse, shift, var = P[base] > 0.5, int(P[base + 1]), int(P[base + 2])
    el.arrange(w, q, G, reverse, shift, we, qe, Ge, perm)
    el.build_system(we, qe, Ge, var, Mc, Bqr, beta, const)
    a = np.empty(el.N_DEGREE + 1)
    b = np.empty(el.N_DEGREE + 1)
    big = np.empty(1)
    margin = el.det_coefficients(Mc, a, b, big)
    info[0] = var
    info[2] = big[0]
    info[3] = margin
    if not margin > el.DEGENERATE_MARGIN:
        info[1] = 0
        return 0
    c = np.empty(MAX_DEGREE + 1, dtype=np.complex128)
    n = trig_to_poly(a, b, c)
    info[1] = n // 2
    aberth(c, n, zr, zi, _ROOT_STEP)
    return n


@_jit
def _refit(Mc, info, zr, zi, n, group, m, A, out_r, out_i):
    """Refit the m roots group[:m] (indices into zr, zi) of det M from exact determinants.

    Near a cluster det M is flat and its trigonometric coefficients, exact only to the
    round-off of its largest values, resolve the roots there badly (to ~1e-3 for three or
    more roots, ~1e-4 for a pair 1e-4 apart). Evaluated directly near the cluster, det M(θ)
    is accurate to the round-off of its *local* size; with the other roots divided out,
    p(z) = z^d det M(θ) / Π_{others} (z − z_j) is exactly a polynomial of degree m in z, fitted
    at m + 1 Chebyshev angles spanning the cluster and solved (:func:`_roots.local_roots`).
    The refitted roots are written to out_r, out_i; returns False if the fit degenerated.
    """
    lo = np.inf
    hi = -np.inf
    ref = math.atan2(zi[group[0]], zr[group[0]])
    for g in range(m):
        t = _wrap(math.atan2(zi[group[g]], zr[group[g]]) - ref)
        lo = min(lo, t)
        hi = max(hi, t)
    centre = ref + 0.5 * (lo + hi)
    half = 0.75 * (hi - lo) + _REFIT_MARGIN
    d = int(info[1])
    big = info[2]
    x = np.empty(m + 1)
    values = np.empty(m + 1, dtype=np.complex128)
    for k in range(m + 1):
        x[k] = math.cos(math.pi * (k + 0.5) / (m + 1))
        theta = centre + half * x[k]
        zk = complex(math.cos(theta), math.sin(theta))
        value = el.det_at(Mc, theta, A) / big * complex(math.cos(d * theta), math.sin(d * theta))
        for j in range(n):
            inside = False
            for g in range(m):
                inside = inside or group[g] == j
            if not inside:
                value /= zk - complex(zr[j], zi[j])
        values[k] = value
    return local_roots(centre, half, x, values, m, out_r, out_i)


@_jit
def _same_solution(C, R_T, p_T, q_out, flags, count, theta, singular, mid):
    """The slot of the first ``count`` that holds the exact solution ``theta``, or −1.

    Equal joints (to DUPLICATE_RTOL) are one solution. So are two close configurations (within
    _SAME_SPAN) whose midpoint also reproduces the pose to _MIDPOINT_RTOL (a thousand times the
    round-off of a polished solution: between two distinct solutions, even a fold's pair
    1e-4 apart, the pose error rises above it), or that are both singular: at a singular
    solution Newton converges only linearly and the configurations that reproduce the pose form
    a sliver up to ~1e-3 long along the Jacobian's null directions, which no fixed joint
    tolerance separates from two distinct solutions.
    """
    for s in range(count):
        far = 0.0
        for j in range(6):
            far = max(far, abs(_wrap(theta[j] - q_out[s, j])))
        if far <= DUPLICATE_RTOL:
            return s
        if far <= _SAME_SPAN:
            if singular and flags[SINGULAR, s]:
                return s
            for j in range(6):
                mid[j] = q_out[s, j] + 0.5 * _wrap(theta[j] - q_out[s, j])
            R, p = fk_tuple(C, mid)
            pos, rot = pose_residual(C, R_T, p_T, R, p)
            if pos <= _MIDPOINT_RTOL and rot <= _MIDPOINT_RTOL:
                return s
    return -1


@_jit
def _accept(C, R_T, p_T, theta, q_out, flags, count, J, A6, e, dq):
    """Polish ``theta`` by Newton on the FK; write it to slot ``count`` if it reproduces the
    pose and is new. Returns (the new count, the slot of the solution it is — new or found
    before —, or −1 if it does not reproduce the pose; N_SOLUTIONS when the slots are full)."""
    steps, creep, patience = _RUNTIME[1], _RUNTIME[2], _RUNTIME[3]
    pos, rot = newton(C, R_T, p_T, theta, steps, J, A6, e, dq, patience)
    err = max(pos, rot)
    if _POLISHED < err <= _CREEP:
        # Slow, linear convergence: a singular solution (Newton's rate there is 1/2 at best).
        # Unless it is one already found (a singular slot close by: creeping costs 60 steps),
        # let it creep in to round-off, so that its joints are as accurate as they can be.
        for s in range(count):
            if flags[SINGULAR, s]:
                far = 0.0
                for j in range(6):
                    far = max(far, abs(_wrap(theta[j] - q_out[s, j])))
                if far <= _SAME_SPAN:
                    return count, s
        pos, rot = newton(C, R_T, p_T, theta, creep, J, A6, e, dq, creep)
    if not (pos <= FK_CHECK_RTOL and rot <= FK_CHECK_RTOL):
        return count, -1
    if count >= N_SOLUTIONS:
        return count, N_SOLUTIONS
    singular = _pivot_ratio(C, theta, J) < JACOBIAN_SINGULAR_RTOL
    same = _same_solution(C, R_T, p_T, q_out, flags, count, theta, singular, e)
    if same >= 0:
        return count, same
    _write_exact(q_out, flags, count, theta, singular)
    return count + 1, count


@_jit
def _from_roots(P, R_T, p_T, G, k, tau, q_out, flags, count):
    """The solutions from arrangement k's roots near the unit circle (within ``tau``) of the
    loop G, polished towards the target (R_T, p_T) and added to the slots.

    Roots within _WIDE of the circle that lie within _GROUP_GAP of each other are a group:
    refitted from exact determinants (:func:`_refit`). Then roots closer than _CLUSTER in θ (a
    double root, or two solutions sharing θ to within the root accuracy) are one candidate
    angle, solved with the null space split. Returns (count, whether the result is doubtful —
    a root on the circle none of whose candidates converged —, whether the arrangement
    degenerated at this pose).
    """
    C = P[CHAIN : CHAIN + CHAIN_SIZE]
    we, qe, Ge, perm, Mc, Bqr, beta, const, zr, zi, info = _roots_workspace()
    n_roots = _arrangement_roots(P, G, k, we, qe, Ge, perm, Mc, Bqr, beta, const, zr, zi, info)
    if n_roots == 0:
        return count, False, True
    var = int(info[0])
    A = np.empty((12, 12))
    # The roots near the circle by angle; groups refitted.
    theta = np.empty(MAX_DEGREE)
    order = np.empty(MAX_DEGREE, dtype=np.int64)
    n_wide = 0
    for i in range(n_roots):
        if abs(math.sqrt(zr[i] * zr[i] + zi[i] * zi[i]) - 1.0) <= _WIDE:
            theta[n_wide] = math.atan2(zi[i], zr[i])
            order[n_wide] = i
            n_wide += 1
    sorted_idx = np.argsort(theta[:n_wide])
    wide = np.empty(MAX_DEGREE, dtype=np.int64)
    for i in range(n_wide):
        wide[i] = order[sorted_idx[i]]
    # start the circular scan after the largest gap, so that no group straddles the start
    start = 0
    if n_wide > 1:
        biggest = -1.0
        for i in range(n_wide):
            a_i = math.atan2(zi[wide[i]], zr[wide[i]])
            a_n = math.atan2(zi[wide[(i + 1) % n_wide]], zr[wide[(i + 1) % n_wide]])
            gap = _wrap(a_n - a_i) % (2.0 * math.pi) if n_wide > 1 else 2.0 * math.pi
            if gap > biggest:
                biggest, start = gap, (i + 1) % n_wide
    cand_theta = np.empty(2 * MAX_DEGREE)
    n_cand = 0
    shaky = False
    group = np.empty(MAX_DEGREE, dtype=np.int64)
    out_r = np.empty(MAX_DEGREE)
    out_i = np.empty(MAX_DEGREE)
    i = 0
    while i < n_wide:
        m = 1
        group[0] = wide[(start + i) % n_wide]
        while i + m < n_wide:
            prev = wide[(start + i + m - 1) % n_wide]
            nxt = wide[(start + i + m) % n_wide]
            gap = _wrap(math.atan2(zi[nxt], zr[nxt]) - math.atan2(zi[prev], zr[prev]))
            if abs(gap) > _GROUP_GAP:
                break
            group[m] = nxt
            m += 1
        # A tight pair (Aberth's two halves of a double root, both settled within _TIGHT) is
        # already as good as a refit would make it: the null space split takes it from there.
        tight = False
        if m == 2:
            dr = zr[group[0]] - zr[group[1]]
            di = zi[group[0]] - zi[group[1]]
            tight = dr * dr + di * di <= _TIGHT * _TIGHT
        refitted = m > 1 and not tight
        refitted = refitted and _refit(Mc, info, zr, zi, n_roots, group, m, A, out_r, out_i)
        if refitted:
            # The refit moved the group's roots far: the global roots were poor there, and so
            # may the refit be (it trusts their count) — doubtful.
            for g in range(m):
                moved = 2.0 * math.pi
                for h in range(m):
                    dr = out_r[h] - zr[group[g]]
                    di = out_i[h] - zi[group[g]]
                    moved = min(moved, math.sqrt(dr * dr + di * di))
                shaky = shaky or moved > _REFIT_TRUST
        for g in range(m):
            rr = out_r[g] if refitted else zr[group[g]]
            ri = out_i[g] if refitted else zi[group[g]]
            if abs(math.sqrt(rr * rr + ri * ri) - 1.0) <= tau:
                cand_theta[n_cand] = math.atan2(ri, rr)
                n_cand += 1
        i += m
    near = np.sort(cand_theta[:n_cand])
    V = np.empty((6, 12))
    ints = np.empty(12, dtype=np.int64)
    cand = np.empty((3, 6))
    q6 = np.empty(6)
    J = np.empty((6, 6))
    A6 = np.empty((6, 7))
    e = np.empty(6)
    dq = np.empty(6)
    missed = False
    i = 0
    while i < n_cand:
        j = i + 1
        while j < n_cand and near[j] - near[j - 1] <= _CLUSTER:
            j += 1
        size = j - i
        # A pair is one double root (or two solutions nearly sharing θ): solved once at its
        # mean. A larger cluster holds several: each of its roots is tried, split.
        n_try = 1 if size <= 2 else size
        for t in range(n_try):
            if size <= 2:
                angle = near[i] if size == 1 else 0.5 * (near[i] + near[i + 1])
            else:
                angle = near[i + t]
            n_c, deep = _candidates_at(
                we, qe, Ge, perm, var, Mc, Bqr, beta, const, angle, size > 1, A, V, ints, cand
            )
            shaky = shaky or deep
            first = -1
            second = False
            for c in range(n_c):
                for jj in range(6):
                    q6[jj] = cand[c, jj]
                count, slot = _accept(C, R_T, p_T, q6, q_out, flags, count, J, A6, e, dq)
                if slot >= 0 and first < 0:
                    first = slot
                elif slot >= 0 and slot != first:
                    second = True
            # A root on the circle whose candidates all fail: an extraneous root of the
            # elimination, or solutions its null space could not give (a singular one). A
            # double root (a pair of roots, or a surely two-dimensional null space) that gives
            # fewer than two solutions: its split failed (three solutions sharing θ, say).
            missed = missed or first < 0 or ((size > 1 or n_c == 2) and not second)
        i = j
    return count, missed or shaky, False


@_jit
def _solve_target(P, R_T, p_T, R_E, p_E, tau, q_out, flags, count):
    """Solutions of the target (R_T, p_T) from the roots of the arm's arrangements for the
    pose (R_E, p_E) (the target itself, or a nudged one), in order: the next arrangement is
    solved only when the previous one's result is doubtful (degenerate at this pose, crowded
    roots, or a root none of whose candidates converged). Returns (count, whether every
    arrangement was doubtful)."""
    G = np.empty((4, 4))
    _loop(P, R_E, p_E, G)
    for k in range(int(P[N_ARR])):
        count, crowded, degenerate = _from_roots(P, R_T, p_T, G, k, tau, q_out, flags, count)
        if not (crowded or degenerate):
            return count, False
    return count, True


@_jit
def _nudged(R_T, p_T, L, which):
    """The target moved by a small fixed twist (rotation _NUDGE radians, translation _NUDGE ×
    length scale, in the tool frame), forwards (``which`` 0) or backwards (1)."""
    sign = 1.0 if which == 0 else -1.0  # opposite moves: a fold keeps its pair on one side
    w = (0.6 * sign * _NUDGE, -0.48 * sign * _NUDGE, 0.64 * sign * _NUDGE)
    v = (-0.36 * sign * _NUDGE * L, 0.8 * sign * _NUDGE * L, 0.48 * sign * _NUDGE * L)
    angle = math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
    k = (w[0] / angle, w[1] / angle, w[2] / angle)
    c, s_ = math.cos(angle), math.sin(angle)
    t = 1.0 - c
    Rw = (
        (c + t * k[0] * k[0], t * k[0] * k[1] - s_ * k[2], t * k[0] * k[2] + s_ * k[1]),
        (t * k[0] * k[1] + s_ * k[2], c + t * k[1] * k[1], t * k[1] * k[2] - s_ * k[0]),
        (t * k[0] * k[2] - s_ * k[1], t * k[1] * k[2] + s_ * k[0], c + t * k[2] * k[2]),
    )
    R2 = v3.mat_mul(R_T, Rw)
    p2 = v3.add(p_T, v3.mat_vec(R_T, v))
    return R2, p2


@_jit
def _solve_pose(P, R_T, p_T, q_out, flags):
    """Fill q_out (16, 6) and flags (4, 16) for the target (R_T, p_T) (a rotation and a point).

    Returns the number of slots written.
    """
    _clear(q_out, flags)
    count, doubtful = _solve_target(
        P, R_T, p_T, R_T, p_T, ROOT_CIRCLE_RTOL, q_out, flags, _RUNTIME[0]
    )
    if doubtful or count == 0:
        # The rescue: at symmetric poses the elimination degenerates (M(θ) singular for every
        # θ) or its roots are unreliable. Take the roots of two slightly moved targets, wider
        # (a singular solution of the target turns into a complex pair of roots there, with
        # an imaginary part of about the square root of the nudge), and polish their
        # candidates on the target itself.
        for which in range(2):
            R2, p2 = _nudged(R_T, p_T, P[CHAIN + CHAIN_SIZE - 1], which)
            count, _ = _solve_target(P, R_T, p_T, R2, p2, _NUDGE_CIRCLE, q_out, flags, count)
    if count == 0:
        count = _least_squares(P, R_T, p_T, q_out, flags)
    return count


@_jit
def _lm(C, R_T, p_T, theta, n_iter, J, A6, e, dq, trial):
    """Levenberg–Marquardt on the pose residual r(θ) = [(p_t − p) / L, φ] (:func:`_residual`)
    from ``theta``, in place: a local minimiser of ‖r‖² = (tool point distance / length
    scale)² + (rotation angle)². Returns ‖r‖ at the final θ. J is its exact Jacobian (−∂r/∂θ)."""
    lam = 1e-3
    err = _residual(C, R_T, p_T, theta, J, e)
    for _ in range(n_iter):
        g_norm = 0.0  # ‖Jᵀ r‖∞: the gradient of ½‖r‖², up to sign
        for c in range(6):
            acc = 0.0
            for r in range(6):
                acc += J[r, c] * e[r]
            g_norm = max(g_norm, abs(acc))
        if g_norm <= 1e-14 * (1.0 + err):
            break
        if not _damped_step(J, e, lam, dq, A6):
            break
        for j in range(6):
            trial[j] = theta[j] + dq[j]
        err_t = _residual(C, R_T, p_T, trial, J, e)
        if err_t < err:
            for j in range(6):
                theta[j] = trial[j]
            err = err_t
            lam = max(lam * 0.2, 1e-12)
        else:
            lam *= 10.0
            if lam > 1e10:
                break
            err = _residual(C, R_T, p_T, theta, J, e)
    _residual(C, R_T, p_T, theta, J, e)
    return err


@_jit
def _residual(C, R_T, p_T, theta, J, r):
    """r (6,) = [(p_t − p) / L, φ] at θ (p the tool point, φ the rotation vector of R_t Rᵀ) and
    J (6, 6) = −∂r/∂θ; returns ‖r‖.

    With the space Jacobian's column i = [v_i; ω_i], the tool point moves by v_i + ω_i × p and
    φ by −J_r(φ)⁻¹ ω_i, J_r⁻¹(φ) = I + ½ [φ]× + (1/θ² − cot(θ/2) / (2θ)) [φ]×², θ = |φ| (the
    inverse right Jacobian of SO(3); Chirikjian, Stochastic Models, Information Theory, and Lie
    Groups, vol. 2, eq. (10.86)).
    """
    L = C[CHAIN_SIZE - 1]
    R, p = fk_and_jacobian(C, theta, J)
    w = rotation_error(R_T, R)
    angle = math.sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2])
    if angle < 1e-4:  # series of 1/θ² − cot(θ/2)/(2θ): 1/12 + θ²/720 (round-off below 1e-4)
        k2 = 1.0 / 12.0 + angle * angle / 720.0
    else:
        k2 = 1.0 / (angle * angle) - 1.0 / (2.0 * angle * math.tan(0.5 * angle))
    acc = 0.0
    for i in range(3):
        r[i] = (p_T[i] - p[i]) / L
        r[i + 3] = w[i]
        acc += r[i] * r[i] + w[i] * w[i]
    for c in range(6):
        v = (J[0, c], J[1, c], J[2, c])
        om = (J[3, c], J[4, c], J[5, c])
        pv = v3.add(v, v3.cross(om, p))  # the tool point's velocity
        wxo = v3.cross(w, om)
        wwo = v3.cross(w, wxo)
        for i in range(3):
            J[i, c] = pv[i] / L
            J[i + 3, c] = om[i] + 0.5 * wxo[i] + k2 * wwo[i]
    return math.sqrt(acc)


@_jit
def _damped_step(J, e, lam, dq, A):
    """dq = (JᵀJ + λ (1 + diag JᵀJ))⁻¹ Jᵀ e by Cholesky (A (6, 7) workspace)."""
    for r in range(6):
        for c in range(r + 1):
            acc = 0.0
            for k in range(6):
                acc += J[k, r] * J[k, c]
            A[r, c] = acc
        A[r, r] += lam * (1.0 + A[r, r])
        acc = 0.0
        for k in range(6):
            acc += J[k, r] * e[k]
        A[r, 6] = acc
    return cholesky_solve6(A, dq)


@_jit
def _root_starts(P, G, k, starts, n_starts):
    """Joint candidates at the roots nearest the unit circle (θ = arg z) of arrangement k for the
    loop G, appended to starts (n, 6) from row n_starts: the configurations where det M comes
    closest to vanishing. Returns the new number of rows."""
    we, qe, Ge, perm, Mc, Bqr, beta, const, zr, zi, info = _roots_workspace()
    n_roots = _arrangement_roots(P, G, k, we, qe, Ge, perm, Mc, Bqr, beta, const, zr, zi, info)
    dist = np.empty(MAX_DEGREE)
    for i in range(n_roots):
        dist[i] = abs(math.sqrt(zr[i] * zr[i] + zi[i] * zi[i]) - 1.0)
    by_dist = np.argsort(dist[:n_roots])
    A = np.empty((12, 12))
    V = np.empty((6, 12))
    ints = np.empty(12, dtype=np.int64)
    cand = np.empty((3, 6))
    split = _RUNTIME[0] > 0
    for r in range(min(n_roots, _N_LS_STARTS)):
        i = by_dist[r]
        angle = math.atan2(zi[i], zr[i])
        n_c, _ = _candidates_at(
            we, qe, Ge, perm, int(info[0]), Mc, Bqr, beta, const, angle, split, A, V, ints, cand
        )
        for c in range(n_c):
            finite = True
            for j in range(6):
                finite = finite and math.isfinite(cand[c, j])
            if finite and n_starts < starts.shape[0]:
                starts[n_starts, :] = cand[c]
                n_starts += 1
    return n_starts


@_jit
def _least_squares(P, R_T, p_T, q_out, flags):
    """No exact solution: the closest configurations found, flagged ``least_squares``.

    The pose is out of reach, so det M(θ) has no root on the unit circle. Starts: the joints at
    the :data:`_N_LS_STARTS` roots nearest the circle (θ = arg z) of the first arrangement that
    is not degenerate at the pose, else of the nudged targets' (:func:`_nudged`), and always
    the zero configuration and its turns of joints 1 and 3 by ±π/2 and π. From each,
    Levenberg–Marquardt (:func:`_lm`) converges to a local minimiser of
    (tool point distance / length scale)² + (rotation angle)². Returned: the smallest found
    and the distinct minimisers tied with it (error within _LS_TIE = 1 % of it, plus
    FK_CHECK_RTOL: mirror images of a symmetric arm), best first, each flagged
    ``least_squares``; one that reproduces the pose to CANDIDATE_RTOL but not FK_CHECK_RTOL
    (a pose at the edge of reach, where Newton converges slowly) is flagged ``unconverged``
    instead, one that reproduces it exactly after all is exact. This is the closest
    configuration the search can justify, not a proof of the global minimum. At least one
    slot is always filled.
    """
    C = P[CHAIN : CHAIN + CHAIN_SIZE]
    n_max = 3 * _N_LS_STARTS + _N_FIXED_STARTS
    starts = np.empty((n_max, 6))
    n_starts = _RUNTIME[0]
    G = np.empty((4, 4))
    for attempt in range(3):  # the target, then the two nudged targets
        if attempt == 0:
            _loop(P, R_T, p_T, G)
        else:
            R2, p2 = _nudged(R_T, p_T, C[CHAIN_SIZE - 1], attempt - 1)
            _loop(P, R2, p2, G)
        for k in range(int(P[N_ARR])):
            n_starts = _root_starts(P, G, k, starts, n_starts)
            if n_starts > 0:
                break
        if n_starts > 0:
            break
    for f in range(_N_FIXED_STARTS):
        for j in range(6):
            starts[n_starts, j] = 0.0
        starts[n_starts, 0] = 0.5 * math.pi * (f % 4)
        starts[n_starts, 2] = 0.5 * math.pi * (f // 4)
        n_starts += 1
    theta = np.empty(6)
    trial = np.empty(6)
    J = np.empty((6, 6))
    A6 = np.empty((6, 7))
    e = np.empty(6)
    dq = np.empty(6)
    results = np.empty((n_max, 6))
    errors = np.empty(n_max)
    n_res = _RUNTIME[0]
    for r in range(n_starts):
        for j in range(6):
            theta[j] = starts[r, j]
        err = _lm(C, R_T, p_T, theta, _LM_ITER, J, A6, e, dq, trial)
        if not math.isfinite(err) or _is_duplicate(results, n_res, theta, 1e-6):
            continue
        results[n_res, :] = theta
        errors[n_res] = err
        n_res += 1
    order = np.argsort(errors[:n_res])
    best = errors[order[0]]
    count = _RUNTIME[0]
    for i in order:
        if errors[i] > (1.0 + _LS_TIE) * best + FK_CHECK_RTOL or count >= N_SOLUTIONS:
            break
        for j in range(6):
            theta[j] = results[i, j]
        pos, rot = newton(C, R_T, p_T, theta, _RUNTIME[1], J, A6, e, dq, _RUNTIME[3])
        exact = pos <= FK_CHECK_RTOL and rot <= FK_CHECK_RTOL
        if not exact:
            for j in range(6):
                theta[j] = results[i, j]
        near = pos <= CANDIDATE_RTOL and rot <= CANDIDATE_RTOL
        singular = _pivot_ratio(C, theta, J) < JACOBIAN_SINGULAR_RTOL
        _write(q_out, flags, count, theta, not (exact or near), singular, near and not exact)
        count += 1
    return count


@_jit
def _solve_one(P, T, q, flags):
    """One pose T (4, 4): the calling convention of :mod:`screwik.solvers._base` (returns the
    input rotation error, or −status when T is refused; the seed in q's first row is not
    used: no solution of a general arm is free)."""
    status, R_T, p_T, deviation = read_target(T, P[CHAIN + CHAIN_SIZE - 1])
    if status != OK:
        _clear(q, flags)
        return -float(status)
    _solve_pose(P, R_T, p_T, q, flags)
    return deviation


def _solve_one_c(P, n, T, q, flags):
    """:func:`_solve_one` with C arguments (pointers): compiled as a C function on first use
    (:func:`~screwik.solvers._base.c_entry`), the kernel a one-pose call reaches from Python."""
    return _solve_one(*c_arrays(P, n, T, q, flags, N_SOLUTIONS))


@_jit
def _solve_range(P, T, q, flags, deviation, status, start, stop):
    """Poses T[start:stop] in turn; q (n, 16, 6), flags (4, n, 16), deviation (n,), status (n,).

    Each pose's flags are filled in a C-contiguous (4, 16) array and copied: the pose kernel
    then has one type signature for both entry points (numba would otherwise compile the whole
    tree again for the strided flags[:, m]).
    """
    local = np.empty((N_FLAGS, N_SOLUTIONS), dtype=np.bool_)
    for m in range(start, stop):
        code, R_T, p_T, deviation[m] = read_target(T[m], P[CHAIN + CHAIN_SIZE - 1])
        status[m] = code
        if code != OK:
            _clear(q[m], local)
        else:
            _solve_pose(P, R_T, p_T, q[m], local)
        for f in range(N_FLAGS):
            for k in range(N_SOLUTIONS):
                flags[f, m, k] = local[f, k]


@_jit
def _solve_serial(P, T, seed, q, flags, deviation, status):
    """Poses T (n, 4, 4) on the calling thread (the ``serial`` kernel of :class:`KernelSolver`)."""
    _solve_range(P, T, q, flags, deviation, status, 0, T.shape[0])


_CHUNK = 16  # poses per task of the batch path; a few tasks per thread balance the load
_executor: ThreadPoolExecutor | None = None


def _solve_many(
    P: NDArray[np.float64],
    T: NDArray[np.float64],
    seed: NDArray[np.float64],
    q: NDArray[np.float64],
    flags: NDArray[np.bool_],
    deviation: NDArray[np.float64],
    status: NDArray[np.int8],
) -> None:
    """Poses T (n, 4, 4) on all cores: the ``many`` kernel of :class:`KernelSolver`.

    Chunks of poses go to a pool of NUMBA_NUM_THREADS Python threads, each running the serial
    compiled kernel (:func:`_solve_range`, which releases the GIL). Not ``prange``: numba's
    parallel compilation of this call tree costs ten seconds more at the first call, the
    threads cost nothing measurable per batch.
    """
    global _executor
    n = T.shape[0]
    threads = max(1, int(numba.config.NUMBA_NUM_THREADS))  # type: ignore[attr-defined]
    if threads == 1 or n <= _CHUNK:
        _solve_range(P, T, q, flags, deviation, status, 0, n)
        return
    if _executor is None:
        _executor = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="screwik-general")
    tasks = [
        _executor.submit(
            _solve_range, P, T, q, flags, deviation, status, start, min(n, start + _CHUNK)
        )
        for start in range(0, n, _CHUNK)
    ]
    for task in tasks:
        task.result()


KERNELS = Kernels(_solve_one, _solve_many, _solve_serial, _solve_one_c)

# --------------------------------------------------------------------------------------------
# The Python face.
# --------------------------------------------------------------------------------------------

Arrangement = tuple[bool, int, int]
"""(reverse, shift, var): see :func:`screwik.solvers._elimination.arrange` and ``build_system``."""

ARRANGEMENTS: tuple[Arrangement, ...] = tuple(
    (reverse, shift, var) for reverse in (False, True) for shift in range(6) for var in range(3)
)
_PROBE_POSES = 24  # per kind: uniform joints, and joints at multiples of π/4
_PROBE_SEED = 20201


def _pack(robot: Robot, arrangements: tuple[Arrangement, ...]) -> NDArray[np.float64]:
    L = robot.length_scale
    M = np.array(robot.home)
    M[:3, 3] /= L
    M_inv = np.eye(4)
    M_inv[:3, :3] = M[:3, :3].T
    M_inv[:3, 3] = -M[:3, :3].T @ M[:3, 3]
    arr = np.zeros(3 * MAX_ARRANGEMENTS)
    for k, (reverse, shift, var) in enumerate(arrangements):
        arr[3 * k : 3 * k + 3] = (float(reverse), float(shift), float(var))
    values: dict[str, object] = {
        "chain": pack_chain(robot), "w": robot.axes, "q": robot.points / L, "M_inv": M_inv,
        "inv_scale": 1.0 / L, "n_arr": float(len(arrangements)), "arr": arr,
    }  # fmt: skip
    params = pack_fields(_FIELDS, values)
    params.setflags(write=False)
    return params


def _probe_joints() -> NDArray[np.float64]:
    """Seeded probe joints: uniform, and multiples of π/4 (the symmetric poses that make some
    arrangements degenerate)."""
    rng = np.random.default_rng(_PROBE_SEED)
    uniform = rng.uniform(-np.pi, np.pi, size=(_PROBE_POSES, 6))
    quarter = rng.integers(-4, 5, size=(_PROBE_POSES, 6)) * (np.pi / 4)
    return np.concatenate([uniform, quarter])


@njit(cache=True, nogil=True, error_model="numpy")
def _doubtful_count(P, T):
    """How many of the poses T (n, 4, 4) arrangement 0 of P alone finds doubtful."""
    q = np.empty((N_SOLUTIONS, 6))
    flags = np.empty((N_FLAGS, N_SOLUTIONS), dtype=np.bool_)
    G = np.empty((4, 4))
    doubtful = 0
    for m in range(T.shape[0]):
        _status, R_T, p_T, _ = read_target(T[m], P[CHAIN + CHAIN_SIZE - 1])
        _clear(q, flags)
        _loop(P, R_T, p_T, G)
        _, shaky, degenerate = _from_roots(
            P, R_T, p_T, G, _RUNTIME[0], ROOT_CIRCLE_RTOL, q, flags, _RUNTIME[0]
        )
        doubtful += shaky or degenerate
    return doubtful


def _variable_joint(arrangement: Arrangement) -> int:
    """The arm joint that is the search variable θ of ``arrangement``."""
    reverse, shift, var = arrangement
    src = (2 + var + shift) % 6
    return 5 - src if reverse else src


def _solve_with(params: NDArray[np.float64], poses: NDArray[np.float64]) -> tuple:
    n = poses.shape[0]
    q = np.empty((n, N_SOLUTIONS, 6))
    flags = np.empty((N_FLAGS, n, N_SOLUTIONS), dtype=np.bool_)
    seeds = np.zeros((1, 6))
    seeds.setflags(write=False)
    _solve_many(params, poses, seeds, q, flags, np.empty(n), np.empty(n, dtype=np.int8))
    return q, flags


def _root_gap(q: NDArray[np.float64], exact: NDArray[np.bool_], joint: int) -> float:
    """The median over poses of the smallest gap between the variable joint's distinct angles
    (radians) among the exact solutions: how well separated the roots of det M are. Solutions
    that share the angle (a double root, split exactly by the null space) do not count; two
    that nearly share it (1e-4 apart, as the CRX's twins in θ2) need a refit."""
    gaps = []
    for pose in range(q.shape[0]):
        angles = q[pose, exact[pose], joint]
        d = np.abs(np.angle(np.exp(1j * (angles[:, None] - angles[None, :]))))
        d = d[np.triu(d > 1e-6, k=1)]
        if d.size:
            gaps.append(float(d.min()))
    return float(np.median(gaps)) if gaps else 0.0


def rank_arrangements(robot: Robot) -> list[tuple[tuple[float, float, float], Arrangement]]:
    """Every arrangement of the loop scored on ``robot``, best first: (score, arrangement).

    Each of the 36 arrangements (chain reversed or not × 6 cyclic shifts, i.e. which joint's
    line is eliminated × which of the three left-hand joints is the search variable) solves the
    seeded probe poses (:func:`_probe_joints`) alone; the score is the fraction of generating
    joints recovered, then the fraction of poses whose roots it finds doubtful (degenerate,
    crowded or shaky: where it needs help), fewest first, then how well its roots are
    separated (:func:`_root_gap`). Many arrangements are degenerate for real arms (axes that
    meet or are parallel make M(θ) singular for every θ, or B rank deficient) and score 0.
    """
    joints = _probe_joints()
    poses = np.ascontiguousarray(robot.fk(joints))
    scored = []
    for arrangement in ARRANGEMENTS:
        params = _pack(robot, (arrangement,))
        doubtful = _doubtful_count(params, poses) / poses.shape[0]
        if doubtful == 1.0:  # degenerate everywhere: nothing to solve
            scored.append(((0.0, -1.0, 0.0), arrangement))
            continue
        q, flags = _solve_with(params, poses)
        exact = flags[VALID] & ~flags[LEAST_SQUARES] & ~flags[UNCONVERGED]
        diff = np.abs(np.angle(np.exp(1j * (q - joints[:, None, :]))))
        hit = np.any(exact & np.all(diff < 1e-6, axis=-1), axis=-1)
        gap = _root_gap(q, exact, _variable_joint(arrangement))
        scored.append(((float(hit.mean()), -doubtful, gap), arrangement))
    scored.sort(key=lambda item: item[0], reverse=True)
    return scored


def choose_arrangement(robot: Robot) -> tuple[tuple[Arrangement, ...], float]:
    """The arrangements the solver tries on ``robot``, in order, and the best one's probe recall.

    The best of :func:`rank_arrangements`, then up to two fallbacks with other search variables
    (a cluster of roots in one arrangement's variable is generally resolved in another's).
    """
    ranked = rank_arrangements(robot)
    best_score, best = ranked[0]
    chosen = [best]
    for score, arrangement in ranked[1:]:
        if len(chosen) == MAX_ARRANGEMENTS or score[0] <= 0.0:
            break
        if all(_variable_joint(arrangement) != _variable_joint(a) for a in chosen):
            chosen.append(arrangement)
    return tuple(chosen), best_score[0]


class GeneralSolver(KernelSolver):
    """All solutions (up to 16) of any 6R arm; ``solve(T, seed)`` -> IKSolutions (K = 16).

    Parameters
    ----------
    robot : Robot
        Any 6R arm. The arrangements of the elimination are chosen on construction
        (:func:`choose_arrangement`, 0.1–1 s after the kernels are compiled).
    arrangements : sequence of (bool, int, int), optional
        Force the arrangements (reverse, shift, var), tried in order, instead of measuring.

    ``seed`` is accepted for the common interface; the general solver has no free joint to
    choose, so it does not change the result.

    Raises
    ------
    ValueError
        If no arrangement recovers any probe pose (the elimination degenerates for every one:
        a planar arm, coincident axes), or for ``arrangements`` that are not valid.
    """

    def __init__(self, robot: Robot, arrangements: tuple[Arrangement, ...] | None = None) -> None:
        if arrangements is None:
            arrangements, score = choose_arrangement(robot)
            if score == 0.0:
                raise ValueError(
                    f"robot {robot.name or '(unnamed)'}: the general solver's elimination "
                    "degenerates or finds nothing for every arrangement of its loop on the probe "
                    "poses (M(θ) singular for every θ: e.g. parallel or coincident axes that "
                    "make the solutions a continuum)"
                )
        else:
            arrangements = tuple(tuple(a) for a in arrangements)  # type: ignore[misc]
            bad = [a for a in arrangements if a not in ARRANGEMENTS]
            if bad or not 1 <= len(arrangements) <= MAX_ARRANGEMENTS:
                raise ValueError(
                    f"arrangements must be 1 to {MAX_ARRANGEMENTS} of (reverse, shift, var) "
                    f"with reverse a bool, shift in 0..5 and var in 0..2; got {arrangements}"
                )
            score = float("nan")
        self.robot = robot
        self.arrangements = arrangements
        self.probe_recall = score
        super().__init__(_pack(robot, arrangements), KERNELS, N_SOLUTIONS)
