/* Every root of a real trigonometric polynomial of degree ≤ 8, by simultaneous iteration.
 *
 * f(θ) = a₀ + Σ_{k=1..d} (a_k cos kθ + b_k sin kθ) is, with z = e^{iθ},
 *
 *     f = Σ_{k=−d..d} c_k z^k,   c_k = (a_k − i b_k) / 2,  c_{−k} = conj(c_k)  (k > 0),
 *
 * so z^d f is a polynomial p(z) of degree 2d whose coefficients read the same backwards up to
 * conjugation (self-inversive): its roots are symmetric under z ↦ 1 / z̄, and the real roots θ
 * of f are exactly its roots on the unit circle. No point of the circle is special — θ = π is as
 * ordinary as θ = 0 (the half-angle tangent would send it to infinity) — and no spurious root
 * appears (the ±i of the (1 + x²) factors of the tangent form).
 *
 * All 2d roots are found at once by the Aberth–Ehrlich iteration (Aberth 1973; Bini 1996,
 * "Numerical computation of polynomial zeros by means of Aberth's method", Numer. Algorithms 13),
 * in the Gauss–Seidel form: each z_k moves by
 *
 *     z_k ← z_k − N_k / (1 − N_k Σ_{j≠k} 1 / (z_k − z_j)),   N_k = p(z_k) / p′(z_k),
 *
 * cubically convergent for simple roots. A root stops moving once |p(z_k)| is within the
 * rounding error bound of Horner's rule at z_k (Bini's stopping rule: the computed value is noise
 * there, a further step could not improve it), so a double root — two joint solutions sharing
 * θ, which the symmetric poses of real arms produce — is returned as a close pair (split by about
 * √ε) rather than iterated forever. No LAPACK, no eigenproblem.
 *
 * Complex numbers are a struct of two doubles with the arithmetic of CPython (and numba, whose
 * results these kernels reproduce): products (ac − bd, ad + bc), quotients by Smith's scaling
 * (_Py_c_quot), moduli by hypot.
 */
#ifndef SCREWIK_ROOTS_H
#define SCREWIK_ROOTS_H

#include <math.h>
#include <stdbool.h>

enum { MAX_DEGREE = 16 }; /* 2 × the trigonometric degree 8 of det M(θ) */
#define SK_PI 3.141592653589793 /* math.pi */

typedef struct {
    double re, im;
} cplx;

static inline cplx cx(double re, double im) { return (cplx){re, im}; }
static inline cplx cx_add(cplx a, cplx b) { return (cplx){a.re + b.re, a.im + b.im}; }
static inline cplx cx_sub(cplx a, cplx b) { return (cplx){a.re - b.re, a.im - b.im}; }
static inline cplx cx_mul(cplx a, cplx b)
{
    return (cplx){a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
/* a / b as CPython's _Py_c_quot (NaN for a zero divisor, where Python raises). */
static inline cplx cx_div(cplx a, cplx b)
{
    double abs_re = fabs(b.re), abs_im = fabs(b.im);
    if (abs_re >= abs_im) {
        if (abs_re == 0.0) {
            return (cplx){NAN, NAN};
        }
        double ratio = b.im / b.re;
        double denom = b.re + b.im * ratio;
        return (cplx){(a.re + a.im * ratio) / denom, (a.im - a.re * ratio) / denom};
    }
    if (abs_im >= abs_re) {
        double ratio = b.re / b.im;
        double denom = b.re * ratio + b.im;
        return (cplx){(a.re * ratio + a.im) / denom, (a.im * ratio - a.re) / denom};
    }
    return (cplx){NAN, NAN};
}
static inline double cx_abs(cplx a) { return hypot(a.re, a.im); }

/* A trigonometric coefficient pair below this × the largest is taken as zero when the degree is
 * read (a numerical guard against dividing by a leading coefficient that is pure round-off; a
 * small but real leading coefficient only sends a root pair towards 0 and ∞, far from the
 * circle, and is kept). */
#define ROOTS_DEGREE_GUARD 1e-15
#define ROOTS_EPS 2.220446049250313e-16
enum { ROOTS_MAX_ITER = 60 }; /* far above the ~8-15 sweeps degree 16 needs from the circle */

/* Coefficients c[0 .. 2d] of p(z) = z^d f(z) (c[j] multiplies z^j) from a[0 .. n_trig],
 * b[0 .. n_trig] (n_trig ≤ 8); returns 2d. */
static inline int trig_to_poly(const double *a, const double *b, int n_trig, cplx *c)
{
    double big = 0.0;
    for (int k = 0; k <= n_trig; k++) {
        big = fabs(a[k]) > big ? fabs(a[k]) : big;
        big = fabs(b[k]) > big ? fabs(b[k]) : big;
    }
    int d = n_trig;
    while (d > 0 && fabs(a[d]) + fabs(b[d]) <= ROOTS_DEGREE_GUARD * big) {
        d -= 1;
    }
    c[d] = cx(a[0], 0.0);
    for (int k = 1; k <= d; k++) {
        c[d + k] = cx(0.5 * a[k], -0.5 * b[k]);
        c[d - k] = cx(0.5 * a[k], 0.5 * b[k]);
    }
    return 2 * d;
}

/* All n roots of p(z) = Σ_{j≤n} c[j] z^j: real parts to zr, imaginary parts to zi (≥ n,).
 *
 * Started on the unit circle (where the roots of a self-inversive polynomial cluster), at
 * angles offset from any symmetry of the problem. A root stops moving when p(z_k) is rounding
 * noise (Bini's rule) or when its last correction was below step_tol × max(1, |z_k|): a simple
 * root is then exact (the convergence is cubic), a multiple one (linear convergence) within
 * about step_tol. Returns the number of sweeps. */
static inline int aberth(const cplx *c, int n, double *zr, double *zi, double step_tol)
{
    if (n == 0) {
        return 0;
    }
    double cr[MAX_DEGREE + 1], ci[MAX_DEGREE + 1], absc[MAX_DEGREE + 1];
    bool done[MAX_DEGREE];
    for (int j = 0; j <= n; j++) {
        cr[j] = c[j].re;
        ci[j] = c[j].im;
        absc[j] = cx_abs(c[j]);
    }
    for (int k = 0; k < n; k++) {
        done[k] = false;
        double angle = 2.0 * SK_PI * (k + 0.25) / n + 0.4;
        zr[k] = cos(angle);
        zi[k] = sin(angle);
    }
    int sweeps = 0;
    for (int it = 0; it < ROOTS_MAX_ITER; it++) {
        sweeps += 1;
        bool moving = false;
        for (int k = 0; k < n; k++) {
            if (done[k]) {
                continue;
            }
            double xr = zr[k], xi = zi[k];
            double r = sqrt(xr * xr + xi * xi);
            double pr = cr[n], pi = ci[n];
            double dr = 0.0, di = 0.0;
            double bound = absc[n];
            for (int j = n - 1; j >= 0; j--) {
                /* dp = dp z + p; p = p z + c_j */
                double ndr = dr * xr - di * xi + pr, ndi = dr * xi + di * xr + pi;
                dr = ndr;
                di = ndi;
                double npr = pr * xr - pi * xi + cr[j], npi = pr * xi + pi * xr + ci[j];
                pr = npr;
                pi = npi;
                bound = bound * r + absc[j];
            }
            double noise = 4.0 * n * ROOTS_EPS * bound;
            if (pr * pr + pi * pi <= noise * noise) { /* p(z_k) is rounding noise: a root */
                done[k] = true;
                continue;
            }
            moving = true;
            double sr = 0.0, si = 0.0;
            for (int j = 0; j < n; j++) {
                if (j != k) {
                    double ur = xr - zr[j], ui = xi - zi[j];
                    double m = 1.0 / (ur * ur + ui * ui);
                    sr += ur * m;
                    si -= ui * m;
                }
            }
            /* ratio = p / p′ */
            double m = (dr != 0.0 || di != 0.0) ? 1.0 / (dr * dr + di * di) : 0.0;
            if (m == 0.0) { /* p′ = 0 off a root: nudge the approximation */
                zr[k] = xr * (1.0 + 1e-7) + 1e-7;
                continue;
            }
            double nr = (pr * dr + pi * di) * m;
            double ni = (pi * dr - pr * di) * m;
            /* correction = ratio / (1 − ratio · s) */
            double er = 1.0 - (nr * sr - ni * si);
            double ei = -(nr * si + ni * sr);
            m = 1.0 / (er * er + ei * ei);
            double wr = (nr * er + ni * ei) * m;
            double wi = (ni * er - nr * ei) * m;
            zr[k] = xr - wr;
            zi[k] = xi - wi;
            double tol = step_tol * (r > 1.0 ? r : 1.0);
            if (wr * wr + wi * wi <= tol * tol) {
                done[k] = true;
            }
        }
        if (!moving) {
            break;
        }
    }
    return sweeps;
}

/* The m roots of the degree-m polynomial through (z_k, values[k]), z_k = e^{i(θc + w x_k)}.
 *
 * A cluster of roots of p that the global coefficients resolve badly is refitted from exact
 * values of p near it, with the other roots divided out (the caller's values): the quotient is
 * exactly a polynomial of degree m in z. It is interpolated in the local variable
 * s = (z − z_c) / (i w z_c) (Newton's divided differences at the m + 1 nodes, then the monomial
 * form), whose nodes lie near x in [−1, 1], and its roots are found by aberth. Writes the roots
 * z to zr, zi (≥ m,); returns false if the fit degenerated. m ≤ MAX_DEGREE. */
static inline bool local_roots(double theta_c, double w, const double *x, const cplx *values,
                               int m, double *zr, double *zi)
{
    cplx zc = cx(cos(theta_c), sin(theta_c));
    cplx s[MAX_DEGREE + 1], dd[MAX_DEGREE + 1], c[MAX_DEGREE + 1];
    cplx iwzc = cx_mul(cx_mul(cx(0.0, 1.0), cx(w, 0.0)), zc);
    for (int k = 0; k <= m; k++) {
        cplx zk = cx(cos(theta_c + w * x[k]), sin(theta_c + w * x[k]));
        s[k] = cx_div(cx_sub(zk, zc), iwzc);
        dd[k] = values[k];
    }
    for (int level = 1; level <= m; level++) { /* divided differences, in place */
        for (int k = m; k >= level; k--) {
            cplx den = cx_sub(s[k], s[k - level]);
            if (den.re == 0.0 && den.im == 0.0) {
                return false;
            }
            dd[k] = cx_div(cx_sub(dd[k], dd[k - 1]), den);
        }
    }
    /* Newton form Σ dd[k] Π_{j<k} (s − s_j) → monomial coefficients c[j] of s^j (Horner) */
    for (int j = 0; j <= m; j++) {
        c[j] = cx(0.0, 0.0);
    }
    c[0] = dd[m];
    for (int k = m - 1; k >= 0; k--) {
        /* c ← c · (s − s_k) + dd[k] */
        for (int j = m - k; j > 0; j--) {
            c[j] = cx_sub(c[j - 1], cx_mul(s[k], c[j]));
        }
        c[0] = cx_sub(dd[k], cx_mul(s[k], c[0]));
    }
    if (c[m].re == 0.0 && c[m].im == 0.0) {
        return false;
    }
    double sr[MAX_DEGREE], si[MAX_DEGREE];
    aberth(c, m, sr, si, 0.0);
    cplx iw = cx_mul(cx(0.0, 1.0), cx(w, 0.0));
    for (int k = 0; k < m; k++) {
        cplx root = cx_mul(zc, cx_add(cx(1.0, 0.0), cx_mul(iw, cx(sr[k], si[k]))));
        zr[k] = root.re;
        zi[k] = root.im;
    }
    return true;
}

#endif
