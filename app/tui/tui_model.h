/*
 * The explorer's screen model, kept apart from ncurses so it can be tested without a
 * terminal, in four parts: the layout of the panes (tui_layout.h), the UI state and the key
 * table (tui_ui.h, tui_keys.h), the braille canvas and axes (tui_canvas.h), and fixed-width
 * number and UTF-8 text formatting (tui_text.h).
 */
#ifndef CAPSULE_TUI_MODEL_H
#define CAPSULE_TUI_MODEL_H

#include "tui_canvas.h"
#include "tui_keys.h"
#include "tui_layout.h"
#include "tui_text.h"
#include "tui_ui.h"

#endif
