/* The table of compiled family kernels (kernels.h). A family's C file defines its kernel; its
 * line here makes it reachable from Python (screwik._onepose.kernels). */
#include "kernels.h"

double sk_general(const double *, intptr_t, const double *, double *, bool *);
double sk_general_doubtful(const double *, intptr_t, const double *, double *, bool *);
double sk_offset_wrist(const double *P, intptr_t n, const double *T, double *q, bool *flags);
double sk_spherical_wrist(const double *P, intptr_t n, const double *T, double *q, bool *flags);
double sk_three_parallel(const double *P, intptr_t n, const double *T, double *q, bool *flags);
double sk_ur_type(const double *P, intptr_t n, const double *T, double *q, bool *flags);

const kernel_entry SCREWIK_KERNELS[] = {
    {"general", sk_general, 16},
    {"general_doubtful", sk_general_doubtful, 16},
    {"offset_wrist", sk_offset_wrist, 8},
    {"spherical_wrist", sk_spherical_wrist, 8},
    {"three_parallel", sk_three_parallel, 8},
    {"ur_type", sk_ur_type, 8},
    {NULL, NULL, 0},
};
