/*
 * The explorer's clocks (tui_clock.h), on clock_gettime: CLOCK_MONOTONIC for wall time, so a
 * change of the system time never stalls or rushes the frame loop, and
 * CLOCK_PROCESS_CPUTIME_ID for the CPU share --bench reports.
 */
#include "tui_clock.h"

#include <time.h>

static double seconds(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double tui_now(void)
{
    return seconds(CLOCK_MONOTONIC);
}

double tui_cpu_now(void)
{
    return seconds(CLOCK_PROCESS_CPUTIME_ID);
}
