/*
 * The explorer's text helpers without a terminal: fixed-width numbers that line up on their
 * decimal point, UTF-8 display widths and clipping, and the ASCII stand-ins used without a
 * UTF-8 locale.
 */
#ifndef CAPSULE_TUI_TEXT_H
#define CAPSULE_TUI_TEXT_H

#include <stddef.h>

/*
 * Format v right-aligned in exactly width columns with `decimals` digits after the point, so
 * columns of numbers line up on the point; falls back to fewer decimals, then to %e, when it
 * would not fit. Returns buf.
 */
char *tui_fmt_fixed(char *buf, size_t len, double v, int width, int decimals);
/* Format v with sig significant digits in at most width columns (%g style, no jitter of width
 * in the common range). */
char *tui_fmt_short(char *buf, size_t len, double v, int width);
/* v in at most 4 significant digits, an exponent without its zeros ("1e-9", "2.5e6", "0.82"):
 * a label under a narrow bar (issue 23.8: "ω 1e-0" for 1e-09). Returns buf. */
char *tui_fmt_compact(char *buf, size_t len, double v);
/* Display width of a UTF-8 string (every code point one column, combining marks none). */
int tui_utf8_width(const char *s);
/* Copy s into out, replacing the non-ASCII characters the program uses by ASCII ones. */
void tui_ascii(const char *s, char *out, size_t len);
/* Copy at most `cols` display columns of s into out (UTF-8 aware); returns columns copied. */
int tui_utf8_clip(const char *s, int cols, char *out, size_t len);

#endif
