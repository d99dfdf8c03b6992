/*
 * The explorer's background jobs (tui_job.h): pthreads with an atomic cancel flag the job
 * polls and a finished flag it sets, polled by the frame loop every 2 ms while it waits.
 */
#include "tui_job.h"
#include "tui_clock.h"
#include "status.h"

#include <math.h>
#include <time.h>

void tui_job_init(tui_job *j)
{
    j->started = 0;
    atomic_init(&j->cancel, 0);
    atomic_init(&j->finished, 0);
}

int tui_job_launch(tui_job *j, pthread_mutex_t *mx, void *(*fn)(void *), void *arg)
{
    pthread_mutex_init(mx, NULL);
    tui_job_init(j);
    if (tui_job_start(j, fn, arg) != 0) {
        pthread_mutex_destroy(mx);
        return -1;
    }
    return 0;
}

int tui_job_start(tui_job *j, void *(*fn)(void *), void *arg)
{
    if (j->started)
        return -1;
    atomic_store(&j->cancel, 0);
    atomic_store(&j->finished, 0);
    if (pthread_create(&j->th, NULL, fn, arg) != 0) {
        atomic_store(&j->finished, 1);
        return -1;
    }
    j->started = 1;
    return 0;
}

void tui_job_finish(tui_job *j)
{
    atomic_store(&j->finished, 1);
}

int tui_job_reap(tui_job *j)
{
    if (!j->started || !atomic_load(&j->finished))
        return 0;
    pthread_join(j->th, NULL);
    j->started = 0;
    return 1;
}

int tui_job_stop(tui_job *j, double secs)
{
    if (!j->started)
        return 0;
    atomic_store(&j->cancel, 1);
    double until = tui_now() + secs;
    while (!atomic_load(&j->finished)) {
        if (tui_now() >= until)
            return -1; /* a step in progress that does not end (a huge period) */
        struct timespec ts = {0, 2000000};
        nanosleep(&ts, NULL);
    }
    pthread_join(j->th, NULL);
    j->started = 0;
    return 0;
}

static void *halves_thread(void *arg)
{
    tui_halves *h = arg;
    int found = 0, first = CAP_OK;
    for (int k = 0; k < 2 && !atomic_load(&h->job.cancel); k++) {
        double to = k == 0 ? h->hi : h->lo;
        pthread_mutex_lock(&h->mx);
        h->half = k;
        pthread_mutex_unlock(&h->mx);
        if (!(fabs(to - h->v0) > 1e-12 * (fabs(h->v0) + 1)))
            continue; /* already at that end */
        int st = h->run(h->user, to);
        if (st == CAP_OK)
            found = 1;
        else if (first == CAP_OK)
            first = st;
    }
    pthread_mutex_lock(&h->mx);
    h->half = 2;
    h->status = found ? CAP_OK : first;
    pthread_mutex_unlock(&h->mx);
    h->t_end = tui_now();
    tui_job_finish(&h->job);
    return NULL;
}

int tui_halves_launch(tui_halves *h)
{
    h->t_start = tui_now();
    return tui_job_launch(&h->job, &h->mx, halves_thread, h);
}
