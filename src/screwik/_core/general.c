/* Every solution (up to 16) of any 6R arm: elimination to one equation in one joint, all roots.
 *
 * The kernel of screwik/solvers/general.py (whose docstring tells the method; the arrangements
 * are chosen there, in Python, over this kernel). Per pose:
 *
 * 1. the target, the arm and the chosen arrangement of the loop (which joint's line is
 *    eliminated, which joint is θ, the chain reversed or not) give the 12 × 12 matrix
 *    polynomial M(θ) (elimination.h);
 * 2. 17 determinants give det M(θ) exactly as a trigonometric polynomial; its 16 complex roots
 *    in z = e^{iθ} come from the Aberth–Ehrlich iteration (roots.h). Roots near the circle that
 *    crowd together are refitted from exact determinants with the other roots divided out
 *    (refit); those within ROOT_CIRCLE_RTOL of the unit circle are the candidate angles;
 * 3. at each candidate θ the null vector of M(θ) gives two more joints — a two-dimensional null
 *    space is split into its two monomial members —, least squares on the eliminated equations
 *    the next two and the remaining rotation the last;
 * 4. every candidate is polished by damped Newton on the POE forward kinematics (chain.h) and
 *    verified: one that reproduces T to FK_CHECK_RTOL is a solution; duplicates take one slot
 *    (same_solution);
 * 5. where the arrangement's result is doubtful the next arrangement of the arm's list is solved
 *    too; where every arrangement doubts (or nothing was found), two slightly moved targets are
 *    solved and their candidates polished on the target itself (the rescue); with no exact
 *    solution at all, least squares (least_squares).
 *
 * The parameter vector is packed by general.py (_pack, its _FIELDS: the GENERAL_* offsets of
 * layout.h). Every workspace is a fixed-size array on the stack.
 */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "chain.h"
#include "elimination.h"
#include "kernels.h"
#include "layout.h"
#include "roots.h"
#include "slots.h"
#include "target.h"
#include "tolerances.h"

#define N_SOLUTIONS GENERAL_N_SOLUTIONS

enum {
    NEWTON_ITER = 30,  /* quadratic from a simple root: ~3 steps; linear into a singular one */
    PATIENCE = 3,      /* Newton's stall rule (chain.h: newton): a start that does not converge */
    LM_ITER = 60,
    CREEP_ITER = 60,
    N_LS_STARTS = 6,   /* roots nearest the circle tried when nothing is exact */
    N_FIXED_STARTS = 8, /* and fixed configurations (joints 1 and 3 turned by multiples of π/2) */
    N_MAX_STARTS = 3 * N_LS_STARTS + N_FIXED_STARTS,
};
#define POLISHED 1e-14 /* a pose error below this is round-off (Newton stops there) */
#define CREEP 1e-4     /* a polish that stopped between POLISHED and this is continued, slowly */
#define LS_TIE 0.01    /* least-squares minimisers this close (relatively) to the best: returned */
/* Aberth stops moving a root once its correction is below this: a simple root is then exact
 * (cubic convergence), a double one within about this, enough for the null space split. */
#define ROOT_STEP 1e-7
/* Roots closer than this in θ are one cluster (a double root computed as a pair, or two
 * solutions sharing θ to within the root accuracy): one candidate angle, null space split. */
#define CLUSTER 1e-6
/* Roots within WIDE of the circle closer than GROUP_GAP (radians) to each other are refitted
 * from exact determinants; the fit spans the group and REFIT_MARGIN on either side ... */
#define WIDE 0.1
#define GROUP_GAP 0.05
#define REFIT_MARGIN 2e-3
/* ... except a pair already within TIGHT of each other (Aberth's halves of a double root). */
#define TIGHT 1e-6
/* A refit that moves a root farther than this (in z) marks the arrangement's result doubtful. */
#define REFIT_TRUST 2e-3
/* Second-smallest pivot of M(θ) (complete pivoting) relative to the largest below which the
 * null space may be two-dimensional (two solutions share θ, or are closer in θ than the roots
 * resolve): its rank-one members are tried too. Below NULL2_SURE it surely is, and the rank-11
 * vector (an arbitrary mix) is not tried. */
#define NULL2_RTOL 1e-2
#define NULL2_SURE 1e-5
/* Third-smallest pivot ratio below which the null space is taken as three-dimensional or more
 * (a root of multiplicity ≥ 3 at a symmetric pose): the arrangement's result is doubtful. */
#define NULL3_RTOL 1e-3
/* Size of the nudge of the rescue (radians, and × length scale): large enough that the moved
 * target's elimination is well conditioned, small enough for Newton to come back. */
#define NUDGE 1e-2
/* Roots of a nudged target within this of the unit circle give candidates (√NUDGE and more). */
#define NUDGE_CIRCLE 0.3
/* Two exact solutions closer than this (radians, every joint) are compared at their midpoint. */
#define SAME_SPAN 1e-2
#define MIDPOINT_RTOL 1e-12

/* One pose's outputs: q (16, 6) and flags (N_FLAGS, 16) row-major. */
typedef struct {
    double *q;
    bool *flags;
} general_out;

static inline bool *flag_at(general_out out, int flag, int slot)
{
    return &out.flags[flag * N_SOLUTIONS + slot];
}

/* The packed chain inside P. */
static inline const double *chain_of(const double *P) { return P + GENERAL_CHAIN; }

/* a % b as Python computes it for floats (the result takes the sign of b). */
static double py_mod(double a, double b)
{
    double mod = fmod(a, b);
    if (mod != 0.0) {
        if ((b < 0.0) != (mod < 0.0)) {
            mod += b;
        }
    }
    else {
        mod = copysign(0.0, b);
    }
    return mod;
}

/* R = the permutation that sorts A[0 .. n − 1] ascending (NaN last), as numba's np.argsort
 * (its default quicksort: insertion sort below 15 elements, median-of-three partitions above;
 * not stable, so ties come out in the order numba gives them). */
static bool sort_lt(double a, double b) { return a < b || (isnan(b) && !isnan(a)); }

static void insertion_sort(const double *A, int *R, int low, int high)
{
    if (high <= low) {
        return;
    }
    for (int i = low + 1; i <= high; i++) {
        int k = R[i];
        double v = A[k];
        int j = i;
        while (j > low && sort_lt(v, A[R[j - 1]])) {
            R[j] = R[j - 1];
            j -= 1;
        }
        R[j] = k;
    }
}

static void swap_int(int *a, int *b)
{
    int t = *a;
    *a = *b;
    *b = t;
}

static int partition(const double *A, int *R, int low, int high)
{
    int mid = (low + high) >> 1;
    if (sort_lt(A[R[mid]], A[R[low]])) {
        swap_int(&R[low], &R[mid]);
    }
    if (sort_lt(A[R[high]], A[R[mid]])) {
        swap_int(&R[high], &R[mid]);
    }
    if (sort_lt(A[R[mid]], A[R[low]])) {
        swap_int(&R[low], &R[mid]);
    }
    double pivot = A[R[mid]];
    swap_int(&R[high], &R[mid]);
    int i = low, j = high - 1;
    for (;;) {
        while (i < high && sort_lt(A[R[i]], pivot)) {
            i += 1;
        }
        while (j >= low && sort_lt(pivot, A[R[j]])) {
            j -= 1;
        }
        if (i >= j) {
            break;
        }
        swap_int(&R[i], &R[j]);
        i += 1;
        j -= 1;
    }
    swap_int(&R[i], &R[high]);
    return i;
}

static void argsort(const double *A, int n, int *R)
{
    for (int i = 0; i < n; i++) {
        R[i] = i;
    }
    if (n < 2) {
        return;
    }
    int stack[2 * 64];
    int ns = 0;
    stack[0] = 0;
    stack[1] = n - 1;
    ns = 1;
    while (ns > 0) {
        ns -= 1;
        int low = stack[2 * ns], high = stack[2 * ns + 1];
        while (high - low >= 15) {
            int i = partition(A, R, low, high);
            if (high - i > i - low) {
                if (high > i) {
                    stack[2 * ns] = i + 1;
                    stack[2 * ns + 1] = high;
                    ns += 1;
                }
                high = i - 1;
            }
            else {
                if (i > low) {
                    stack[2 * ns] = low;
                    stack[2 * ns + 1] = i - 1;
                    ns += 1;
                }
                low = i + 1;
            }
        }
        insertion_sort(A, R, low, high);
    }
}

/* Whether theta is within tol (every joint, wrapped) of one of the first count rows of q. */
static bool is_duplicate(const double (*q)[6], int count, const double theta[6], double tol)
{
    for (int s = 0; s < count; s++) {
        bool far = false;
        for (int j = 0; j < 6; j++) {
            if (fabs(wrap_angle(theta[j] - q[s][j])) > tol) {
                far = true;
                break;
            }
        }
        if (!far) {
            return true;
        }
    }
    return false;
}

/* Smallest over largest pivot of complete-pivoting LU of the space Jacobian at theta with
 * position rows divided by the length scale. */
static double pivot_ratio(const double *C, const double theta[6])
{
    double J[6][6];
    mat3 R;
    vec3 p;
    fk_and_jacobian(C, theta, J, &R, &p);
    double L = chain_scale(C);
    for (int c = 0; c < 6; c++) {
        for (int r = 0; r < 3; r++) {
            J[r][c] /= L;
        }
    }
    double top = 0.0, smallest = INFINITY;
    for (int k = 0; k < 6; k++) {
        int br = k, bc = k;
        double big = -1.0;
        for (int r = k; r < 6; r++) {
            for (int c = k; c < 6; c++) {
                if (fabs(J[r][c]) > big) {
                    big = fabs(J[r][c]);
                    br = r;
                    bc = c;
                }
            }
        }
        if (k == 0) {
            top = big;
        }
        smallest = py_min(smallest, big);
        if (big == 0.0) {
            break;
        }
        for (int c = 0; c < 6; c++) {
            double t = J[k][c];
            J[k][c] = J[br][c];
            J[br][c] = t;
        }
        for (int r = 0; r < 6; r++) {
            double t = J[r][k];
            J[r][k] = J[r][bc];
            J[r][bc] = t;
        }
        for (int r = k + 1; r < 6; r++) {
            double f = J[r][k] / J[k][k];
            for (int c = k + 1; c < 6; c++) {
                J[r][c] -= f * J[k][c];
            }
        }
    }
    return top > 0.0 ? smallest / top : 0.0;
}

/* Joint-order candidates (up to 3) at a candidate angle θ of det M: written to out (3, 6).
 *
 * The null vector of M(θ) read as rank 11 and, where two solutions share or nearly share θ
 * (split, or a second-smallest pivot below NULL2_RTOL), the two rank-one members of its null
 * space read as rank 10. Returns how many candidates; *deep tells whether the null space looks
 * three-dimensional or more (three or more solutions sharing θ, which the split cannot give). */
static int candidates_at(const elim_system *S, int var, double theta_v, bool split,
                         double out[3][6], bool *deep)
{
    int o1 = var == 0 ? 1 : 0, o2 = var == 2 ? 1 : 2;
    double A[12][12], v1[12], V2[2][12], members[2][12];
    double ratio, ratio3;
    matrix_at((const double(*)[12][12])S->Mc, cos(theta_v), sin(theta_v), A);
    null_space(A, v1, V2, &ratio, &ratio3);
    const double *vectors[3] = {v1, V2[0], V2[1]};
    int n = 1;
    if ((split || ratio < NULL2_RTOL) && rank_one_members(V2[0], V2[1], members) == 2) {
        if (ratio < NULL2_SURE) { /* surely rank 10: the rank-11 vector is an arbitrary mix */
            vectors[0] = members[0];
            vectors[1] = members[1];
            n = 2;
        }
        else {
            vectors[1] = members[0];
            vectors[2] = members[1];
            n = 3;
        }
    }
    double theta_e[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, left[3], rj[2];
    for (int c = 0; c < n; c++) {
        double tx, ty;
        monomial_angles(vectors[c], &tx, &ty);
        left[var] = theta_v;
        left[o1] = tx;
        left[o2] = ty;
        right_joints(S, left, rj);
        theta_e[0] = rj[0];
        theta_e[1] = rj[1];
        theta_e[2] = left[0];
        theta_e[3] = left[1];
        theta_e[4] = left[2];
        theta_e[5] = eliminated_joint(S, theta_e);
        for (int i = 0; i < 6; i++) {
            out[c][S->perm[i]] = theta_e[i];
        }
    }
    *deep = ratio3 < NULL3_RTOL;
    return n;
}

/* Write theta (wrapped) and its flags into slot. */
static void write_general(general_out out, int slot, const double theta[6], bool least_squares,
                          bool singular, bool unconverged)
{
    for (int j = 0; j < 6; j++) {
        out.q[6 * slot + j] = wrap_angle(theta[j]);
    }
    *flag_at(out, FLAG_VALID, slot) = true;
    *flag_at(out, FLAG_LEAST_SQUARES, slot) = least_squares;
    *flag_at(out, FLAG_SINGULAR, slot) = singular;
    *flag_at(out, FLAG_UNCONVERGED, slot) = unconverged;
}

/* Every slot missing (NaN, no flag). */
static void clear_general(general_out out)
{
    for (int s = 0; s < N_SOLUTIONS; s++) {
        for (int f = 0; f < N_FLAGS; f++) {
            *flag_at(out, f, s) = false;
        }
        for (int j = 0; j < 6; j++) {
            out.q[6 * s + j] = NAN;
        }
    }
}

/* G (4, 4) = the normalised loop T M⁻¹ of the target (positions / length scale). */
static void loop_of(const double *P, mat3 R_T, vec3 p_T, double G[4][4])
{
    const double *M_inv = P + GENERAL_M_INV;
    const double *R = &R_T.r[0].x, *p = &p_T.x;
    double Tn[4][4];
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 3; c++) {
            Tn[r][c] = R[3 * r + c];
        }
        Tn[r][3] = p[r] * P[GENERAL_INV_SCALE];
        Tn[3][r] = 0.0;
    }
    Tn[3][3] = 1.0;
    for (int r = 0; r < 4; r++) {
        for (int c = 0; c < 4; c++) {
            G[r][c] = Tn[r][0] * M_inv[c] + Tn[r][1] * M_inv[4 + c] + Tn[r][2] * M_inv[8 + c]
                      + Tn[r][3] * M_inv[12 + c];
        }
    }
}

/* One arrangement's elimination at one loop and all roots of its det M(θ). */
typedef struct {
    elim_system S;
    double zr[MAX_DEGREE], zi[MAX_DEGREE];
    int var;      /* the variable joint (0, 1, 2: θ2, θ3 or θ4 of the arrangement) */
    int d;        /* half the number of roots */
    double big;   /* the normalisation of det */
} arrangement_roots;

/* Set up arrangement k of the arm for the normalised loop G; all roots of det M(θ). Returns the
 * number of roots: 0 when M(θ) is singular for every θ (a degenerate arrangement, or a pose
 * where the elimination degenerates). */
static int roots_of(const double *P, const double G[4][4], int k, arrangement_roots *ar)
{
    const double *base = P + GENERAL_ARR + 3 * k;
    bool reverse = base[0] > 0.5;
    int shift = (int)base[1], var = (int)base[2];
    arrange(P + GENERAL_AXES, P + GENERAL_POINTS, G, reverse, shift, &ar->S);
    build_system(&ar->S, var);
    double a[N_DEGREE + 1], b[N_DEGREE + 1];
    double margin = det_coefficients((const double(*)[12][12])ar->S.Mc, a, b, &ar->big);
    ar->var = var;
    if (!(margin > DEGENERATE_MARGIN)) {
        ar->d = 0;
        return 0;
    }
    cplx c[MAX_DEGREE + 1];
    int n = trig_to_poly(a, b, N_DEGREE, c);
    ar->d = n / 2;
    aberth(c, n, ar->zr, ar->zi, ROOT_STEP);
    return n;
}

/* Refit the m roots group[:m] (indices into zr, zi) of det M from exact determinants.
 *
 * Near a cluster det M is flat and its trigonometric coefficients, exact only to the round-off
 * of its largest values, resolve the roots there badly (to ~1e-3 for three or more roots, ~1e-4
 * for a pair 1e-4 apart). Evaluated directly near the cluster, det M(θ) is accurate to the
 * round-off of its *local* size; with the other roots divided out,
 * p(z) = z^d det M(θ) / Π_{others} (z − z_j) is exactly a polynomial of degree m in z, fitted at
 * m + 1 Chebyshev angles spanning the cluster and solved (roots.h: local_roots). The refitted
 * roots are written to out_r, out_i; returns false if the fit degenerated. */
static bool refit(const arrangement_roots *ar, int n, const int *group, int m, double *out_r,
                  double *out_i)
{
    const double *zr = ar->zr, *zi = ar->zi;
    double lo = INFINITY, hi = -INFINITY;
    double ref = atan2(zi[group[0]], zr[group[0]]);
    for (int g = 0; g < m; g++) {
        double t = wrap_angle(atan2(zi[group[g]], zr[group[g]]) - ref);
        lo = py_min(lo, t);
        hi = py_max(hi, t);
    }
    double centre = ref + 0.5 * (lo + hi);
    double half = 0.75 * (hi - lo) + REFIT_MARGIN;
    int d = ar->d;
    double x[MAX_DEGREE + 1];
    cplx values[MAX_DEGREE + 1];
    for (int k = 0; k <= m; k++) {
        x[k] = cos(SK_PI * (k + 0.5) / (m + 1));
        double theta = centre + half * x[k];
        cplx zk = cx(cos(theta), sin(theta));
        double det = det_at((const double(*)[12][12])ar->S.Mc, theta) / ar->big;
        cplx value = cx_mul(cx(det, 0.0), cx(cos(d * theta), sin(d * theta)));
        for (int j = 0; j < n; j++) {
            bool inside = false;
            for (int g = 0; g < m; g++) {
                inside = inside || group[g] == j;
            }
            if (!inside) {
                value = cx_div(value, cx_sub(zk, cx(zr[j], zi[j])));
            }
        }
        values[k] = value;
    }
    return local_roots(centre, half, x, values, m, out_r, out_i);
}

/* The largest wrapped joint difference between theta and row s of q. */
static double joint_distance(const double theta[6], const double *q_s)
{
    double far = 0.0;
    for (int j = 0; j < 6; j++) {
        far = py_max(far, fabs(wrap_angle(theta[j] - q_s[j])));
    }
    return far;
}

/* The slot of the first count that holds the exact solution theta, or −1.
 *
 * Equal joints (to DUPLICATE_RTOL) are one solution. So are two close configurations (within
 * SAME_SPAN) whose midpoint also reproduces the pose to MIDPOINT_RTOL (a thousand times the
 * round-off of a polished solution: between two distinct solutions, even a fold's pair 1e-4
 * apart, the pose error rises above it), or that are both singular: at a singular solution
 * Newton converges only linearly and the configurations that reproduce the pose form a sliver up
 * to ~1e-3 long along the Jacobian's null directions, which no fixed joint tolerance separates
 * from two distinct solutions. */
static int same_solution(const double *C, mat3 R_T, vec3 p_T, general_out out, int count,
                         const double theta[6], bool singular)
{
    for (int s = 0; s < count; s++) {
        const double *q_s = out.q + 6 * s;
        double far = joint_distance(theta, q_s);
        if (far <= DUPLICATE_RTOL) {
            return s;
        }
        if (far <= SAME_SPAN) {
            if (singular && *flag_at(out, FLAG_SINGULAR, s)) {
                return s;
            }
            double mid[6], pos, rot;
            for (int j = 0; j < 6; j++) {
                mid[j] = q_s[j] + 0.5 * wrap_angle(theta[j] - q_s[j]);
            }
            mat3 R;
            vec3 p;
            fk_tuple(C, mid, &R, &p);
            pose_residual(C, R_T, p_T, R, p, &pos, &rot);
            if (pos <= MIDPOINT_RTOL && rot <= MIDPOINT_RTOL) {
                return s;
            }
        }
    }
    return -1;
}

/* Polish theta by Newton on the FK; write it to slot *count if it reproduces the pose and is
 * new (then *count grows). Returns the slot of the solution it is — new or found before —, or
 * −1 if it does not reproduce the pose; N_SOLUTIONS when the slots are full. */
static int accept(const double *C, mat3 R_T, vec3 p_T, double theta[6], general_out out,
                  int *count)
{
    double J[6][6], pos, rot;
    newton(C, R_T, p_T, theta, NEWTON_ITER, PATIENCE, J, &pos, &rot);
    double err = py_max(pos, rot);
    if (POLISHED < err && err <= CREEP) {
        /* Slow, linear convergence: a singular solution (Newton's rate there is 1/2 at best).
         * Unless it is one already found (a singular slot close by: creeping costs 60 steps),
         * let it creep in to round-off, so that its joints are as accurate as they can be. */
        for (int s = 0; s < *count; s++) {
            if (*flag_at(out, FLAG_SINGULAR, s) && joint_distance(theta, out.q + 6 * s) <= SAME_SPAN) {
                return s;
            }
        }
        newton(C, R_T, p_T, theta, CREEP_ITER, CREEP_ITER, J, &pos, &rot);
    }
    if (!(pos <= FK_CHECK_RTOL && rot <= FK_CHECK_RTOL)) {
        return -1;
    }
    if (*count >= N_SOLUTIONS) {
        return N_SOLUTIONS;
    }
    bool singular = pivot_ratio(C, theta) < JACOBIAN_SINGULAR_RTOL;
    int same = same_solution(C, R_T, p_T, out, *count, theta, singular);
    if (same >= 0) {
        return same;
    }
    write_general(out, *count, theta, false, singular, false);
    *count += 1;
    return *count - 1;
}

/* The solutions from arrangement k's roots near the unit circle (within tau) of the loop G,
 * polished towards the target (R_T, p_T) and added to the slots.
 *
 * Roots within WIDE of the circle that lie within GROUP_GAP of each other are a group: refitted
 * from exact determinants (refit). Then roots closer than CLUSTER in θ (a double root, or two
 * solutions sharing θ to within the root accuracy) are one candidate angle, solved with the null
 * space split. Updates *count; *doubtful tells whether the result is doubtful — a root on the
 * circle none of whose candidates converged, a refit that moved its roots far, a null space of
 * dimension three —, *degenerate whether the arrangement degenerated at this pose. */
static void from_roots(const double *P, mat3 R_T, vec3 p_T, const double G[4][4], int k,
                       double tau, general_out out, int *count, bool *doubtful, bool *degenerate)
{
    const double *C = chain_of(P);
    arrangement_roots ar;
    int n_roots = roots_of(P, G, k, &ar);
    *doubtful = false;
    *degenerate = false;
    if (n_roots == 0) {
        *degenerate = true;
        return;
    }
    const double *zr = ar.zr, *zi = ar.zi;
    int var = ar.var;
    /* The roots near the circle by angle; groups refitted. */
    double theta[MAX_DEGREE] = {0.0};
    int order[MAX_DEGREE], sorted_idx[MAX_DEGREE], wide[MAX_DEGREE];
    int n_wide = 0;
    for (int i = 0; i < n_roots; i++) {
        if (fabs(sqrt(zr[i] * zr[i] + zi[i] * zi[i]) - 1.0) <= WIDE) {
            theta[n_wide] = atan2(zi[i], zr[i]);
            order[n_wide] = i;
            n_wide += 1;
        }
    }
    argsort(theta, n_wide, sorted_idx);
    for (int i = 0; i < n_wide; i++) {
        wide[i] = order[sorted_idx[i]];
    }
    /* start the circular scan after the largest gap, so that no group straddles the start */
    int start = 0;
    if (n_wide > 1) {
        double biggest = -1.0;
        for (int i = 0; i < n_wide; i++) {
            double a_i = atan2(zi[wide[i]], zr[wide[i]]);
            double a_n = atan2(zi[wide[(i + 1) % n_wide]], zr[wide[(i + 1) % n_wide]]);
            double gap = py_mod(wrap_angle(a_n - a_i), 2.0 * SK_PI);
            if (gap > biggest) {
                biggest = gap;
                start = (i + 1) % n_wide;
            }
        }
    }
    double cand_theta[2 * MAX_DEGREE] = {0.0};
    int n_cand = 0;
    bool shaky = false;
    int group[MAX_DEGREE];
    double out_r[MAX_DEGREE], out_i[MAX_DEGREE];
    int i = 0;
    while (i < n_wide) {
        int m = 1;
        group[0] = wide[(start + i) % n_wide];
        while (i + m < n_wide) {
            int prev = wide[(start + i + m - 1) % n_wide];
            int nxt = wide[(start + i + m) % n_wide];
            double gap = wrap_angle(atan2(zi[nxt], zr[nxt]) - atan2(zi[prev], zr[prev]));
            if (fabs(gap) > GROUP_GAP) {
                break;
            }
            group[m] = nxt;
            m += 1;
        }
        /* A tight pair (Aberth's two halves of a double root, both settled within TIGHT) is
         * already as good as a refit would make it: the null space split takes it from there. */
        bool tight = false;
        if (m == 2) {
            double dr = zr[group[0]] - zr[group[1]];
            double di = zi[group[0]] - zi[group[1]];
            tight = dr * dr + di * di <= TIGHT * TIGHT;
        }
        bool refitted = m > 1 && !tight;
        refitted = refitted && refit(&ar, n_roots, group, m, out_r, out_i);
        if (refitted) {
            /* The refit moved the group's roots far: the global roots were poor there, and so
             * may the refit be (it trusts their count) — doubtful. */
            for (int g = 0; g < m; g++) {
                double moved = 2.0 * SK_PI;
                for (int h = 0; h < m; h++) {
                    double dr = out_r[h] - zr[group[g]];
                    double di = out_i[h] - zi[group[g]];
                    moved = py_min(moved, sqrt(dr * dr + di * di));
                }
                shaky = shaky || moved > REFIT_TRUST;
            }
        }
        for (int g = 0; g < m; g++) {
            double rr = refitted ? out_r[g] : zr[group[g]];
            double ri = refitted ? out_i[g] : zi[group[g]];
            if (fabs(sqrt(rr * rr + ri * ri) - 1.0) <= tau) {
                cand_theta[n_cand] = atan2(ri, rr);
                n_cand += 1;
            }
        }
        i += m;
    }
    double near[2 * MAX_DEGREE];
    int by_angle[2 * MAX_DEGREE];
    argsort(cand_theta, n_cand, by_angle);
    for (int c = 0; c < n_cand; c++) {
        near[c] = cand_theta[by_angle[c]];
    }
    double cand[3][6], q6[6];
    bool missed = false;
    i = 0;
    while (i < n_cand) {
        int j = i + 1;
        while (j < n_cand && near[j] - near[j - 1] <= CLUSTER) {
            j += 1;
        }
        int size = j - i;
        /* A pair is one double root (or two solutions nearly sharing θ): solved once at its
         * mean. A larger cluster holds several: each of its roots is tried, split. */
        int n_try = size <= 2 ? 1 : size;
        for (int t = 0; t < n_try; t++) {
            double angle;
            if (size <= 2) {
                angle = size == 1 ? near[i] : 0.5 * (near[i] + near[i + 1]);
            }
            else {
                angle = near[i + t];
            }
            bool deep;
            int n_c = candidates_at(&ar.S, var, angle, size > 1, cand, &deep);
            shaky = shaky || deep;
            int first = -1;
            bool second = false;
            for (int c = 0; c < n_c; c++) {
                memcpy(q6, cand[c], sizeof q6);
                int slot = accept(C, R_T, p_T, q6, out, count);
                if (slot >= 0 && first < 0) {
                    first = slot;
                }
                else if (slot >= 0 && slot != first) {
                    second = true;
                }
            }
            /* A root on the circle whose candidates all fail: an extraneous root of the
             * elimination, or solutions its null space could not give (a singular one). A
             * double root (a pair of roots, or a surely two-dimensional null space) that gives
             * fewer than two solutions: its split failed (three solutions sharing θ, say). */
            missed = missed || first < 0 || ((size > 1 || n_c == 2) && !second);
        }
        i = j;
    }
    *doubtful = missed || shaky;
}

/* Solutions of the target (R_T, p_T) from the roots of the arm's arrangements for the pose
 * (R_E, p_E) (the target itself, or a nudged one), in order: the next arrangement is solved
 * only when the previous one's result is doubtful (degenerate at this pose, crowded roots, or a
 * root none of whose candidates converged). Returns whether every arrangement was doubtful. */
static bool solve_target(const double *P, mat3 R_T, vec3 p_T, mat3 R_E, vec3 p_E, double tau,
                         general_out out, int *count)
{
    double G[4][4];
    loop_of(P, R_E, p_E, G);
    for (int k = 0; k < (int)P[GENERAL_N_ARR]; k++) {
        bool crowded, degenerate;
        from_roots(P, R_T, p_T, (const double(*)[4])G, k, tau, out, count, &crowded,
                   &degenerate);
        if (!(crowded || degenerate)) {
            return false;
        }
    }
    return true;
}

/* The target moved by a small fixed twist (rotation NUDGE radians, translation NUDGE × length
 * scale, in the tool frame), forwards (which 0) or backwards (1). */
static void nudged(mat3 R_T, vec3 p_T, double L, int which, mat3 *R2, vec3 *p2)
{
    double sign = which == 0 ? 1.0 : -1.0; /* opposite moves: a fold keeps its pair on one side */
    double w[3] = {0.6 * sign * NUDGE, -0.48 * sign * NUDGE, 0.64 * sign * NUDGE};
    vec3 v = {-0.36 * sign * NUDGE * L, 0.8 * sign * NUDGE * L, 0.48 * sign * NUDGE * L};
    double angle = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    double k[3] = {w[0] / angle, w[1] / angle, w[2] / angle};
    double c = cos(angle), s_ = sin(angle);
    double t = 1.0 - c;
    mat3 Rw = {{{c + t * k[0] * k[0], t * k[0] * k[1] - s_ * k[2], t * k[0] * k[2] + s_ * k[1]},
                {t * k[0] * k[1] + s_ * k[2], c + t * k[1] * k[1], t * k[1] * k[2] - s_ * k[0]},
                {t * k[0] * k[2] - s_ * k[1], t * k[1] * k[2] + s_ * k[0], c + t * k[2] * k[2]}}};
    *R2 = m3_mul(R_T, Rw);
    *p2 = v3_add(p_T, m3_vec(R_T, v));
}

/* r = [(p_t − p) / L, φ] at θ (p the tool point, φ the rotation vector of R_t Rᵀ) and
 * J = −∂r/∂θ; returns ‖r‖.
 *
 * With the space Jacobian's column i = [v_i; ω_i], the tool point moves by v_i + ω_i × p and φ
 * by −J_r(φ)⁻¹ ω_i, J_r⁻¹(φ) = I + ½ [φ]× + (1/θ² − cot(θ/2) / (2θ)) [φ]×², θ = |φ| (the
 * inverse right Jacobian of SO(3); Chirikjian, Stochastic Models, Information Theory, and Lie
 * Groups, vol. 2, eq. (10.86)). */
static double residual(const double *C, mat3 R_T, vec3 p_T, const double theta[6],
                       double J[6][6], double r[6])
{
    double L = chain_scale(C);
    mat3 R;
    vec3 p;
    fk_and_jacobian(C, theta, J, &R, &p);
    vec3 w = rotation_error(R_T, R);
    double angle = sqrt(w.x * w.x + w.y * w.y + w.z * w.z);
    double k2;
    if (angle < 1e-4) { /* series of 1/θ² − cot(θ/2)/(2θ): 1/12 + θ²/720 (round-off below) */
        k2 = 1.0 / 12.0 + angle * angle / 720.0;
    }
    else {
        k2 = 1.0 / (angle * angle) - 1.0 / (2.0 * angle * tan(0.5 * angle));
    }
    const double *pt = &p_T.x, *pp = &p.x, *wv = &w.x;
    double acc = 0.0;
    for (int i = 0; i < 3; i++) {
        r[i] = (pt[i] - pp[i]) / L;
        r[i + 3] = wv[i];
        acc += r[i] * r[i] + wv[i] * wv[i];
    }
    for (int c = 0; c < 6; c++) {
        vec3 v = {J[0][c], J[1][c], J[2][c]};
        vec3 om = {J[3][c], J[4][c], J[5][c]};
        vec3 pv = v3_add(v, v3_cross(om, p)); /* the tool point's velocity */
        vec3 wxo = v3_cross(w, om);
        vec3 wwo = v3_cross(w, wxo);
        J[0][c] = pv.x / L;
        J[1][c] = pv.y / L;
        J[2][c] = pv.z / L;
        J[3][c] = om.x + 0.5 * wxo.x + k2 * wwo.x;
        J[4][c] = om.y + 0.5 * wxo.y + k2 * wwo.y;
        J[5][c] = om.z + 0.5 * wxo.z + k2 * wwo.z;
    }
    return sqrt(acc);
}

/* dq = (JᵀJ + λ (1 + diag JᵀJ))⁻¹ Jᵀ e by Cholesky. */
static bool damped_step(const double J[6][6], const double e[6], double lam, double dq[6])
{
    double A[6][7];
    normal_equations(J, e, A);
    for (int r = 0; r < 6; r++) {
        A[r][r] += lam * (1.0 + A[r][r]);
    }
    return cholesky_solve6(A, dq);
}

/* Levenberg–Marquardt on the pose residual r(θ) = [(p_t − p) / L, φ] (residual) from theta, in
 * place: a local minimiser of ‖r‖² = (tool point distance / length scale)² + (rotation
 * angle)². Returns ‖r‖ at the final θ. */
static double lm(const double *C, mat3 R_T, vec3 p_T, double theta[6], int n_iter)
{
    double J[6][6], e[6], dq[6], trial[6];
    double lam = 1e-3;
    double err = residual(C, R_T, p_T, theta, J, e);
    for (int it = 0; it < n_iter; it++) {
        double g_norm = 0.0; /* ‖Jᵀ r‖∞: the gradient of ½‖r‖², up to sign */
        for (int c = 0; c < 6; c++) {
            double acc = 0.0;
            for (int r = 0; r < 6; r++) {
                acc += J[r][c] * e[r];
            }
            g_norm = py_max(g_norm, fabs(acc));
        }
        if (g_norm <= 1e-14 * (1.0 + err)) {
            break;
        }
        if (!damped_step((const double(*)[6])J, e, lam, dq)) {
            break;
        }
        for (int j = 0; j < 6; j++) {
            trial[j] = theta[j] + dq[j];
        }
        double err_t = residual(C, R_T, p_T, trial, J, e);
        if (err_t < err) {
            memcpy(theta, trial, sizeof trial);
            err = err_t;
            lam = py_max(lam * 0.2, 1e-12);
        }
        else {
            lam *= 10.0;
            if (lam > 1e10) {
                break;
            }
            err = residual(C, R_T, p_T, theta, J, e);
        }
    }
    return err;
}

/* Joint candidates at the roots nearest the unit circle (θ = arg z) of arrangement k for the
 * loop G, appended to starts from row n_starts: the configurations where det M comes closest to
 * vanishing. Returns the new number of rows. */
static int root_starts(const double *P, const double G[4][4], int k, double starts[][6],
                       int n_starts)
{
    arrangement_roots ar;
    int n_roots = roots_of(P, G, k, &ar);
    double dist[MAX_DEGREE];
    int by_dist[MAX_DEGREE];
    for (int i = 0; i < n_roots; i++) {
        dist[i] = fabs(sqrt(ar.zr[i] * ar.zr[i] + ar.zi[i] * ar.zi[i]) - 1.0);
    }
    argsort(dist, n_roots, by_dist);
    double cand[3][6];
    for (int r = 0; r < (n_roots < N_LS_STARTS ? n_roots : N_LS_STARTS); r++) {
        int i = by_dist[r];
        double angle = atan2(ar.zi[i], ar.zr[i]);
        bool deep;
        int n_c = candidates_at(&ar.S, ar.var, angle, false, cand, &deep);
        for (int c = 0; c < n_c; c++) {
            bool finite = true;
            for (int j = 0; j < 6; j++) {
                finite = finite && isfinite(cand[c][j]);
            }
            if (finite && n_starts < N_MAX_STARTS) {
                memcpy(starts[n_starts], cand[c], sizeof cand[c]);
                n_starts += 1;
            }
        }
    }
    return n_starts;
}

/* No exact solution: the closest configurations found, flagged least_squares.
 *
 * The pose is out of reach, so det M(θ) has no root on the unit circle. Starts: the joints at
 * the N_LS_STARTS roots nearest the circle (θ = arg z) of the first arrangement that is not
 * degenerate at the pose, else of the nudged targets' (nudged), and always the zero
 * configuration and its turns of joints 1 and 3 by ±π/2 and π. From each, Levenberg–Marquardt
 * (lm) converges to a local minimiser of (tool point distance / length scale)² + (rotation
 * angle)². Returned: the smallest found and the distinct minimisers tied with it (error within
 * LS_TIE = 1 % of it, plus FK_CHECK_RTOL: mirror images of a symmetric arm), best first, each
 * flagged least_squares; one that reproduces the pose to CANDIDATE_RTOL but not FK_CHECK_RTOL (a
 * pose at the edge of reach, where Newton converges slowly) is flagged unconverged instead, one
 * that reproduces it exactly after all is exact. This is the closest configuration the search
 * can justify, not a proof of the global minimum. At least one slot is always filled. Returns
 * the number of slots written. */
static int least_squares(const double *P, mat3 R_T, vec3 p_T, general_out out)
{
    const double *C = chain_of(P);
    double starts[N_MAX_STARTS][6];
    int n_starts = 0;
    double G[4][4];
    for (int attempt = 0; attempt < 3; attempt++) { /* the target, then the nudged targets */
        if (attempt == 0) {
            loop_of(P, R_T, p_T, G);
        }
        else {
            mat3 R2;
            vec3 p2;
            nudged(R_T, p_T, chain_scale(C), attempt - 1, &R2, &p2);
            loop_of(P, R2, p2, G);
        }
        for (int k = 0; k < (int)P[GENERAL_N_ARR]; k++) {
            n_starts = root_starts(P, (const double(*)[4])G, k, starts, n_starts);
            if (n_starts > 0) {
                break;
            }
        }
        if (n_starts > 0) {
            break;
        }
    }
    for (int f = 0; f < N_FIXED_STARTS; f++) {
        for (int j = 0; j < 6; j++) {
            starts[n_starts][j] = 0.0;
        }
        starts[n_starts][0] = 0.5 * SK_PI * (f % 4);
        starts[n_starts][2] = 0.5 * SK_PI * (f / 4);
        n_starts += 1;
    }
    double theta[6], results[N_MAX_STARTS][6], errors[N_MAX_STARTS];
    int n_res = 0;
    for (int r = 0; r < n_starts; r++) {
        memcpy(theta, starts[r], sizeof theta);
        double err = lm(C, R_T, p_T, theta, LM_ITER);
        if (!isfinite(err) || is_duplicate((const double(*)[6])results, n_res, theta, 1e-6)) {
            continue;
        }
        memcpy(results[n_res], theta, sizeof theta);
        errors[n_res] = err;
        n_res += 1;
    }
    if (n_res == 0) {
        return 0; /* every start diverged (not seen: LM from a finite start stays finite) */
    }
    int order[N_MAX_STARTS];
    argsort(errors, n_res, order);
    double best = errors[order[0]];
    int count = 0;
    for (int o = 0; o < n_res; o++) {
        int i = order[o];
        if (errors[i] > (1.0 + LS_TIE) * best + FK_CHECK_RTOL || count >= N_SOLUTIONS) {
            break;
        }
        double J[6][6], pos, rot;
        memcpy(theta, results[i], sizeof theta);
        newton(C, R_T, p_T, theta, NEWTON_ITER, PATIENCE, J, &pos, &rot);
        bool exact = pos <= FK_CHECK_RTOL && rot <= FK_CHECK_RTOL;
        if (!exact) {
            memcpy(theta, results[i], sizeof theta);
        }
        bool near = pos <= CANDIDATE_RTOL && rot <= CANDIDATE_RTOL;
        bool singular = pivot_ratio(C, theta) < JACOBIAN_SINGULAR_RTOL;
        write_general(out, count, theta, !(exact || near), singular, near && !exact);
        count += 1;
    }
    return count;
}

/* Fill the slots for the target (R_T, p_T) (a rotation and a point). Returns the number of
 * slots written. */
static int solve_pose(const double *P, mat3 R_T, vec3 p_T, general_out out)
{
    clear_general(out);
    int count = 0;
    bool doubtful = solve_target(P, R_T, p_T, R_T, p_T, ROOT_CIRCLE_RTOL, out, &count);
    if (doubtful || count == 0) {
        /* The rescue: at symmetric poses the elimination degenerates (M(θ) singular for every θ)
         * or its roots are unreliable. Take the roots of two slightly moved targets, wider (a
         * singular solution of the target turns into a complex pair of roots there, with an
         * imaginary part of about the square root of the nudge), and polish their candidates on
         * the target itself. */
        for (int which = 0; which < 2; which++) {
            mat3 R2;
            vec3 p2;
            nudged(R_T, p_T, chain_scale(P + GENERAL_CHAIN), which, &R2, &p2);
            solve_target(P, R_T, p_T, R2, p2, NUDGE_CIRCLE, out, &count);
        }
    }
    if (count == 0) {
        count = least_squares(P, R_T, p_T, out);
    }
    return count;
}

/* One pose T: the kernels.h convention (the seed in q's first row is not used: no solution of a
 * general arm is free). */
double sk_general(const double *P, intptr_t n, const double *T, double *q, bool *flags)
{
    (void)n;
    general_out out = {q, flags};
    target t = read_target(T, chain_scale(P + GENERAL_CHAIN));
    if (t.status != TARGET_OK) {
        clear_general(out);
        return -(double)t.status;
    }
    solve_pose(P, t.R, t.p, out);
    return t.rotation_error;
}

/* Whether arrangement 0 of P alone finds the pose T doubtful (degenerate at T, crowded or shaky
 * roots, a root none of whose candidates converged), as 1.0 or 0.0 — what general.py's
 * rank_arrangements counts over its probe poses. The kernels.h convention (≥ 0: the batch
 * driver stores it as the pose's rotation error); q and flags receive arrangement 0's solutions. */
double sk_general_doubtful(const double *P, intptr_t n, const double *T, double *q, bool *flags)
{
    (void)n;
    general_out out = {q, flags};
    target t = read_target(T, chain_scale(P + GENERAL_CHAIN));
    clear_general(out);
    if (t.status != TARGET_OK) {
        return -(double)t.status;
    }
    double G[4][4];
    int count = 0;
    bool shaky, degenerate;
    loop_of(P, t.R, t.p, G);
    from_roots(P, t.R, t.p, (const double(*)[4])G, 0, ROOT_CIRCLE_RTOL, out, &count, &shaky,
               &degenerate);
    return (shaky || degenerate) ? 1.0 : 0.0;
}
