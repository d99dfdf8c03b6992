/*
 * The message on the explorer's status line: a sentence that replaces the numbers for a few
 * seconds, or until the next one; errors stay and are drawn in red. The sink every part of
 * the explorer writes its news to; depends only on the clock.
 */
#ifndef CAPSULE_TUI_MSG_H
#define CAPSULE_TUI_MSG_H

typedef struct tui_msgline {
    char text[256];
    double until; /* tui_now() at which it goes (HUGE_VAL: when replaced or cleared) */
    int err;      /* an error: drawn in red */
    int by_key;   /* goes at the next key (every timed message) */
} tui_msgline;

/* Say fmt for secs seconds or until the next key (secs 0: until replaced or cleared, not by a
 * key); err draws it as an error. */
void tui_msg(tui_msgline *m, int err, double secs, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* No message: the numbers again. */
void tui_msg_clear(tui_msgline *m);
/* A key was pressed: a message that goes at the next key goes. */
void tui_msg_key(tui_msgline *m);
/* 1 if the message is on screen at time now. */
int tui_msg_shown(const tui_msgline *m, double now);

#endif
