/* The table of compiled family kernels (kernels.h). A family's C file defines its kernel; its
 * line here makes it reachable from Python (screwik._onepose.kernels). */
#include "kernels.h"

double sk_general(const double *, intptr_t, const double *, double *, bool *);
double sk_general_doubtful(const double *, intptr_t, const double *, double *, bool *);

const kernel_entry SCREWIK_KERNELS[] = {
    {"general", sk_general, 16},
    {"general_doubtful", sk_general_doubtful, 16},
    {NULL, NULL, 0},
};
