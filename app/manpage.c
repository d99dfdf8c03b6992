/*
 * capsule manpage (hidden): print the man page capsule(1) in roff, made from the same tables
 * as --help, so that the two cannot drift apart: every listed command (app/commands.c) with
 * its usage, its paragraph and its options; the option groups several commands share (the run
 * options, the sweep options) once, in their own section; the methods (stepper table), the
 * parameters (core/params.c's table: name, symbol, unit, default, range); then the files,
 * environment, exit status and examples. A command without option tables yet appears with its
 * own --help text, verbatim.
 *
 * Text goes through one writer that escapes for roff: backslash, '-' (as \- so that options
 * copy and paste), the apostrophe, a '.' at the start of a line, UTF-8 (as \[uXXXX]); a pair
 * of backticks `...` becomes bold. The build runs this into build/capsule.1 with HOME and
 * XDG_DATA_HOME neutral, so the page does not name the builder's home.
 */
#include "cli.h"
#include "commands.h"
#include "stepper.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef PRESET_DIR
#define PRESET_DIR "/usr/local/share/capsule/presets"
#endif

typedef struct roff {
    FILE *f;
    int bol;  /* at the beginning of an output line */
    int bold; /* inside `...` */
} roff;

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
static void put_n(roff *r, const char *text, size_t n, int fill)
{
    const unsigned char *s = (const unsigned char *)text, *end = s + n;
    while (s < end) {
        unsigned char c = *s;
        if (c == '\n' && fill)
            c = ' ';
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

static void put(roff *r, const char *text, int fill)
{
    put_n(r, text, strlen(text), fill);
}

/* A roff request or macro line ("SH", "NAME"), starting on a line of its own. */
static void req(roff *r, const char *macro, const char *arg)
{
    if (!r->bol)
        fputc('\n', r->f);
    fprintf(r->f, ".%s%s%s\n", macro, arg ? " " : "", arg ? arg : "");
    r->bol = 1;
    r->bold = 0;
}

static void endline(roff *r)
{
    if (!r->bol) {
        fputc('\n', r->f);
        r->bol = 1;
    }
}

/* Text in a font (B bold, I italic) and back to roman. */
static void font(roff *r, char ft, const char *text, size_t n)
{
    fprintf(r->f, "\\f%c", ft);
    r->bol = 0;
    put_n(r, text, n, 1);
    fputs("\\fR", r->f);
}

/*
 * A usage line or an option's placeholder: options (-x, --name) bold, words in capitals
 * (FILE, NAME=VALUE) and "run options" italic; lower-case words bold when lower_literal
 * (choice values: dense|bisect), else italic; brackets, bars and commas roman.
 */
static void put_synopsis(roff *r, const char *s, int lower_literal)
{
    while (*s) {
        size_t n;
        if (*s == '-' && (s[1] == '-' || isalpha((unsigned char)s[1]))) {
            n = strcspn(s, " []|=");
            font(r, 'B', s, n);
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
            font(r, upper || phrase || !lower_literal ? 'I' : 'B', s, n);
        } else {
            n = 1;
            put_n(r, s, 1, 1);
        }
        s += n;
    }
}

/* The help text of an option, or any paragraph: re-filled. */
static void paragraph(roff *r, const char *text)
{
    put(r, text, 1);
    endline(r);
}

/* A block of text kept line by line, indented, such as a table --help prints. */
static void verbatim(roff *r, const char *text)
{
    if (!text || !*text)
        return;
    req(r, "PP", NULL);
    req(r, "RS", "4");
    req(r, "nf", NULL);
    put(r, text, 0);
    endline(r);
    req(r, "fi", NULL);
    req(r, "RE", NULL);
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
    req(r, "TP", NULL);
    char t[160];
    snprintf(t, sizeof t, "%.*s", (int)tn, tag);
    if (t[0] == '-')
        put_synopsis(r, t, 1);
    else
        font(r, 'B', t, strlen(t));
    endline(r);
    put_n(r, text, n, 1);
    endline(r);
}

/*
 * A block of help text as --help lays it out, as man items: lines at the least indent with
 * a second column become .TP items (the first column bold), deeper lines continue the item,
 * or, starting with '-', are its own options (nested items); other lines are paragraphs.
 * A block with no common second column is kept line by line.
 */
static void help_block(roff *r, const char *text)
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
        req(r, "PP", NULL);
        paragraph(r, text);
        return;
    }
    int c = second_column(ls, n, m);
    if (c < 0) {
        verbatim(r, text);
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
            endline(r); /* continues the text before */
            put_n(r, t, tl, 1);
            continue;
        }
        int item = l->indent == m && gapped(l);
        int sub = l->indent > m && t[0] == '-';
        if (!sub && nested) {
            req(r, "RE", NULL);
            nested = 0;
        }
        if (item || sub) {
            if (sub && !nested) {
                req(r, "RS", NULL);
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
                req(r, "PP", NULL);
            para = 1;
            put_n(r, t, tl, 1);
            endline(r);
        }
    }
    if (nested)
        req(r, "RE", NULL);
}

/* What a function printing help (help_tail, help_extra) writes, captured. */
static void help_fn(roff *r, void (*fn)(FILE *))
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f)
        return;
    fn(f);
    if (fclose(f) == 0)
        help_block(r, buf);
    free(buf);
}

static void option_item(roff *r, const opt_spec *s)
{
    req(r, "TP", NULL);
    if (s->shortname) {
        fprintf(r->f, "\\fB\\-%c\\fR, ", s->shortname);
        r->bol = 0;
    }
    font(r, 'B', "--", 2);
    font(r, 'B', s->name, strlen(s->name));
    const char *arg = s->arg ? s->arg : s->type == OPT_CHOICE ? s->choices : NULL;
    if (arg) {
        fputc(' ', r->f);
        put_synopsis(r, arg, 1);
    }
    endline(r);
    paragraph(r, s->help ? s->help : "");
}

static void option_list(roff *r, const opt_spec *specs)
{
    for (const opt_spec *s = specs; s->name; s++)
        option_item(r, s);
}

/* Groups whose specs more than one listed command takes: they get a section of their own. */
static int shared_group(const opt_spec *specs)
{
    int users = 0;
    for (size_t i = 0; i < commands_count(); i++) {
        const cmd_entry *c = commands_at(i);
        for (const opt_group *g = c->groups; g && g->specs; g++)
            users += g->specs == specs;
    }
    return users > 1;
}

static void section_name(const char *title, char *buf, size_t len)
{
    size_t k = 0;
    for (; title[k] && k + 1 < len; k++)
        buf[k] = (char)toupper((unsigned char)title[k]);
    buf[k] = '\0';
}

/*
 * The usage of c (what --help prints after "usage: capsule "): a line that starts with
 * "capsule" is another form of the command, any other line continues the one before.
 */
static void usage_lines(roff *r, const cmd_entry *c)
{
    const char *u = c->usage ? c->usage : c->name;
    req(r, "PP", NULL);
    for (int first = 1; *u; first = 0) {
        while (*u == ' ')
            u++;
        size_t n = strcspn(u, "\n");
        char line[512];
        snprintf(line, sizeof line, "%.*s", (int)n, u);
        const char *rest = line;
        if (first || strncmp(line, "capsule ", 8) == 0) {
            if (!first)
                req(r, "br", NULL);
            if (!first)
                rest += 8;
            size_t w = strcspn(rest, " ");
            font(r, 'B', "capsule ", 8);
            font(r, 'B', rest, w);
            rest += w;
        } /* else the newline before is the space */
        put_synopsis(r, rest, 0);
        endline(r);
        u += n;
        if (*u == '\n')
            u++;
    }
}

static void command_section(roff *r, const cmd_entry *c)
{
    req(r, "SS", c->name);
    if (!c->groups && !c->usage) {
        /* no tables yet: the command's own --help */
        req(r, "PP", NULL);
        paragraph(r, c->summary);
        char *text = commands_help_text(c);
        verbatim(r, text);
        free(text);
        return;
    }
    usage_lines(r, c);
    req(r, "PP", NULL);
    paragraph(r, c->about ? c->about : c->summary);
    for (const opt_group *g = c->groups; g && g->specs; g++) {
        if (g->title && shared_group(g->specs)) {
            char sec[64];
            section_name(g->title, sec, sizeof sec);
            char title[64];
            snprintf(title, sizeof title, "%s", g->title);
            title[0] = (char)tolower((unsigned char)title[0]);
            req(r, "PP", NULL);
            put(r, "It also takes the ", 1);
            font(r, 'I', title, strlen(title));
            put(r, " (", 1);
            font(r, 'B', sec, strlen(sec));
            put(r, " below).", 1);
            endline(r);
            continue;
        }
        if (g->title) {
            req(r, "PP", NULL);
            font(r, 'I', g->title, strlen(g->title));
            put(r, ":", 1);
            endline(r);
        }
        option_list(r, g->specs);
        if (g->help_extra && g->help_extra != cli_run_help_extra)
            help_fn(r, g->help_extra);
    }
    if (c->help_tail)
        help_fn(r, c->help_tail);
}

/* The sections of the shared groups, in the order the commands first take them. */
static void shared_sections(roff *r)
{
    const opt_spec *done[16];
    size_t ndone = 0;
    for (size_t i = 0; i < commands_count(); i++) {
        for (const opt_group *g = commands_at(i)->groups; g && g->specs; g++) {
            if (!g->title || !shared_group(g->specs))
                continue;
            size_t k = 0;
            while (k < ndone && done[k] != g->specs)
                k++;
            if (k < ndone || ndone == sizeof done / sizeof done[0])
                continue;
            done[ndone++] = g->specs;
            char sec[64];
            section_name(g->title, sec, sizeof sec);
            req(r, "SH", sec);
            put(r, "Taken by", 1);
            int first = 1;
            for (size_t j = 0; j < commands_count(); j++) {
                const cmd_entry *c = commands_at(j);
                for (const opt_group *h = c->groups; h && h->specs; h++)
                    if (h->specs == g->specs) {
                        put(r, first ? " " : ", ", 1);
                        font(r, 'B', c->name, strlen(c->name));
                        first = 0;
                    }
            }
            put(r, ".", 1);
            endline(r);
            option_list(r, g->specs);
            if (g->help_extra && g->help_extra != cli_run_help_extra)
                help_fn(r, g->help_extra);
        }
    }
}

static void methods_section(roff *r)
{
    req(r, "SH", "METHODS");
    paragraph(r, "The integrators --method names (core/stepper.c):");
    for (size_t k = 0; k < stepper_count(); k++) {
        const stepper_type *m = stepper_at(k);
        req(r, "TP", NULL);
        font(r, 'B', m->name, strlen(m->name));
        endline(r);
        paragraph(r, m->help);
    }
}

static void num(char *buf, size_t len, double v)
{
    if (isinf(v))
        snprintf(buf, len, "%sinf", v < 0 ? "-" : "");
    else
        snprintf(buf, len, "%g", v);
}

static void range_text(const param_info *e, char *buf, size_t len)
{
    char lo[32], hi[32];
    num(lo, sizeof lo, e->min);
    num(hi, sizeof hi, e->max);
    if (isinf(e->min) && isinf(e->max))
        snprintf(buf, len, "any finite value");
    else if (isinf(e->max))
        snprintf(buf, len, "%s %s", e->min_open ? ">" : ">=", lo);
    else
        snprintf(buf, len, "%s%s, %s%s", e->min_open ? "(" : "[", lo, hi, e->max_open ? ")" : "]");
}

static void params_section(roff *r)
{
    static const char *const kinds[] = {
        [PK_DIMLESS] = "Dimensionless parameters (paper Eq. 7; MODEL.md 1)",
        [PK_DIMENSIONAL] = "Dimensional parameters: setting one sets its dimensionless one",
        [PK_PHYSICAL] = "The physical base",
        [PK_INITIAL] = "The initial state at tau = 0",
        [PK_CHOICE] = "Model choices"};
    req(r, "SH", "PARAMETERS");
    paragraph(r, "What --set NAME=VALUE and a preset's keys set (core/params.c). The defaults are "
                 "the paper's Table 1 PS1.");
    capsule_params p;
    params_default(&p);
    int kind = -1;
    for (size_t k = 0; k < params_count(); k++) {
        const param_info *e = params_info(k);
        if (e->kind != kind) {
            kind = e->kind;
            req(r, "SS", NULL);
            put(r, kind >= 0 && kind <= PK_CHOICE ? kinds[kind] : "Other", 1);
            endline(r);
        }
        req(r, "TP", NULL);
        font(r, 'B', e->name, strlen(e->name));
        if (strcmp(e->symbol, e->name) != 0 || strcmp(e->unit, "-") != 0) {
            put(r, " (", 1);
            if (strcmp(e->symbol, e->name) != 0)
                put(r, e->symbol, 1);
            if (strcmp(e->symbol, e->name) != 0 && strcmp(e->unit, "-") != 0)
                put(r, ", ", 1);
            if (strcmp(e->unit, "-") != 0)
                put(r, e->unit, 1);
            put(r, ")", 1);
        }
        endline(r);
        char val[64], text[512], range[96];
        if (e->kind == PK_CHOICE)
            params_format(&p, (int)k, val, sizeof val);
        else
            snprintf(val, sizeof val, "%.6g", params_get(&p, (int)k));
        if (e->kind == PK_CHOICE) {
            snprintf(text, sizeof text, "%s: %s. Default %s.", e->help, e->choices, val);
        } else {
            range_text(e, range, sizeof range);
            snprintf(text, sizeof text, "%s. Default %s; %s.", e->help, val, range);
        }
        /* the help's first letter in capitals: it starts a sentence here */
        text[0] = (char)toupper((unsigned char)text[0]);
        paragraph(r, text);
    }
}

static void item(roff *r, const char *tag, char ft, const char *text)
{
    req(r, "TP", NULL);
    font(r, ft, tag, strlen(tag));
    endline(r);
    paragraph(r, text);
}

static void files_env_exit(roff *r)
{
    req(r, "SH", "FILES");
    paragraph(r, "A preset NAME is NAME.ini in the first of these directories that has it (after "
                 "CAPSULE_PRESET_DIR); `capsule presets --paths` shows which file each comes "
                 "from.");
    item(r, "BINDIR/../presets", 'I',
         "Beside the directory of the binary: the source tree's presets/ when capsule runs from "
         "its build directory.");
    item(r, "BINDIR/../share/capsule/presets", 'I',
         "The shipped presets of an installed capsule, found from the binary's own path "
         "(/proc/self/exe), so that an installation under any PREFIX, or staged under DESTDIR, "
         "finds them: /usr/share/capsule/presets for /usr/bin/capsule. Searched when the "
         "previous directory does not exist.");
    item(r, PRESET_DIR, 'I', "Where this build was configured to be installed (PREFIX).");
    item(r, "~/.local/share/capsule/presets", 'I',
         "Your own presets ($XDG_DATA_HOME/capsule/presets when XDG_DATA_HOME is set): what "
         "`capsule run --save-preset NAME` and the explorer's w key write.");
    req(r, "SH", "ENVIRONMENT");
    item(r, "CAPSULE_PRESET_DIR", 'B', "A directory of presets searched before all others.");
    item(r, "XDG_DATA_HOME", 'B',
         "If set to an absolute path, your own presets are in $XDG_DATA_HOME/capsule/presets.");
    item(r, "HOME", 'B', "Otherwise they are in $HOME/.local/share/capsule/presets.");
    item(r, "NO_COLOR", 'B', "If set, the explorer draws without colours (as with --mono).");
    item(r, "LC_ALL, LC_CTYPE, LANG", 'B',
         "In a UTF-8 locale the explorer draws with box lines and braille plots; otherwise in "
         "ASCII.");
    req(r, "SH", "EXIT STATUS");
    item(r, "0", 'B', "Success.");
    item(r, "1", 'B',
         "The run stopped (lift-off N <= 0, a vanishing slip determinant, divergence; the "
         "message names the tau), or a file could not be written.");
    item(r, "2", 'B', "Bad usage or input: the message names the option and the text.");
}

static void examples(roff *r)
{
    static const char *const ex[][2] = {
        {"capsule run --set nu=1.3", "Table 2 PS2 at nu = 1.3: the steady state."},
        {"capsule run --set k=0.3 --set Omega=9 --json",
         "Dimensional parameters convert to the dimensionless ones."},
        {"capsule sweep --param rho --from 0.1 --to 1.5 --steps 200 \\\n"
         "    --ic follow --direction both",
         "Follow the attractor up and down in rho (hysteresis)."},
        {"capsule figure bifurcation --preset table2-ps2 -o fig8.pdf",
         "The paper's Fig. 8 as a PDF."},
        {"capsule map --x rho:0.5:1.2:100 --y nu:0.01:5.1:100 \\\n"
         "    --csv map.csv --png map.png",
         "The average progression over a grid of two parameters."},
        {"capsule report -o report", "Every figure of the paper, with an index."},
        {"capsule tui --preset table1-ps1", "The live explorer."},
    };
    req(r, "SH", "EXAMPLES");
    for (size_t k = 0; k < sizeof ex / sizeof ex[0]; k++) {
        req(r, "PP", NULL);
        paragraph(r, ex[k][1]);
        req(r, "PP", NULL);
        req(r, "RS", "4");
        req(r, "EX", NULL);
        put(r, ex[k][0], 0);
        endline(r);
        req(r, "EE", NULL);
        req(r, "RE", NULL);
    }
}

static int man_exec(int argc, char **argv)
{
    (void)argv;
    if (argc > 1) {
        cli_error("manpage takes no arguments (it prints capsule(1) in roff)");
        return EXIT_USAGE;
    }
    /* the page must not name the home directory of whoever builds it */
    setenv("HOME", "~", 1);
    unsetenv("XDG_DATA_HOME");
    roff r = {stdout, 1, 0};
    fputs(".\\\" capsule(1), generated by `capsule manpage` from the command and option\n"
          ".\\\" tables (app/commands.c, app/cmd_*.c, core/params.c): do not edit.\n",
          r.f);
    fprintf(r.f, ".TH CAPSULE 1 \"%s\" \"capsule %s\" \"User Commands\"\n", version_date(),
            version_string());
    /* no hyphenation (option names and paths stay whole), ragged right */
    fputs(".nh\n.ad l\n", r.f);
    req(&r, "SH", "NAME");
    paragraph(&r, "capsule - the vibro-driven capsule robot of Liu, Yu & Cang (2018), with exact "
                  "stick-slip events");
    req(&r, "SH", "SYNOPSIS");
    fputs(".B capsule\n.I command\n.RI [ options ]\n.br\n.B capsule\n.I command\n.B \\-\\-help\n"
          ".br\n.B capsule \\-\\-version\n",
          r.f);
    req(&r, "SH", "DESCRIPTION");
    paragraph(&r, "capsule simulates the capsule robot of Liu, Yu & Cang, \"On the dynamics of a "
                  "vibro-driven capsule system\" (Arch. Appl. Mech. 2018): a capsule that crawls "
                  "along a surface, driven only by a pendulum swinging inside it, held back and "
                  "let go by dry friction. The model is integrated with exact stick-slip events "
                  "(no smoothing of Sign).");
    req(&r, "PP", NULL);
    paragraph(&r, "Each command below has --help. Options may come in any order, as --name "
                  "value or --name=value; a long option may be shortened to a unique prefix. "
                  "With no command on a terminal, capsule starts the explorer (capsule tui).");
    req(&r, "SH", "COMMANDS");
    for (size_t i = 0; i < commands_count(); i++)
        command_section(&r, commands_at(i));
    shared_sections(&r);
    methods_section(&r);
    params_section(&r);
    files_env_exit(&r);
    examples(&r);
    req(&r, "SH", "SEE ALSO");
    paragraph(&r, "Y. Liu, J. Yu, S. Cang, \"On the dynamics of a vibro-driven capsule system\", "
                  "Archive of Applied Mechanics 88 (2018).");
    fflush(stdout);
    return ferror(stdout) ? EXIT_FAIL : EXIT_OK;
}

const cmd_entry cmd_manpage_entry = {
    .name = "manpage", .summary = "print the man page capsule(1) in roff", .exec = man_exec};
