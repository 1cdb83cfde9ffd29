/* The table of compiled family kernels (kernels.h). A family's C file defines its kernel; its
 * line here makes it reachable from Python (screwik._onepose.kernels). */
#include "kernels.h"

const kernel_entry SCREWIK_KERNELS[] = {
    {NULL, NULL, 0},
};
