/*
 * The status line's message (tui_msg.h): formatted into a fixed buffer (cut, never
 * overflowing), with its expiry on the monotonic clock.
 */
#include "tui_msg.h"
#include "tui_clock.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

void tui_msg(tui_msgline *m, int err, double secs, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(m->text, sizeof m->text, fmt, ap);
    va_end(ap);
    m->err = err;
    m->by_key = secs > 0; /* news goes at the next key too; a stop's reason stays */
    m->until = secs > 0 ? tui_now() + secs : HUGE_VAL;
}

void tui_msg_clear(tui_msgline *m)
{
    m->err = 0;
    m->by_key = 0;
    m->text[0] = '\0';
}

void tui_msg_key(tui_msgline *m)
{
    if (m->by_key)
        tui_msg_clear(m);
}

int tui_msg_shown(const tui_msgline *m, double now)
{
    return m->text[0] && now < m->until;
}
