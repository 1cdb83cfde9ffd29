/* Slot bookkeeping shared by the compiled closed-form kernels.
 *
 * A closed-form kernel fills, for one pose, the (cos θ, sin θ) of every joint of its K branches,
 * (K, 6) each, and the (N_FLAGS, K) flag rows of screwik/solutions.py (VALID, LEAST_SQUARES,
 * SINGULAR, UNCONVERGED); these helpers write a branch into its slot and clear the slots no
 * branch fills. They hold no mathematics of any family.
 */
#ifndef SCREWIK_SLOTS_H
#define SCREWIK_SLOTS_H

#include "multiversion.h"
#include "target.h"
#include "vec3.h"

enum { FLAG_VALID = 0, FLAG_LEAST_SQUARES = 1, FLAG_SINGULAR = 2, FLAG_UNCONVERGED = 3,
       N_FLAGS = 4 };

/* One pose's outputs: cosines (K, 6) (then the angles, in place), sines (K, 6), flags
 * (N_FLAGS, K) row-major. */
typedef struct {
    double *cosines;
    double *sines;
    bool *flags;
    int K;
} slots;

static inline bool *slot_flag(slots out, int flag, int slot) { return &out.flags[flag * out.K + slot]; }

/* Start a pose: every slot unwritten (VALID false); close_slots clears the rest. */
static inline void open_slots(slots out)
{
    for (int s = 0; s < out.K; s++) {
        *slot_flag(out, FLAG_VALID, s) = false;
    }
}

/* Write the six roots of a branch and its flags into slot. */
static inline void write_slot(slots out, int slot, const root2 roots[6], bool least_squares,
                              bool singular)
{
    for (int j = 0; j < 6; j++) {
        out.cosines[6 * slot + j] = roots[j].c;
        out.sines[6 * slot + j] = roots[j].s;
    }
    *slot_flag(out, FLAG_VALID, slot) = true;
    *slot_flag(out, FLAG_LEAST_SQUARES, slot) = least_squares;
    *slot_flag(out, FLAG_SINGULAR, slot) = singular;
    *slot_flag(out, FLAG_UNCONVERGED, slot) = false;
}

/* End a pose: every slot no branch wrote is missing (NaN, no flag). */
static inline void close_slots(slots out)
{
    for (int s = 0; s < out.K; s++) {
        if (!*slot_flag(out, FLAG_VALID, s)) {
            *slot_flag(out, FLAG_LEAST_SQUARES, s) = false;
            *slot_flag(out, FLAG_SINGULAR, s) = false;
            *slot_flag(out, FLAG_UNCONVERGED, s) = false;
            for (int j = 0; j < 6; j++) {
                out.cosines[6 * s + j] = NAN;
                out.sines[6 * s + j] = NAN;
            }
        }
    }
}

/* A closed-form family's kernel entry (the calling convention of kernels.h, 8 slots: 2 shoulders ×
 * 2 elbows × 2 wrists) around the family's static solve_pose(P, R_T, p_T, seed, out): the seed
 * read from q's first row before q is written, the pose checked by read_target with the family's
 * length scale P[length_scale_field], the pose solved, then the angle pass over every slot (a
 * missing slot's NaN stays NaN). A macro, not a function taking solve_pose by pointer: the entry
 * is compiled for several x86-64 levels (SK_MULTIVERSION, multiversion.h) with everything it
 * calls inlined, which a call through a pointer would defeat. */
#define SK_CLOSED_FORM_ENTRY(entry, length_scale_field)                                        \
    SK_MULTIVERSION double entry(const double *P, intptr_t n, const double *T, double *q,      \
                                 bool *flags)                                                  \
    {                                                                                          \
        (void)n;                                                                               \
        double seed[6], sines[8 * 6];                                                          \
        for (int j = 0; j < 6; j++) {                                                          \
            seed[j] = q[j];                                                                    \
        }                                                                                      \
        target t = read_target(T, P[length_scale_field]);                                      \
        if (t.status != TARGET_OK) {                                                           \
            return -(double)t.status;                                                          \
        }                                                                                      \
        slots out = {q, sines, flags, 8};                                                      \
        solve_pose(P, t.R, t.p, seed, out);                                                    \
        angles_from_cos_sin(q, sines, 8 * 6);                                                  \
        return t.rotation_error;                                                               \
    }

/* The root of θ + π. */
static inline root2 turned(root2 r) { return (root2){-r.c, -r.s}; }
/* The root of a free joint set to θ (taken from the seed). */
static inline root2 free_root(double theta) { return (root2){cos(theta), sin(theta)}; }

#endif
