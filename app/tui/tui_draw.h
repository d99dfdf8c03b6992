/*
 * The explorer's screen on ncurses (tui_draw.c): it puts the screen together (frame, title,
 * parameter panel, status line, key bar, help overlay) from the panes (tui_panes.h) and the
 * drawing primitives (tui_paint.h), and sets up the colours.
 */
#ifndef CAPSULE_TUI_DRAW_H
#define CAPSULE_TUI_DRAW_H

#include <stddef.h>

#include "tui_app.h"

/* Colours (when the terminal has them): the CP_* pairs, Okabe-Ito with 256 colours. */
void tui_init_colors(explorer *ex);
/* The whole screen, from the explorer's state and records. */
void tui_draw(explorer *ex);
/* The status line's numbers, joined and cut to width (also the export's caption). */
void tui_status_text(explorer *ex, const tui_stats *st, int width, char *out, size_t len);

#endif
