/* Choosing one solution among the branches: eq. (27) of the paper, 2π representatives, limits.
 *
 * best_candidate does the mathematics for one pose; the batched IKSolutions.nearest and the
 * sequential path follower of screwik.trajectory both run it (through screwik._onepose), so there
 * is one copy of it.
 *
 * The cost of eq. (27), E = Σ_j w_j (θ′_j − θ_j)², is a sum of one term per joint, and every joint
 * angle θ stands for all its representatives θ + 2πn. So for each branch the best representative
 * of each joint is found on its own: the n nearest to the reference, round((θ_ref − θ) / 2π),
 * clamped into the integers whose θ + 2πn lie inside the joint's limits (the term is convex in n,
 * so the clamp of the unconstrained optimum is the constrained one). No combination of
 * representatives is enumerated. A joint with infinite limits on both sides is unlimited: its
 * representative is the one within π of the reference; one bounded on one side takes the nearest
 * on the allowed side. Written for any number of joints (6, or 7 for a redundant arm).
 */
#ifndef SCREWIK_SELECTION_H
#define SCREWIK_SELECTION_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#define SELECTION_TWO_PI (2.0 * 3.141592653589793)

/* The integers n with lower ≤ θ + 2πn ≤ upper, as [n_lo, n_hi] (n_lo > n_hi when none). An
 * infinite limit gives an infinite end. Rounding is corrected so that the representatives lie
 * inside the limits exactly, not only to round-off. */
static inline void representative_range(double theta, double lower, double upper, double *n_lo,
                                        double *n_hi)
{
    if (isinf(lower)) {
        *n_lo = -INFINITY;
    }
    else {
        *n_lo = ceil((lower - theta) / SELECTION_TWO_PI);
        if (theta + SELECTION_TWO_PI * *n_lo < lower) {
            *n_lo += 1.0;
        }
    }
    if (isinf(upper)) {
        *n_hi = INFINITY;
    }
    else {
        *n_hi = floor((upper - theta) / SELECTION_TWO_PI);
        if (theta + SELECTION_TWO_PI * *n_hi > upper) {
            *n_hi -= 1.0;
        }
    }
}

static inline double nearest_representative(double theta, double ref, double n_lo, double n_hi)
{
    double n = floor((ref - theta) / SELECTION_TWO_PI + 0.5);
    return fmin(fmax(n, n_lo), n_hi);
}

/* The branch of q (K, nj) with the least eq. (27) cost from ref (nj,) inside the limits. Exact
 * branches are preferred; a valid branch that is not exact is chosen only when no exact one fits
 * the limits. Fills out_q (nj,) with the chosen representatives and out_rep (nj,) with each
 * joint's representative index n − n_lo (0 for a joint unbounded on a side); returns the slot, or
 * −1 (out_q NaN, out_rep −1) when no valid branch has a representative inside the limits. */
static inline int64_t best_candidate(const double *q, const bool *valid, const bool *exact,
                                     int64_t K, int64_t nj, const double *ref,
                                     const double *lower, const double *upper,
                                     const double *weights, double *out_q, int64_t *out_rep)
{
    int64_t best_slot = -1;
    int best_tier = 2;
    double best_cost = INFINITY;
    for (int64_t k = 0; k < K; k++) {
        if (!valid[k]) {
            continue;
        }
        int tier = exact[k] ? 0 : 1;
        if (tier > best_tier) {
            continue;
        }
        double cost = 0.0;
        bool feasible = true;
        for (int64_t j = 0; j < nj; j++) {
            double theta = q[k * nj + j], n_lo, n_hi;
            representative_range(theta, lower[j], upper[j], &n_lo, &n_hi);
            if (n_lo > n_hi) {
                feasible = false;
                break;
            }
            double d = theta + SELECTION_TWO_PI * nearest_representative(theta, ref[j], n_lo, n_hi)
                       - ref[j];
            cost += weights[j] * d * d;
        }
        if (!feasible) {
            continue;
        }
        if (tier < best_tier || cost < best_cost) {
            best_tier = tier;
            best_cost = cost;
            best_slot = k;
        }
    }
    if (best_slot < 0) {
        for (int64_t j = 0; j < nj; j++) {
            out_q[j] = NAN;
            out_rep[j] = -1;
        }
        return -1;
    }
    for (int64_t j = 0; j < nj; j++) {
        double theta = q[best_slot * nj + j], n_lo, n_hi;
        representative_range(theta, lower[j], upper[j], &n_lo, &n_hi);
        double n = nearest_representative(theta, ref[j], n_lo, n_hi);
        out_q[j] = theta + SELECTION_TWO_PI * n;
        out_rep[j] = (isinf(n_lo) || isinf(n_hi)) ? 0 : (int64_t)(n - n_lo);
    }
    return best_slot;
}

/* Follow a path from point first: each point takes the best candidate from the last.
 *
 * q (n, K, nj), valid / exact / singular (n, K); reference (nj,) is the configuration before point
 * first (updated in place to the last choice); reseeded (n,) marks the points already solved again
 * with the previous configuration as seed. Outputs: chosen q (n, nj), slot (n,), the unconstrained
 * choice's slot (n,) and whether it leaves the limits (n,). Stops at the first point whose chosen
 * branch is singular and not yet reseeded (returns its index, reference left at the configuration
 * before it), else returns n. */
static inline int64_t follow_path(const double *q, const bool *valid, const bool *exact,
                                  const bool *singular, int64_t n, int64_t K, int64_t nj,
                                  const double *lower, const double *upper, const double *weights,
                                  double *reference, int64_t first, const bool *reseeded,
                                  double *out_q, int64_t *out_slot, int64_t *free_slot,
                                  bool *out_limit)
{
    double no_lower[16], no_upper[16], free_q[16];
    int64_t rep[16];
    for (int64_t j = 0; j < nj; j++) {
        no_lower[j] = -INFINITY;
        no_upper[j] = INFINITY;
    }
    for (int64_t i = first; i < n; i++) {
        const double *qi = q + i * K * nj;
        int64_t slot = best_candidate(qi, valid + i * K, exact + i * K, K, nj, reference, lower,
                                      upper, weights, out_q + i * nj, rep);
        int64_t free = best_candidate(qi, valid + i * K, exact + i * K, K, nj, reference,
                                      no_lower, no_upper, weights, free_q, rep);
        free_slot[i] = free;
        bool outside = false;
        if (free >= 0) {
            for (int64_t j = 0; j < nj; j++) {
                if (free_q[j] < lower[j] || free_q[j] > upper[j]) {
                    outside = true;
                }
            }
        }
        out_limit[i] = outside;
        out_slot[i] = slot;
        if (slot >= 0 && singular[i * K + slot] && !reseeded[i]) {
            return i;
        }
        if (slot >= 0) {
            for (int64_t j = 0; j < nj; j++) {
                reference[j] = out_q[i * nj + j];
            }
        }
    }
    return n;
}

#endif
