/* The spherical wrist: θ4, θ5, θ6 of three axes through one point (screwik/solvers/_wrist.py).
 *
 * Solved once the arm's rotation is known (NIKA-T's steps 5 and 6, the spherical-wrist family's
 * last step). With R_w the rotation the wrist must make,
 *
 * 1. θ4, θ5 by sp2: rot(ω4, θ4) rot(ω5, θ5) ω6 = R_w ω6 (two solutions);
 * 2. θ6 by sp1: rot(ω6, θ6) x6 = R5ᵀ R4ᵀ R_w x6, x6 a unit vector ⟂ ω6.
 *
 * Axes 4 and 6 aligned (R_w ω6 on axis 4) is the wrist singularity: θ4 is free and taken from the
 * seed (θ4 and θ4 + π fill the two slots), θ5 then by sp1 and θ6 as above, all flagged singular.
 *
 * The orthogonal wrist — ω6 = σ ω4 (σ = ±1) and ω5 ⟂ ω4 at zero joints, decided once per robot
 * by orthogonal_sign in Python — takes a shortcut: in the frame (ω4, ω5, ω4 × ω5),
 * rot(ω4, θ4) rot(ω5, θ5) ω4 = (cos θ5, sin θ4 sin θ5, −cos θ4 sin θ5), so with a = σ ω4ᵀ R_w ω6,
 * b = ω5ᵀ R_w ω6, c = (ω4 × ω5)ᵀ R_w ω6 and r = √(b² + c²) = |sin θ5|, the first solution is
 * (cos θ4, sin θ4) = (−c, b) / r, (cos θ5, sin θ5) = (a, σ r) (normalised), and the second is
 * (θ4 + π, −θ5, θ6 + π). θ6 is still solved by sp1 (in that frame's coordinates) for the computed
 * θ4, θ5, so that its error compensates theirs. Near the singularity (r ≤ sing) the general route
 * is taken.
 */
#ifndef SCREWIK_WRIST_H
#define SCREWIK_WRIST_H

#include "slots.h"
#include "subproblems.h"

/* count 1 (least squares: the closest wrist) or 2 solutions, each (root4, root5, root6) with its
 * own least-squares flag; singular for the pose. */
typedef struct {
    int count;
    root2 solutions[2][3];
    bool least_squares[2];
    bool singular;
} wrist_result;

/* θ4, θ5, θ6 with rot(ω4, θ4) rot(ω5, θ5) rot(ω6, θ6) = R_w, given R_w ω6 = target6 and
 * R_w x6 = target_x (axes through one point, unit vectors; tol, sing the dimensionless
 * exactness and singularity tolerances; sign46 the robot's orthogonal_sign). */
static inline wrist_result spherical_wrist(vec3 w4, vec3 w5, vec3 w6, vec3 x6, vec3 target6,
                                           vec3 target_x, double seed4, double tol, double sing,
                                           double sign46)
{
    wrist_result out;
    if (sign46 != 0.0) { /* the orthogonal wrist, in the frame (ω4, ω5, ω4 × ω5) */
        vec3 e3 = v3_cross(w4, w5);
        double b = v3_dot(w5, target6);
        double c = v3_dot(e3, target6);
        double r = length2(b, c);
        if (r > sing) {
            double a = sign46 * v3_dot(w4, target6);
            double n5 = length2(a, r);
            double c4 = -c / r, s4 = b / r;
            double c5 = a / n5, s5 = sign46 * r / n5;
            /* θ6 by sp1 on v = R5ᵀ R4ᵀ R_w x6, its two rotations about frame axes done in frame
             * coordinates: about ω4 by −θ4, then about ω5 by −θ5. */
            double x = v3_dot(w4, target_x), y = v3_dot(w5, target_x), z = v3_dot(e3, target_x);
            double y1 = c4 * y + s4 * z, z1 = c4 * z - s4 * y;
            double x2 = c5 * x - s5 * z1, z2 = s5 * x + c5 * z1;
            /* rot(ω6, θ6) x6 = v, ω6 = σ ω4, x6 = (0, p, q) and v = (x2, y1, z2) in the frame. */
            double p = v3_dot(w5, x6), q = v3_dot(e3, x6);
            double n_p = length2(p, q), n_v = length2(y1, z2);
            bool ls6 = fabs(n_p - n_v) > tol || fabs(x2) > tol;
            double rho = n_p * n_v;
            root2 root6 = {1.0, 0.0};
            if (rho > 0.0) {
                root6 = (root2){(p * y1 + q * z2) / rho, sign46 * (p * z2 - q * y1) / rho};
            }
            root2 root4 = {c4, s4}, root5 = {c5, s5};
            out.count = 2;
            out.solutions[0][0] = root4;
            out.solutions[0][1] = root5;
            out.solutions[0][2] = root6;
            out.solutions[1][0] = turned(root4);
            out.solutions[1][1] = (root2){c5, -s5};
            out.solutions[1][2] = turned(root6);
            out.least_squares[0] = out.least_squares[1] = ls6;
            out.singular = false;
            return out;
        }
    }
    sp2_result w = sp2_kernel(w6, target6, w4, w5, tol);
    bool free4 = w.infinite || v3_norm(v3_reject(target6, w4)) <= sing;
    root2 pairs[2][2];
    if (free4) { /* axes 4 and 6 aligned: θ4 from the seed, θ5 by sp1 below */
        root2 root4 = free_root(seed4);
        pairs[0][0] = root4;
        pairs[0][1] = w.a[1];
        pairs[1][0] = turned(root4);
        pairs[1][1] = w.a[1];
    } else {
        pairs[0][0] = w.a[0];
        pairs[0][1] = w.a[1];
        pairs[1][0] = w.b[0];
        pairs[1][1] = w.b[1];
    }
    out.singular = free4 || w.margin < sing;
    root2 zero = {1.0, 0.0};
    for (int k = 0; k < 2; k++) {
        out.solutions[k][0] = out.solutions[k][1] = out.solutions[k][2] = zero;
        out.least_squares[k] = false;
    }
    out.count = w.least_squares ? 1 : 2;
    for (int k = 0; k < out.count; k++) {
        root2 root4 = pairs[k][0], root5 = pairs[k][1];
        bool ls5 = false;
        if (free4) {
            sp1_result r5 = sp1_kernel(w6, v3_rotate(w4, root4.c, -root4.s, target6), w5, tol);
            root5 = r5.root;
            ls5 = r5.least_squares;
        }
        vec3 x_after4 = v3_rotate(w4, root4.c, -root4.s, target_x);
        vec3 x6_target = v3_rotate(w5, root5.c, -root5.s, x_after4);
        sp1_result r6 = sp1_kernel(x6, x6_target, w6, tol);
        out.solutions[k][0] = root4;
        out.solutions[k][1] = root5;
        out.solutions[k][2] = r6.root;
        out.least_squares[k] = w.least_squares || ls5 || r6.least_squares;
    }
    return out;
}

#endif
