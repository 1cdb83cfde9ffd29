/* A batch of independent items on several threads, for the bindings that release the GIL.
 *
 * run_batch(body, ctx, n, chunk, n_threads) calls body(ctx, start, stop) over [0, n) in chunks of
 * `chunk` items taken from a shared counter, on n_threads threads, the calling one among them:
 * items of uneven cost (a calibrated arm's poses, some of which search) spread over the threads.
 * With one thread, or one chunk, no thread is started. A body touches no Python object (the
 * caller has released the GIL) and writes only its own items' outputs.
 */
#ifndef SCREWIK_PARALLEL_H
#define SCREWIK_PARALLEL_H

#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>

typedef void (*batch_body)(void *ctx, intptr_t start, intptr_t stop);

typedef struct {
    batch_body body;
    void *ctx;
    intptr_t n, chunk;
    atomic_intptr_t next;
} batch_run;

static inline void *batch_run_worker(void *arg)
{
    batch_run *run = (batch_run *)arg;
    for (;;) {
        intptr_t start = atomic_fetch_add(&run->next, run->chunk);
        if (start >= run->n) {
            return NULL;
        }
        run->body(run->ctx, start, start + run->chunk < run->n ? start + run->chunk : run->n);
    }
}

enum { MAX_BATCH_THREADS = 256 };

/* Returns 0, or −1 when a started thread could not be joined (its items are done all the same:
 * the calling thread works until the counter runs out). A thread that cannot be started leaves
 * its share to the others. */
static inline int run_batch(batch_body body, void *ctx, intptr_t n, intptr_t chunk,
                            intptr_t n_threads)
{
    if (chunk < 1) {
        chunk = 1;
    }
    intptr_t useful = (n + chunk - 1) / chunk;
    if (n_threads > useful) {
        n_threads = useful;
    }
    if (n_threads > MAX_BATCH_THREADS) {
        n_threads = MAX_BATCH_THREADS;
    }
    if (n_threads <= 1) {
        if (n > 0) {
            body(ctx, 0, n);
        }
        return 0;
    }
    batch_run run = {body, ctx, n, chunk, 0};
    atomic_init(&run.next, 0);
    pthread_t threads[MAX_BATCH_THREADS];
    intptr_t started = 0;
    for (intptr_t i = 1; i < n_threads; i++) {
        if (pthread_create(&threads[started], NULL, batch_run_worker, &run) != 0) {
            break;
        }
        started++;
    }
    batch_run_worker(&run);
    int failed = 0;
    for (intptr_t i = 0; i < started; i++) {
        if (pthread_join(threads[i], NULL) != 0) {
            failed = 1;
        }
    }
    return failed ? -1 : 0;
}

#endif
