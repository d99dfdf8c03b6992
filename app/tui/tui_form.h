/*
 * The live sweep's set-up form (b), without a terminal: the parameter, the range, the number
 * of values, the direction (up, down, both: hysteresis) and the initial state of each value
 * (fresh from the preset's, or following the attractor from the last value's end). It opens
 * with defaults the explorer gives (the preset's [sweep] for its parameter, the zoomed range
 * of a sweep on screen); Enter checks the fields and hands back a request.
 */
#ifndef CAPSULE_TUI_FORM_H
#define CAPSULE_TUI_FORM_H

#include <stddef.h>

#include "tui_edit.h"

/* What a sweep is to do. */
typedef struct tui_sweep_req {
    int param; /* table index, a number (not a choice) */
    double from, to;
    int steps;     /* values per pass, 2..TUI_FORM_MAXSTEPS */
    int direction; /* enum sweep_dir: SWEEP_UP, SWEEP_DOWN, SWEEP_BOTH */
    int ic;        /* enum sweep_ic: SWEEP_FRESH, SWEEP_FOLLOW */
} tui_sweep_req;

#define TUI_FORM_MAXSTEPS 2000

enum tui_form_field { TF_PARAM, TF_FROM, TF_TO, TF_STEPS, TF_DIR, TF_IC, TF_COUNT };

/* The defaults for parameter `param` (the explorer's: range, steps, direction, ic). */
typedef void (*tui_form_defaults)(void *user, int param, tui_sweep_req *out);

typedef struct tui_form {
    int open;
    int field; /* enum tui_form_field */
    int param, direction, ic;
    int curves; /* the curves' form (V): the second parameter and its range, no steps */
    tui_line from, to, steps;
    tui_form_defaults defaults;
    void *user;
} tui_form;

/* Open the form on req's values (the text fields selected). */
void tui_form_open(tui_form *f, const tui_sweep_req *req);
/* Open it as the curves' form (V): the fields parameter, from and to only (TF_TO is the last),
 * for the second parameter Q of the curves and its range. */
void tui_form_open_curves(tui_form *f, const tui_sweep_req *req);
/*
 * A key while the form is open. ↑ ↓ Tab move between fields; ← → choose on the parameter,
 * direction and initial-state fields and edit on the others; typing edits a number. Enter
 * checks every field: 1 with *out filled (the form closes), or -1 with a sentence in msg (the
 * form stays open, on the field at fault). Esc closes it: 2. Anything else: 0.
 */
typedef struct tui_form_keys {
    int up, down, enter, esc;
    tui_line_keys line; /* left, right, home, end, backspace, delete */
} tui_form_keys;
int tui_form_key(tui_form *f, int key, const tui_form_keys *k, tui_sweep_req *out, char *msg,
                 size_t len);

/* The keys every form shares (this one and the settings', tui_setform.h), for a form of count
 * fields: Esc closes (2); Enter runs check(form, out, msg, len), which closes it on 1 (its
 * result); up, down and Tab move between the fields, a text field (line(form, field), NULL for
 * a choice) opening with its text selected (0). -3 when key is none of these. */
typedef int (*tui_form_check)(void *form, void *out, char *msg, size_t len);
int tui_form_common(int *open, int *field, int count, int key, const tui_form_keys *k,
                    tui_form_check check, tui_line *(*line)(void *form, int field), void *form,
                    void *out, char *msg, size_t len);

#endif
