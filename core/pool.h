/* Run one worker function on several threads (the caller is one of them) and wait for all:
 * the thread pool of the sweep and map engines, which hand out work through their own atomic
 * counters. C11 threads. */
#ifndef CAPSULE_POOL_H
#define CAPSULE_POOL_H

/* Run fn(arg) on n threads (n >= 1, the calling thread included); returns when all are done.
 * If a thread cannot be started the others do its share. */
void pool_run(int n, int (*fn)(void *), void *arg);

#endif
