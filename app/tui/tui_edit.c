/*
 * The one-line editor (tui_edit.h): a byte buffer with a cursor. A field opens with its text
 * selected; the first character typed replaces it, the first Backspace clears it, a motion
 * key keeps it and only drops the selection. Words for Ctrl-W are runs of non-blanks.
 */
#include "tui_edit.h"

#include <stdio.h>
#include <string.h>

void tui_line_set(tui_line *l, const char *s, int select)
{
    snprintf(l->text, sizeof l->text, "%s", s ? s : "");
    l->len = (int)strlen(l->text);
    l->cur = l->len;
    l->selected = select && l->len > 0;
    l->overflow = s && strlen(s) >= sizeof l->text;
}

static void erase(tui_line *l, int from, int to)
{
    if (from < 0)
        from = 0;
    if (to > l->len)
        to = l->len;
    if (to <= from)
        return;
    memmove(l->text + from, l->text + to, (size_t)(l->len - to + 1));
    l->len -= to - from;
    if (l->cur > to)
        l->cur -= to - from;
    else if (l->cur > from)
        l->cur = from;
}

int tui_line_key(tui_line *l, int key, const tui_line_keys *k, int (*ok)(int ch))
{
    int sel = l->selected;
    if (key == k->left || key == k->right || key == k->home || key == k->end || key == TL_CTRL_A ||
        key == TL_CTRL_E) {
        l->selected = 0;
        if (key == k->left && l->cur > 0 && !sel)
            l->cur--;
        else if (key == k->right && l->cur < l->len && !sel)
            l->cur++;
        else if (key == k->home || key == TL_CTRL_A || (sel && key == k->left))
            l->cur = 0;
        else if (key == k->end || key == TL_CTRL_E || (sel && key == k->right))
            l->cur = l->len;
        return 1;
    }
    if (sel && (key == k->bs || key == k->del || key == TL_CTRL_U || key == TL_CTRL_W ||
                key == TL_CTRL_K)) {
        tui_line_set(l, "", 0);
        return 1;
    }
    if (key == k->bs) {
        erase(l, l->cur - 1, l->cur);
        return 1;
    }
    if (key == k->del) {
        erase(l, l->cur, l->cur + 1);
        return 1;
    }
    if (key == TL_CTRL_U) {
        erase(l, 0, l->cur);
        return 1;
    }
    if (key == TL_CTRL_K) {
        erase(l, l->cur, l->len);
        return 1;
    }
    if (key == TL_CTRL_W) {
        int a = l->cur;
        while (a > 0 && l->text[a - 1] == ' ')
            a--;
        while (a > 0 && l->text[a - 1] != ' ')
            a--;
        erase(l, a, l->cur);
        return 1;
    }
    if (key >= 32 && key < 127 && (!ok || ok(key))) {
        if (sel)
            tui_line_set(l, "", 0);
        if (l->len < TUI_LINELEN - 1) {
            memmove(l->text + l->cur + 1, l->text + l->cur, (size_t)(l->len - l->cur + 1));
            l->text[l->cur++] = (char)key;
            l->len++;
        } else {
            l->overflow = 1;
        }
        return 1;
    }
    return 0;
}

void tui_line_trimmed(const tui_line *l, char *out, size_t len)
{
    int a = 0, b = l->len;
    while (a < b && (l->text[a] == ' ' || l->text[a] == '\t'))
        a++;
    while (b > a && (l->text[b - 1] == ' ' || l->text[b - 1] == '\t'))
        b--;
    snprintf(out, len, "%.*s", b - a, l->text + a);
}
