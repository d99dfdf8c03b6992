/*
 * The help overlay (?), `capsule tui --help` and the key bar, made from the key table
 * (tui_keys.h). The help lines are built from the entries once, on first use: a 16-column key
 * label, then the text, a '\n' in it continuing under the text; entries without a label share
 * the line above. The key bar takes the entries' bar items in table order while they fit, and
 * always the right-end ones.
 */
#include "tui_keys.h"
#include "tui_text.h"

#include <stdio.h>
#include <string.h>

/* Under the keys in the help: what the screen shows. */
static const char *const notes[] = {
    "τ = ω_n t, T = 2π/ω, ′ = d/dτ; Poincaré points at τ = nT; averages: 50 T.",
};

#define HELP_MAX   40
#define HELP_WIDTH 160
#define LABEL_COLS 16

/* Append one line to the help; returns the new count. */
static size_t help_add(char (*text)[HELP_WIDTH], size_t n, const char *label, const char *s,
                       size_t len)
{
    if (n >= HELP_MAX)
        return n;
    int pad = LABEL_COLS - tui_utf8_width(label);
    snprintf(text[n], HELP_WIDTH, "%s%*s%.*s", label, pad > 1 ? pad : 1, "", (int)len, s);
    return n + 1;
}

const char *const *tui_help_lines(size_t *n)
{
    static char text[HELP_MAX][HELP_WIDTH];
    static const char *lines[HELP_MAX];
    static size_t count;
    if (count == 0) {
        size_t nb;
        const tui_binding *bindings = tui_bindings(&nb);
        snprintf(text[count++], HELP_WIDTH, "KEYS");
        for (size_t i = 0; i < nb; i++) {
            const tui_binding *b = &bindings[i];
            if (!b->label)
                continue;
            const char *s = b->help ? b->help : "", *label = b->label;
            for (;;) {
                const char *e = strchr(s, '\n');
                size_t len = e ? (size_t)(e - s) : strlen(s);
                count = help_add(text, count, label, s, len);
                label = "";
                if (!e)
                    break;
                s = e + 1;
            }
        }
        for (size_t i = 0; i < sizeof notes / sizeof notes[0] && count < HELP_MAX; i++)
            snprintf(text[count++], HELP_WIDTH, "%s", notes[i]);
        for (size_t i = 0; i < count; i++)
            lines[i] = text[i];
    }
    *n = count;
    return lines;
}

static int shown_width(const char *s, int ascii)
{
    if (!ascii)
        return tui_utf8_width(s);
    char a[256];
    tui_ascii(s, a, sizeof a);
    return (int)strlen(a);
}

void tui_keys_bar(int width, int ascii, char *out, size_t len)
{
    size_t nb;
    const tui_binding *bindings = tui_bindings(&nb);
    char tail[128] = "";
    for (size_t i = 0; i < nb; i++)
        if (bindings[i].bar && (bindings[i].flags & TB_BAR_END)) {
            if (tail[0])
                strncat(tail, "  ", sizeof tail - strlen(tail) - 1);
            strncat(tail, bindings[i].bar, sizeof tail - strlen(tail) - 1);
        }
    int w = 1, tw = shown_width(tail, ascii);
    snprintf(out, len, " ");
    for (size_t i = 0; i < nb; i++) {
        const tui_binding *b = &bindings[i];
        if (!b->bar || (b->flags & TB_BAR_END))
            continue;
        int iw = shown_width(b->bar, ascii) + 2;
        if (w + iw + tw > width)
            break;
        strncat(out, b->bar, len - strlen(out) - 1);
        strncat(out, "  ", len - strlen(out) - 1);
        w += iw;
    }
    strncat(out, tail, len - strlen(out) - 1);
}
