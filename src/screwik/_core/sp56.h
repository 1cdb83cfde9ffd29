/* Elias and Wen's subproblems 5 and 6 ("IK-Geo", 2022): up to four solutions, the real roots of
 * a quartic (screwik/subproblems.py states their contract; this is its compiled core).
 *
 * Both reduce to two circles: U u + W w = e for unit u = (cos θ1, sin θ1), w = (cos θ2, sin θ2),
 * U, W 2×2 (circles_kernel). Derivation:
 *
 * - Eliminate the block with the larger smallest singular value (its inverse amplifies errors
 *   least; a block can be small without being ill-conditioned, as U is with the wrist centre near
 *   axis 1 in sp5), say W: w = adj(W)(e − U u) / det W, so ‖w‖ = 1 reads
 *   f(θ1) = ‖g − M u‖² − det(W)² = 0 with g = adj(W) e, M = adj(W) U: a trigonometric polynomial
 *   of degree 2, a0 + a1 cos θ + b1 sin θ + a2 cos 2θ + b2 sin 2θ.
 * - θ = φ0 + 2 atan t turns it into a quartic in t whose leading coefficient is f(φ0 + π). φ0 + π
 *   is the largest |f| of eight equispaced samples, so the leading coefficient is at least the
 *   root mean square of f (discrete Parseval, exact for degree 2 < 8/2): the quartic never
 *   degenerates and its roots stay bounded. Every real root by poly.h.
 * - A block with σ_min ≤ tol (an angle drops out of one combination of the equations: axes that
 *   meet or are parallel) is solved without the quartic: the combination nᵀ(·) with n ⟂ the
 *   block's range gives the other angle by a cos-sin equation, then the remaining combination
 *   gives this one (two roots each).
 * - Every candidate is polished by damped Newton on U u + W w = e itself and kept only if its
 *   residual is at most tol: near a double root that is what makes it exact.
 * - No exact solution: the least-squares minimiser of ‖U u + W w − e‖ on the torus, from a grid
 *   of starts and Levenberg–Marquardt.
 *
 * 2×2 matrices are row-major mat2; 2-vectors (residuals, right-hand sides) are vec2; angles are
 * root2 (cos, sin), as everywhere in the core.
 */
#ifndef SCREWIK_SP56_H
#define SCREWIK_SP56_H

#include <float.h>

#include "multiversion.h"
#include "poly.h"
#include "subproblems.h"
#include "tolerances.h"

typedef struct {
    double m[4]; /* row-major: m[0] m[1] / m[2] m[3] */
} mat2;

typedef struct {
    double x, y;
} vec2;

/* A pair of angles (θ1 by u, θ2 by w) of the two circles. */
typedef struct {
    root2 u, w;
} root_duo;

#define SP56_EPS DBL_EPSILON
enum {
    SP56_LS_GRID = 20,  /* starts per angle of the least-squares search (18° apart) */
    SP56_LS_STARTS = 3, /* Levenberg–Marquardt runs from the best grid minima */
    SP56_LM_STEPS = 60,
    SP56_POLISH_STEPS = 3,
};

/* cos, sin of j π/4 (j = 0..7) and of 2π j / SP56_LS_GRID, as Python's math computes them (the
 * numba original's tuples, so that the samples are the same numbers). */
static const double SP56_C8[8] = {1.0, 0.7071067811865476, 6.123233995736766e-17,
                                  -0.7071067811865475, -1.0, -0.7071067811865477,
                                  -1.8369701987210297e-16, 0.7071067811865474};
static const double SP56_S8[8] = {0.0, 0.7071067811865475, 1.0, 0.7071067811865476,
                                  1.2246467991473532e-16, -0.7071067811865475, -1.0,
                                  -0.7071067811865477};
static const double SP56_C_GRID[SP56_LS_GRID] = {
    1.0, 0.9510565162951535, 0.8090169943749475, 0.5877852522924731, 0.30901699437494745,
    6.123233995736766e-17, -0.30901699437494734, -0.587785252292473, -0.8090169943749473,
    -0.9510565162951535, -1.0, -0.9510565162951538, -0.8090169943749476, -0.5877852522924732,
    -0.30901699437494756, -1.8369701987210297e-16, 0.30901699437494723, 0.5877852522924729,
    0.8090169943749473, 0.9510565162951535};
static const double SP56_S_GRID[SP56_LS_GRID] = {
    0.0, 0.3090169943749474, 0.5877852522924731, 0.8090169943749475, 0.9510565162951535, 1.0,
    0.9510565162951536, 0.8090169943749475, 0.5877852522924732, 0.3090169943749475,
    1.2246467991473532e-16, -0.3090169943749469, -0.587785252292473, -0.8090169943749473,
    -0.9510565162951535, -1.0, -0.9510565162951536, -0.8090169943749476, -0.5877852522924734,
    -0.3090169943749476};

static inline root2 sp56_zero(void) { return (root2){1.0, 0.0}; }
static inline root2 sp56_nan2(void) { return (root2){NAN, NAN}; }

/* (a, b, c) with hᵀ rot(k, θ) p = a cos θ + b sin θ + c (the sp4 expansion). */
static inline void trig_coefficients(vec3 h, vec3 k, vec3 p, double *a, double *b, double *c)
{
    *a = v3_dot(h, v3_reject(p, k));
    *b = v3_dot(h, v3_cross(k, p));
    *c = v3_dot(k, p) * v3_dot(k, h);
}

/* The root of θ + δ from the root of θ and (cos δ, sin δ). */
static inline root2 turn(root2 root, double c, double s)
{
    return (root2){root.c * c - root.s * s, root.s * c + root.c * s};
}

/* The root of θ + δ. Polishing steps are tiny: below 1e-4 rad the series
 * cos δ = 1 − δ²/2 + δ⁴/24, sin δ = δ − δ³/6 + δ⁵/120 is exact in float64 (the next terms are
 * below 1e-24 relative) and needs no libm call. */
static inline root2 turn_by(root2 root, double delta)
{
    if (fabs(delta) < 1e-4) {
        double d2 = delta * delta;
        return turn(root, 1.0 - d2 * (0.5 - d2 / 24.0),
                    delta * (1.0 - d2 * (1.0 - d2 / 20.0) / 6.0));
    }
    return turn(root, cos(delta), sin(delta));
}

/* M u for a row-major 2×2 M. */
static inline vec2 mat_root(mat2 M, root2 u)
{
    return (vec2){M.m[0] * u.c + M.m[1] * u.s, M.m[2] * u.c + M.m[3] * u.s};
}

static inline vec2 sub2(vec2 a, vec2 b) { return (vec2){a.x - b.x, a.y - b.y}; }

static inline vec2 circles_residual(mat2 U, mat2 W, vec2 e, root2 u, root2 w)
{
    vec2 a = mat_root(U, u), b = mat_root(W, w);
    return (vec2){a.x + b.x - e.x, a.y + b.y - e.y};
}

/* The roots of a0 + a1 cos φ + b1 sin φ + a2 cos 2φ + b2 sin 2φ = 0 as (cos φ, sin φ) in roots;
 * returns their count, −1 when the function vanishes at all eight samples to round-off of scale,
 * the size of the terms it was computed from (identically zero: every φ is a root). */
static inline int trig2_roots(double a0, double a1, double b1, double a2, double b2, double scale,
                              root2 roots[4])
{
    double best = -1.0;
    int j_best = 0;
    for (int j = 0; j < 8; j++) {
        double c = SP56_C8[j], s = SP56_S8[j];
        double f = a0 + a1 * c + b1 * s + a2 * (c * c - s * s) + b2 * (2.0 * s * c);
        if (fabs(f) > best) {
            best = fabs(f);
            j_best = j;
        }
    }
    for (int i = 0; i < 4; i++) {
        roots[i] = sp56_nan2();
    }
    if (best <= 16.0 * SP56_EPS * scale) {
        return -1;
    }
    /* φ = φ0 + ψ, φ0 = (the largest sample) + π: ψ = π is t = ∞, the leading coefficient. */
    double c0 = -SP56_C8[j_best], s0 = -SP56_S8[j_best];
    double c20 = c0 * c0 - s0 * s0, s20 = 2.0 * s0 * c0;
    double A1 = a1 * c0 + b1 * s0, B1 = b1 * c0 - a1 * s0;
    double A2 = a2 * c20 + b2 * s20, B2 = b2 * c20 - a2 * s20;
    /* cos ψ = (1 − t²)/(1 + t²), sin ψ = 2t/(1 + t²), times (1 + t²)²: */
    poly_roots t = real_roots_kernel(a0 + A1 + A2, 2.0 * B1 + 4.0 * B2, 2.0 * a0 - 6.0 * A2,
                                     2.0 * B1 - 4.0 * B2, a0 - A1 + A2, ROOT_TOUCH_RTOL);
    for (int i = 0; i < t.count; i++) {
        double ti = t.roots[i];
        double d = 1.0 + ti * ti;
        roots[i] = turn((root2){c0, s0}, (1.0 - ti * ti) / d, 2.0 * ti / d);
    }
    return t.count;
}

/* The unit w minimising ‖B w − r‖ (B 2×2): every global minimiser within tol of the smallest
 * residual (at most two) in roots; returns their count, *residual the smallest residual.
 *
 * The critical points of ‖B w − r‖² = wᵀSw − 2mᵀw + ‖r‖² (S = BᵀB, m = Bᵀr) on the circle are
 * the roots of S12 cos 2θ + ½(S22 − S11) sin 2θ + m1 sin θ − m2 cos θ = 0. */
static inline int circle_fit(mat2 B, vec2 r, double tol, root2 out[4], double *residual)
{
    const double *b = B.m;
    double S11 = b[0] * b[0] + b[2] * b[2];
    double S12 = b[0] * b[1] + b[2] * b[3];
    double S22 = b[1] * b[1] + b[3] * b[3];
    double m1 = b[0] * r.x + b[2] * r.y;
    double m2 = b[1] * r.x + b[3] * r.y;
    root2 roots[4];
    int count = trig2_roots(0.0, -m2, m1, S12, 0.5 * (S22 - S11),
                            S11 + S22 + fabs(m1) + fabs(m2), roots);
    for (int i = 0; i < 4; i++) {
        out[i] = sp56_nan2();
    }
    if (count < 0) { /* every w is as good */
        vec2 bz = mat_root(B, sp56_zero());
        out[0] = sp56_zero();
        *residual = length2(bz.x - r.x, bz.y - r.y);
        return 1;
    }
    double best = INFINITY;
    double values[4] = {INFINITY, INFINITY, INFINITY, INFINITY};
    for (int i = 0; i < count; i++) {
        vec2 bw = mat_root(B, roots[i]);
        double value = length2(bw.x - r.x, bw.y - r.y);
        values[i] = value;
        best = py_min(best, value);
    }
    int n = 0;
    for (int i = 0; i < count; i++) {
        if (values[i] <= best + tol && n < 2) {
            out[n++] = roots[i];
        }
    }
    if (n == 0) { /* no critical point found (cannot happen for a smooth function on a circle) */
        vec2 bz = mat_root(B, sp56_zero());
        out[0] = sp56_zero();
        *residual = length2(bz.x - r.x, bz.y - r.y);
        return 1;
    }
    *residual = best;
    return n;
}

/* Candidates (u, w) of B w + C u = r with B well conditioned: the roots u of
 * ‖adj(B)(r − C u)‖² = det(B)², each with w = sign(det B)(g − M u)/‖g − M u‖. Returns their
 * count, −1 when every u is a root. */
static inline int eliminate(mat2 B, mat2 C, vec2 r, root_duo pairs[4])
{
    double b11 = B.m[0], b12 = B.m[1], b21 = B.m[2], b22 = B.m[3];
    double det = b11 * b22 - b12 * b21;
    double g1 = b22 * r.x - b12 * r.y;
    double g2 = b11 * r.y - b21 * r.x;
    double m11 = b22 * C.m[0] - b12 * C.m[2];
    double m12 = b22 * C.m[1] - b12 * C.m[3];
    double m21 = b11 * C.m[2] - b21 * C.m[0];
    double m22 = b11 * C.m[3] - b21 * C.m[1];
    double S11 = m11 * m11 + m21 * m21;
    double S12 = m11 * m12 + m21 * m22;
    double S22 = m12 * m12 + m22 * m22;
    double n1 = m11 * g1 + m21 * g2;
    double n2 = m12 * g1 + m22 * g2;
    double e0 = (g1 * g1 + g2 * g2) - det * det;
    root2 roots[4];
    int count = trig2_roots(0.5 * (S11 + S22) + e0, -2.0 * n1, -2.0 * n2, 0.5 * (S11 - S22), S12,
                            S11 + S22 + g1 * g1 + g2 * g2 + det * det, roots);
    double sign = det > 0.0 ? 1.0 : -1.0;
    for (int i = 0; i < 4; i++) {
        pairs[i] = (root_duo){sp56_nan2(), sp56_nan2()};
    }
    for (int i = 0; i < count; i++) {
        root2 u = roots[i];
        double wx = g1 - (m11 * u.c + m12 * u.s);
        double wy = g2 - (m21 * u.c + m22 * u.s);
        double n = length2(wx, wy);
        root2 w = n > 0.0 ? (root2){sign * wx / n, sign * wy / n} : sp56_zero();
        pairs[i] = (root_duo){u, w};
    }
    return count;
}

/* Candidates (x, y) of S x + B y = r when the block S is singular (σ_min(S) ≤ tol): with m the
 * direction of S's range and n ⟂ m, nᵀB y = nᵀr gives y (a cos-sin equation, two roots), then
 * mᵀS x = mᵀ(r − B y) gives x (two roots each). Returns the count; *infinite when an angle is
 * free (free_s, free_o its root). */
static inline int decouple(mat2 S, mat2 B, vec2 r, double tol, root2 free_s, root2 free_o,
                           root_duo pairs[4], bool *infinite)
{
    const double *s = S.m, *b = B.m;
    double col1 = length2(s[0], s[2]);
    double col2 = length2(s[1], s[3]);
    double mx, my;
    if (col1 >= col2) {
        mx = s[0] / col1;
        my = s[2] / col1;
    }
    else {
        mx = s[1] / col2;
        my = s[3] / col2;
    }
    double nx = -my, ny = mx;
    sp4_result y_eq = cos_sin_equation(nx * b[0] + ny * b[2], nx * b[1] + ny * b[3],
                                       nx * r.x + ny * r.y, tol);
    root2 ya = y_eq.a, yb = y_eq.b;
    bool free_y = y_eq.infinite;
    if (free_y) { /* y is in the other equation only: one equation in two angles, a curve */
        ya = free_o;
        vec2 by = mat_root(B, ya);
        double a_x = length2(mx * s[0] + my * s[2], mx * s[1] + my * s[3]);
        if (fabs(mx * (r.x - by.x) + my * (r.y - by.y)) > a_x) {
            /* no x pairs with the preferred y: take the y that centres x's equation instead */
            ya = cos_sin_equation(mx * b[0] + my * b[2], mx * b[1] + my * b[3],
                                  mx * r.x + my * r.y, tol)
                     .a;
        }
        yb = ya;
    }
    for (int i = 0; i < 4; i++) {
        pairs[i] = (root_duo){sp56_nan2(), sp56_nan2()};
    }
    *infinite = free_y;
    int count = 0;
    for (int i_y = 0; i_y < (free_y ? 1 : 2); i_y++) {
        root2 y = i_y == 0 ? ya : yb;
        vec2 oy = mat_root(B, y);
        sp4_result x_eq = cos_sin_equation(mx * s[0] + my * s[2], mx * s[1] + my * s[3],
                                           mx * (r.x - oy.x) + my * (r.y - oy.y), tol);
        pairs[count++] = (root_duo){x_eq.infinite ? free_s : x_eq.a, y};
        if (x_eq.infinite) {
            *infinite = true;
        }
        else {
            pairs[count++] = (root_duo){x_eq.b, y};
        }
    }
    return count;
}

/* Damped Newton on U u + W w = e from (u, w): each step δ = −Jᵀ(J Jᵀ + μ I)⁻¹ F with
 * μ = ε ‖J‖², kept only when it lowers the residual. Updates *u, *w; *residual; returns the
 * margin |det J| / ‖J‖² (0 where two solutions meet or an angle is free). */
static inline double circles_polish(mat2 U, mat2 W, vec2 e, root2 *u_io, root2 *w_io,
                                    double scale, double *residual)
{
    root2 u = *u_io, w = *w_io;
    vec2 F = circles_residual(U, W, e, u, w);
    double res = length2(F.x, F.y);
    double margin = 0.0;
    for (int step = 0; step <= SP56_POLISH_STEPS; step++) {
        vec2 ju = mat_root(U, (root2){-u.s, u.c});
        vec2 jw = mat_root(W, (root2){-w.s, w.c});
        double jj = ju.x * ju.x + ju.y * ju.y + jw.x * jw.x + jw.y * jw.y;
        if (step == SP56_POLISH_STEPS || res <= 4.0 * SP56_EPS * scale || jj == 0.0) {
            margin = jj > 0.0 ? fabs(ju.x * jw.y - ju.y * jw.x) / jj : 0.0;
            break;
        }
        double mu = SP56_EPS * jj;
        double g11 = ju.x * ju.x + jw.x * jw.x + mu;
        double g12 = ju.x * ju.y + jw.x * jw.y;
        double g22 = ju.y * ju.y + jw.y * jw.y + mu;
        double det = g11 * g22 - g12 * g12;
        double z1 = (g22 * F.x - g12 * F.y) / det;
        double z2 = (g11 * F.y - g12 * F.x) / det;
        double d_u = -(ju.x * z1 + ju.y * z2);
        double d_w = -(jw.x * z1 + jw.y * z2);
        root2 u_new = turn_by(u, d_u), w_new = turn_by(w, d_w);
        vec2 F_new = circles_residual(U, W, e, u_new, w_new);
        double res_new = length2(F_new.x, F_new.y);
        if (!(res_new < res)) {
            margin = fabs(ju.x * jw.y - ju.y * jw.x) / jj;
            break;
        }
        u = u_new;
        w = w_new;
        F = F_new;
        res = res_new;
    }
    *u_io = u;
    *w_io = w;
    *residual = res;
    return margin;
}

/* A number that increases with θ in (−π, π] as atan2 does, without computing it: the position
 * of (cos θ, sin θ) along the square's perimeter, in (−2, 2]. */
static inline double pseudo_angle(root2 root)
{
    double size = fabs(root.c) + fabs(root.s);
    double c = root.c / size, s = root.s / size;
    return s >= 0.0 ? 1.0 - c : c - 1.0;
}

/* The first count pairs (u, w) and margins, ordered by θ1 then θ2 (stable), in place. */
static inline void sort_pairs(root_duo pairs[4], double margins[4], int count)
{
    double keys1[4] = {INFINITY, INFINITY, INFINITY, INFINITY};
    double keys2[4] = {INFINITY, INFINITY, INFINITY, INFINITY};
    for (int i = 0; i < count; i++) {
        keys1[i] = pseudo_angle(pairs[i].u);
        keys2[i] = pseudo_angle(pairs[i].w);
    }
    root_duo out[4] = {pairs[0], pairs[1], pairs[2], pairs[3]};
    double out_m[4] = {margins[0], margins[1], margins[2], margins[3]};
    for (int i = 0; i < count; i++) {
        int rank = 0;
        for (int j = 0; j < count; j++) {
            bool before = keys1[j] < keys1[i]
                          || (keys1[j] == keys1[i]
                              && (keys2[j] < keys2[i] || (keys2[j] == keys2[i] && j < i)));
            if (before) {
                rank++;
            }
        }
        out[rank] = pairs[i];
        out_m[rank] = margins[i];
    }
    for (int i = 0; i < 4; i++) {
        pairs[i] = out[i];
        margins[i] = out_m[i];
    }
}

/* The residual minimised in least squares (returned), and its Jacobian in (θ1, θ2) (*ju, *jw).
 *
 * kind 0 (sp6): F = U u + W w − e, P = (U, W, e, ...).
 * kind 1 (sp5): F = (k2ᵀ(v1 − v3), ρ1 − ρ3) with v1 = o1 + x1 cos θ1 + y1 sin θ1, v3 likewise
 * in θ2 (sp5's θ3), ρ the distance from the axis k2; P = (o1, x1, y1, o3, x3, y3, k2) flat. */
static inline vec2 ls_residual(int kind, const double P[21], root2 u, root2 w, vec2 *ju,
                               vec2 *jw)
{
    if (kind == 0) {
        mat2 U = {{P[0], P[1], P[2], P[3]}}, W = {{P[4], P[5], P[6], P[7]}};
        vec2 F = circles_residual(U, W, (vec2){P[8], P[9]}, u, w);
        *ju = mat_root(U, (root2){-u.s, u.c});
        *jw = mat_root(W, (root2){-w.s, w.c});
        return F;
    }
    vec3 o1 = v3_at(P, 0), x1 = v3_at(P, 3), y1 = v3_at(P, 6);
    vec3 o3 = v3_at(P, 9), x3 = v3_at(P, 12), y3 = v3_at(P, 15), k2 = v3_at(P, 18);
    vec3 v1 = v3_add(o1, v3_add(v3_scale(u.c, x1), v3_scale(u.s, y1)));
    vec3 d1 = v3_sub(v3_scale(u.c, y1), v3_scale(u.s, x1));
    vec3 vv3 = v3_add(o3, v3_add(v3_scale(w.c, x3), v3_scale(w.s, y3)));
    vec3 d3 = v3_sub(v3_scale(w.c, y3), v3_scale(w.s, x3));
    vec3 r1 = v3_reject(v1, k2), r3 = v3_reject(vv3, k2);
    double rho1 = v3_norm(r1), rho3 = v3_norm(r3);
    vec2 F = {v3_dot(k2, v1) - v3_dot(k2, vv3), rho1 - rho3};
    *ju = (vec2){v3_dot(k2, d1), rho1 > 0.0 ? v3_dot(r1, d1) / rho1 : 0.0};
    *jw = (vec2){-v3_dot(k2, d3), rho3 > 0.0 ? -v3_dot(r3, d3) / rho3 : 0.0};
    return F;
}

/* A local minimiser of ‖F(θ1, θ2)‖ (ls_residual) from (u, w), in place; returns ‖F‖ there. */
SK_COLD static double levenberg_marquardt(int kind, const double P[21], root2 *u_io, root2 *w_io)
{
    root2 u = *u_io, w = *w_io;
    vec2 ju, jw;
    vec2 F = ls_residual(kind, P, u, w, &ju, &jw);
    double value = F.x * F.x + F.y * F.y;
    double mu = 1e-3 * (ju.x * ju.x + ju.y * ju.y + jw.x * jw.x + jw.y * jw.y) + SP56_EPS;
    for (int it = 0; it < SP56_LM_STEPS; it++) {
        double h11 = ju.x * ju.x + ju.y * ju.y;
        double h12 = ju.x * jw.x + ju.y * jw.y;
        double h22 = jw.x * jw.x + jw.y * jw.y;
        double g1 = ju.x * F.x + ju.y * F.y;
        double g2 = jw.x * F.x + jw.y * F.y;
        double a11 = h11 + mu, a22 = h22 + mu;
        double det = a11 * a22 - h12 * h12;
        double d_u = -(a22 * g1 - h12 * g2) / det;
        double d_w = -(a11 * g2 - h12 * g1) / det;
        root2 u_new = turn(u, cos(d_u), sin(d_u));
        root2 w_new = turn(w, cos(d_w), sin(d_w));
        vec2 ju_new, jw_new;
        vec2 F_new = ls_residual(kind, P, u_new, w_new, &ju_new, &jw_new);
        double value_new = F_new.x * F_new.x + F_new.y * F_new.y;
        if (value_new < value) {
            u = u_new;
            w = w_new;
            F = F_new;
            ju = ju_new;
            jw = jw_new;
            value = value_new;
            mu = py_max(0.3 * mu, SP56_EPS * (h11 + h22));
        }
        else {
            mu *= 10.0;
        }
        if (fabs(d_u) + fabs(d_w) <= 4.0 * SP56_EPS) {
            break;
        }
    }
    *u_io = u;
    *w_io = w;
    return sqrt(value);
}

/* The global minimiser of ‖F‖ on the torus, in practice: the best of Levenberg–Marquardt runs
 * from the lowest local minima of a grid of SP56_LS_GRID² starts. */
SK_COLD static void least_squares_search(int kind, const double P[21], root2 *best_u,
                                        root2 *best_w)
{
    enum { n = SP56_LS_GRID };
    double values[n][n];
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++) {
            vec2 ju, jw;
            vec2 F = ls_residual(kind, P, (root2){SP56_C_GRID[i], SP56_S_GRID[i]},
                                 (root2){SP56_C_GRID[j], SP56_S_GRID[j]}, &ju, &jw);
            values[i][j] = F.x * F.x + F.y * F.y;
        }
    }
    *best_u = sp56_zero();
    *best_w = sp56_zero();
    double best = INFINITY;
    for (int start = 0; start < SP56_LS_STARTS; start++) {
        int i_min = -1, j_min = -1;
        double v_min = INFINITY;
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                double v = values[i][j];
                if (v >= v_min) {
                    continue;
                }
                bool local = true;
                for (int di = -1; di <= 1; di++) {
                    for (int dj = -1; dj <= 1; dj++) {
                        if (values[(i + di + n) % n][(j + dj + n) % n] < v) {
                            local = false;
                        }
                    }
                }
                if (local) {
                    i_min = i;
                    j_min = j;
                    v_min = v;
                }
            }
        }
        if (i_min < 0) {
            break;
        }
        values[i_min][j_min] = INFINITY; /* the next start is another minimum */
        root2 u = {SP56_C_GRID[i_min], SP56_S_GRID[i_min]};
        root2 w = {SP56_C_GRID[j_min], SP56_S_GRID[j_min]};
        double res = levenberg_marquardt(kind, P, &u, &w);
        if (res < best) {
            *best_u = u;
            *best_w = w;
            best = res;
        }
    }
}

/* Up to four pairs (u, w) of U u + W w = e, with their flags. */
typedef struct {
    int count;
    root_duo pairs[4];
    double margins[4];
    bool least_squares, infinite;
} circles_result;

/* U u + W w = e for u = (cos θ1, sin θ1), w = (cos θ2, sin θ2): up to four exact pairs sorted by
 * θ1 then θ2, each with its margin (circles_polish); a touching double solution appears twice.
 * free_u/free_w are the roots taken by an angle that drops out (infinite). No exact pair: with
 * search, the least-squares minimiser of ‖U u + W w − e‖ (count 1, least_squares), else count
 * 0. */
static inline circles_result circles_kernel(mat2 U, mat2 W, vec2 e, double tol, root2 free_u,
                                            root2 free_w, bool search)
{
    circles_result out;
    for (int i = 0; i < 4; i++) {
        out.pairs[i] = (root_duo){sp56_nan2(), sp56_nan2()};
        out.margins[i] = 0.0;
    }
    out.infinite = false;
    const double *uu = U.m, *ww = W.m;
    double norm_u = sqrt(uu[0] * uu[0] + uu[1] * uu[1] + uu[2] * uu[2] + uu[3] * uu[3]);
    double norm_w = sqrt(ww[0] * ww[0] + ww[1] * ww[1] + ww[2] * ww[2] + ww[3] * ww[3]);
    double scale = norm_u + norm_w + length2(e.x, e.y);
    if (norm_u <= tol && norm_w <= tol) { /* neither angle matters */
        double res = length2(e.x, e.y);
        out.count = 1;
        out.pairs[0] = (root_duo){free_u, free_w};
        out.least_squares = res > tol;
        out.infinite = true;
        return out;
    }
    if (norm_u <= tol || norm_w <= tol) { /* one angle drops out: the other fits the circle */
        root2 roots[4];
        double res;
        int count = norm_u <= tol ? circle_fit(W, e, tol, roots, &res)
                                  : circle_fit(U, e, tol, roots, &res);
        if (res > tol) {
            count = 1; /* least squares: the minimiser */
        }
        for (int i = 0; i < count; i++) {
            out.pairs[i] = norm_u <= tol ? (root_duo){free_u, roots[i]}
                                         : (root_duo){roots[i], free_w};
        }
        out.count = count;
        out.least_squares = res > tol;
        out.infinite = true;
        return out;
    }
    double det_u = uu[0] * uu[3] - uu[1] * uu[2];
    double det_w = ww[0] * ww[3] - ww[1] * ww[2];
    double sigma_u = fabs(det_u) / norm_u; /* ≈ the smaller singular value (within √2) */
    double sigma_w = fabs(det_w) / norm_w;
    root_duo cands[4];
    int count;
    bool infinite = false;
    if (py_min(sigma_u, sigma_w) <= tol) {
        if (sigma_u <= sigma_w) {
            count = decouple(U, W, e, tol, free_u, free_w, cands, &infinite);
        }
        else {
            count = decouple(W, U, e, tol, free_w, free_u, cands, &infinite);
            for (int i = 0; i < count; i++) {
                cands[i] = (root_duo){cands[i].w, cands[i].u};
            }
        }
    }
    else if (sigma_w >= sigma_u) { /* invert the block whose inverse amplifies errors least */
        count = eliminate(W, U, e, cands);
    }
    else {
        count = eliminate(U, W, e, cands);
        for (int i = 0; i < count; i++) {
            cands[i] = (root_duo){cands[i].w, cands[i].u};
        }
    }
    if (count < 0) { /* a whole circle of solutions: one representative */
        infinite = true;
        root2 roots[4];
        double res;
        if (sigma_w >= sigma_u) {
            circle_fit(W, sub2(e, mat_root(U, free_u)), tol, roots, &res);
            cands[0] = (root_duo){free_u, roots[0]};
        }
        else {
            circle_fit(U, sub2(e, mat_root(W, free_w)), tol, roots, &res);
            cands[0] = (root_duo){roots[0], free_w};
        }
        count = 1;
    }
    int n = 0;
    for (int i = 0; i < count; i++) {
        root2 u = cands[i].u, w = cands[i].w;
        double res;
        double margin = circles_polish(U, W, e, &u, &w, scale, &res);
        if (res <= tol) {
            out.pairs[n] = (root_duo){u, w};
            out.margins[n] = margin;
            n++;
        }
    }
    out.infinite = infinite;
    if (n > 0) {
        sort_pairs(out.pairs, out.margins, n);
        out.count = n;
        out.least_squares = false;
        return out;
    }
    for (int i = 0; i < 4; i++) {
        out.margins[i] = 0.0;
    }
    if (!search) {
        out.count = 0;
        out.least_squares = true;
        return out;
    }
    double P[21] = {uu[0], uu[1], uu[2], uu[3], ww[0], ww[1], ww[2], ww[3], e.x, e.y};
    root2 u, w;
    least_squares_search(0, P, &u, &w);
    out.count = 1;
    out.pairs[0] = (root_duo){u, w};
    out.least_squares = true;
    return out;
}

/* h₁ᵀrot(k₁, θ1)p₁ + h₂ᵀrot(k₂, θ2)p₂ = d1 and h₃ᵀrot(k₃, θ1)p₃ + h₄ᵀrot(k₄, θ2)p₄ = d2 (h, k, p
 * rows 1..4 of the equations): circles_kernel's result, pairs (root1, root2), free1/free2 the
 * roots a free angle takes. */
static inline circles_result sp6_kernel(const vec3 h[4], const vec3 k[4], const vec3 p[4],
                                        double d1, double d2, double tol, root2 free1,
                                        root2 free2)
{
    double a1, b1, c1, a2, b2, c2, a3, b3, c3, a4, b4, c4;
    trig_coefficients(h[0], k[0], p[0], &a1, &b1, &c1);
    trig_coefficients(h[1], k[1], p[1], &a2, &b2, &c2);
    trig_coefficients(h[2], k[2], p[2], &a3, &b3, &c3);
    trig_coefficients(h[3], k[3], p[3], &a4, &b4, &c4);
    mat2 U = {{a1, b1, a3, b3}}, W = {{a2, b2, a4, b4}};
    vec2 e = {d1 - c1 - c2, d2 - c3 - c4};
    return circles_kernel(U, W, e, tol, free1, free2, true);
}

/* Up to four triples (root1, root2, root3) of sp5, with their flags. */
typedef struct {
    int count;
    root2 triples[4][3];
    double margins[4];
    bool least_squares, infinite;
} sp5_result;

/* p0 + rot(k1, θ1) p1 = rot(k2, θ2)(p2 + rot(k3, θ3) p3): up to four triples sorted by θ1 then
 * θ3.
 *
 * rot(k2, ·) keeps the k2-component and the length of v3 = p2 + rot(k3, θ3) p3, so an exact
 * solution has k2ᵀv1 = k2ᵀv3 and ‖v1‖² = ‖v3‖² for v1 = p0 + rot(k1, θ1) p1: two equations linear
 * in the cosines and sines of θ1 and θ3 (circles_kernel, the second divided by 2L, L the larger
 * of ‖p0‖ + ‖p1‖ and ‖p2‖ + ‖p3‖, to keep both in units of length); then θ2 by sp1 (v3 -> v1
 * about k2). Least squares: the minimiser of ‖v1 − rot(k2, θ2) v3‖, i.e. of
 * (k2ᵀ(v1 − v3))² + (ρ1 − ρ3)² over (θ1, θ3) with ρ the distance from the axis k2. */
static inline sp5_result sp5_kernel(vec3 p0, vec3 p1, vec3 p2, vec3 p3, vec3 k1, vec3 k2, vec3 k3,
                                    double tol, root2 free1, root2 free2, root2 free3)
{
    double L = py_max(v3_norm(p0) + v3_norm(p1), v3_norm(p2) + v3_norm(p3));
    if (L == 0.0) {
        L = 1.0;
    }
    double a11, b11, c11, a13, b13, c13, a21, b21, c21, a23, b23, c23;
    trig_coefficients(k2, k1, p1, &a11, &b11, &c11);
    trig_coefficients(k2, k3, p3, &a13, &b13, &c13);
    trig_coefficients(p0, k1, p1, &a21, &b21, &c21);
    trig_coefficients(p2, k3, p3, &a23, &b23, &c23);
    mat2 U = {{a11, b11, a21 / L, b21 / L}};
    mat2 W = {{-a13, -b13, -a23 / L, -b23 / L}};
    double lengths = v3_dot(p2, p2) + v3_dot(p3, p3) - v3_dot(p0, p0) - v3_dot(p1, p1);
    vec2 e = {v3_dot(k2, v3_sub(p2, p0)) - c11 + c13, (0.5 * lengths - c21 + c23) / L};
    circles_result c = circles_kernel(U, W, e, tol, free1, free3, false);
    bool least_squares = c.least_squares, infinite = c.infinite;
    if (c.count == 0) {
        vec3 o1 = v3_add(p0, v3_scale(v3_dot(k1, p1), k1));
        vec3 x1 = v3_reject(p1, k1), y1 = v3_cross(k1, p1);
        vec3 o3 = v3_add(p2, v3_scale(v3_dot(k3, p3), k3));
        vec3 x3 = v3_reject(p3, k3), y3 = v3_cross(k3, p3);
        const double P[21] = {o1.x, o1.y, o1.z, x1.x, x1.y, x1.z, y1.x, y1.y, y1.z,
                              o3.x, o3.y, o3.z, x3.x, x3.y, x3.z, y3.x, y3.y, y3.z,
                              k2.x, k2.y, k2.z};
        root2 u, w;
        least_squares_search(1, P, &u, &w);
        if (v3_norm(x1) <= tol) { /* θ1 moves nothing */
            u = free1;
        }
        if (v3_norm(x3) <= tol) {
            w = free3;
        }
        c.pairs[0] = (root_duo){u, w};
        for (int i = 0; i < 4; i++) {
            c.margins[i] = 0.0;
        }
        c.count = 1;
        least_squares = true;
    }
    sp5_result out;
    for (int i = 0; i < 4; i++) {
        out.triples[i][0] = out.triples[i][1] = out.triples[i][2] = sp56_nan2();
        out.margins[i] = 0.0;
    }
    int n = 0;
    for (int i = 0; i < c.count; i++) {
        root2 u = c.pairs[i].u, w = c.pairs[i].w;
        vec3 v_1 = v3_add(p0, v3_rotate(k1, u.c, u.s, p1));
        vec3 v_3 = v3_add(p2, v3_rotate(k3, w.c, w.s, p3));
        sp1_result t2 = sp1_kernel(v_3, v_1, k2, tol);
        root2 root_2 = t2.root;
        if (t2.infinite) {
            root_2 = free2;
            infinite = true;
        }
        double miss = v3_norm(v3_sub(v_1, v3_rotate(k2, root_2.c, root_2.s, v_3)));
        if (least_squares || miss <= tol) {
            out.triples[n][0] = u;
            out.triples[n][1] = root_2;
            out.triples[n][2] = w;
            out.margins[n] = c.margins[i];
            n++;
        }
    }
    out.count = n;
    out.infinite = infinite;
    /* n == 0: the reduced equations held but not the vector one: cannot happen beyond tol */
    out.least_squares = n == 0 ? true : least_squares;
    return out;
}

#endif
