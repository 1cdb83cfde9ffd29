/* The UR-type family's kernel: all 8 closed-form solutions of one pose (axes 2 ∥ 3 ∥ 4, axes 5
 * and 6 meeting at c).
 *
 * The method, its singular cases and its least squares are described in
 * screwik/solvers/ur_type.py, which packs the robot's constants into P (its _FIELDS, whose
 * offsets ur_type_fields.h holds, written by setup.py from that tuple). With R_g = R_T R_Mᵀ,
 * φ = θ2 + σ3 θ3 + σ4 θ4 and p_c the target's c:
 *
 * 1. θ1 by sp4: ω2ᵀ rot(ω1, −θ1)(p_c − q1) = d, the lateral offset (two roots);
 * 2. joint 1 undone: y = e1⁻¹ p_c and R1ᵀ R_g;
 * 3. φ and θ5 by sp2: rot(ω2, φ) rot(ω5, θ5) ω6 = R1ᵀ R_g ω6 = v (two solutions);
 * 4. θ6 by sp1: rot(ω6, θ6) x6 = R5ᵀ rot(ω2, −φ) R1ᵀ R_g x6;
 * 5. θ3 by sp3: ‖e3 r4 − r2‖ = ‖p4 − r2‖ in the plane ⟂ ω2, p4 = y − rot(ω2, φ)(c − r4);
 * 6. θ2 by sp1: rot(ω2, θ2)(e3 r4 − r2) = p4 − r2;
 * 7. θ4 = σ4 (φ − θ2 − σ3 θ3), by the angle-difference formulas.
 *
 * Slot 4 i + 2 j + k takes root i of θ1, root j of θ3 and solution k of (φ, θ5).
 */
#include "kernels.h"
#include "multiversion.h"
#include "slots.h"
#include "subproblems.h"
#include "target.h"
#include "ur_type_fields.h"

enum { N_SOLUTIONS = 8 };

/* At the wrist singularity: φ itself if the elbow reaches p4(φ), else the nearest φ at which it
 * does (p4 on the elbow's stretched or folded circle: sp3 about axis 2).
 *
 * to_y = y − r2. p4 − r2 = (y − r2) − rot(ω2, φ)(c − r4), so its in-plane distance from axis 2
 * is ‖rot(ω2, φ) u′ − w′‖ (u′, w′ the in-plane parts of c − r4 and y − r2).
 */
static root2 reachable_phi(const double *P, root2 root_phi, vec3 to_y)
{
    vec3 w2 = v3_at(P, W2), c_r4 = v3_at(P, C_R4);
    double lo = P[ELBOW_MIN], hi = P[ELBOW_MAX], tol_len = P[TOL_LEN];
    vec3 u = v3_reject(c_r4, w2);
    vec3 w = v3_reject(to_y, w2);
    double distance = v3_norm(v3_sub(v3_rotate(w2, root_phi.c, root_phi.s, u), w));
    if (lo - tol_len <= distance && distance <= hi + tol_len) {
        return root_phi;
    }
    double bound = distance > hi ? hi : lo;
    sp3_result phi = sp3_kernel(u, w, w2, bound, tol_len);
    if (phi.infinite) { /* c on axis 4: p4 does not depend on φ */
        return root_phi;
    }
    double near_a = phi.a.c * root_phi.c + phi.a.s * root_phi.s; /* cos(φa − φ) */
    double near_b = phi.b.c * root_phi.c + phi.b.s * root_phi.s;
    return near_a >= near_b ? phi.a : phi.b;
}

/* Fill the slots' cos θ, sin θ (8, 6) and flags for the target rotation R_T (a rotation, as
 * read_target returns it) and position p_T; missing branches get NaN. */
static void solve_pose(const double *P, mat3 R_T, vec3 p_T, const double seed[6], slots out)
{
    open_slots(out);

    vec3 w1 = v3_at(P, W1), q1 = v3_at(P, Q1), w2 = v3_at(P, W2), w3 = v3_at(P, W3);
    vec3 w5 = v3_at(P, W5), w6 = v3_at(P, W6), x6 = v3_at(P, X6), r2 = v3_at(P, R2);
    vec3 r3_r2 = v3_at(P, R3_R2), r4_r3 = v3_at(P, R4_R3), r2_r3 = v3_at(P, R2_R3);
    vec3 c_r4 = v3_at(P, C_R4);
    double tol_len = P[TOL_LEN], sing_len = P[SING_LEN];
    double tol_unit = P[TOL_UNIT], sing_unit = P[SING_UNIT];
    double sign3 = P[SIGN3], sign4 = P[SIGN4];
    /* The orientation is needed only through R_g ω6 and R_g x6, R_g = R_T R_Mᵀ: R_Mᵀ ω6 and
     * R_Mᵀ x6 are constants of the robot (tool frame), packed as W6_TOOL, X6_TOOL. */
    vec3 target_w6 = m3_vec(R_T, v3_at(P, W6_TOOL));
    vec3 target_x6 = m3_vec(R_T, v3_at(P, X6_TOOL));

    /* 1. θ1 from p_c, where axes 5 and 6 meet: ω2ᵀ rot(ω1, −θ1)(p_c − q1) = d (sp4 in −θ1). */
    vec3 p_c = v3_add(m3_vec(R_T, v3_at(P, C_TOOL)), p_T);
    sp4_result r1 = sp4_kernel(w2, v3_sub(p_c, q1), w1, P[D_LAT], tol_len);
    root2 shoulder[2] = {{r1.a.c, -r1.a.s}, {r1.b.c, -r1.b.s}}; /* θ1 = −(the sp4's angle) */
    if (r1.infinite) { /* p_c on axis 1 and the lateral equation met whatever θ1: θ1 is free */
        shoulder[0] = free_root(seed[0]);
        shoulder[1] = turned(free_root(seed[0]));
    }
    bool ls1 = r1.least_squares;
    bool sing1 = r1.infinite || r1.margin < sing_len;

    for (int i = 0; i < (ls1 ? 1 : 2); i++) {
        root2 root1 = shoulder[i];
        double c1 = root1.c, s1 = root1.s;
        /* 2. Undo joint 1: where joints 2-6 must take c, and what they must do to ω6 and x6. */
        vec3 to_y = v3_sub(v3_add(q1, v3_rotate(w1, c1, -s1, v3_sub(p_c, q1))), r2); /* y − r2 */
        vec3 v = v3_rotate(w1, c1, -s1, target_w6);        /* R1ᵀ R_g ω6 */
        vec3 x_target = v3_rotate(w1, c1, -s1, target_x6); /* R1ᵀ R_g x6 */
        /* 3. φ = θ2 ± θ3 ± θ4 and θ5 by sp2: rot(ω2, φ) rot(ω5, θ5) ω6 = v. */
        bool free_w = v3_norm(v3_reject(v, w2)) <= sing_unit;
        bool ls5 = false;
        /* Exactness of the wrist's sp1s: treating axis 6 as exactly parallel to axes 2-4 when it
         * is within SINGULAR_RTOL of it leaves residuals up to about that much. */
        double tol_w = free_w ? tol_unit + 2.0 * sing_unit : tol_unit;
        root2 wrist[2][2]; /* (φ, θ5) of each wrist solution */
        bool ls_w;
        double margin_w;
        if (free_w) { /* axis 6 parallel to axes 2-4: only φ ± θ6 is fixed; θ5 by sp1 */
            sp1_result r5 = sp1_kernel(w6, v, w5, tol_w);
            ls5 = r5.least_squares;
            root2 zero = {1.0, 0.0}; /* φ set per slot below */
            wrist[0][0] = wrist[1][0] = zero;
            wrist[0][1] = wrist[1][1] = r5.root;
            ls_w = false;
            margin_w = 0.0;
        }
        else {
            sp2_result r = sp2_kernel(w6, v, w2, w5, tol_unit);
            wrist[0][0] = r.a[0];
            wrist[0][1] = r.a[1];
            wrist[1][0] = r.b[0];
            wrist[1][1] = r.b[1];
            ls_w = r.least_squares;
            margin_w = r.margin;
        }
        bool sing_w = free_w || margin_w < sing_unit;
        for (int k = 0; k < (ls_w ? 1 : 2); k++) {
            root2 root_phi = wrist[k][0], root5 = wrist[k][1];
            double c5 = root5.c, s5 = root5.s;
            if (free_w) {
                /* θ6 from the seed (+ π in slot 1), then φ by sp1:
                 * rot(ω2, φ) R5 R6 x6 = R1ᵀ R_g x6 (its ω2-components differ by at most
                 * 2 SINGULAR_RTOL: whether the wrist reaches is sp1's for θ5 above); then φ
                 * within the elbow's reach. */
                root2 seed6 = k == 0 ? free_root(seed[5]) : turned(free_root(seed[5]));
                vec3 moved_x6 = v3_rotate(w5, c5, s5, v3_rotate(w6, seed6.c, seed6.s, x6));
                root_phi = sp1_kernel(moved_x6, x_target, w2, tol_unit).root;
                root_phi = reachable_phi(P, root_phi, to_y);
            }
            double c_phi = root_phi.c, s_phi = root_phi.s;
            /* 4. θ6 by sp1: rot(ω6, θ6) x6 = R5ᵀ rot(ω2, −φ) R1ᵀ R_g x6. */
            vec3 x6_target = v3_rotate(w5, c5, -s5, v3_rotate(w2, c_phi, -s_phi, x_target));
            sp1_result r6 = sp1_kernel(x6, x6_target, w6, tol_w);
            /* 5. θ3 by sp3: ‖e3 r4 − r2‖ = ‖p4 − r2‖ in the plane ⟂ ω2,
             * p4 − r2 = (y − r2) − rot(ω2, φ)(c − r4). */
            vec3 to_p4 = v3_sub(to_y, v3_rotate(w2, c_phi, s_phi, c_r4));
            double delta = v3_norm(v3_reject(to_p4, w2));
            sp3_result r3 = sp3_kernel(r4_r3, r2_r3, w3, delta, tol_len);
            const root2 elbow[2] = {r3.a, r3.b};
            bool sing3 = r3.infinite || r3.margin < sing_len;
            for (int j = 0; j < (r3.least_squares ? 1 : 2); j++) {
                root2 root3 = elbow[j];
                double c3 = root3.c, s3 = root3.s;
                /* 6. θ2 by sp1: rot(ω2, θ2)(e3 r4 − r2) = p4 − r2. */
                vec3 to_r4 = v3_add(r3_r2, v3_rotate(w3, c3, s3, r4_r3));
                sp1_result res2 = sp1_kernel(to_r4, to_p4, w2, tol_len);
                root2 angle2 = res2.root;
                if (res2.infinite) { /* p4 on axis 2: θ2 is free */
                    angle2 = free_root(seed[1]);
                }
                double c2 = angle2.c, s2 = angle2.s;
                /* 7. θ4 = σ4 (φ − θ2 − σ3 θ3), by the angle-sum and -difference formulas. */
                double c23 = c2 * c3 - sign3 * s2 * s3;
                double s23 = s2 * c3 + sign3 * c2 * s3;
                root2 root4 = {c_phi * c23 + s_phi * s23, sign4 * (s_phi * c23 - c_phi * s23)};
                const root2 roots[6] = {root1, angle2, root3, root4, root5, r6.root};
                write_slot(out, 4 * i + 2 * j + k, roots,
                           ls1 || ls_w || ls5 || r6.least_squares || r3.least_squares
                               || res2.least_squares,
                           sing1 || sing_w || sing3 || res2.infinite);
            }
        }
    }
    close_slots(out);
}

/* The family's kernel (slots.h), the one entry screwik._onepose calls. */
SK_CLOSED_FORM_ENTRY(sk_ur_type, LENGTH_SCALE)
