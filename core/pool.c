/* pool_run: start n - 1 threads on fn, run fn on the caller too, join. The work itself is
 * divided by the caller's fn (an atomic next-index counter), so a thread that fails to start
 * only means fewer workers, never lost work. */
#include "pool.h"

#include <stdlib.h>
#include <threads.h>

void pool_run(int n, int (*fn)(void *), void *arg)
{
    thrd_t *th = n > 1 ? calloc((size_t)n, sizeof *th) : NULL;
    int started = 0;
    for (int t = 1; th && t < n; t++, started++)
        if (thrd_create(&th[t], fn, arg) != thrd_success)
            break;
    fn(arg);
    for (int t = 1; t <= started; t++)
        thrd_join(th[t], NULL);
    free(th);
}
