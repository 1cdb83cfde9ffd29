/* Every real root of a polynomial of degree ≤ 4 (the quartics of SP5, SP6).
 *
 * The method is isolation by the derivative, which finds *every* real root and stays accurate
 * near double roots, where closed forms (Ferrari) and companion-matrix eigenvalues lose them:
 *
 * 1. The real critical points of p — the simple real roots of p′, found by the same method one
 *    degree lower, down to the closed-form quadratic — cut the real line into intervals on which
 *    p is monotone. An interval whose ends have strictly opposite signs holds exactly one root.
 * 2. That root is found by safeguarded Newton iteration: Newton steps kept inside the shrinking
 *    bracket, bisection when a step leaves it or fails to halve it (the "rtsafe" rule of Press
 *    et al., Numerical Recipes, §9.4), to the last bit. Bisection is geometric when the bracket
 *    spans orders of magnitude (and splits at 0 first), so a root of 1e-80 costs a few steps;
 *    next to an extremum x the search starts at x ± √(2|p(x)/p″(x)|), the root of the quadratic
 *    model, exact to second order for the near-double roots a tangency makes.
 * 3. A local extremum x where p comes within `touch` × its evaluation scale Σ|a_i||x|^i of zero
 *    *without crossing it* (a minimum above zero, a maximum below) is a double root moved off
 *    the axis by round-off: it is reported twice. An extremum exactly at zero is a double root
 *    too. Two real roots that are distinct in float64 are always found separately.
 *
 * Large roots need no bound: for |x| > 1 the polynomial is evaluated through its reversal
 * y^n p(1/y) at y = 1/x, so no power of a large x is ever formed. A zero leading coefficient
 * lowers the degree; a tiny one gives a large root, found to full relative precision. The
 * coefficients are scaled by the power of two nearest their largest magnitude first (exactly).
 * A triple root is reported once; the zero polynomial gives no root.
 *
 * A quartic is first tried by a fast path: Ferrari's factorisation into two quadratics (through
 * the resolvent cubic's largest root), each real root polished by Newton on p, its answer kept
 * only under a certificate (quartic_fast): four roots when p changes sign at the midpoints
 * between them; two when p changes sign between them and the cofactor of their quadratic is
 * positive definite beyond its error bound. Anything else is left to the isolation, which
 * decides: the fast path never changes how many roots are found, only the last bits of a root.
 *
 * A polynomial is c[5], lowest degree first (c[i] multiplies x^i), with its degree n (c[n] != 0,
 * c[i] = 0 above n). real_roots_kernel is the entry the subproblems call; the batched Python face
 * is screwik._poly.real_roots (through bind_sp56.c: real_roots).
 */
#ifndef SCREWIK_POLY_H
#define SCREWIK_POLY_H

#include <float.h>
#include <math.h>
#include <stdbool.h>

#include "multiversion.h"
#include "vec3.h"

#define POLY_EPS DBL_EPSILON
/* Safeguarded Newton halves the bracket at least every other step: 2 × 64 bisections of a
 * bracket within [-1, 1] reach the spacing of float64 anywhere in it. */
enum { POLY_MAX_STEPS = 128, POLY_POLISH_STEPS = 6 };
/* The fast path: how far (× the touch tolerance) p must stay from zero where its certificate
 * evaluates it; Horner's rule evaluates a quartic to within 8 ε of its scale, so a sign beyond
 * 32 ε is certain. */
#define POLY_FAST_MARGIN 1e3
#define POLY_SIGN_MARGIN (32.0 * DBL_EPSILON)

/* count real roots in increasing order (NaN-padded); simple: the sign-change roots only, what
 * the next degree up takes as its extrema. */
typedef struct {
    int count;
    double roots[4];
    int n_simple;
    double simple[4];
} poly_roots;

/* a^b for an integer b by binary powers (numba's float ** int, which the numba original used). */
static inline double poly_int_power(double a, int b)
{
    double r = 1.0;
    bool invert = b < 0;
    int e = invert ? -b : b;
    while (e != 0) {
        if (e & 1) {
            r *= a;
        }
        e >>= 1;
        a *= a;
    }
    return invert ? 1.0 / r : r;
}

/* ---------------------------------------------------------------------------------------------
 * Evaluation
 * ------------------------------------------------------------------------------------------- */

static inline int poly_degree(const double c[5])
{
    int n = 4;
    while (n > 0 && c[n] == 0.0) {
        n--;
    }
    return n;
}

/* p(x) (returned) and p′(x) (*slope) by Horner's rule (for |x| ≤ 1). */
static inline double poly_value_and_slope(const double c[5], int n, double x, double *slope)
{
    double v = c[n], d = 0.0;
    for (int i = n - 1; i >= 0; i--) {
        d = d * x + v;
        v = v * x + c[i];
    }
    *slope = d;
    return v;
}

static inline double poly_value(const double c[5], int n, double x)
{
    double d;
    return poly_value_and_slope(c, n, x, &d);
}

/* The coefficients (lowest first) of y^n p(1/y): c[n], c[n − 1], ..., c[0], then zeros. */
static inline void poly_reversal(const double c[5], int n, double r[5])
{
    r[0] = c[n];
    r[1] = n >= 1 ? c[n - 1] : 0.0;
    r[2] = n >= 2 ? c[n - 2] : 0.0;
    r[3] = n >= 3 ? c[n - 3] : 0.0;
    r[4] = n >= 4 ? c[n - 4] : 0.0;
}

/* p(x) (returned) and Σ|c_i||x|^i (*scale), both divided by max(1, |x|)^n: no overflow. */
static inline double poly_scaled_value(const double c[5], int n, double x, double *scale)
{
    if (fabs(x) <= 1.0) {
        double ax = fabs(x), v = c[n], s = fabs(c[n]);
        for (int i = n - 1; i >= 0; i--) {
            v = v * x + c[i];
            s = s * ax + fabs(c[i]);
        }
        *scale = s;
        return v;
    }
    double y = 1.0 / x, ay = fabs(y), v = c[0], s = fabs(c[0]);
    for (int i = 1; i <= n; i++) { /* y^n p(1/y) = c0 y^n + c1 y^(n-1) + ... + cn */
        v = v * y + c[i];
        s = s * ay + fabs(c[i]);
    }
    if (x < 0.0 && n % 2 == 1) { /* p(x) / |x|^n = sign(x)^n · y^n p(1/y) */
        v = -v;
    }
    *scale = s;
    return v;
}

static inline double poly_sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }

/* ---------------------------------------------------------------------------------------------
 * One root in a bracket
 * ------------------------------------------------------------------------------------------- */

/* Where to bisect [lo, hi]: at 0 if it is inside, geometrically if the ends differ by more than a
 * factor 4 (a root of 1e-80 is then found in a few steps, not hundreds), else at the midpoint. */
static inline double poly_split(double lo, double hi)
{
    if (lo < 0.0 && 0.0 < hi) {
        return 0.0;
    }
    if (lo > 0.0 && hi > 4.0 * lo) {
        return sqrt(lo) * sqrt(hi);
    }
    if (hi < 0.0 && lo < 4.0 * hi) {
        return -(sqrt(-lo) * sqrt(-hi));
    }
    return 0.5 * (lo + hi);
}

/* The root in [a, b] ⊂ [−1, 1] of p, whose values at a and b have strictly opposite signs (and
 * which has one root there): safeguarded Newton to full precision, from start when it lies in the
 * bracket (else from the regula falsi point). */
static inline double poly_rtsafe(const double c[5], int n, double a, double b, double start)
{
    double fa = poly_value(c, n, a), fb = poly_value(c, n, b);
    if (fa == 0.0) {
        return a;
    }
    if (fb == 0.0) {
        return b;
    }
    if ((fa < 0.0) == (fb < 0.0)) {
        /* No sign change after all: the root is at an end, where the caller's evaluation (on p,
         * or on its reversal across the cut at ±1) rounded the other way. */
        return fabs(fa) <= fabs(fb) ? a : b;
    }
    double neg = fa < 0.0 ? a : b, pos = fa < 0.0 ? b : a;
    double lo_b = py_min(a, b), hi_b = py_max(a, b);
    double falsi = py_min(py_max(a - fa * (b - a) / (fb - fa), lo_b), hi_b);
    double x = (lo_b < start && start < hi_b) ? start : falsi;
    double step_old = hi_b - lo_b, step = step_old;
    for (int it = 0; it < POLY_MAX_STEPS; it++) {
        double df, f = poly_value_and_slope(c, n, x, &df);
        if (f == 0.0) {
            return x;
        }
        if (f < 0.0) {
            neg = x;
        }
        else {
            pos = x;
        }
        double lo = py_min(neg, pos), hi = py_max(neg, pos);
        if (hi - lo <= 2.0 * POLY_EPS * py_max(fabs(lo), fabs(hi))) {
            return x;
        }
        double x_new = poly_split(lo, hi);
        if (df != 0.0 && fabs(2.0 * f) <= fabs(step_old * df)) {
            double newton = f / df;
            if (fabs(newton) <= 2.0 * POLY_EPS * fabs(x)) { /* converged (from one side) */
                return x - newton;
            }
            double candidate = x - newton;
            if (lo < candidate && candidate < hi) {
                x_new = candidate;
            }
        }
        step_old = step;
        step = fabs(x_new - x);
        if (step <= 2.0 * POLY_EPS * fabs(x_new)) {
            return x_new;
        }
        x = x_new;
    }
    return x;
}

/* The root of p in (lo, hi), lo < hi (±inf allowed), p monotone there, with the sign sign_lo at
 * lo (as a limit at −inf) and the opposite sign at hi; start a first guess (NaN for none). The
 * bracket is first cut at ±1, so that the root is found on p in [−1, 1] or on the reversal
 * y^n p(1/y) in y = 1/x ∈ [−1, 1]. */
static inline double poly_bracket_root(const double c[5], int n, double lo, double hi,
                                       double sign_lo, double start)
{
    static const double cuts[2] = {-1.0, 1.0};
    for (int i = 0; i < 2; i++) {
        double cut = cuts[i];
        if (lo < cut && cut < hi) {
            double scale, v = poly_scaled_value(c, n, cut, &scale);
            if (v == 0.0) {
                return cut;
            }
            if (poly_sign(v) == sign_lo) {
                lo = cut;
            }
            else {
                hi = cut;
            }
        }
    }
    if (lo >= -1.0 && hi <= 1.0) {
        return poly_rtsafe(c, n, lo, hi, start);
    }
    double r[5];
    poly_reversal(c, n, r);
    double y_a = isinf(hi) ? 0.0 : 1.0 / hi; /* x in [1, inf] or [-inf, -1] -> y in [-1, 1] */
    double y_b = isinf(lo) ? 0.0 : 1.0 / lo;
    double y = poly_rtsafe(r, n, py_min(y_a, y_b), py_max(y_a, y_b), 1.0 / start);
    return 1.0 / y;
}

/* A first guess for a root next to the extremum x (p(x) = v), on the side of toward:
 * x ± √(2|v / p″(x)|), the root of the quadratic model. NaN when |x| is too large to expand
 * about. */
static inline double poly_beside(const double c[5], int n, double x, double v, double toward)
{
    if (fabs(x) > 1e60) {
        return NAN;
    }
    /* p″(x) by Horner, as p(x) v was: both unscaled when |x| <= 1, else both / |x|^n. */
    double d2 = 0.0;
    for (int i = n; i > 1; i--) {
        d2 = d2 * x + (double)(i * (i - 1)) * c[i];
    }
    if (fabs(x) > 1.0) {
        d2 /= poly_int_power(fabs(x), n);
    }
    if (d2 == 0.0) {
        return NAN;
    }
    double delta = sqrt(2.0 * fabs(v / d2));
    return toward > x ? x + delta : x - delta;
}

/* ---------------------------------------------------------------------------------------------
 * All roots, by degree
 * ------------------------------------------------------------------------------------------- */

static inline poly_roots poly_no_roots(void)
{
    poly_roots out = {0, {NAN, NAN, NAN, NAN}, 0, {NAN, NAN, NAN, NAN}};
    return out;
}

/* Every real root of p (degree n ≥ 2, c[n] != 0) given its m local extrema in increasing order
 * (the simple real roots of p′): roots sorted, with touching double roots twice. */
static inline poly_roots poly_isolate(const double c[5], int n, const double extrema[4], int m,
                                      double touch)
{
    poly_roots out = poly_no_roots();
    double lead = c[n] > 0.0 ? 1.0 : -1.0;
    double prev_x = -INFINITY, prev_v = lead;
    double prev_s = n % 2 == 0 ? lead : -lead; /* the sign of p at −inf */
    for (int j = 0; j <= m; j++) {
        double x, v, scale, s;
        if (j < m) {
            x = extrema[j];
            v = poly_scaled_value(c, n, x, &scale);
            s = poly_sign(v);
        }
        else {
            x = INFINITY;
            v = lead;
            scale = 1.0;
            s = lead;
        }
        if (prev_s * s < 0.0 && out.count < 4) {
            /* Start beside the extremum nearer to zero: near-double roots hug it. */
            double start;
            if (j < m && (j == 0 || fabs(v) < fabs(prev_v))) {
                start = poly_beside(c, n, x, v, prev_x);
            }
            else if (j > 0) {
                start = poly_beside(c, n, prev_x, prev_v, x);
            }
            else {
                start = NAN;
            }
            double root = poly_bracket_root(c, n, prev_x, x, prev_s, start);
            out.roots[out.count++] = root;
            out.simple[out.n_simple++] = root;
        }
        if (j < m) {
            /* p′ has the sign of c[n] beyond the last extremum, so that one is a minimum when
             * c[n] > 0; minima and maxima alternate. */
            bool is_min = ((m - 1 - j) % 2 == 0) == (lead > 0.0);
            bool crossing = is_min ? v < 0.0 : v > 0.0;
            if ((v == 0.0 || (!crossing && fabs(v) <= touch * scale)) && out.count <= 2) {
                out.roots[out.count] = x;
                out.roots[out.count + 1] = x;
                out.count += 2;
            }
        }
        prev_x = x;
        prev_v = v;
        prev_s = s;
    }
    return out;
}

/* One Newton step on the quadratic c from x (the closed form's discriminant rounds); on the
 * reversal c0 y² + c1 y + c2 in y = 1/x when |x| > 1. */
static inline double poly_newton_step(const double c[5], double x)
{
    if (fabs(x) <= 1.0) {
        double v = (c[2] * x + c[1]) * x + c[0];
        double d = 2.0 * c[2] * x + c[1];
        return d != 0.0 ? x - v / d : x;
    }
    double y = 1.0 / x;
    double v = (c[0] * y + c[1]) * y + c[2];
    double d = 2.0 * c[0] * y + c[1];
    double y_new = d != 0.0 ? y - v / d : y;
    return y_new != 0.0 ? 1.0 / y_new : x;
}

/* The roots of c[2] x² + c[1] x + c[0] (c[2] != 0). */
static inline poly_roots poly_quadratic(const double c[5], double touch)
{
    poly_roots out = poly_no_roots();
    double c0 = c[0], c1 = c[1], c2 = c[2];
    double disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc > 0.0) {
        double q = -0.5 * (c1 + copysign(sqrt(disc), c1));
        double r1 = poly_newton_step(c, q / c2), r2 = poly_newton_step(c, c0 / q);
        out.count = out.n_simple = 2;
        out.roots[0] = out.simple[0] = py_min(r1, r2);
        out.roots[1] = out.simple[1] = py_max(r1, r2);
        return out;
    }
    double x = -c1 / (2.0 * c2);
    double scale, v = poly_scaled_value(c, 2, x, &scale);
    if (disc == 0.0 || fabs(v) <= touch * scale) {
        out.count = 2;
        out.roots[0] = out.roots[1] = x;
    }
    return out;
}

/* The roots of the polynomial c of degree n (c[n] != 0). */
SK_COLD static poly_roots poly_all_roots(const double c[5], int n, double touch)
{
    if (n == 0) {
        return poly_no_roots();
    }
    if (n == 1) {
        poly_roots out = poly_no_roots();
        out.count = out.n_simple = 1;
        out.roots[0] = out.simple[0] = -c[0] / c[1];
        return out;
    }
    if (n == 2) {
        return poly_quadratic(c, touch);
    }
    if (n == 3) {
        const double slope3[5] = {c[1], 2.0 * c[2], 3.0 * c[3], 0.0, 0.0};
        poly_roots e = poly_quadratic(slope3, 0.0);
        return poly_isolate(c, 3, e.simple, e.n_simple, touch);
    }
    const double slope4[5] = {c[1], 2.0 * c[2], 3.0 * c[3], 4.0 * c[4], 0.0};
    const double curvature[5] = {slope4[1], 2.0 * slope4[2], 3.0 * slope4[3], 0.0, 0.0};
    poly_roots e2 = poly_quadratic(curvature, 0.0);
    poly_roots e = poly_isolate(slope4, 3, e2.simple, e2.n_simple, 0.0);
    return poly_isolate(c, 4, e.simple, e.n_simple, touch);
}

/* ---------------------------------------------------------------------------------------------
 * The quartic's fast path: Ferrari's factorisation, Newton polishing, a certificate
 * ------------------------------------------------------------------------------------------- */

/* The largest real root of m³ + A m² + B m + C (Cardano or Viète), polished by Newton. */
static inline double poly_resolvent_root(double A, double B, double C)
{
    double shift = A / 3.0;
    double P = B - A * shift;
    double Q = (2.0 * shift * shift - B) * shift + C;
    double disc = 0.25 * Q * Q + P * P * P / 27.0;
    double w;
    if (disc > 0.0) { /* one real root: u³ = −Q/2 ∓ √disc, the sign that avoids cancellation */
        double u = cbrt(-0.5 * Q - copysign(sqrt(disc), Q));
        w = u != 0.0 ? u - P / (3.0 * u) : 0.0;
    }
    else if (P < 0.0) { /* three real roots: the largest of Viète's */
        double r = sqrt(-P / 3.0);
        w = 2.0 * r * cos(acos(py_min(py_max(-0.5 * Q / (r * r * r), -1.0), 1.0)) / 3.0);
    }
    else {
        w = 0.0;
    }
    double m = w - shift;
    for (int i = 0; i < 2; i++) {
        double f = ((m + A) * m + B) * m + C;
        double d = (3.0 * m + 2.0 * A) * m + B;
        if (d == 0.0) {
            break;
        }
        m -= f / d;
    }
    return m;
}

/* Newton's method on the quartic c from x (on its reversal in y = 1/x when |x| > 1), to the last
 * bit. Returns the root; *bound: |root − the nearest root of c| ≤ bound to first order,
 * (|p| + 16 ε Σ|c_i||x|^i) / |p′| at the root; infinite when Newton did not settle. */
static inline double poly_polish(const double c[5], double x, double *bound)
{
    bool reverse = fabs(x) > 1.0;
    double poly[5];
    if (reverse) {
        poly_reversal(c, 4, poly);
    }
    else {
        for (int i = 0; i < 5; i++) {
            poly[i] = c[i];
        }
    }
    double z = reverse ? 1.0 / x : x;
    for (int it = 0; it < POLY_POLISH_STEPS; it++) {
        double d, f = poly_value_and_slope(poly, 4, z, &d);
        if (d == 0.0) {
            *bound = INFINITY;
            return x;
        }
        double step = f / d;
        z -= step;
        if (fabs(step) <= 4.0 * POLY_EPS * fabs(z)) {
            double scale, v = poly_scaled_value(poly, 4, z, &scale);
            double b = (fabs(v) + 16.0 * POLY_EPS * scale) / fabs(d);
            if (!reverse) {
                *bound = b;
                return z;
            }
            if (z == 0.0 || b >= 0.5 * fabs(z)) {
                *bound = INFINITY;
                return x;
            }
            *bound = b / (z * z - b * fabs(z));
            return 1.0 / z;
        }
    }
    *bound = INFINITY;
    return x;
}

/* Whether p(x) has the sign want by more than margin × its evaluation scale. */
static inline bool poly_clear_sign(const double c[5], double x, double want, double margin)
{
    double scale, v = poly_scaled_value(c, 4, x, &scale);
    return v * want > margin * scale;
}

/* Whether x⁴ + a x³ + b x² + ... = (x − r1*)(x − r2*) q(x), with r_i* the roots within e_i of
 * r_i, has a cofactor q that is positive definite beyond its error bound: then r1*, r2* are all
 * the real roots. q = x² + u x + v, u = a + s, v = b + s u − t (s, t the sum and product of the
 * roots); its minimum v − u²/4 must exceed 16 times its error bound, from the roots' bounds and
 * the rounding of each operation. *centre: −u/2, q's centre. */
static inline bool poly_pair_is_complex(double a, double b, double r1, double e1, double r2,
                                        double e2, double *centre)
{
    double s = r1 + r2, t = r1 * r2;
    double ds = e1 + e2 + POLY_EPS * fabs(s);
    double dt = fabs(r2) * e1 + fabs(r1) * e2 + e1 * e2 + POLY_EPS * fabs(t);
    double u = a + s;
    double du = ds + 2.0 * POLY_EPS * (fabs(a) + fabs(s));
    double su = s * u;
    double v = b + su - t;
    double dv = fabs(s) * du + fabs(u) * ds + dt + 3.0 * POLY_EPS * (fabs(b) + fabs(su) + fabs(t));
    double low = v - 0.25 * u * u;
    double d_low = dv + 0.5 * fabs(u) * du + 2.0 * POLY_EPS * (fabs(v) + 0.25 * u * u);
    *centre = -0.5 * u;
    return low > 16.0 * d_low;
}

/* A 4-array in increasing order (a five-comparison sorting network). */
static inline void poly_sorted4(double x[4])
{
    double a = x[0], b = x[1], cc = x[2], d = x[3], t;
    if (b < a) { t = a; a = b; b = t; }
    if (d < cc) { t = cc; cc = d; d = t; }
    if (cc < a) { t = a; a = cc; cc = t; }
    if (d < b) { t = b; b = d; d = t; }
    if (cc < b) { t = b; b = cc; cc = t; }
    x[0] = a;
    x[1] = b;
    x[2] = cc;
    x[3] = d;
}

/* The real roots of the quartic c (c[4] != 0) by Ferrari's factorisation into two quadratics,
 * each real root polished by Newton on c, when a certificate holds: returns whether it does
 * (then out holds count and roots). Certificates, with signs checked by more than 32 ε of the
 * evaluation scale (beyond Horner's rounding):
 *  - four roots: p changes sign at the three midpoints between the sorted roots;
 *  - two roots: p changes sign between them, the cofactor of their quadratic is positive
 *    definite beyond its error bound (poly_pair_is_complex), and p at the cofactor's centre is
 *    farther than POLY_FAST_MARGIN × touch of its scale from zero, where the isolation would
 *    report a touching double root.
 * No root, a near-double root, a failed polish or a biquadratic's degenerate resolvent is not
 * certified and left to the isolation. */
static inline bool poly_quartic_fast(const double c[5], double touch, poly_roots *out)
{
    *out = poly_no_roots();
    double lead = c[4];
    double a = c[3] / lead, b = c[2] / lead, cc = c[1] / lead, d = c[0] / lead;
    /* Depressed: x = y − a/4, y⁴ + p y² + q y + r. */
    double s = 0.25 * a;
    double p = b - 6.0 * s * s;
    double q = cc - 2.0 * b * s + 8.0 * s * s * s;
    double r = d - cc * s + b * s * s - 3.0 * s * s * s * s;
    /* (y² + p/2 + m)² − 2m (y − q/(4m))² for the resolvent's largest root m > 0. */
    double m = poly_resolvent_root(p, 0.25 * p * p - r, -0.125 * q * q);
    if (!(m > 0.0)) {
        return false;
    }
    double root2m = sqrt(2.0 * m), half = 0.5 * p + m, offset = q / (2.0 * root2m);
    int count = 0;
    double roots[4] = {NAN, NAN, NAN, NAN}, bounds[4] = {NAN, NAN, NAN, NAN};
    for (int i = 0; i < 2; i++) { /* y² + σ√(2m) y + p/2 + m − σ q/(2√(2m)) */
        double sigma = i == 0 ? 1.0 : -1.0;
        double bq = sigma * root2m, cq = half - sigma * offset;
        double disc = bq * bq - 4.0 * cq;
        if (disc >= 0.0) {
            double big = -0.5 * (bq + copysign(sqrt(disc), bq));
            double ys[2] = {big, big != 0.0 ? cq / big : 0.0};
            for (int k = 0; k < 2; k++) {
                double bound, x = poly_polish(c, ys[k] - s, &bound);
                if (!(bound < INFINITY)) {
                    return false;
                }
                roots[count] = x;
                bounds[count] = bound;
                count++;
            }
        }
    }
    if (count == 0) {
        return false;
    }
    double sign = lead > 0.0 ? 1.0 : -1.0;
    if (count == 2) {
        if (roots[1] < roots[0]) {
            double t = roots[0];
            roots[0] = roots[1];
            roots[1] = t;
            t = bounds[0];
            bounds[0] = bounds[1];
            bounds[1] = t;
        }
        if (!poly_clear_sign(c, 0.5 * (roots[0] + roots[1]), -sign, POLY_SIGN_MARGIN)) {
            return false;
        }
        double centre;
        if (!poly_pair_is_complex(a, b, roots[0], bounds[0], roots[1], bounds[1], &centre)) {
            return false;
        }
        double want = ((centre < roots[0]) == (centre < roots[1])) ? sign : -sign;
        if (!poly_clear_sign(c, centre, want, POLY_FAST_MARGIN * py_max(touch, POLY_EPS))) {
            return false;
        }
        out->count = 2;
        out->roots[0] = roots[0];
        out->roots[1] = roots[1];
        return true;
    }
    poly_sorted4(roots);
    for (int i = 0; i < 3; i++) { /* beyond the largest root p has the sign of c4; it alternates */
        double want = i % 2 == 1 ? sign : -sign;
        if (!poly_clear_sign(c, 0.5 * (roots[i] + roots[i + 1]), want, POLY_SIGN_MARGIN)) {
            return false;
        }
    }
    out->count = 4;
    for (int i = 0; i < 4; i++) {
        out->roots[i] = roots[i];
    }
    return true;
}

/* Which path real_roots_path takes: both (the kernel), the fast path alone (count −1 when it
 * does not certify its answer), the isolation alone. The last two exist for the tests, which
 * compare the two algorithms. */
enum { POLY_PATH_KERNEL = 0, POLY_PATH_FAST = 1, POLY_PATH_ISOLATION = 2 };

/* Every real root of c[4] x⁴ + ... + c[0] (lowest first, any leading zeros), by path. */
static inline poly_roots real_roots_path(const double coefficients[5], double touch, int path)
{
    double big = fabs(coefficients[0]);
    for (int i = 1; i < 5; i++) {
        big = py_max(big, fabs(coefficients[i]));
    }
    if (big == 0.0) {
        poly_roots out = poly_no_roots();
        out.count = path == POLY_PATH_FAST ? -1 : 0;
        return out;
    }
    int e;
    frexp(big, &e);
    big = poly_int_power(2.0, e); /* a power of two: the scaling is exact */
    double c[5];
    for (int i = 0; i < 5; i++) {
        c[i] = coefficients[i] / big;
    }
    int n = poly_degree(c);
    if (path != POLY_PATH_ISOLATION && n == 4) {
        poly_roots out;
        if (poly_quartic_fast(c, touch, &out)) {
            return out;
        }
    }
    if (path == POLY_PATH_FAST) {
        poly_roots out = poly_no_roots();
        out.count = -1;
        return out;
    }
    return poly_all_roots(c, n, touch);
}

/* Every real root of c4 x⁴ + c3 x³ + c2 x² + c1 x + c0 (any leading zeros), in increasing order,
 * NaN-padded, a touching double root (with touch the relative tolerance) twice. */
static inline poly_roots real_roots_kernel(double c0, double c1, double c2, double c3, double c4,
                                           double touch)
{
    const double c[5] = {c0, c1, c2, c3, c4};
    return real_roots_path(c, touch, POLY_PATH_KERNEL);
}

#endif
