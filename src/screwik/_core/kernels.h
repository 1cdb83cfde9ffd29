/* The compiled solvers' one calling convention, and the kernels screwik._onepose exposes.
 *
 *   double kernel(const double *P, intptr_t n_params, const double *T, double *q, bool *flags)
 *
 * P the solver's packed parameter vector (n_params numbers, laid out by the family's Python
 * module), T one pose (4, 4) C-contiguous, q (K, 6) holding the seed in its first row on entry
 * (read before q is written) and the angles on return, flags (N_FLAGS, K). Returns the input
 * rotation error (>= 0), or −status (a TARGET_* code of target.h) when T is refused.
 *
 * A kernel touches no Python object and no global state, so the batch driver
 * (_onepose.c: solve_many) runs it on several threads at once.
 */
#ifndef SCREWIK_KERNELS_H
#define SCREWIK_KERNELS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

typedef double (*ik_kernel)(const double *P, intptr_t n_params, const double *T, double *q,
                            bool *flags);

typedef struct {
    const char *name; /* the family's name, as screwik/solvers/_base.py asks for it */
    ik_kernel one;
    int K;            /* slots */
} kernel_entry;

/* Every compiled family kernel (kernels.c), ended by {NULL, NULL, 0}. */
extern const kernel_entry SCREWIK_KERNELS[];

#endif
