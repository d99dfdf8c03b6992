/*
 * capsule figure KIND: the command. The kinds, their options and what becomes of a request
 * are app/fig's (fig_kind.c); the command parses the options of the kind named first from its
 * command line into a fig_options (one parse over the kind's option groups: those of every
 * kind, --values for the kinds that take them, the kind's own, the view of the 3D kinds, the
 * sweep and run options) in the figure's prologue (fig_start: the one of every command,
 * app/cli/cli_start.c, with the kind's checks), which checks them before any work, then
 * fig_make builds and writes the figure. --help lists the kinds with their own options.
 */
#include "cli.h"
#include "commands.h"
#include "fig.h"

#include <stddef.h>
#include <stdio.h>
#include <string.h>

/* One kind's line in the list: its name and help, then its own options. */
static void kind_help(FILE *f, const fig_kind *k)
{
    const char *h = k->help;
    fprintf(f, "  %-13s ", k->name);
    for (const char *nl; (nl = strchr(h, '\n')); h = nl + 1)
        fprintf(f, "%.*s\n%16s", (int)(nl - h), h, "");
    fprintf(f, "%s\n", h);
    for (int g = 0; g < 2; g++)
        for (const opt_spec *s = g ? (k->needs & FIG_3D ? fig_view_specs : NULL) : k->options;
             s && s->name; s++) {
            char t[160];
            opt_spec_text(s, t, sizeof t);
            fprintf(f, "%16s%-22s ", "", t);
            const char *o = s->help;
            for (const char *nl; (nl = strchr(o, '\n')); o = nl + 1)
                fprintf(f, "%.*s\n%39s", (int)(nl - o), o, "");
            fprintf(f, "%s\n", o);
        }
}

static void kinds_help(FILE *f)
{
    fputs("Kinds (capsule figure KIND --help: the options of one):\n", f);
    for (size_t i = 0; i < fig_kind_count(); i++)
        kind_help(f, fig_kind_at(i));
    fputs("Each kind has its own default run length (e.g. time 20 + 10 periods, phase 100 + 10);\n"
          "--transient/--periods and presets override it.\n",
          f);
}

static const opt_group figure_groups[] = {
    {NULL, fig_figure_specs, 0, NULL},
    {NULL, fig_values_specs, 0, kinds_help},
    {"Sweep options", cli_sweep_specs, offsetof(fig_options, q.r), NULL},
    {"Run options", cli_run_specs, offsetof(fig_options, q.r), cli_run_help_extra},
    {0}};

const cmd_entry cmd_figure_entry = {
    .name = "figure",
    .summary = "one figure (PNG, SVG or PDF) of an analysis",
    .usage = "figure KIND [run options] [sweep options] [--param NAME --values a,b,c]\n"
             "                      [--size WxH] [kind options] -o FILE.png|.svg|.pdf",
    .about = "Draw one of the program's figures, each matching one of the paper's, into an\n"
             "image file (written under a temporary name and renamed).",
    .groups = figure_groups,
    .exec = cmd_figure,
};

/* The command entry of one kind: the common options, --values if it takes them, its own, the
 * view of a 3D kind, the sweep and run options (fig_kind_groups). */
static cmd_entry kind_entry(const fig_kind *k, opt_group *groups, char *name, size_t nlen,
                            char *usage, size_t len, char *about, size_t alen)
{
    cmd_entry e = cmd_figure_entry;
    fig_kind_groups(k, groups);
    snprintf(usage, len,
             "figure %s [run options] [sweep options] [--size WxH] [options of this kind]\n"
             "                      -o FILE.png|.svg|.pdf",
             k->name);
    snprintf(name, nlen, "figure %s", k->name); /* errors say "try capsule figure KIND --help" */
    e.name = name;
    e.usage = usage;
    snprintf(about, alen, "%s\nDefault size: %g x %g cm (%s) at 300 dpi%s.", k->help, k->wcm,
             k->hcm, k->wcm == FIG_COLUMN_CM ? "a column wide" : "a page wide",
             k->size ? ", larger with --values" : "");
    e.about = about;
    e.groups = groups;
    return e;
}

int cmd_figure(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        opt_help(argc < 2 ? stderr : stdout, &cmd_figure_entry);
        return argc < 2 ? EXIT_USAGE : EXIT_OK;
    }
    const fig_kind *k = fig_kind_find(argv[1]);
    if (!k) {
        char list[256] = "";
        for (size_t i = 0; i < fig_kind_count(); i++) {
            strcat(list, i ? ", " : "");
            strcat(list, fig_kind_at(i)->name);
        }
        cli_error("figure: unknown kind '%s' (known: %s)", argv[1], list);
        return EXIT_USAGE;
    }
    fig_options a;
    memset(&a, 0, sizeof a);
    opt_group groups[FIG_GROUPS];
    char name[64], usage[256], about[512];
    cmd_entry e =
        kind_entry(k, groups, name, sizeof name, usage, sizeof usage, about, sizeof about);
    /* argv[1] (the kind) stands where the prologue's parse expects the command's name */
    int rc = fig_start(k, &e, argc - 1, argv + 1, &a);
    if (rc == OPT_GO)
        rc = fig_make(k, &a);
    fig_options_free(&a);
    return rc;
}
