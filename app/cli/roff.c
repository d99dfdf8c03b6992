/*
 * Writing roff for man pages (man(7) macros): text escaped for roff (backslash, '-' as \- so
 * that options copy and paste, the apostrophe, a '.' at the start of a line, UTF-8 as
 * \[uXXXX]; a pair of backticks `...` becomes bold), macro lines, fonts, a synopsis in the
 * usual bold and italic, and a block of help text as --help lays it out turned into man items.
 */
#include "roff.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

/* One UTF-8 sequence at s as \[uXXXX]; returns the bytes used. */
static int put_utf8(roff *r, const unsigned char *s)
{
    unsigned cp;
    int n;
    if (s[0] >= 0xF0)
        cp = s[0] & 0x07u, n = 4;
    else if (s[0] >= 0xE0)
        cp = s[0] & 0x0Fu, n = 3;
    else
        cp = s[0] & 0x1Fu, n = 2;
    for (int k = 1; k < n; k++) {
        if ((s[k] & 0xC0) != 0x80) {
            fputc('?', r->f);
            return k;
        }
        cp = (cp << 6) | (s[k] & 0x3Fu);
    }
    fprintf(r->f, "\\[u%04X]", cp);
    return n;
}

/*
 * Write n bytes of text, escaped. fill: newlines become spaces (the text is re-filled by
 * roff) and leading blanks are dropped; otherwise lines are kept as they are (.nf blocks).
 */
void roff_put_n(roff *r, const char *text, size_t n, int fill)
{
    const unsigned char *s = (const unsigned char *)text, *end = s + n;
    int joined = 0; /* after a newline turned into a space: the indent goes too */
    while (s < end) {
        unsigned char c = *s;
        if (c == '\n' && fill) {
            c = ' ';
            if (joined) {
                s++;
                continue;
            }
            joined = 1;
        } else if (c == ' ' && joined) {
            s++;
            continue;
        } else {
            joined = 0;
        }
        if (r->bol && fill && c == ' ') {
            s++;
            continue;
        }
        if (r->bol && c == '.')
            fputs("\\&", r->f);
        r->bol = 0;
        if (c == '\n') {
            fputc('\n', r->f);
            r->bol = 1;
        } else if (c == '\\') {
            fputs("\\e", r->f);
        } else if (c == '-') {
            fputs("\\-", r->f);
        } else if (c == '\'') {
            fputs("\\(aq", r->f);
        } else if (c == '`') {
            fputs(r->bold ? "\\fR" : "\\fB", r->f);
            r->bold = !r->bold;
        } else if (c >= 0x80) {
            s += put_utf8(r, s);
            continue;
        } else {
            fputc(c, r->f);
        }
        s++;
    }
}

void roff_put(roff *r, const char *text, int fill)
{
    roff_put_n(r, text, strlen(text), fill);
}

/* A roff request or macro line ("SH", "NAME"), starting on a line of its own. */
void roff_req(roff *r, const char *macro, const char *arg)
{
    if (!r->bol)
        fputc('\n', r->f);
    fprintf(r->f, ".%s%s%s\n", macro, arg ? " " : "", arg ? arg : "");
    r->bol = 1;
    r->bold = 0;
}

void roff_endline(roff *r)
{
    if (!r->bol) {
        fputc('\n', r->f);
        r->bol = 1;
    }
}

/* Text in a font (B bold, I italic) and back to roman. */
void roff_font(roff *r, char ft, const char *text, size_t n)
{
    fprintf(r->f, "\\f%c", ft);
    r->bol = 0;
    roff_put_n(r, text, n, 1);
    fputs("\\fR", r->f);
}

/*
 * A usage line or an option's placeholder: options (-x, --name) bold, words in capitals
 * (FILE, NAME=VALUE) and "run options" italic; lower-case words bold when lower_literal
 * (choice values: dense|bisect), else italic; brackets, bars and commas roman.
 */
void roff_synopsis(roff *r, const char *s, int lower_literal)
{
    while (*s) {
        size_t n;
        if (*s == '-' && (s[1] == '-' || isalpha((unsigned char)s[1]))) {
            n = strcspn(s, " []|=");
            roff_font(r, 'B', s, n);
        } else if (isalnum((unsigned char)*s) || *s == '_') {
            n = 0;
            int upper = 1;
            while (isalnum((unsigned char)s[n]) || s[n] == '_' || s[n] == '.' ||
                   (s[n] == '=' && upper) || (s[n] == ':' && upper)) {
                upper &= !islower((unsigned char)s[n]);
                n++;
            }
            /* "run options", "sweep options": one italic phrase */
            int phrase = strncmp(s + n, " options", 8) == 0;
            if (phrase)
                n += 8;
            roff_font(r, upper || phrase || !lower_literal ? 'I' : 'B', s, n);
        } else {
            n = 1;
            roff_put_n(r, s, 1, 1);
        }
        s += n;
    }
}

/* The help text of an option, or any paragraph: re-filled. */
void roff_paragraph(roff *r, const char *text)
{
    roff_put(r, text, 1);
    roff_endline(r);
}

/* A block of text kept line by line, indented, such as a table --help prints. */
void roff_verbatim(roff *r, const char *text)
{
    if (!text || !*text)
        return;
    roff_req(r, "PP", NULL);
    roff_req(r, "RS", "4");
    roff_req(r, "nf", NULL);
    roff_put(r, text, 0);
    roff_endline(r);
    roff_req(r, "fi", NULL);
    roff_req(r, "RE", NULL);
}

/* A line of a help block: its text, length, indent and display width (UTF-8 aware). */
typedef struct hline {
    const char *s;
    size_t len;
    int indent;
} hline;

/* Byte offset of display column col in line l, or -1 past its end. */
static int col_byte(const hline *l, int col)
{
    int c = 0;
    for (size_t b = 0; b < l->len; b++) {
        if (((unsigned char)l->s[b] & 0xC0) == 0x80)
            continue;
        if (c++ == col)
            return (int)b;
    }
    return -1;
}

/* Whether the text after the indent has a gap of two blanks: a two-column line. */
static int gapped(const hline *l)
{
    for (size_t b = (size_t)l->indent + 1; b + 1 < l->len; b++)
        if (l->s[b] == ' ' && l->s[b + 1] == ' ' && l->s[b - 1] != ' ')
            return 1;
    return 0;
}

/* The column where the second column of every two-column line at indent m starts, or -1. */
static int second_column(const hline *ls, size_t n, int m)
{
    for (int c = m + 2; c < 60; c++) {
        int fits = 1, any = 0;
        for (size_t i = 0; i < n && fits; i++) {
            if (ls[i].indent != m || !gapped(&ls[i]))
                continue;
            int b = col_byte(&ls[i], c);
            fits = b >= 2 && ls[i].s[b] != ' ' && ls[i].s[b - 1] == ' ' && ls[i].s[b - 2] == ' ';
            any = 1;
        }
        if (fits && any)
            return c;
    }
    return -1;
}

/* An item's first column: an option (with its placeholder) or a name, then its text. */
static void tagged(roff *r, const char *tag, size_t tn, const char *text, size_t n)
{
    while (tn > 0 && tag[tn - 1] == ' ')
        tn--;
    roff_req(r, "TP", NULL);
    char t[160];
    snprintf(t, sizeof t, "%.*s", (int)tn, tag);
    if (t[0] == '-')
        roff_synopsis(r, t, 1);
    else
        roff_font(r, 'B', t, strlen(t));
    roff_endline(r);
    roff_put_n(r, text, n, 1);
    roff_endline(r);
}

/*
 * A block of help text as --help lays it out, as man items: lines at the least indent with
 * a second column become .TP items (the first column bold), deeper lines continue the item,
 * or, starting with '-', are its own options (nested items); other lines are paragraphs.
 * A block with no common second column is kept line by line.
 */
void roff_help_block(roff *r, const char *text)
{
    hline ls[256];
    size_t n = 0;
    int m = 1000;
    for (const char *p = text; *p && n < sizeof ls / sizeof ls[0];) {
        size_t len = strcspn(p, "\n");
        ls[n] = (hline){p, len, (int)strspn(p, " ")};
        if (ls[n].indent > 0 && (size_t)ls[n].indent < len && ls[n].indent < m)
            m = ls[n].indent;
        n++;
        p += len + (p[len] == '\n');
    }
    if (m == 1000) { /* nothing indented: one paragraph */
        roff_req(r, "PP", NULL);
        roff_paragraph(r, text);
        return;
    }
    int c = second_column(ls, n, m);
    if (c < 0) {
        roff_verbatim(r, text);
        return;
    }
    int para = 0, nested = 0;
    for (size_t i = 0; i < n; i++) {
        const hline *l = &ls[i];
        const char *t = l->s + l->indent;
        size_t tl = l->len - (size_t)l->indent;
        if (tl == 0)
            continue;
        if (l->indent > m && !gapped(l)) {
            roff_endline(r); /* continues the text before */
            roff_put_n(r, t, tl, 1);
            continue;
        }
        int item = l->indent == m && gapped(l);
        int sub = l->indent > m && t[0] == '-';
        if (!sub && nested) {
            roff_req(r, "RE", NULL);
            nested = 0;
        }
        if (item || sub) {
            if (sub && !nested) {
                roff_req(r, "RS", NULL);
                nested = 1;
            }
            int b = item ? col_byte(l, c) : -1;
            size_t tn = b > 0 ? (size_t)b - (size_t)l->indent : strcspn(t, " ");
            if (!item)
                for (size_t k = 0; k + 1 < tl; k++)
                    if (t[k] == ' ' && t[k + 1] == ' ') {
                        tn = k;
                        break;
                    }
            const char *d = t + tn;
            while (d < t + tl && *d == ' ')
                d++;
            tagged(r, t, tn, d, tl - (size_t)(d - t));
            para = 0;
        } else {
            if (!para)
                roff_req(r, "PP", NULL);
            para = 1;
            roff_put_n(r, t, tl, 1);
            roff_endline(r);
        }
    }
    if (nested)
        roff_req(r, "RE", NULL);
}

/* What a function printing help (help_tail, help_extra) writes, captured. */
void roff_help_fn(roff *r, void (*fn)(FILE *))
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f)
        return;
    fn(f);
    if (fclose(f) == 0)
        roff_help_block(r, buf);
    free(buf);
}
