/*
 * capsule manpage (hidden): print the man page capsule(1) in roff, made from the same tables
 * as --help, so that the two cannot drift apart: every listed command (app/cmd/commands.c) with
 * its usage, its paragraph and its options; the option groups several commands share (the run
 * options, the sweep options) once, in their own section; the methods (stepper table), the
 * parameters (core/params.c's table: name, symbol, unit, default, range); then the files,
 * environment, exit status and examples. A command without option tables yet appears with its
 * own --help text, verbatim.
 *
 * Text goes through app/cli/roff.c, which escapes it. The build runs this into build/capsule.1
 * with HOME and XDG_DATA_HOME neutral, so the page does not name the builder's home.
 */
#include "cli.h"
#include "commands.h"
#include "roff.h"
#include "stepper.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef PRESET_DIR
#define PRESET_DIR "/usr/local/share/capsule/presets"
#endif

static void option_item(roff *r, const opt_spec *s)
{
    roff_req(r, "TP", NULL);
    if (s->shortname) {
        fprintf(r->f, "\\fB\\-%c\\fR, ", s->shortname);
        r->bol = 0;
    }
    roff_font(r, 'B', "--", 2);
    roff_font(r, 'B', s->name, strlen(s->name));
    const char *arg = s->arg ? s->arg : s->type == OPT_CHOICE ? s->choices : NULL;
    if (arg) {
        fputc(' ', r->f);
        roff_synopsis(r, arg, 1);
    }
    roff_endline(r);
    roff_paragraph(r, s->help ? s->help : "");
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
    roff_req(r, "PP", NULL);
    for (int first = 1; *u; first = 0) {
        while (*u == ' ')
            u++;
        size_t n = strcspn(u, "\n");
        char line[512];
        snprintf(line, sizeof line, "%.*s", (int)n, u);
        const char *rest = line;
        if (first || strncmp(line, "capsule ", 8) == 0) {
            if (!first)
                roff_req(r, "br", NULL);
            if (!first)
                rest += 8;
            size_t w = strcspn(rest, " ");
            roff_font(r, 'B', "capsule ", 8);
            roff_font(r, 'B', rest, w);
            rest += w;
        } /* else the newline before is the space */
        roff_synopsis(r, rest, 0);
        roff_endline(r);
        u += n;
        if (*u == '\n')
            u++;
    }
}

static void command_section(roff *r, const cmd_entry *c)
{
    roff_req(r, "SS", c->name);
    if (!c->groups && !c->usage) {
        /* no tables yet: the command's own --help */
        roff_req(r, "PP", NULL);
        roff_paragraph(r, c->summary);
        char *text = commands_help_text(c);
        roff_verbatim(r, text);
        free(text);
        return;
    }
    usage_lines(r, c);
    roff_req(r, "PP", NULL);
    roff_paragraph(r, c->about ? c->about : c->summary);
    for (const opt_group *g = c->groups; g && g->specs; g++) {
        if (g->title && shared_group(g->specs)) {
            char sec[64];
            section_name(g->title, sec, sizeof sec);
            char title[64];
            snprintf(title, sizeof title, "%s", g->title);
            title[0] = (char)tolower((unsigned char)title[0]);
            roff_req(r, "PP", NULL);
            roff_put(r, "It also takes the ", 1);
            roff_font(r, 'I', title, strlen(title));
            roff_put(r, " (", 1);
            roff_font(r, 'B', sec, strlen(sec));
            roff_put(r, " below).", 1);
            roff_endline(r);
            continue;
        }
        if (g->title) {
            roff_req(r, "PP", NULL);
            roff_font(r, 'I', g->title, strlen(g->title));
            roff_put(r, ":", 1);
            roff_endline(r);
        }
        option_list(r, g->specs);
        if (g->help_extra && g->help_extra != cli_run_help_extra)
            roff_help_fn(r, g->help_extra);
    }
    if (c->help_tail)
        roff_help_fn(r, c->help_tail);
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
            roff_req(r, "SH", sec);
            roff_put(r, "Taken by", 1);
            int first = 1;
            for (size_t j = 0; j < commands_count(); j++) {
                const cmd_entry *c = commands_at(j);
                for (const opt_group *h = c->groups; h && h->specs; h++)
                    if (h->specs == g->specs) {
                        roff_put(r, first ? " " : ", ", 1);
                        roff_font(r, 'B', c->name, strlen(c->name));
                        first = 0;
                    }
            }
            roff_put(r, ".", 1);
            roff_endline(r);
            option_list(r, g->specs);
            if (g->help_extra && g->help_extra != cli_run_help_extra)
                roff_help_fn(r, g->help_extra);
        }
    }
}

static void methods_section(roff *r)
{
    roff_req(r, "SH", "METHODS");
    roff_paragraph(r, "The integrators --method names (core/stepper.c):");
    for (size_t k = 0; k < stepper_count(); k++) {
        const stepper_type *m = stepper_at(k);
        roff_req(r, "TP", NULL);
        roff_font(r, 'B', m->name, strlen(m->name));
        roff_endline(r);
        roff_paragraph(r, m->help);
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
        [PK_DIMLESS] = "Dimensionless parameters (paper Eq. 7; docs/MODEL.md 1)",
        [PK_DIMENSIONAL] = "Dimensional parameters: setting one sets its dimensionless one",
        [PK_PHYSICAL] = "The physical base",
        [PK_INITIAL] = "The initial state at tau = 0",
        [PK_CHOICE] = "Model choices"};
    roff_req(r, "SH", "PARAMETERS");
    roff_paragraph(
        r, "What --set NAME=VALUE and a preset's keys set (core/params.c). The defaults are "
           "the paper's Table 1 PS1.");
    capsule_params p;
    params_default(&p);
    int kind = -1;
    for (size_t k = 0; k < params_count(); k++) {
        const param_info *e = params_info(k);
        if (e->kind != kind) {
            kind = e->kind;
            roff_req(r, "SS", NULL);
            roff_put(r, kind >= 0 && kind <= PK_CHOICE ? kinds[kind] : "Other", 1);
            roff_endline(r);
        }
        roff_req(r, "TP", NULL);
        roff_font(r, 'B', e->name, strlen(e->name));
        if (strcmp(e->symbol, e->name) != 0 || strcmp(e->unit, "-") != 0) {
            roff_put(r, " (", 1);
            if (strcmp(e->symbol, e->name) != 0)
                roff_put(r, e->symbol, 1);
            if (strcmp(e->symbol, e->name) != 0 && strcmp(e->unit, "-") != 0)
                roff_put(r, ", ", 1);
            if (strcmp(e->unit, "-") != 0)
                roff_put(r, e->unit, 1);
            roff_put(r, ")", 1);
        }
        roff_endline(r);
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
        roff_paragraph(r, text);
    }
}

/* A tagged paragraph of the FILES, ENVIRONMENT and EXIT STATUS sections: the tag in font
 * ft (roff_font's B or I) and its text. */
typedef struct man_item {
    const char *tag;
    char ft;
    const char *text;
} man_item;

static void items(roff *r, const char *section, const char *intro, const man_item *it, size_t n)
{
    roff_req(r, "SH", section);
    if (intro)
        roff_paragraph(r, intro);
    for (size_t k = 0; k < n; k++) {
        roff_req(r, "TP", NULL);
        roff_font(r, it[k].ft, it[k].tag, strlen(it[k].tag));
        roff_endline(r);
        roff_paragraph(r, it[k].text);
    }
}

static void files_env_exit(roff *r)
{
    static const man_item files[] = {
        {"BINDIR/../presets", 'I',
         "Beside the directory of the binary: the source tree's presets/ when capsule runs from "
         "its build directory."},
        {"BINDIR/../share/capsule/presets", 'I',
         "The shipped presets of an installed capsule, found from the binary's own path "
         "(/proc/self/exe), so that an installation under any PREFIX, or staged under DESTDIR, "
         "finds them: /usr/share/capsule/presets for /usr/bin/capsule. Searched when the "
         "previous directory does not exist."},
        {PRESET_DIR, 'I', "Where this build was configured to be installed (PREFIX)."},
        {"~/.local/share/capsule/presets", 'I',
         "Your own presets ($XDG_DATA_HOME/capsule/presets when XDG_DATA_HOME is set): what "
         "`capsule run --save-preset NAME` and the explorer's w key write."},
    };
    static const man_item env[] = {
        {"CAPSULE_PRESET_DIR", 'B', "A directory of presets searched before all others."},
        {"XDG_DATA_HOME", 'B',
         "If set to an absolute path, your own presets are in $XDG_DATA_HOME/capsule/presets."},
        {"HOME", 'B', "Otherwise they are in $HOME/.local/share/capsule/presets."},
        {"NO_COLOR", 'B', "If set, the explorer draws without colours (as with --mono)."},
        {"LC_ALL, LC_CTYPE, LANG", 'B',
         "In a UTF-8 locale the explorer draws with box lines and braille plots; otherwise in "
         "ASCII."},
    };
    static const man_item exits[] = {
        {"0", 'B', "Success."},
        {"1", 'B',
         "The run stopped (lift-off N <= 0, a vanishing slip determinant, divergence; the "
         "message names the tau), or a file could not be written."},
        {"2", 'B', "Bad usage or input: the message names the option and the text."},
    };
    items(r, "FILES",
          "A preset NAME is NAME.ini in the first of these directories that has it (after "
          "CAPSULE_PRESET_DIR); `capsule presets --paths` shows which file each comes "
          "from.",
          files, sizeof files / sizeof files[0]);
    items(r, "ENVIRONMENT", NULL, env, sizeof env / sizeof env[0]);
    items(r, "EXIT STATUS", NULL, exits, sizeof exits / sizeof exits[0]);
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
    roff_req(r, "SH", "EXAMPLES");
    for (size_t k = 0; k < sizeof ex / sizeof ex[0]; k++) {
        roff_req(r, "PP", NULL);
        roff_paragraph(r, ex[k][1]);
        roff_req(r, "PP", NULL);
        roff_req(r, "RS", "4");
        roff_req(r, "EX", NULL);
        roff_put(r, ex[k][0], 0);
        roff_endline(r);
        roff_req(r, "EE", NULL);
        roff_req(r, "RE", NULL);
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
          ".\\\" tables (app/cmd/commands.c, app/cmd/cmd_*.c, core/params.c): do not edit.\n",
          r.f);
    fprintf(r.f, ".TH CAPSULE 1 \"%s\" \"capsule %s\" \"User Commands\"\n", version_date(),
            version_string());
    /* no hyphenation (option names and paths stay whole), ragged right */
    fputs(".nh\n.ad l\n", r.f);
    roff_req(&r, "SH", "NAME");
    roff_paragraph(&r,
                   "capsule - the vibro-driven capsule robot of Liu, Yu & Cang (2018), with exact "
                   "stick-slip events");
    roff_req(&r, "SH", "SYNOPSIS");
    fputs(".B capsule\n.I command\n.RI [ options ]\n.br\n.B capsule\n.I command\n.B \\-\\-help\n"
          ".br\n.B capsule \\-\\-version\n",
          r.f);
    roff_req(&r, "SH", "DESCRIPTION");
    roff_paragraph(&r,
                   "capsule simulates the capsule robot of Liu, Yu & Cang, \"On the dynamics of a "
                   "vibro-driven capsule system\" (Arch. Appl. Mech. 2018): a capsule that crawls "
                   "along a surface, driven only by a pendulum swinging inside it, held back and "
                   "let go by dry friction. The model is integrated with exact stick-slip events "
                   "(no smoothing of Sign).");
    roff_req(&r, "PP", NULL);
    roff_paragraph(&r, "Each command below has --help. Options may come in any order, as --name "
                       "value or --name=value; a long option may be shortened to a unique prefix. "
                       "With no command on a terminal, capsule starts the explorer (capsule tui).");
    roff_req(&r, "SH", "COMMANDS");
    for (size_t i = 0; i < commands_count(); i++)
        command_section(&r, commands_at(i));
    shared_sections(&r);
    methods_section(&r);
    params_section(&r);
    files_env_exit(&r);
    examples(&r);
    roff_req(&r, "SH", "SEE ALSO");
    roff_paragraph(&r,
                   "Y. Liu, J. Yu, S. Cang, \"On the dynamics of a vibro-driven capsule system\", "
                   "Archive of Applied Mechanics 88 (2018).");
    fflush(stdout);
    return ferror(stdout) ? EXIT_FAIL : EXIT_OK;
}

const cmd_entry cmd_manpage_entry = {
    .name = "manpage", .summary = "print the man page capsule(1) in roff", .exec = man_exec};
