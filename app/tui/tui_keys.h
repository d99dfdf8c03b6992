/*
 * The explorer's command keys, in one table (in the spirit of htop's `keys['q'] = actionQuit`):
 * each entry binds keys to a handler that changes the UI state and returns reaction flags
 * (tui_effect: TE_REDRAW, TE_QUIT, ...) for the main loop, and carries the text the help
 * overlay (?), `capsule tui --help` and the key bar at the bottom are made from. Adding a key
 * is one entry. The value editor and the name prompt (tui_ui.h) take the keys while open.
 */
#ifndef CAPSULE_TUI_KEYS_H
#define CAPSULE_TUI_KEYS_H

#include <stddef.h>

#include "params.h"
#include "tui_ui.h"

/* The commands of the key table, by name (what tui_key_action reports). */
enum tui_action {
    TA_NONE = 0,
    TA_QUIT,
    TA_PREV,
    TA_NEXT,
    TA_INC,
    TA_DEC,
    TA_FINER,
    TA_COARSER,
    TA_EDIT,
    TA_PAUSE,
    TA_RESET,
    TA_FASTER,
    TA_SLOWER,
    TA_PLOT_THETA,
    TA_PLOT_X,
    TA_TIME_X,
    TA_TIME_THETA,
    TA_HELP,
    TA_SWEEP,
    TA_CANCEL,
    TA_EXPORT,
    TA_REDRAW,
    TA_FIRST,
    TA_LAST,
    TA_SAVE,
    TA_UNDO,
    TA_REDO,
    TA_ORIGIN,
    TA_ZOOM_IN,
    TA_ZOOM_OUT,
    TA_ZOOM_FIT,
    TA_PAN_LEFT,
    TA_PAN_DOWN,
    TA_PAN_UP,
    TA_PAN_RIGHT,
    TA_CURSOR,
    TA_TIME_STRIP,
    TA_FIND,
    TA_LOG_STEP,
    TA_STEP_PERIOD,
    TA_VIEW_POINCARE,
    TA_VIEW_BASINS,
    TA_VIEW_SWEEP,
    TA_CONTINUE,
    TA_STATE_INIT,
    TA_CLEAR,
    TA_SETTINGS,
    TA_CURVES
};

/* A command: changes u (and p), returns a set of tui_effect. */
typedef int (*tui_handler)(tui_ui *u, capsule_params *p);

/* How an entry shows (while the help overlay is open, any key only closes it). */
enum tui_binding_flags {
    TB_BAR_END = 1 << 2 /* its key bar item is always shown, at the right end */
};

#define TUI_BIND_KEYS 6

/* One entry of the key table. */
typedef struct tui_binding {
    int action;              /* TA_* */
    int keys[TUI_BIND_KEYS]; /* the keys bound to it, 0 ends the list */
    tui_handler fn;          /* NULL: a line of help only (the mouse) */
    const char *label;       /* the keys as the help shows them; NULL: on the line above */
    const char *help;        /* what they do; a '\n' goes on to the next line */
    const char *bar;         /* the key bar's item, or NULL */
    int flags;               /* tui_binding_flags */
} tui_binding;

/* The key table, in the order of the help. */
const tui_binding *tui_bindings(size_t *n);
/* The entry a key is bound to, or NULL. */
const tui_binding *tui_binding_of(int key);
/* The action bound to a key (TA_NONE for unbound keys). */
int tui_key_action(int key);
/*
 * Handle one key (tui_keys_modes.c): the value editor, a prompt or a form when open; the
 * cursor's keys while it is on (arrows and hjkl move it; on the sweep's view it goes from
 * point to point, PgUp PgDn ten at a time, Enter runs there; on the theta-theta' plane and the
 * basins Enter starts from it; Esc or c hide it); else the key table. Changes u and p, returns
 * a set of tui_effect. Errors (a value out of range, text that is not a number) leave p
 * unchanged and set TE_MESSAGE with u->msg saying why.
 */
int tui_ui_key(tui_ui *u, capsule_params *p, int key);

/* The help text (tui_help.c): a title, every key and what it does, notes (the ? overlay and
 * --help). */
const char *const *tui_help_lines(size_t *n);
/* The key bar for `width` columns: the table's items in order while they fit, then the
 * right-end ones; widths measured as shown (ascii: after tui_ascii). */
void tui_keys_bar(int width, int ascii, char *out, size_t len);

#endif
