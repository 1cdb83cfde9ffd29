/* SK_MULTIVERSION: a kernel entry compiled for several x86-64 levels, the best the CPU runs picked
 * once when the module is loaded (GCC and clang function multi-versioning, an ELF ifunc).
 *
 * The wheel's baseline, x86-64 with SSE2, does the angle loop (vec3.h's fast_atan2) two lanes at
 * a time; AVX2 (x86-64-v3) four and AVX-512 (x86-64-v4) eight, which numba, compiling for the
 * host, did: an offset-wrist pose takes 0.43 µs on AVX-512 against 0.65 on the baseline (AMD
 * EPYC, Zen 5). The numbers are the same on every level: -ffp-contract=off forbids fused
 * multiply-adds, and the rest is IEEE arithmetic element by element (no reassociation).
 * flatten inlines every function the entry calls into it, so that all of the kernel is compiled
 * for each level, not only the entry. Elsewhere (another architecture, macOS, a libc without
 * ifunc) it expands to nothing.
 */
#ifndef SCREWIK_MULTIVERSION_H
#define SCREWIK_MULTIVERSION_H

#include <stdint.h> /* defines __GLIBC__ on glibc */

/* (-DSK_MULTIVERSION= builds one version, for the compiler's target.) */
#if !defined(SK_MULTIVERSION) && defined(__x86_64__) && defined(__ELF__) && defined(__GLIBC__) \
    && defined(__has_attribute)
#if __has_attribute(target_clones)
#define SK_MULTIVERSION \
    __attribute__((flatten, target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
#endif
#ifndef SK_MULTIVERSION
#define SK_MULTIVERSION
#endif

/* SK_COLD: a function on a rare path (a least-squares search that runs only when a subproblem
 * has no exact solution) kept out of line, so that flatten does not copy it into every clone of
 * every kernel: compiled once per file, it cut the build of the core from ~95 s to ~25 s here. */
#if defined(__GNUC__)
#define SK_COLD __attribute__((noinline, cold))
#else
#define SK_COLD
#endif

#endif
