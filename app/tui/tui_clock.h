/*
 * The explorer's clocks, in seconds: the monotonic wall clock (frame times, message expiry,
 * sweep timing) and the process's CPU time (--bench). Depends on nothing else of the program.
 */
#ifndef CAPSULE_TUI_CLOCK_H
#define CAPSULE_TUI_CLOCK_H

/* Monotonic wall clock, seconds. */
double tui_now(void);
/* CPU time used by the process (every thread), seconds. */
double tui_cpu_now(void);

#endif
