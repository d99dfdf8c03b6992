/*
 * A one-line text editor for the explorer's value field, name prompt and sweep form, without
 * a terminal: the text, a cursor, and "all selected" (a field opens with its old text
 * selected, so typing replaces it). The usual line-editing keys: Left, Right, Home / Ctrl-A,
 * End / Ctrl-E, Backspace, Delete, Ctrl-U (to the start), Ctrl-K (to the end), Ctrl-W (the
 * word before the cursor).
 */
#ifndef CAPSULE_TUI_EDIT_H
#define CAPSULE_TUI_EDIT_H

#include <stddef.h>

#define TUI_LINELEN 400

typedef struct tui_line {
    char text[TUI_LINELEN];
    int len;      /* bytes (the editor takes ASCII only) */
    int cur;      /* cursor: 0..len */
    int selected; /* the whole text is selected: a character replaces it, Backspace clears it */
    int overflow; /* a character was typed that did not fit: the text is not what was typed */
} tui_line;

/* Control keys the editor knows (their code points). */
enum { TL_CTRL_A = 1, TL_CTRL_E = 5, TL_CTRL_K = 11, TL_CTRL_U = 21, TL_CTRL_W = 23 };

/* Set the text (cut to fit), the cursor at its end; select: all of it selected. */
void tui_line_set(tui_line *l, const char *s, int select);
/* An editing key: 1 if it was one (l changed or the cursor moved), 0 if not (Enter, Esc, ...).
 * ok, when not NULL, says which characters may be typed. left, right, home, end, bs, del are
 * the caller's codes for those keys. */
typedef struct tui_line_keys {
    int left, right, home, end, bs, del;
} tui_line_keys;
int tui_line_key(tui_line *l, int key, const tui_line_keys *k, int (*ok)(int ch));
/* The text without leading and trailing blanks. */
void tui_line_trimmed(const tui_line *l, char *out, size_t len);

#endif
