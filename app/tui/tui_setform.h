/*
 * The explorer's settings form (m), without a terminal: the integration method, its tolerance
 * (adaptive methods) or step (fixed ones), and the transient and recorded periods of the sweeps
 * and basins ("auto": until the Poincare map has converged, as capsule sweep does without
 * --transient). Each number is checked against the command line's own option range, with its
 * sentence (core/parse.h), so the form takes what `--tol`, `--dt`, `--transient` and `--periods`
 * take.
 */
#ifndef CAPSULE_TUI_SETFORM_H
#define CAPSULE_TUI_SETFORM_H

#include <stddef.h>

#include "stepper.h"
#include "tui_edit.h"
#include "tui_form.h"

/* What the settings are. */
typedef struct tui_settings {
    const stepper_type *method;
    double tol;    /* adaptive methods */
    double dt;     /* fixed-step methods; 0: T/1000 */
    int transient; /* per swept value; -1: auto (until converged, the fixed 100 as fallback) */
    int periods;   /* recorded per swept value */
} tui_settings;

enum tui_set_field { TS_METHOD, TS_TOL, TS_DT, TS_TRANSIENT, TS_PERIODS, TS_COUNT };

typedef struct tui_setform {
    int open;
    int field;  /* enum tui_set_field */
    int method; /* index in the stepper registry */
    tui_line tol, dt, transient, periods;
} tui_setform;

/* Open the form on s's values (text fields selected). */
void tui_setform_open(tui_setform *f, const tui_settings *s);
/* A key while open (the sweep form's keys, tui_form.h): ↑ ↓ Tab between fields, ← → choose
 * the method, typing edits a number. Enter checks: 1 with *out filled (closed), or -1 with the
 * command line's sentence in msg (open, on the field at fault); Esc closes: 2; else 0. */
int tui_setform_key(tui_setform *f, int key, const tui_form_keys *k, tui_settings *out, char *msg,
                    size_t len);
/* The text field of field k, NULL for the method. */
const tui_line *tui_setform_line(const tui_setform *f, int k);

#endif
