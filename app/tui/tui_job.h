/*
 * One background job of the explorer on a thread of its own (the live sweep, tui_sweep.h, the
 * live stability, tui_stab.h, the basins, the continuation and the curves): started, asked to stop
 * through its cancel flag, which the job reads between steps, and joined once it says it has
 * finished, so the frame loop never waits on it.
 */
#ifndef CAPSULE_TUI_JOB_H
#define CAPSULE_TUI_JOB_H

#include <pthread.h>
#include <stdatomic.h>

typedef struct tui_job {
    pthread_t th;
    int started; /* a thread to join */
    atomic_int cancel, finished;
} tui_job;

/* No thread, not cancelled, not finished. */
void tui_job_init(tui_job *j);
/* Run fn(arg) on a new thread (cancel and finished cleared first); fn ends with
 * tui_job_finish. 0, or -1 when one is still to be joined or the thread did not start (then
 * finished is set, as for a job that ended at once). */
int tui_job_start(tui_job *j, void *(*fn)(void *), void *arg);
/* A new job on fn(arg) with its results' lock mx: mx initialised, the job initialised and
 * started; 0, or -1 (mx destroyed again) when the thread did not start. */
int tui_job_launch(tui_job *j, pthread_mutex_t *mx, void *(*fn)(void *), void *arg);
/* Said by the job's thread as its last act. */
void tui_job_finish(tui_job *j);
/* If the thread has finished, join it; returns 1 just that once. */
int tui_job_reap(tui_job *j);
/* Ask the job to stop and join it, waiting at most secs: 0, or -1 when it has not ended (it
 * goes on in the background; a later reap or stop joins it). */
int tui_job_stop(tui_job *j, double secs);

/*
 * A job over the two halves of a range from v0 (the live continuation and the curves): toward
 * hi, then toward lo, a half already at its end skipped, each integrated by run(user, to) on
 * the job's thread until the job is cancelled. half (0 up, 1 down, 2 done) and status (CAP_OK
 * when a half succeeded, else the first half's failure) change under mx.
 */
typedef struct tui_halves {
    tui_job job;
    pthread_mutex_t mx;
    double v0, lo, hi; /* the value now and its range */
    int half;
    int status;
    double t_start, t_end;
    int (*run)(void *user, double to);
    void *user;
} tui_halves;

/* Start h (v0, lo, hi, run and user set): its lock initialised, t_start now; 0, or -1 (the lock
 * destroyed again) when the thread did not start. */
int tui_halves_launch(tui_halves *h);

#endif
