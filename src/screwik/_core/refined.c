/* Calibrated arms: every branch of the ideal model's closed form refined on the true model.
 *
 * The compiled half of screwik/solvers/refined.py (its module docstring tells the whole method;
 * the Python half calls the family solver, the compensation's second solve and the general
 * solver). Per pose: every branch by damped Newton on the true model's POE forward kinematics
 * (chain.h: newton, quadratic from the ideal model's solution); a branch that does not converge,
 * or lands on an earlier branch's solution, retried from points along the direction its
 * Jacobian is least sensitive to (near a singularity the true solutions lie along it); a
 * least-squares branch of the ideal model that the true model may reach searched the same way,
 * and from it a second solution looked for in a free slot. Then the batch helpers of the Python
 * half: widen (the family's K slots into the 16 of the general-backed result, marking the poses
 * in doubt) and polish (Newton from the compensated candidates).
 *
 * The parameter vector P is laid out by refined.py's _FIELDS (layout.h, REFINED_*): the true
 * model's packed chain, then the settings (reach gap, fallback move, Newton's steps and stall
 * rule, the distance at which two branches are one solution, the retry steps, last).
 *
 * Arrays: q (K, 6) per pose, row-major; flags (N_FLAGS, ., K) with a row stride (the distance
 * between two flag rows of one pose: K for one pose, n K in a batch (N_FLAGS, n, K)); met (K).
 */
#include "pyarrays.h"
#include <string.h>

#include "chain.h"
#include "parallel.h"
#include "slots.h"
#include "target.h"

enum { REFINED_MAX_K = 64 };

typedef struct {
    const double *C;        /* the true model's chain */
    double reach_gap;       /* a least-squares branch missing by more is not searched */
    double far_move;        /* a branch that moved farther puts its pose in doubt */
    double same;            /* two branches closer than this (every joint) are one solution */
    int steps, patience;    /* Newton's iteration limit and stall rule */
    const double *retry;    /* steps (radians) along the near-null direction */
    int n_retry;
} refine_settings;

static refine_settings
settings_of(const double *P)
{
    refine_settings s;
    s.C = P + REFINED_CHAIN;
    s.reach_gap = P[REFINED_REACH_GAP];
    s.far_move = P[REFINED_FAR_MOVE];
    s.same = P[REFINED_SAME_SOLUTION];
    s.steps = (int)P[REFINED_NEWTON_STEPS];
    s.patience = (int)P[REFINED_PATIENCE];
    s.retry = P + REFINED_RETRY_STEPS;
    s.n_retry = REFINED_N_PARAMS - REFINED_RETRY_STEPS; /* the last field */
    return s;
}

/* One pose's flag rows: flag(fl, f, k) of slot k. */
typedef struct {
    bool *base;
    intptr_t stride;
} flag_rows;

static inline bool *flag(flag_rows fl, int f, int k) { return &fl.base[f * fl.stride + k]; }

/* a and b (6 angles) are one solution: every joint within `same` after wrapping. */
static bool
same_solution(const double *a, const double *b, double same)
{
    for (int j = 0; j < 6; j++) {
        if (fabs(wrap_angle(a[j] - b[j])) > same) {
            return false;
        }
    }
    return true;
}

static bool
converged(double pos_err, double rot_err)
{
    return pos_err <= FK_CHECK_RTOL && rot_err <= FK_CHECK_RTOL;
}

/* q[k] differs from every accepted (exact) branch: those before slot k while the branches are
 * refined in order, every other one (`every`) once they all are. */
static bool
is_new(const double *q, int K, flag_rows fl, int k, bool every, double same)
{
    int last = every ? K : k;
    for (int i = 0; i < last; i++) {
        if (i == k) {
            continue;
        }
        bool exact = *flag(fl, FLAG_VALID, i)
                     && !(*flag(fl, FLAG_LEAST_SQUARES, i) || *flag(fl, FLAG_UNCONVERGED, i));
        if (exact && same_solution(q + 6 * i, q + 6 * k, same)) {
            return false;
        }
    }
    return true;
}

/* The unit joint direction the Jacobian at q (position rows / length scale) is least sensitive
 * to: where a nearly singular branch's true solutions lie. */
static void
null_direction(const double *C, const double *q, double out[6])
{
    double J[6][6];
    mat3 R;
    vec3 p;
    fk_and_jacobian(C, q, J, &R, &p);
    double L = chain_scale(C);
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 6; c++) {
            J[r][c] /= L;
        }
    }
    least_sensitive_direction((const double(*)[6])J, out);
}

/* Look for a new solution into slot k from points along the near-null direction at `origin`;
 * true when one was found (q[k] holds it). `every`: as in is_new. */
static bool
search(const refine_settings *s, target t, double *q, int K, flag_rows fl, int k,
       const double *origin, bool every)
{
    double direction[6], J[6][6], pos_err, rot_err;
    null_direction(s->C, origin, direction);
    double *qk = q + 6 * k;
    for (int i = 0; i < s->n_retry; i++) {
        for (int j = 0; j < 6; j++) {
            qk[j] = origin[j] + s->retry[i] * direction[j];
        }
        newton(s->C, t.R, t.p, qk, s->steps, s->patience, J, &pos_err, &rot_err);
        if (converged(pos_err, rot_err) && is_new(q, K, fl, k, every, s->same)) {
            return true;
        }
    }
    return false;
}

/* The ideal model's closest configuration q misses the target by at most the reach gap on the
 * true model (position / length scale, rotation): the true model may reach it. */
static bool
near_miss(const refine_settings *s, target t, const double *q)
{
    mat3 R;
    vec3 p;
    double pos_err, rot_err;
    fk_tuple(s->C, q, &R, &p);
    pose_residual(s->C, t.R, t.p, R, p, &pos_err, &rot_err);
    return pos_err <= s->reach_gap && rot_err <= s->reach_gap;
}

/* Refine every branch of one pose T on the true model: q (K, 6), flags and met (K) in place. A
 * branch that did not converge, or converged onto an earlier one (met[k] set), is left at the
 * ideal model's joints, flagged unconverged: the compensation pass (RefinedSolver._compensate)
 * takes it from there. A refused T is left as the family solver answered it. */
static void
refine_pose(const refine_settings *s, const double *T, double *q, int K, flag_rows fl,
            bool *met)
{
    target t = read_target(T, chain_scale(s->C));
    if (t.status != TARGET_OK) {
        return;
    }
    bool was_least_squares[REFINED_MAX_K];
    double starts[REFINED_MAX_K][6];
    double J[6][6], pos_err, rot_err;
    for (int k = 0; k < K; k++) {
        was_least_squares[k] = false;
        if (*flag(fl, FLAG_VALID, k) && *flag(fl, FLAG_LEAST_SQUARES, k)) {
            /* Out of the ideal model's reach by more than the models differ: out of the true
             * model's too; keep the ideal model's closest configuration, not worth a search. */
            was_least_squares[k] = near_miss(s, t, q + 6 * k);
        }
        memcpy(starts[k], q + 6 * k, 6 * sizeof(double));
    }
    for (int k = 0; k < K; k++) {
        if (!*flag(fl, FLAG_VALID, k)
            || (*flag(fl, FLAG_LEAST_SQUARES, k) && !was_least_squares[k])) {
            continue;
        }
        newton(s->C, t.R, t.p, q + 6 * k, s->steps, s->patience, J, &pos_err, &rot_err);
        bool ok = converged(pos_err, rot_err);
        bool found = ok && is_new(q, K, fl, k, false, s->same);
        if (!found) { /* a nearly singular branch: its true solutions lie along the null direction */
            found = search(s, t, q, K, fl, k, starts[k], false);
        }
        if (found) {
            *flag(fl, FLAG_LEAST_SQUARES, k) = false;
            *flag(fl, FLAG_UNCONVERGED, k) = false;
        }
        else if (*flag(fl, FLAG_LEAST_SQUARES, k)) { /* out of the true model's reach too */
            memcpy(q + 6 * k, starts[k], 6 * sizeof(double));
        }
        else {
            met[k] = ok;
            *flag(fl, FLAG_UNCONVERGED, k) = true;
            memcpy(q + 6 * k, starts[k], 6 * sizeof(double));
        }
    }
    /* Where the ideal model was out of reach (a stretched elbow, say), the true model may reach
     * the pose twice close by: look for a second solution into the free slots. */
    for (int source = 0; source < K; source++) {
        if (!was_least_squares[source]) {
            continue;
        }
        for (int k = 0; k < K; k++) {
            if (*flag(fl, FLAG_VALID, k)) {
                continue;
            }
            if (search(s, t, q, K, fl, k, starts[source], true)) {
                *flag(fl, FLAG_VALID, k) = true;
                *flag(fl, FLAG_LEAST_SQUARES, k) = false;
                *flag(fl, FLAG_SINGULAR, k) = false;
                *flag(fl, FLAG_UNCONVERGED, k) = false;
            }
            else {
                for (int j = 0; j < 6; j++) {
                    q[6 * k + j] = NAN;
                }
            }
            break;
        }
    }
    for (int i = 0; i < 6 * K; i++) {
        q[i] = wrap_angle(q[i]);
    }
}

/* Slot k emptied: no flag, NaN angles. */
static void
drop(double *q, flag_rows fl, int k)
{
    for (int f = 0; f < N_FLAGS; f++) {
        *flag(fl, f, k) = false;
    }
    for (int j = 0; j < 6; j++) {
        q[6 * k + j] = NAN;
    }
}

/* One pose of widen: q, q_ideal (K, 6), its flags, met (K), into q_out (K_out, 6) and its flags
 * (the slots past K NaN, no flag). Returns whether the pose is in doubt: a branch unconverged,
 * lost (met another) or moved farther than far_move from the ideal model's, or no exact
 * solution. */
static bool
widen_pose(const double *q, const double *q_ideal, int K, flag_rows fl, const bool *met,
           double far_move, double *q_out, int K_out, flag_rows fl_out)
{
    bool bad = false, any_exact = false;
    for (int k = 0; k < K; k++) {
        for (int j = 0; j < 6; j++) {
            q_out[6 * k + j] = q[6 * k + j];
            if (fabs(wrap_angle(q[6 * k + j] - q_ideal[6 * k + j])) > far_move) { /* NaN: no */
                bad = true;
            }
        }
        for (int f = 0; f < N_FLAGS; f++) {
            *flag(fl_out, f, k) = *flag(fl, f, k);
        }
        if (*flag(fl, FLAG_UNCONVERGED, k) || met[k]) {
            bad = true;
        }
        else if (*flag(fl, FLAG_VALID, k) && !*flag(fl, FLAG_LEAST_SQUARES, k)) {
            any_exact = true;
        }
    }
    for (int k = K; k < K_out; k++) {
        for (int j = 0; j < 6; j++) {
            q_out[6 * k + j] = NAN;
        }
        for (int f = 0; f < N_FLAGS; f++) {
            *flag(fl_out, f, k) = false;
        }
    }
    return bad || !any_exact;
}

/* ----------------------------------------------------------------------------------------
 * Python bindings
 * ---------------------------------------------------------------------------------------- */

#define DATA(obj, type) ((type *)PyArray_DATA((PyArrayObject *)(obj)))
#define DIM(obj, i) PyArray_DIM((PyArrayObject *)(obj), (i))

static int
check_params(PyObject *P)
{
    npy_intp shape[1] = {REFINED_N_PARAMS};
    return sk_check_array(P, "P", NPY_DOUBLE, 1, shape, 0);
}

/* The slots K of q (n, K, 6) (or (K, 6) when ndim is 2), checked: 1 <= K <= REFINED_MAX_K. */
static int
slots_of(PyObject *q, const char *name, int ndim, npy_intp n, int writable, int *K)
{
    npy_intp shape[3] = {n, -1, 6};
    if (sk_check_array(q, name, NPY_DOUBLE, ndim, ndim == 3 ? shape : shape + 1, writable) < 0) {
        return -1;
    }
    npy_intp k = DIM(q, ndim - 2);
    if (k < 1 || k > REFINED_MAX_K) {
        PyErr_Format(PyExc_ValueError, "%s must have between 1 and %d slots", name,
                     (int)REFINED_MAX_K);
        return -1;
    }
    *K = (int)k;
    return 0;
}

typedef struct {
    refine_settings s;
    const double *T;
    double *q;
    bool *flags, *met;
    intptr_t n;
    int K;
} refine_job;

static void
refine_range(void *ctx, intptr_t start, intptr_t stop)
{
    refine_job *job = (refine_job *)ctx;
    int K = job->K;
    for (intptr_t m = start; m < stop; m++) {
        flag_rows fl = {job->flags + m * K, job->n * K};
        refine_pose(&job->s, job->T + 16 * m, job->q + 6 * K * m, K, fl, job->met + K * m);
    }
}

enum { REFINE_CHUNK = 16 }; /* poses per unit of work (a pose takes 1-100 µs) */

/* refine_many(P, T (n, 4, 4), q (n, K, 6), flags (N_FLAGS, n, K), met (n, K), n_threads):
 * refine_pose on every pose, in place, on n_threads threads with the GIL released. */
static PyObject *
refine_many(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 6) {
        PyErr_SetString(PyExc_TypeError, "refine_many(P, T, q, flags, met, n_threads) takes 6 "
                                         "arguments");
        return NULL;
    }
    npy_intp T_shape[3] = {-1, 4, 4};
    if (check_params(args[0]) < 0 || sk_check_array(args[1], "T", NPY_DOUBLE, 3, T_shape, 0) < 0) {
        return NULL;
    }
    npy_intp n = DIM(args[1], 0);
    int K;
    if (slots_of(args[2], "q", 3, n, 1, &K) < 0) {
        return NULL;
    }
    npy_intp flags_shape[3] = {N_FLAGS, n, K}, met_shape[2] = {n, K};
    if (sk_check_array(args[3], "flags", NPY_BOOL, 3, flags_shape, 1) < 0
        || sk_check_array(args[4], "met", NPY_BOOL, 2, met_shape, 1) < 0) {
        return NULL;
    }
    refine_job job = {settings_of(DATA(args[0], const double)), DATA(args[1], const double),
                      DATA(args[2], double), DATA(args[3], bool), DATA(args[4], bool), n, K};
    if (sk_run_batch(args[5], refine_range, &job, n, REFINE_CHUNK) < 0) {
        return NULL;
    }
    Py_RETURN_NONE;
}

/* refine_and_widen(P, T (4, 4), q (K, 6), q_ideal (K, 6), flags (N_FLAGS, K), met (K),
 * q_out (K_out, 6), flags_out (N_FLAGS, K_out)) -> 0, 1 or 2: one pose in one call (a
 * calibrated arm's one-pose path), on the calling thread with the GIL released. Keeps the ideal
 * model's branches in q_ideal, refines q, flags and met in place, then, unless a branch is left
 * unconverged, widens into q_out, flags_out. Returns 1 when a branch is unconverged (the caller
 * compensates and widens), 2 when the widened pose is in doubt (the caller asks the general
 * solver), 0 when q_out, flags_out are the answer. */
static PyObject *
refine_and_widen(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 8) {
        PyErr_SetString(PyExc_TypeError, "refine_and_widen(P, T, q, q_ideal, flags, met, q_out, "
                                         "flags_out) takes 8 arguments");
        return NULL;
    }
    npy_intp T_shape[2] = {4, 4};
    int K, K_out;
    if (check_params(args[0]) < 0 || sk_check_array(args[1], "T", NPY_DOUBLE, 2, T_shape, 0) < 0
        || slots_of(args[2], "q", 2, 0, 1, &K) < 0
        || slots_of(args[6], "q_out", 2, 0, 1, &K_out) < 0) {
        return NULL;
    }
    npy_intp q_shape[2] = {K, 6}, flags_shape[2] = {N_FLAGS, K}, met_shape[1] = {K};
    npy_intp flags_out_shape[2] = {N_FLAGS, K_out};
    if (sk_check_array(args[3], "q_ideal", NPY_DOUBLE, 2, q_shape, 1) < 0
        || sk_check_array(args[4], "flags", NPY_BOOL, 2, flags_shape, 1) < 0
        || sk_check_array(args[5], "met", NPY_BOOL, 1, met_shape, 1) < 0
        || sk_check_array(args[7], "flags_out", NPY_BOOL, 2, flags_out_shape, 1) < 0) {
        return NULL;
    }
    if (K_out < K) {
        PyErr_SetString(PyExc_ValueError, "q_out must have at least the slots of q");
        return NULL;
    }
    refine_settings s = settings_of(DATA(args[0], const double));
    const double *T = DATA(args[1], const double);
    double *q = DATA(args[2], double), *q_ideal = DATA(args[3], double);
    double *q_out = DATA(args[6], double);
    flag_rows fl = {DATA(args[4], bool), K}, fl_out = {DATA(args[7], bool), K_out};
    bool *met = DATA(args[5], bool);
    long status = 0;
    Py_BEGIN_ALLOW_THREADS
    memcpy(q_ideal, q, 6 * (size_t)K * sizeof(double));
    refine_pose(&s, T, q, K, fl, met);
    for (int k = 0; k < K; k++) {
        if (*flag(fl, FLAG_UNCONVERGED, k)) {
            status = 1;
            break;
        }
    }
    if (status == 0) {
        status = widen_pose(q, q_ideal, K, fl, met, s.far_move, q_out, K_out, fl_out) ? 2 : 0;
    }
    Py_END_ALLOW_THREADS
    return PyLong_FromLong(status);
}

/* widen(P, q (n, K, 6), q_ideal (n, K, 6), flags (N_FLAGS, n, K), met (n, K),
 * q_out (n, K_out, 6), flags_out (N_FLAGS, n, K_out), doubtful (n,)): widen_pose on every pose,
 * in one pass (a calibrated arm's batch pays a microsecond for it, not NumPy's overheads). */
static PyObject *
widen(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 8) {
        PyErr_SetString(PyExc_TypeError, "widen(P, q, q_ideal, flags, met, q_out, flags_out, "
                                         "doubtful) takes 8 arguments");
        return NULL;
    }
    npy_intp any3[3] = {-1, -1, 6};
    if (check_params(args[0]) < 0 || sk_check_array(args[1], "q", NPY_DOUBLE, 3, any3, 0) < 0) {
        return NULL;
    }
    npy_intp n = DIM(args[1], 0);
    int K, K_out;
    if (slots_of(args[1], "q", 3, n, 0, &K) < 0 || slots_of(args[5], "q_out", 3, n, 1, &K_out) < 0) {
        return NULL;
    }
    npy_intp q_shape[3] = {n, K, 6}, flags_shape[3] = {N_FLAGS, n, K}, met_shape[2] = {n, K};
    npy_intp flags_out_shape[3] = {N_FLAGS, n, K_out}, N[1] = {n};
    if (sk_check_array(args[2], "q_ideal", NPY_DOUBLE, 3, q_shape, 0) < 0
        || sk_check_array(args[3], "flags", NPY_BOOL, 3, flags_shape, 0) < 0
        || sk_check_array(args[4], "met", NPY_BOOL, 2, met_shape, 0) < 0
        || sk_check_array(args[6], "flags_out", NPY_BOOL, 3, flags_out_shape, 1) < 0
        || sk_check_array(args[7], "doubtful", NPY_BOOL, 1, N, 1) < 0) {
        return NULL;
    }
    if (K_out < K) {
        PyErr_SetString(PyExc_ValueError, "q_out must have at least the slots of q");
        return NULL;
    }
    double far_move = DATA(args[0], const double)[REFINED_FAR_MOVE];
    const double *q = DATA(args[1], const double), *q_ideal = DATA(args[2], const double);
    bool *flags = DATA(args[3], bool), *flags_out = DATA(args[6], bool);
    const bool *met = DATA(args[4], const bool);
    double *q_out = DATA(args[5], double);
    bool *doubtful = DATA(args[7], bool);
    Py_BEGIN_ALLOW_THREADS
    for (npy_intp m = 0; m < n; m++) {
        flag_rows fl = {flags + m * K, n * K}, fl_out = {flags_out + m * K_out, n * K_out};
        doubtful[m] = widen_pose(q + 6 * K * m, q_ideal + 6 * K * m, K, fl, met + K * m,
                                 far_move, q_out + 6 * K_out * m, K_out, fl_out);
    }
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

/* polish(P, T (n, 4, 4), q (n, K, 6), flags (N_FLAGS, n, K), met (n, K), poses (c,) int64,
 * slots (c,) int64, candidates (c, 6)): Newton from each compensated candidate, serially (the
 * candidates of one pose are checked against each other); a converged new solution replaces
 * its slot, exact. What is left: a branch that only met others is dropped, the rest stay
 * unconverged. */
static PyObject *
polish(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    (void)self;
    if (nargs != 8) {
        PyErr_SetString(PyExc_TypeError, "polish(P, T, q, flags, met, poses, slots, candidates) "
                                         "takes 8 arguments");
        return NULL;
    }
    npy_intp T_shape[3] = {-1, 4, 4};
    if (check_params(args[0]) < 0 || sk_check_array(args[1], "T", NPY_DOUBLE, 3, T_shape, 0) < 0) {
        return NULL;
    }
    npy_intp n = DIM(args[1], 0);
    int K;
    if (slots_of(args[2], "q", 3, n, 1, &K) < 0) {
        return NULL;
    }
    npy_intp flags_shape[3] = {N_FLAGS, n, K}, met_shape[2] = {n, K}, any1[1] = {-1};
    if (sk_check_array(args[3], "flags", NPY_BOOL, 3, flags_shape, 1) < 0
        || sk_check_array(args[4], "met", NPY_BOOL, 2, met_shape, 0) < 0
        || sk_check_array(args[5], "poses", NPY_INT64, 1, any1, 0) < 0) {
        return NULL;
    }
    npy_intp count = DIM(args[5], 0);
    npy_intp c_shape[1] = {count}, cand_shape[2] = {count, 6};
    if (sk_check_array(args[6], "slots", NPY_INT64, 1, c_shape, 0) < 0
        || sk_check_array(args[7], "candidates", NPY_DOUBLE, 2, cand_shape, 0) < 0) {
        return NULL;
    }
    const int64_t *poses = DATA(args[5], const int64_t), *slot = DATA(args[6], const int64_t);
    for (npy_intp c = 0; c < count; c++) {
        if (poses[c] < 0 || poses[c] >= n || slot[c] < 0 || slot[c] >= K) {
            PyErr_SetString(PyExc_IndexError, "a (pose, slot) of polish is out of range");
            return NULL;
        }
    }
    refine_settings s = settings_of(DATA(args[0], const double));
    const double *T = DATA(args[1], const double);
    double *q = DATA(args[2], double);
    bool *flags = DATA(args[3], bool);
    const bool *met = DATA(args[4], const bool);
    const double *candidates = DATA(args[7], const double);
    Py_BEGIN_ALLOW_THREADS
    for (npy_intp c = 0; c < count; c++) {
        npy_intp m = (npy_intp)poses[c];
        int k = (int)slot[c];
        target t = read_target(T + 16 * m, chain_scale(s.C));
        if (t.status != TARGET_OK) {
            continue;
        }
        double *qm = q + 6 * K * m;
        flag_rows fl = {flags + m * K, n * K};
        double trial[6], saved[6], J[6][6], pos_err, rot_err;
        memcpy(trial, candidates + 6 * c, sizeof trial);
        newton(s.C, t.R, t.p, trial, s.steps, s.patience, J, &pos_err, &rot_err);
        if (converged(pos_err, rot_err)) {
            memcpy(saved, qm + 6 * k, sizeof saved);
            for (int j = 0; j < 6; j++) {
                qm[6 * k + j] = wrap_angle(trial[j]);
            }
            if (is_new(qm, K, fl, k, true, s.same)) {
                *flag(fl, FLAG_UNCONVERGED, k) = false;
                continue;
            }
            memcpy(qm + 6 * k, saved, sizeof saved);
        }
        if (met[K * m + k]) {
            drop(qm, fl, k);
        }
    }
    Py_END_ALLOW_THREADS
    Py_RETURN_NONE;
}

PyMethodDef SK_REFINED_METHODS[] = {
    {"refine_many", (PyCFunction)(void (*)(void))refine_many, METH_FASTCALL,
     "refine_many(P, T, q, flags, met, n_threads): every pose's branches refined in place."},
    {"refine_and_widen", (PyCFunction)(void (*)(void))refine_and_widen, METH_FASTCALL,
     "refine_and_widen(P, T, q, q_ideal, flags, met, q_out, flags_out) -> 0, 1 or 2: one pose."},
    {"widen", (PyCFunction)(void (*)(void))widen, METH_FASTCALL,
     "widen(P, q, q_ideal, flags, met, q_out, flags_out, doubtful): the wide result, in doubt."},
    {"polish", (PyCFunction)(void (*)(void))polish, METH_FASTCALL,
     "polish(P, T, q, flags, met, poses, slots, candidates): Newton from compensated candidates."},
    {NULL, NULL, 0, NULL},
};
