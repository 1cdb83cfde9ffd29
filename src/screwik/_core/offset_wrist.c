/* NIKA-T, the offset-wrist family's kernel: all 8 closed-form solutions of one pose.
 *
 * The method and its steps are described in screwik/solvers/offset_wrist.py, which packs the
 * robot's constants into P (its _FIELDS, whose offsets offset_wrist_fields.h holds, written by
 * setup.py from that tuple). With p_w the target's wrist centre:
 *
 * 1. θ1 by sp4: (rot(ω1, θ1) ω2)ᵀ (p_w − q1) = ω2ᵀ (c − q1), the lateral offset (two roots);
 * 2. the translation transform: p′ = p_w − rot(ω1, θ1) o;
 * 3. θ3 by sp3: ‖e3′ c′ − q12‖ = ‖p′ − q12‖ (two roots);
 * 4. θ2 by sp1: e2′ (e3′ c′) = e1⁻¹ p′;
 * 5.-6. θ4, θ5, θ6 by the spherical wrist (wrist.h).
 *
 * Slot 4 i + 2 j + k takes root i of θ1, root j of θ3 and solution k of the wrist. Out of reach, a
 * branch's θ1 moves to the nearest local minimum of the distance of its wrist centre
 * (closest_shoulder), θ1..θ3 are least squares, then the wrist solves the orientation; two θ1
 * branches that reach the same minimum are one.
 */
#include "kernels.h"
#include "multiversion.h"
#include "offset_wrist_fields.h"
#include "slots.h"
#include "subproblems.h"
#include "target.h"
#include "wrist.h"

enum { N_SOLUTIONS = 8 };

/* Bracketing steps of closest_shoulder (radians): the first, then doubling up to half a turn. */
#define FIRST_STEP (1.0 / 32.0)
/* Secant-bisection steps at most (superlinear: about 10 are taken). */
#define MAX_SECANT 64
/* Two θ1 closer than this (radians) after the search are one branch (the minima the search
 * converges to are resolved to ~1e-12; distinct ones are far apart). */
#define SAME_SHOULDER 1e-7

static const double PI = 3.141592653589793;

typedef struct {
    vec3 p_shift; /* p′, the target wrist centre without the shoulder offset */
    sp3_result r; /* θ3 */
} elbow_result;

/* Steps 2 and 3 for the θ1 root: p′ and the θ3 roots.
 *
 * p′ = p_w − rot(ω1, θ1) o is the target without the shoulder offset; θ3 by sp3 about axis 3:
 * ‖e3′ c′ − q12‖ = δ. The arm's wrist centre keeps its lateral offset from q12,
 * d12 = ω2ᵀ(c′ − q12) (= d when axis 1 ⟂ axis 2), so δ is the target's in-plane distance with
 * that offset: √(‖p′ − q12‖² − t² + d12²), t the target's lateral component (= d12 when θ1 is
 * exact). sp3's p = c′ − q3′, q = q12 − q3′ about ω3 are constants of the robot (packed set-up).
 */
static inline elbow_result elbow(const double *P, root2 root1, vec3 p_wrist)
{
    vec3 w1 = v3_at(P, W1), w2 = v3_at(P, W2), q12 = v3_at(P, Q12);
    elbow_result out;
    out.p_shift = v3_sub(p_wrist, v3_rotate(w1, root1.c, root1.s, v3_at(P, OFFSET)));
    vec3 to_target = v3_sub(out.p_shift, q12);
    double lateral = v3_dot(v3_rotate(w1, root1.c, root1.s, w2), to_target);
    double d12 = P[D12];
    double delta = sqrt(
        py_max(v3_dot(to_target, to_target) - lateral * lateral + d12 * d12, 0.0));
    out.r = sp3_solve(sp3_consts_at(P, ELBOW_SP3), delta, P[TOL_LEN]);
    return out;
}

typedef struct {
    double f, df;
} gap_value;

/* (f, f′) at θ1 = theta: f(θ1) the squared distance from the target wrist centre to the nearest
 * wrist centre the arm reaches with joint 1 at θ1.
 *
 * With joint 1 fixed, the arm reaches the wrist centres at the lateral coordinate d12 (along
 * rot(ω1, θ1) ω2, from q12) whose in-plane distance from the shifted axis 2 lies in
 * [rho_min, rho_max] (folded to stretched). With u = p_w − q12, the target's lateral coordinate
 * is t(θ1) = uᵀ rot(ω1, θ1) ω2 and its squared distance from q12 after the translation transform
 * n(θ1) = ‖u − rot(ω1, θ1) o‖², both a cos θ1 + b sin θ1 + c (k holds a_t, b_t, c_t, a_n, b_n,
 * c_n); its in-plane distance is ρ = √(n − t²), and
 *
 *     f(θ1) = (t − d12)² + e², e = ρ − clamp(ρ, rho_min, rho_max).
 */
static gap_value gap(const double k[6], double d12, double rho_min, double rho_max, double theta)
{
    double c = cos(theta), s = sin(theta);
    double t = k[0] * c + k[1] * s + k[2];
    double dt = k[1] * c - k[0] * s;
    double n = k[3] * c + k[4] * s + k[5];
    double dn = k[4] * c - k[3] * s;
    double rho = sqrt(py_max(n - t * t, 0.0));
    double e = rho - py_min(py_max(rho, rho_min), rho_max);
    double de = 0.0;
    if (e != 0.0 && rho > 0.0) {
        de = (dn - 2.0 * t * dt) / (2.0 * rho);
    }
    gap_value out = {(t - d12) * (t - d12) + e * e, 2.0 * ((t - d12) * dt + e * de)};
    return out;
}

typedef struct {
    root2 root;
    bool moved;
} shoulder_result;

/* The θ1 root of the nearest local minimum of gap from root1, and whether it moved.
 *
 * Downhill steps from θ1 (1/32 rad, doubling, at most half a turn) until f′ changes sign, then
 * f′ = 0 by the Illinois variant of regula falsi inside that bracket (a bisection step when it
 * stalls): a safeguarded, superlinear 1-D search.
 */
static shoulder_result closest_shoulder(const double *P, vec3 p_wrist, root2 root1)
{
    vec3 w1 = v3_at(P, W1), w2 = v3_at(P, W2), o = v3_at(P, OFFSET);
    vec3 u = v3_sub(p_wrist, v3_at(P, Q12));
    double u1 = v3_dot(u, w1) * P[COS12];
    const double k[6] = {
        v3_dot(u, w2) - u1, v3_dot(u, v3_at(P, W1XW2)), u1,
        -2.0 * v3_dot(u, o), -2.0 * v3_dot(u, v3_at(P, W1XO)), v3_dot(u, u) + v3_dot(o, o),
    };
    double d12 = P[D12], rho_min = P[RHO_MIN], rho_max = P[RHO_MAX];
    double theta0 = atan2(root1.s, root1.c);
    double g0 = gap(k, d12, rho_min, rho_max, theta0).df;
    if (g0 == 0.0) {
        return (shoulder_result){root1, false};
    }
    double direction = g0 > 0.0 ? -1.0 : 1.0;
    double a = theta0, ga = g0;
    double step = FIRST_STEP;
    double travelled = 0.0;
    double b = a, gb = ga;
    bool bracketed = false;
    while (travelled < PI) {
        b = a + direction * step;
        gb = gap(k, d12, rho_min, rho_max, b).df;
        if ((gb > 0.0) != (ga > 0.0) || gb == 0.0) {
            bracketed = true;
            break;
        }
        a = b;
        ga = gb;
        travelled += step;
        step *= 2.0;
    }
    if (!bracketed) { /* f falls for half a turn (it cannot for a whole one): the last point */
        return (shoulder_result){{cos(a), sin(a)}, true};
    }
    /* Illinois: f′(a), f′(b) of opposite signs; the end that stays twice in a row has its f′
     * halved, which keeps both ends moving (superlinear convergence). */
    int side = 0;
    double m = b;
    for (int iteration = 0; iteration < MAX_SECANT; iteration++) {
        m = (a * gb - b * ga) / (gb - ga);
        if (!(py_min(a, b) < m && m < py_max(a, b))) { /* round-off at the end: bisect */
            m = 0.5 * (a + b);
        }
        double gm = gap(k, d12, rho_min, rho_max, m).df;
        if (gm == 0.0) {
            break;
        }
        if ((gm > 0.0) == (gb > 0.0)) {
            b = m;
            gb = gm;
            if (side == -1) {
                ga *= 0.5;
            }
            side = -1;
        }
        else {
            a = m;
            ga = gm;
            if (side == 1) {
                gb *= 0.5;
            }
            side = 1;
        }
        if (fabs(b - a) <= 4e-16 * (1.0 + fabs(m))) {
            break;
        }
    }
    return (shoulder_result){{cos(m), sin(m)}, true};
}

/* The two angles are within SAME_SHOULDER of each other. */
static bool same_root(root2 a, root2 b)
{
    double sin_diff = a.s * b.c - a.c * b.s;
    double cos_diff = a.c * b.c + a.s * b.s;
    return cos_diff > 0.0 && fabs(sin_diff) < SAME_SHOULDER;
}

/* Fill the slots' cos θ, sin θ (8, 6) and flags for the target rotation R_T (a rotation, as
 * read_target returns it) and position p_T; missing branches get NaN. */
static void solve_pose(const double *P, mat3 R_T, vec3 p_T, const double seed[6], slots out)
{
    open_slots(out);

    vec3 w1 = v3_at(P, W1), q1 = v3_at(P, Q1), w2 = v3_at(P, W2), w3 = v3_at(P, W3);
    vec3 q2s = v3_at(P, Q2S), q3s = v3_at(P, Q3S), q12 = v3_at(P, Q12), cs = v3_at(P, CS);
    vec3 w4 = v3_at(P, W4), w5 = v3_at(P, W5), w6 = v3_at(P, W6), x6 = v3_at(P, X6);
    double tol_len = P[TOL_LEN], sing_len = P[SING_LEN];
    double tol_unit = P[TOL_UNIT], sing_unit = P[SING_UNIT], sign46 = P[SIGN46];
    double sign3 = v3_dot(w2, w3) > 0.0 ? 1.0 : -1.0; /* axes 2, 3 parallel or antiparallel */
    /* The wrist needs R_target = R_T R_Mᵀ = R1 ⋯ R6 only through R_target ω6 and R_target x6;
     * R_Mᵀ ω6 and R_Mᵀ x6 are constants of the robot (tool frame), packed as W6_TOOL, X6_TOOL. */
    vec3 target_w6 = m3_vec(R_T, v3_at(P, W6_TOOL));
    vec3 target_x6 = m3_vec(R_T, v3_at(P, X6_TOOL));

    /* 1. θ1 from the wrist centre: ω2ᵀ rot(ω1, −θ1)(p_w − q1) = lateral offset (sp4 in −θ1). */
    vec3 p_wrist = v3_add(m3_vec(R_T, v3_at(P, C_TOOL)), p_T);
    double d_lat = P[D_LAT];
    double distance = v3_norm(v3_sub(p_wrist, q12));
    double d_aim = d_lat;
    if (distance - P[OFFSET_LEN] > P[REACH]) {
        /* Surely out of reach, whatever θ1: the closest wrist centre lies on the line from q12 to
         * the target, so aim the lateral equation at that line's lateral component (exact without
         * a shoulder offset, close with one); the arm stretches and sp3 flags least squares. */
        d_aim = d_lat * distance / P[REACH];
    }
    sp4_result r1 = sp4_kernel(w2, v3_sub(p_wrist, q1), w1, d_aim, tol_len);
    bool ls1 = r1.least_squares, free1 = r1.infinite;
    root2 root_a = {r1.a.c, -r1.a.s}, root_b = {r1.b.c, -r1.b.s}; /* θ1 = −(the sp4's angle) */
    if (free1) { /* wrist centre on axis 1: θ1 is free */
        root_a = free_root(seed[0]);
        root_b = turned(root_a);
    }
    bool sing1 = free1 || r1.margin < sing_len;

    /* 2.-3. The elbow of each θ1 root (the translation transform, then sp3). A branch that cannot
     * reach the wrist centre moves θ1 to the nearest minimum of its distance. */
    elbow_result elbows[2] = {elbow(P, root_a, p_wrist), elbow(P, root_b, p_wrist)};
    bool moved_a = false, moved_b = false;
    if (!free1 && (ls1 || elbows[0].r.least_squares)) {
        shoulder_result s = closest_shoulder(P, p_wrist, root_a);
        root_a = s.root;
        moved_a = s.moved;
        elbows[0] = elbow(P, root_a, p_wrist);
    }
    if (!(free1 || ls1) && elbows[1].r.least_squares) {
        shoulder_result s = closest_shoulder(P, p_wrist, root_b);
        root_b = s.root;
        moved_b = s.moved;
        elbows[1] = elbow(P, root_b, p_wrist);
    }
    /* Two θ1 that met are one branch: drop the one that moved (the second when both did). */
    bool exists[2] = {true, !ls1};
    if (!ls1 && (moved_a || moved_b) && same_root(root_a, root_b)) {
        exists[0] = !moved_a || moved_b;
        exists[1] = moved_a && !moved_b;
    }
    const root2 shoulder[2] = {root_a, root_b};
    const bool moved[2] = {moved_a, moved_b};

    for (int i = 0; i < 2; i++) {
        if (!exists[i]) {
            continue;
        }
        root2 root1 = shoulder[i];
        double c1 = root1.c, s1 = root1.s;
        sp3_result r3 = elbows[i].r;
        const root2 elbow_roots[2] = {r3.a, r3.b};
        bool ls3 = r3.least_squares;
        bool sing3 = r3.infinite || r3.margin < sing_len;
        bool ls_arm = ls1 || ls3 || moved[i];
        /* Undo joint 1 (R1ᵀ): the wrist centre's target and the wrist's two target vectors. */
        vec3 y = v3_add(q1, v3_rotate(w1, c1, -s1, v3_sub(elbows[i].p_shift, q1)));
        vec3 w6_after1 = v3_rotate(w1, c1, -s1, target_w6);
        vec3 x6_after1 = v3_rotate(w1, c1, -s1, target_x6);
        for (int j = 0; j < (ls3 ? 1 : 2); j++) {
            root2 root3 = elbow_roots[j];
            double c3 = root3.c, s3 = root3.s;
            /* 4. θ2 by sp1 about axis 2: e2′ (e3′ c′) = e1⁻¹ p′. */
            vec3 x = v3_add(q3s, v3_rotate(w3, c3, s3, v3_sub(cs, q3s)));
            sp1_result r2 = sp1_kernel(v3_sub(x, q2s), v3_sub(y, q2s), w2, tol_len);
            root2 angle2 = r2.root;
            if (r2.infinite) { /* wrist centre on axis 2: θ2 is free */
                angle2 = free_root(seed[1]);
            }
            double c2 = angle2.c, s2 = angle2.s;
            /* R2 R3 = rot(ω2, θ2 ± θ3): undo both at once (angle-sum formulas, no sin/cos). */
            double c23 = c2 * c3 - sign3 * s2 * s3;
            double s23 = s2 * c3 + sign3 * c2 * s3;
            vec3 target6 = v3_rotate(w2, c23, -s23, w6_after1); /* R_w ω6 */
            vec3 target_x = v3_rotate(w2, c23, -s23, x6_after1); /* R_w x6 */
            /* 5.-6. The wrist: θ4, θ5 by sp2, then θ6 by sp1 (wrist.h). */
            wrist_result w = spherical_wrist(w4, w5, w6, x6, target6, target_x, seed[3], tol_unit,
                                             sing_unit, sign46);
            for (int k = 0; k < w.count; k++) {
                const root2 roots[6] = {root1, angle2, root3, w.solutions[k][0],
                                        w.solutions[k][1], w.solutions[k][2]};
                write_slot(out, 4 * i + 2 * j + k, roots,
                           ls_arm || r2.least_squares || w.least_squares[k],
                           sing1 || sing3 || r2.infinite || w.singular);
            }
        }
    }
    close_slots(out);
}

/* The family's kernel (slots.h), the one entry screwik._onepose calls. */
SK_CLOSED_FORM_ENTRY(sk_offset_wrist, LENGTH_SCALE)
