/* The elimination of the general 6R: one trigonometric equation det M(θ) = 0 in one joint angle.
 *
 * After Raghavan and Roth (1993) and Manocha and Canny (1994), written for screw coordinates.
 *
 * Let the loop be E0 E1 E2 E3 E4 E5 = G (E_i = exp(ξ̂_i θ_i), the joints of an *arrangement* of
 * the arm, see arrange). The line of joint 5 is not moved by E5, so one point p and the
 * direction l of that line satisfy
 *
 *     E2 E3 E4 (p, l) = E1⁻¹ E0⁻¹ G (p, l).
 *
 * The 14 quantities F = [p, l, p·p, p·l, p × l, (p·p) l − 2 (p·l) p] of a line (relative to a
 * fixed origin) change under one rotation about a fixed axis by a map that is *linear* in
 * (cos θ, sin θ, 1) (the Raghavan–Roth property; it holds because a rigid motion acts affinely on
 * these 14 numbers and a rotation about an axis through the origin keeps them degree one). So
 * both sides are multilinear: the left in (c, s, 1) of θ2, θ3, θ4 (27 coefficient vectors), the
 * right in those of θ0, θ1 (9 vectors). The coefficients are found exactly by evaluating the
 * motion at the three angles 0, 2π/3, 4π/3 per joint and inverting the 3 × 3 trigonometric
 * interpolation (VINV of elimination_tables.h).
 *
 * 1. The 8 monomials of θ0, θ1 (c0 c1, c0 s1, c0, s0 c1, s0 s1, s0, c1, s1) enter 14 equations
 *    through a 14 × 8 matrix B: the 6 rows of the left null space of B (Householder QR) give 6
 *    equations free of θ0, θ1, linear in (c, s, 1) of each of θ2, θ3, θ4.
 * 2. One of those three joints is the *variable* θ; the other two enter through the half-angle
 *    tangents X, Y (times (1 + X²)(1 + Y²)): 6 equations in the 9 monomials X^j Y^k (j, k ≤ 2);
 *    with their multiples by X, 12 equations in 12 monomials X^j Y^k (j ≤ 3, k ≤ 2):
 *    M(θ) v = 0, M(θ) = cos θ M_c + sin θ M_s + M_1 (12 × 12).
 * 3. det M(θ) is a trigonometric polynomial of degree 8 (the degree-24 polynomial of the
 *    textbook in tan(θ/2) with its spurious factor (1 + tan²(θ/2))⁴ divided out): at most 16
 *    roots, the 16 solutions of the 6R. It is sampled at 17 angles and interpolated exactly (a
 *    real DFT).
 * 4. Its roots are found by roots.h (all of them, as the roots of a degree-16 polynomial in
 *    z = e^{iθ}); the real ones lie on the unit circle.
 * 5. At each root the null vector of M(θ) (LU with complete pivoting) gives X and Y, hence the
 *    other two joints; a two-dimensional null space (two solutions with the same θ) is split into
 *    its rank-one members. θ0, θ1 follow from B (least squares on the 14 equations) and θ5 from
 *    the remaining rotation about axis 5.
 *
 * There is no eigenproblem: θ = π is an ordinary point of the circle (no infinite eigenvalue),
 * and the spurious roots at tan(θ/2) = ±i never appear.
 */
#ifndef SCREWIK_ELIMINATION_H
#define SCREWIK_ELIMINATION_H

#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "chain.h" /* py_max */
#include "elimination_tables.h"

/* An arrangement whose determinant margin (det_coefficients) is below this is degenerate: M(θ)
 * is singular for every θ to round-off (the margin is ~1e-16 there, and ~1e-8 to 1e-3 for a
 * usable arrangement of the arms measured). */
#define DEGENERATE_MARGIN 1e-15

/* One arrangement of the arm for a loop: axes, points, loop pose, the arm joint each E_i turns,
 * and the elimination's matrices (build_system). */
typedef struct {
    double we[6][3], qe[6][3], Ge[4][4];
    int perm[6];
    double Mc[3][12][12]; /* M(θ) = cos θ Mc[0] + sin θ Mc[1] + Mc[2] */
    double Bqr[14][8], beta[8], cst[14]; /* Householder QR of B, the constant right-hand side */
} elim_system;

/* out = G⁻¹ for a rigid transform G (4, 4). */
static inline void elim_invert(const double G[4][4], double out[4][4])
{
    for (int a = 0; a < 3; a++) {
        for (int b = 0; b < 3; b++) {
            out[a][b] = G[b][a];
        }
        out[a][3] = -(G[0][a] * G[0][3] + G[1][a] * G[1][3] + G[2][a] * G[2][3]);
    }
    out[3][0] = 0.0;
    out[3][1] = 0.0;
    out[3][2] = 0.0;
    out[3][3] = 1.0;
}

/* The loop E0 ⋯ E5 = Ge of one arrangement of the arm e1 ⋯ e6 = G (w, q (6, 3) row-major).
 *
 * reverse: the inverse loop e6⁻¹ ⋯ e1⁻¹ = G⁻¹ (axes −w_i in reverse order, same angles).
 * shift k: the cyclic shift e_k ⋯ e_5 e_0′ ⋯ e_(k−1)′ = G with e_j′ = G⁻¹ e_j G (axis moved by
 * G⁻¹, same angle). Writes we, qe, Ge and perm: E_i turns joint perm[i] of the arm by that
 * joint's angle. */
static inline void arrange(const double *w, const double *q, const double G[4][4], bool reverse,
                           int shift, elim_system *S)
{
    double Gr[4][4], Gi[4][4];
    if (reverse) {
        elim_invert(G, Gr);
    }
    else {
        for (int r = 0; r < 4; r++) {
            for (int c = 0; c < 4; c++) {
                Gr[r][c] = G[r][c];
            }
        }
    }
    elim_invert((const double(*)[4])Gr, Gi);
    for (int i = 0; i < 6; i++) {
        int src = i + shift;
        bool wrapped = src >= 6;
        src = wrapped ? src - 6 : src;
        int joint = reverse ? 5 - src : src;
        double sign = reverse ? -1.0 : 1.0;
        for (int a = 0; a < 3; a++) {
            S->we[i][a] = sign * w[3 * joint + a];
            S->qe[i][a] = q[3 * joint + a];
        }
        if (wrapped) {
            const double *we = S->we[i], *qe = S->qe[i];
            double x0 = Gi[0][0] * we[0] + Gi[0][1] * we[1] + Gi[0][2] * we[2];
            double x1 = Gi[1][0] * we[0] + Gi[1][1] * we[1] + Gi[1][2] * we[2];
            double x2 = Gi[2][0] * we[0] + Gi[2][1] * we[1] + Gi[2][2] * we[2];
            double y0 = Gi[0][0] * qe[0] + Gi[0][1] * qe[1] + Gi[0][2] * qe[2] + Gi[0][3];
            double y1 = Gi[1][0] * qe[0] + Gi[1][1] * qe[1] + Gi[1][2] * qe[2] + Gi[1][3];
            double y2 = Gi[2][0] * qe[0] + Gi[2][1] * qe[1] + Gi[2][2] * qe[2] + Gi[2][3];
            S->we[i][0] = x0;
            S->we[i][1] = x1;
            S->we[i][2] = x2;
            S->qe[i][0] = y0;
            S->qe[i][1] = y1;
            S->qe[i][2] = y2;
        }
        S->perm[i] = joint;
    }
    for (int r = 0; r < 4; r++) {
        for (int c = 0; c < 4; c++) {
            S->Ge[r][c] = Gr[r][c];
        }
    }
}

/* Rotate the point x and direction dirn about axis i of (we, qe), in place. */
static inline void elim_turn(const elim_system *S, int i, double c, double s, double x[3],
                             double dirn[3])
{
    double w0 = S->we[i][0], w1 = S->we[i][1], w2 = S->we[i][2];
    double v = 1.0 - c;
    for (int which = 0; which < 2; which++) {
        double a0, a1, a2;
        if (which == 0) {
            a0 = x[0] - S->qe[i][0];
            a1 = x[1] - S->qe[i][1];
            a2 = x[2] - S->qe[i][2];
        }
        else {
            a0 = dirn[0];
            a1 = dirn[1];
            a2 = dirn[2];
        }
        double k = (w0 * a0 + w1 * a1 + w2 * a2) * v;
        double r0 = c * a0 + s * (w1 * a2 - w2 * a1) + k * w0;
        double r1 = c * a1 + s * (w2 * a0 - w0 * a2) + k * w1;
        double r2 = c * a2 + s * (w0 * a1 - w1 * a0) + k * w2;
        if (which == 0) {
            x[0] = r0 + S->qe[i][0];
            x[1] = r1 + S->qe[i][1];
            x[2] = r2 + S->qe[i][2];
        }
        else {
            dirn[0] = r0;
            dirn[1] = r1;
            dirn[2] = r2;
        }
    }
}

/* out (14,) = [p, d, p·p, p·d, p × d, (p·p) d − 2 (p·d) p], p = x − origin, d = dirn. */
static inline void line14(const double x[3], const double dirn[3], const double origin[3],
                          double out[14])
{
    double p0 = x[0] - origin[0], p1 = x[1] - origin[1], p2 = x[2] - origin[2];
    double pp = p0 * p0 + p1 * p1 + p2 * p2;
    double pl = p0 * dirn[0] + p1 * dirn[1] + p2 * dirn[2];
    out[0] = p0;
    out[1] = p1;
    out[2] = p2;
    out[3] = dirn[0];
    out[4] = dirn[1];
    out[5] = dirn[2];
    out[6] = pp;
    out[7] = pl;
    out[8] = p1 * dirn[2] - p2 * dirn[1];
    out[9] = p2 * dirn[0] - p0 * dirn[2];
    out[10] = p0 * dirn[1] - p1 * dirn[0];
    out[11] = pp * dirn[0] - 2.0 * pl * p0;
    out[12] = pp * dirn[1] - 2.0 * pl * p1;
    out[13] = pp * dirn[2] - 2.0 * pl * p2;
}

/* E2 E3 E4 applied to the point and direction of line 5 (x, dirn written). */
static inline void left_point(const elim_system *S, double theta2, double theta3, double theta4,
                              double x[3], double dirn[3])
{
    for (int a = 0; a < 3; a++) {
        x[a] = S->qe[5][a];
        dirn[a] = S->we[5][a];
    }
    double angles[3] = {theta2, theta3, theta4};
    for (int i = 4; i > 1; i--) {
        elim_turn(S, i, cos(angles[i - 2]), sin(angles[i - 2]), x, dirn);
    }
}

/* Coefficient of X^power in (1 + X²)·(cos, sin, 1)[trig] with X = tan(θ/2). */
static inline double elim_half(int power, int trig)
{
    if (trig == 0) { /* cos: 1 − X² */
        return power == 0 ? 1.0 : (power == 2 ? -1.0 : 0.0);
    }
    if (trig == 1) { /* sin: 2X */
        return power == 1 ? 2.0 : 0.0;
    }
    return power != 1 ? 1.0 : 0.0; /* 1: 1 + X² */
}

/* In-place Householder QR of A (14, 8): R on and above the diagonal, reflectors below, scaled to
 * w0 = 1 (β′ = β v0²). Returns min |R_kk| / max |R_kk|. */
static inline double householder(double A[14][8], double beta[8])
{
    const int m = 14, n = 8;
    double rmin = INFINITY, rmax = 0.0;
    for (int k = 0; k < n; k++) {
        double norm = 0.0;
        for (int r = k; r < m; r++) {
            norm += A[r][k] * A[r][k];
        }
        norm = sqrt(norm);
        if (norm == 0.0) {
            beta[k] = 0.0;
            rmin = 0.0;
            continue;
        }
        double alpha = A[k][k] >= 0.0 ? -norm : norm;
        double v0 = A[k][k] - alpha;
        A[k][k] = v0;
        double vv = v0 * v0;
        for (int r = k + 1; r < m; r++) {
            vv += A[r][k] * A[r][k];
        }
        beta[k] = 2.0 / vv;
        for (int col = k + 1; col < n; col++) {
            double dot = 0.0;
            for (int r = k; r < m; r++) {
                dot += A[r][k] * A[r][col];
            }
            dot *= beta[k];
            for (int r = k; r < m; r++) {
                A[r][col] -= dot * A[r][k];
            }
        }
        A[k][k] = alpha; /* the diagonal holds R_kk; the reflector, scaled to v_k = 1, below it */
        rmin = fabs(alpha) < rmin ? fabs(alpha) : rmin;
        rmax = fabs(alpha) > rmax ? fabs(alpha) : rmax;
        if (v0 != 0.0) {
            for (int r = k + 1; r < m; r++) {
                A[r][k] /= v0;
            }
            beta[k] *= v0 * v0;
        }
        else {
            beta[k] = 0.0;
        }
    }
    return rmax > 0.0 ? rmin / rmax : 0.0;
}

/* Y (14, ncol), row stride ld, := Qᵀ Y for the reflectors stored by householder (w0 = 1). */
static inline void apply_qt(const double A[14][8], const double beta[8], double *Y, int ncol,
                            int ld)
{
    for (int k = 0; k < 8; k++) {
        if (beta[k] == 0.0) {
            continue;
        }
        for (int col = 0; col < ncol; col++) {
            double dot = Y[k * ld + col];
            for (int r = k + 1; r < 14; r++) {
                dot += A[r][k] * Y[r * ld + col];
            }
            dot *= beta[k];
            Y[k * ld + col] -= dot;
            for (int r = k + 1; r < 14; r++) {
                Y[r * ld + col] -= dot * A[r][k];
            }
        }
    }
}

/* The matrix polynomial Mc of the arrangement S (arranged) with variable var.
 *
 * var 0, 1, 2: the variable is θ2, θ3 or θ4. Also writes the Householder QR of B (Bqr, beta)
 * and the constant right-hand side cst, which right_joints needs. Returns the smallest |R_kk| /
 * largest of that QR (the rank margin of B). */
static inline double build_system(elim_system *S, int var)
{
    const double *origin = S->qe[2];
    double x[3], dirn[3];
    /* Left side: samples of E2 E3 E4 (line 5) at the 27 node triples, then interpolation. */
    double left[3][3][3][14], coef[3][3][3][14];
    for (int a = 0; a < 3; a++) {
        for (int b = 0; b < 3; b++) {
            for (int c = 0; c < 3; c++) {
                for (int k = 0; k < 3; k++) {
                    x[k] = S->qe[5][k];
                    dirn[k] = S->we[5][k];
                }
                int nodes[3] = {a, b, c};
                for (int i = 4; i > 1; i--) {
                    int node = nodes[i - 2];
                    elim_turn(S, i, NODE_COS[node], NODE_SIN[node], x, dirn);
                }
                line14(x, dirn, origin, left[a][b][c]);
            }
        }
    }
    memset(coef, 0, sizeof coef);
    for (int i = 0; i < 3; i++) {
        for (int a = 0; a < 3; a++) {
            double v = VINV[i][a];
            for (int b = 0; b < 3; b++) {
                for (int c = 0; c < 3; c++) {
                    for (int n = 0; n < 14; n++) {
                        coef[i][b][c][n] += v * left[a][b][c][n];
                    }
                }
            }
        }
    }
    memset(left, 0, sizeof left);
    for (int j = 0; j < 3; j++) {
        for (int b = 0; b < 3; b++) {
            double v = VINV[j][b];
            for (int i = 0; i < 3; i++) {
                for (int c = 0; c < 3; c++) {
                    for (int n = 0; n < 14; n++) {
                        left[i][j][c][n] += v * coef[i][b][c][n];
                    }
                }
            }
        }
    }
    memset(coef, 0, sizeof coef);
    for (int k = 0; k < 3; k++) {
        for (int c = 0; c < 3; c++) {
            double v = VINV[k][c];
            for (int i = 0; i < 3; i++) {
                for (int j = 0; j < 3; j++) {
                    for (int n = 0; n < 14; n++) {
                        coef[i][j][k][n] += v * left[i][j][c][n];
                    }
                }
            }
        }
    }
    /* Right side: samples of E1⁻¹ E0⁻¹ Ge (line 5) at the 9 node pairs (θ0, θ1). */
    double p_t[3], l_t[3];
    for (int a = 0; a < 3; a++) {
        p_t[a] = S->Ge[a][0] * S->qe[5][0] + S->Ge[a][1] * S->qe[5][1]
                 + S->Ge[a][2] * S->qe[5][2] + S->Ge[a][3];
        l_t[a] = S->Ge[a][0] * S->we[5][0] + S->Ge[a][1] * S->we[5][1]
                 + S->Ge[a][2] * S->we[5][2];
    }
    double right[3][3][14], rc[3][3][14];
    for (int a = 0; a < 3; a++) {
        for (int b = 0; b < 3; b++) {
            for (int k = 0; k < 3; k++) {
                x[k] = p_t[k];
                dirn[k] = l_t[k];
            }
            int nodes2[2] = {a, b};
            for (int i = 0; i < 2; i++) {
                int node = nodes2[i];
                elim_turn(S, i, NODE_COS[node], -NODE_SIN[node], x, dirn);
            }
            line14(x, dirn, origin, right[a][b]);
        }
    }
    memset(rc, 0, sizeof rc);
    for (int i = 0; i < 3; i++) {
        for (int a = 0; a < 3; a++) {
            double v = VINV[i][a];
            for (int b = 0; b < 3; b++) {
                for (int n = 0; n < 14; n++) {
                    rc[i][b][n] += v * right[a][b][n];
                }
            }
        }
    }
    memset(right, 0, sizeof right);
    for (int j = 0; j < 3; j++) {
        for (int b = 0; b < 3; b++) {
            double v = VINV[j][b];
            for (int i = 0; i < 3; i++) {
                for (int n = 0; n < 14; n++) {
                    right[i][j][n] += v * rc[i][b][n];
                }
            }
        }
    }
    /* B: the 8 non-constant monomials of (θ0, θ1); the constant joins the left side. */
    for (int n = 0; n < 14; n++) {
        S->cst[n] = right[2][2][n];
        for (int col = 0; col < 8; col++) {
            S->Bqr[n][col] = right[col / 3][col % 3][n];
        }
    }
    double E[14][27];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            for (int k = 0; k < 3; k++) {
                for (int n = 0; n < 14; n++) {
                    E[n][9 * i + 3 * j + k] = coef[i][j][k][n];
                }
            }
        }
    }
    for (int n = 0; n < 14; n++) {
        E[n][26] -= S->cst[n];
    }
    double margin = householder(S->Bqr, S->beta);
    apply_qt((const double(*)[8])S->Bqr, S->beta, &E[0][0], 27, 27);
    /* Order the three joints as (variable, first other, second other). */
    int o1 = var == 0 ? 1 : 0, o2 = var == 2 ? 1 : 2;
    memset(S->Mc, 0, sizeof S->Mc);
    int idx[3];
    for (int t = 0; t < 3; t++) {
        for (int m = 0; m < 6; m++) {
            for (int pj = 0; pj < 3; pj++) {
                for (int pk = 0; pk < 3; pk++) {
                    double acc = 0.0;
                    for (int jj = 0; jj < 3; jj++) {
                        double hj = elim_half(pj, jj);
                        if (hj == 0.0) {
                            continue;
                        }
                        for (int kk = 0; kk < 3; kk++) {
                            double hk = elim_half(pk, kk);
                            if (hk == 0.0) {
                                continue;
                            }
                            idx[var] = t;
                            idx[o1] = jj;
                            idx[o2] = kk;
                            acc += hj * hk * E[8 + m][9 * idx[0] + 3 * idx[1] + idx[2]];
                        }
                    }
                    S->Mc[t][m][3 * pj + pk] = acc;
                    S->Mc[t][6 + m][3 * (pj + 1) + pk] = acc;
                }
            }
        }
    }
    return margin;
}

/* θ0, θ1 from the 14 equations B m = F_left − const (least squares): out[0], out[1]. */
static inline void right_joints(const elim_system *S, const double theta_left[3], double out[2])
{
    double x[3], dirn[3], f[14], rhs[14], m[8];
    left_point(S, theta_left[0], theta_left[1], theta_left[2], x, dirn);
    line14(x, dirn, S->qe[2], f);
    for (int n = 0; n < 14; n++) {
        rhs[n] = f[n] - S->cst[n];
    }
    apply_qt((const double(*)[8])S->Bqr, S->beta, rhs, 1, 1);
    for (int k = 7; k >= 0; k--) {
        double acc = rhs[k];
        for (int col = k + 1; col < 8; col++) {
            acc -= S->Bqr[k][col] * m[col];
        }
        m[k] = S->Bqr[k][k] != 0.0 ? acc / S->Bqr[k][k] : 0.0;
    }
    /* m = (c0 c1, c0 s1, c0, s0 c1, s0 s1, s0, c1, s1) */
    out[0] = atan2(m[5], m[2]);
    out[1] = atan2(m[7], m[6]);
}

/* out (12, 12) = c Mc[0] + s Mc[1] + Mc[2]. */
static inline void matrix_at(const double Mc[3][12][12], double c, double s, double out[12][12])
{
    for (int r = 0; r < 12; r++) {
        for (int col = 0; col < 12; col++) {
            out[r][col] = c * Mc[0][r][col] + s * Mc[1][r][col] + Mc[2][r][col];
        }
    }
}

/* det A for A (12, 12), destroyed (LU with partial pivoting). */
static inline double det12(double A[12][12])
{
    const int n = 12;
    double det = 1.0;
    for (int k = 0; k < n; k++) {
        int m = k;
        double big = fabs(A[k][k]);
        for (int r = k + 1; r < n; r++) {
            if (fabs(A[r][k]) > big) {
                big = fabs(A[r][k]);
                m = r;
            }
        }
        if (big == 0.0) {
            return 0.0;
        }
        if (m != k) {
            for (int c = k; c < n; c++) {
                double tmp = A[k][c];
                A[k][c] = A[m][c];
                A[m][c] = tmp;
            }
            det = -det;
        }
        double piv = A[k][k];
        det *= piv;
        for (int r = k + 1; r < n; r++) {
            double f = A[r][k] / piv;
            if (f != 0.0) {
                for (int c = k + 1; c < n; c++) {
                    A[r][c] -= f * A[k][c];
                }
            }
        }
    }
    return det;
}

/* det M(θ). */
static inline double det_at(const double Mc[3][12][12], double theta)
{
    double A[12][12];
    matrix_at(Mc, cos(theta), sin(theta), A);
    return det12(A);
}

/* det(c Mc0 + s Mc1 + Mc2) = a0 + Σ_k (a_k cos kθ + b_k sin kθ), k ≤ 8.
 *
 * The coefficients a (9,), b (9,) come from 17 samples, normalised by their largest |det|
 * (written to *big_out). Returns the *determinant margin*: the largest sample |det| over that
 * sample's Hadamard bound Π ‖row‖. It is about the round-off (1e-16) when M(θ) is singular for
 * every θ (a degenerate arrangement: the roots would be noise) and far above it otherwise. */
static inline double det_coefficients(const double Mc[3][12][12], double a[N_DEGREE + 1],
                                      double b[N_DEGREE + 1], double *big_out)
{
    double A[12][12], d[N_NODES];
    double big = 0.0;
    int top = 0;
    for (int n = 0; n < N_NODES; n++) {
        matrix_at(Mc, DFT_COS[1][n], DFT_SIN[1][n], A);
        d[n] = det12(A);
        if (fabs(d[n]) > big) {
            big = fabs(d[n]);
            top = n;
        }
    }
    matrix_at(Mc, DFT_COS[1][top], DFT_SIN[1][top], A); /* the margin of the largest sample */
    double hadamard = 1.0;                               /* |det A| ≤ Π ‖row‖ */
    for (int r = 0; r < 12; r++) {
        double acc = 0.0;
        for (int col = 0; col < 12; col++) {
            acc += A[r][col] * A[r][col];
        }
        hadamard *= sqrt(acc);
    }
    double margin = hadamard > 0.0 ? big / hadamard : 0.0;
    *big_out = big;
    if (big == 0.0) {
        for (int k = 0; k <= N_DEGREE; k++) {
            a[k] = 0.0;
            b[k] = 0.0;
        }
        return 0.0;
    }
    for (int k = 0; k <= N_DEGREE; k++) {
        double sa = 0.0, sb = 0.0;
        for (int n = 0; n < N_NODES; n++) {
            sa += d[n] * DFT_COS[k][n];
            sb += d[n] * DFT_SIN[k][n];
        }
        double scale = (k == 0 ? 1.0 : 2.0) / (N_NODES * big);
        a[k] = sa * scale;
        b[k] = sb * scale;
    }
    b[0] = 0.0;
    return margin;
}

/* The approximate null space of A (12, 12), destroyed: one LU with complete pivoting.
 *
 * Writes v1, the null vector of the last pivot (A read as rank 11), and V2 (2, 12), a basis of
 * the two-dimensional null space of the last two pivots (A read as rank 10). Writes
 * (|U_10,10|, |U_9,9|) / |U_00|, the second- and third-smallest pivots relative to the largest,
 * to ratio and ratio3: small when two (three) solutions share or nearly share the angle. */
static inline void null_space(double A[12][12], double v1[12], double V2[2][12], double *ratio,
                              double *ratio3)
{
    const int n = 12;
    int cols[12];
    double y[12];
    for (int k = 0; k < n; k++) {
        cols[k] = k;
    }
    for (int k = 0; k < n; k++) {
        int br = k, bc = k;
        double big = -1.0;
        for (int r = k; r < n; r++) {
            for (int c = k; c < n; c++) {
                if (fabs(A[r][c]) > big) {
                    big = fabs(A[r][c]);
                    br = r;
                    bc = c;
                }
            }
        }
        if (br != k) {
            for (int c = 0; c < n; c++) {
                double tmp = A[k][c];
                A[k][c] = A[br][c];
                A[br][c] = tmp;
            }
        }
        if (bc != k) {
            for (int r = 0; r < n; r++) {
                double tmp = A[r][k];
                A[r][k] = A[r][bc];
                A[r][bc] = tmp;
            }
            int tc = cols[k];
            cols[k] = cols[bc];
            cols[bc] = tc;
        }
        double piv = A[k][k];
        if (piv == 0.0) {
            continue;
        }
        for (int r = k + 1; r < n; r++) {
            double f = A[r][k] / piv;
            if (f != 0.0) {
                for (int c = k + 1; c < n; c++) {
                    A[r][c] -= f * A[k][c];
                }
            }
        }
    }
    double top = fabs(A[0][0]);
    *ratio = top > 0.0 ? fabs(A[n - 2][n - 2]) / top : 0.0;
    *ratio3 = top > 0.0 ? fabs(A[n - 3][n - 3]) / top : 0.0;
    for (int which = 0; which < 3; which++) { /* 0: rank 11; 1, 2: rank 10 */
        int free_;
        for (int k = 0; k < n; k++) {
            y[k] = 0.0;
        }
        if (which == 0) {
            y[n - 1] = 1.0;
            free_ = n - 1;
        }
        else {
            y[n - 3 + which] = 1.0;
            free_ = n - 2;
        }
        for (int k = free_ - 1; k >= 0; k--) {
            double acc = 0.0;
            for (int c = k + 1; c < n; c++) {
                acc += A[k][c] * y[c];
            }
            y[k] = A[k][k] != 0.0 ? -acc / A[k][k] : 0.0;
        }
        for (int k = 0; k < n; k++) {
            if (which == 0) {
                v1[cols[k]] = y[k];
            }
            else {
                V2[which - 1][cols[k]] = y[k];
            }
        }
    }
}

/* θ = 2 atan(num / den), continuous through den = 0 (θ = ±π). */
static inline double half_angle(double num, double den)
{
    if (den < 0.0) {
        num = -num;
        den = -den;
    }
    return 2.0 * atan2(num, den);
}

/* (θ_X, θ_Y) from a vector v (12,) ∝ X^j Y^k (index 3 j + k): the best-scaled ratios. */
static inline void monomial_angles(const double v[12], double *tx, double *ty)
{
    double best = -1.0, nx = 0.0, dx = 1.0;
    for (int j = 0; j < 3; j++) {
        for (int k = 0; k < 3; k++) {
            double s = fabs(v[3 * (j + 1) + k]) + fabs(v[3 * j + k]);
            if (s > best) {
                best = s;
                nx = v[3 * (j + 1) + k];
                dx = v[3 * j + k];
            }
        }
    }
    best = -1.0;
    double ny = 0.0, dy = 1.0;
    for (int j = 0; j < 4; j++) {
        for (int k = 0; k < 2; k++) {
            double s = fabs(v[3 * j + k + 1]) + fabs(v[3 * j + k]);
            if (s > best) {
                best = s;
                ny = v[3 * j + k + 1];
                dy = v[3 * j + k];
            }
        }
    }
    *tx = half_angle(nx, dx);
    *ty = half_angle(ny, dy);
}

/* The members μ va + ν vb of a 2-D null space with the monomial (rank-one) structure.
 *
 * Reshaped as 4 × 3 (rows X^j, columns Y^k) a monomial vector is (1, X, X², X³)ᵀ (1, Y, Y²):
 * every entry's X-neighbour is X times it, its Y-neighbour Y times it, and the matrix has rank
 * one. Each of these conditions on two entries of μ va + ν vb is a quadratic form
 * p μ² + r μν + t ν² that vanishes on the members; the one with the largest coefficients is
 * solved (a fixed choice can vanish identically: at symmetric poses two columns of every member
 * are proportional, or only one column is nonzero, Y = 0, and every rank-one minor vanishes
 * while the X-shift conditions still separate the members); a slightly negative discriminant (a
 * near-double member, rounding) counts as zero. The two members are written to out (2, 12).
 * Returns how many (0 when every minor vanishes or the quadratic has no real root). */
static inline int rank_one_members(const double va[12], const double vb[12], double out[2][12])
{
    double na = 0.0, nb = 0.0;
    for (int k = 0; k < 12; k++) {
        na = py_max(na, fabs(va[k]));
        nb = py_max(nb, fabs(vb[k]));
    }
    if (na == 0.0 || nb == 0.0) {
        return 0;
    }
    double best = -1.0, p = 0.0, r = 0.0, t = 0.0;
    /* Index pairs (i1, i2, i3, i4) of the conditions v[i1] v[i4] − v[i2] v[i3] = 0. */
    for (int kind = 0; kind < 3; kind++) {
        int n_pos = kind == 0 ? 9 : (kind == 1 ? 8 : 12);
        for (int u = 0; u < n_pos; u++) {
            for (int w = u + 1; w < n_pos; w++) {
                int i1, i2, i3, i4;
                if (kind == 0) { /* X-shift: v[j+1, k] = X v[j, k] (j ≤ 2) */
                    i1 = 3 * (u / 3) + u % 3;
                    i2 = 3 * (u / 3 + 1) + u % 3;
                    i3 = 3 * (w / 3) + w % 3;
                    i4 = 3 * (w / 3 + 1) + w % 3;
                }
                else if (kind == 1) { /* Y-shift: v[j, k+1] = Y v[j, k] (k ≤ 1) */
                    i1 = 3 * (u / 2) + u % 2;
                    i2 = 3 * (u / 2) + u % 2 + 1;
                    i3 = 3 * (w / 2) + w % 2;
                    i4 = 3 * (w / 2) + w % 2 + 1;
                }
                else { /* rank one: v[j, k] v[j', k'] = v[j, k'] v[j', k] */
                    int j1 = u / 3, k1 = u % 3, j2 = w / 3, k2 = w % 3;
                    if (j1 == j2 || k1 == k2) {
                        continue;
                    }
                    i1 = 3 * j1 + k1;
                    i2 = 3 * j1 + k2;
                    i3 = 3 * j2 + k1;
                    i4 = 3 * j2 + k2;
                }
                /* det [[μ a1 + ν b1, μ a2 + ν b2], [μ a3 + ν b3, μ a4 + ν b4]] */
                double a1 = va[i1] / na, a2 = va[i2] / na, a3 = va[i3] / na, a4 = va[i4] / na;
                double b1 = vb[i1] / nb, b2 = vb[i2] / nb, b3 = vb[i3] / nb, b4 = vb[i4] / nb;
                double pp = a1 * a4 - a2 * a3;
                double rr = a1 * b4 + b1 * a4 - a2 * b3 - b2 * a3;
                double tt = b1 * b4 - b2 * b3;
                double size = py_max(py_max(fabs(pp), fabs(rr)), fabs(tt));
                if (size > best) {
                    best = size;
                    p = pp;
                    r = rr;
                    t = tt;
                }
            }
        }
    }
    if (!(best > 0.0)) {
        return 0;
    }
    double disc = r * r - 4.0 * p * t;
    if (disc < 0.0) {
        if (disc < -1e-8 * best * best) {
            return 0;
        }
        disc = 0.0;
    }
    double sq = sqrt(disc);
    double h = -0.5 * (r + (r >= 0.0 ? sq : -sq));
    /* roots (μ : ν) without cancellation (va, vb scaled by 1 / na, 1 / nb) */
    double mu_a, nu_a, mu_b, nu_b;
    if (fabs(p) >= fabs(t)) {
        mu_a = h; /* μ/ν = h / p */
        nu_a = p;
        mu_b = h != 0.0 ? t : 0.0; /* μ/ν = t / h */
        nu_b = h != 0.0 ? h : 1.0;
    }
    else {
        mu_a = t; /* ν/μ = h / t */
        nu_a = h;
        mu_b = h != 0.0 ? h : 1.0; /* ν/μ = p / h */
        nu_b = h != 0.0 ? p : 0.0;
    }
    for (int k = 0; k < 12; k++) {
        out[0][k] = mu_a * va[k] / na + nu_a * vb[k] / nb;
        out[1][k] = mu_b * va[k] / na + nu_b * vb[k] / nb;
    }
    return 2;
}

/* θ5 from the rotation that remains: rot(we5, θ5) = (R0 ⋯ R4)ᵀ R_Ge, θ_e[0 .. 4] given. */
static inline double eliminated_joint(const elim_system *S, const double theta_e[6])
{
    double R[3][3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}, Ri[3][3], Rn[3][3];
    for (int i = 0; i < 5; i++) {
        double c = cos(theta_e[i]), s = sin(theta_e[i]);
        double w0 = S->we[i][0], w1 = S->we[i][1], w2 = S->we[i][2];
        double v = 1.0 - c;
        Ri[0][0] = c + w0 * w0 * v;
        Ri[0][1] = w0 * w1 * v - w2 * s;
        Ri[0][2] = w0 * w2 * v + w1 * s;
        Ri[1][0] = w1 * w0 * v + w2 * s;
        Ri[1][1] = c + w1 * w1 * v;
        Ri[1][2] = w1 * w2 * v - w0 * s;
        Ri[2][0] = w2 * w0 * v - w1 * s;
        Ri[2][1] = w2 * w1 * v + w0 * s;
        Ri[2][2] = c + w2 * w2 * v;
        for (int r = 0; r < 3; r++) {
            for (int col = 0; col < 3; col++) {
                Rn[r][col] = R[r][0] * Ri[0][col] + R[r][1] * Ri[1][col] + R[r][2] * Ri[2][col];
            }
        }
        memcpy(R, Rn, sizeof R);
    }
    double rest[3][3]; /* Rᵀ R_Ge */
    for (int r = 0; r < 3; r++) {
        for (int col = 0; col < 3; col++) {
            rest[r][col] = R[0][r] * S->Ge[0][col] + R[1][r] * S->Ge[1][col]
                           + R[2][r] * S->Ge[2][col];
        }
    }
    const double *w = S->we[5];
    double u0, u1, u2; /* u ⟂ w */
    if (fabs(w[0]) < 0.9) {
        u0 = 0.0;
        u1 = w[2];
        u2 = -w[1];
    }
    else {
        u0 = -w[2];
        u1 = 0.0;
        u2 = w[0];
    }
    double n = sqrt(u0 * u0 + u1 * u1 + u2 * u2);
    u0 = u0 / n;
    u1 = u1 / n;
    u2 = u2 / n;
    double r0 = rest[0][0] * u0 + rest[0][1] * u1 + rest[0][2] * u2;
    double r1 = rest[1][0] * u0 + rest[1][1] * u1 + rest[1][2] * u2;
    double r2 = rest[2][0] * u0 + rest[2][1] * u1 + rest[2][2] * u2;
    double cx0 = u1 * r2 - u2 * r1;
    double cx1 = u2 * r0 - u0 * r2;
    double cx2 = u0 * r1 - u1 * r0;
    return atan2(w[0] * cx0 + w[1] * cx1 + w[2] * cx2, u0 * r0 + u1 * r1 + u2 * r2);
}

#endif
