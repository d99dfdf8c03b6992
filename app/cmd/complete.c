/*
 * capsule complete WORD... (hidden): the shell completion's oracle. The bash completion
 * (app/cmd/capsule.bash) passes the words of the command line up to the cursor, the last one being
 * the word to complete (possibly empty); this prints how to complete it: a first line "words",
 * "files" or "dirs" (the shell adds file or directory names), then the candidates, one a line,
 * each the whole word (--locate=dense, rho=), which the shell trims to what it replaces.
 *
 * Everything comes from the tables: the command names from the command table; a command's
 * options and which of them take values from its option groups (for a command without tables
 * yet, from the option lines of its --help); a value from the option's type and placeholder:
 * a choice's values, parameter names after --set (NAME=, then a choice parameter's values),
 * numeric parameter names for --param and NAME:FROM:TO:N, the methods for --method, preset
 * names for --preset and a PRESET argument, files for FILE and directories for DIR. A
 * positional argument such as figure's KIND takes the words of the help's "Kinds:" list.
 */
#include "cli.h"
#include "commands.h"
#include "stepper.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

enum { MODE_WORDS, MODE_FILES, MODE_DIRS };

/* What completion needs of an option: from an opt_spec, or read off a help line. */
typedef struct view {
    char name[48];
    char shortname;
    int nvalues;
    char arg[64];      /* placeholder ("FILE", "NAME=VALUE", "TAU NAME=VALUE") or "" */
    char choices[128]; /* OPT_CHOICE: "dense|bisect", or "" */
} view;

typedef struct out {
    const char *prefix; /* only candidates starting with it */
    int mode;
    char **words;
    size_t n, cap;
} out;

static void add(out *o, const char *word)
{
    if (strncmp(word, o->prefix, strlen(o->prefix)) != 0)
        return;
    for (size_t k = 0; k < o->n; k++)
        if (strcmp(o->words[k], word) == 0)
            return;
    if (o->n == o->cap) {
        size_t cap = o->cap ? 2 * o->cap : 32;
        char **w = realloc(o->words, cap * sizeof *w);
        if (!w)
            return;
        o->words = w;
        o->cap = cap;
    }
    char *copy = strdup(word);
    if (copy)
        o->words[o->n++] = copy;
}

/* pre + word, as one candidate. */
static void add2(out *o, const char *pre, const char *word, size_t n)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s%.*s", pre, (int)n, word);
    add(o, buf);
}

/* Each alternative of "a|b|c" that is not a placeholder in capitals (N|max gives max). */
static void add_alternatives(out *o, const char *pre, const char *alts)
{
    for (const char *p = alts; *p;) {
        size_t n = strcspn(p, "|");
        if (n > 0 && !isupper((unsigned char)p[0]))
            add2(o, pre, p, n);
        p += n + (p[n] == '|');
    }
}

static void one_preset(void *user, const char *name, const char *description, const char *path)
{
    (void)description;
    (void)path;
    add2(user, "", name, strlen(name));
}

/* Preset names, or files once the word looks like a path. */
static void add_presets(out *o, const char *pre, const char *text)
{
    if (strchr(text, '/') || text[0] == '.' || text[0] == '~') {
        o->mode = MODE_FILES;
        return;
    }
    out names = {.prefix = ""};
    preset_list(one_preset, &names);
    for (size_t k = 0; k < names.n; k++) {
        add2(o, pre, names.words[k], strlen(names.words[k]));
        free(names.words[k]);
    }
    free(names.words);
}

/* Parameter names followed by suffix ("=" or ":"); numeric_only leaves out the choices. */
static void add_params(out *o, const char *pre, const char *suffix, int numeric_only)
{
    for (size_t k = 0; k < params_count(); k++) {
        const param_info *e = params_info(k);
        if (numeric_only && e->kind == PK_CHOICE)
            continue;
        char buf[96];
        snprintf(buf, sizeof buf, "%s%s", e->name, suffix);
        add2(o, pre, buf, strlen(buf));
    }
}

/* NAME=VALUE: the names, then a choice parameter's values. */
static void add_assignment(out *o, const char *pre, const char *text)
{
    const char *eq = strchr(text, '=');
    if (!eq) {
        add_params(o, pre, "=", 0);
        return;
    }
    char name[64];
    snprintf(name, sizeof name, "%.*s", (int)(eq - text), text);
    int k = params_find(name);
    if (k >= 0 && params_info((size_t)k)->choices) {
        char p2[160];
        snprintf(p2, sizeof p2, "%s%s=", pre, name);
        add_alternatives(o, p2, params_info((size_t)k)->choices);
    }
}

/* Value j of option v, being typed as text; pre goes before each candidate. */
static void add_values(out *o, const view *v, int j, const char *pre, const char *text)
{
    if (v->choices[0]) {
        add_alternatives(o, pre, v->choices);
        return;
    }
    /* the j-th word of the placeholder ("TAU NAME=VALUE") */
    const char *ph = v->arg;
    for (int k = 0; k < j && *ph; k++) {
        ph += strcspn(ph, " ");
        ph += *ph == ' ';
    }
    char arg[64];
    snprintf(arg, sizeof arg, "%.*s", (int)strcspn(ph, " "), ph);
    if (strcmp(v->name, "preset") == 0 || strstr(arg, "PRESET"))
        add_presets(o, pre, text);
    else if (strcmp(v->name, "method") == 0)
        for (size_t k = 0; k < stepper_count(); k++)
            add2(o, pre, stepper_at(k)->name, strlen(stepper_at(k)->name));
    else if (strcmp(v->name, "param") == 0)
        add_params(o, pre, "", 1);
    else if (strstr(arg, "NAME=VALUE"))
        add_assignment(o, pre, text);
    else if (strncmp(arg, "NAME:", 5) == 0 && !strchr(text, ':'))
        add_params(o, pre, ":", 1);
    else if (strstr(arg, "FILE"))
        o->mode = MODE_FILES;
    else if (strstr(arg, "DIR"))
        o->mode = MODE_DIRS;
    else if (strchr(arg, '|'))
        add_alternatives(o, pre, arg);
}

/* The options of a command with tables. */
static size_t views_from_tables(const cmd_entry *c, view *v, size_t max)
{
    size_t n = 0;
    for (const opt_group *g = c->groups; g && g->specs; g++)
        for (const opt_spec *s = g->specs; s->name && n < max; s++, n++) {
            memset(&v[n], 0, sizeof v[n]);
            snprintf(v[n].name, sizeof v[n].name, "%s", s->name);
            v[n].shortname = s->shortname;
            v[n].nvalues = s->type == OPT_CALL ? s->nvalues : s->type != OPT_FLAG;
            snprintf(v[n].arg, sizeof v[n].arg, "%s", s->arg ? s->arg : "");
            if (s->type == OPT_CHOICE)
                snprintf(v[n].choices, sizeof v[n].choices, "%s", s->choices);
        }
    return n;
}

/* v[n] unless an option of that name (or short name) is there already: the new count. */
static size_t keep_new(view *v, size_t n)
{
    for (size_t k = 0; k < n; k++)
        if ((v[n].name[0] && strcmp(v[k].name, v[n].name) == 0) ||
            (!v[n].name[0] && v[k].shortname == v[n].shortname))
            return n;
    return n + 1;
}

/* Options in the usage lines ("[-o DIR]", "[--size WxH]"), for a command without tables. */
static size_t views_from_usage(const char *help, view *v, size_t n, size_t max)
{
    /* the first line and the indented lines that continue it */
    const char *end = strchr(help, '\n');
    while (end && end[1] == ' ')
        end = strchr(end + 1, '\n');
    for (const char *p = strchr(help, '-'); p && (!end || p < end) && n < max;
         p = strchr(p + 1, '-')) {
        if (p == help || (p[-1] != ' ' && p[-1] != '['))
            continue;
        const char *o = p + (p[1] == '-'); /* the last dash */
        size_t w = strcspn(o + 1, " ]\n");
        if (!isalpha((unsigned char)o[1]))
            continue;
        memset(&v[n], 0, sizeof v[n]);
        if (o == p && w == 1)
            v[n].shortname = o[1];
        else
            snprintf(v[n].name, sizeof v[n].name, "%.*s", (int)w, o + 1);
        const char *a = o + 1 + w;
        if (a[0] == ' ' && isupper((unsigned char)a[1])) {
            v[n].nvalues = 1;
            snprintf(v[n].arg, sizeof v[n].arg, "%.*s", (int)strcspn(a + 1, " ]\n"), a + 1);
        }
        n = keep_new(v, n);
    }
    return n;
}

/*
 * The options of a command without tables, from the option lines of its --help
 * ("  -o, --output FILE    the image"): a word one space after the name is its placeholder;
 * then those only its usage shows. Appended to the n views there are; the new count.
 */
static size_t views_from_help(const char *help, view *v, size_t n, size_t max)
{
    if (!help)
        return n;
    for (const char *line = help; line && *line && n < max;) {
        const char *nl = strchr(line, '\n');
        size_t ind = strspn(line, " ");
        const char *p = line + ind;
        char shortname = 0;
        if (ind >= 1 && ind <= 4 && p[0] == '-' && isalpha((unsigned char)p[1]) && p[2] == ',') {
            shortname = p[1];
            p += 3 + strspn(p + 3, " ");
        }
        if (ind >= 1 && ind <= 4 && strncmp(p, "--", 2) == 0 && isalpha((unsigned char)p[2])) {
            size_t w = strcspn(p + 2, " \n=");
            memset(&v[n], 0, sizeof v[n]);
            snprintf(v[n].name, sizeof v[n].name, "%.*s", (int)w, p + 2);
            v[n].shortname = shortname;
            const char *a = p + 2 + w;
            if (a[0] == ' ' && a[1] != ' ' && a[1] != '\n' && a[1] != '\0') {
                v[n].nvalues = 1;
                snprintf(v[n].arg, sizeof v[n].arg, "%.*s", (int)strcspn(a + 1, " \n"), a + 1);
            }
            n = keep_new(v, n);
        }
        line = nl ? nl + 1 : NULL;
    }
    return views_from_usage(help, v, n, max);
}

/* The option a word names: exact, else a unique prefix (as getopt_long takes it). */
static const view *find_view(const view *v, size_t n, const char *name, size_t len)
{
    const view *hit = NULL;
    int hits = 0;
    for (size_t k = 0; k < n; k++) {
        if (!v[k].name[0] || strncmp(v[k].name, name, len) != 0)
            continue;
        if (strlen(v[k].name) == len)
            return &v[k];
        hit = &v[k];
        hits++;
    }
    return hits == 1 ? hit : NULL;
}

/* The first word after the command's name in its usage ("figure KIND ..." gives KIND). */
static void positional_name(const cmd_entry *c, const char *help, char *buf, size_t len)
{
    const char *u = c->usage;
    if (!u && help && strncmp(help, "usage: capsule ", 15) == 0)
        u = help + 15;
    buf[0] = '\0';
    if (!u)
        return;
    u += strcspn(u, " \n");
    u += strspn(u, " ");
    if (isupper((unsigned char)u[0]))
        snprintf(buf, len, "%.*s", (int)strcspn(u, " \n["), u);
}

/* Whether a help line is the title of the list of the placeholder's values: not indented,
 * ending in ':', with the plural in any case ("Kinds:", "Figure kinds (KIND):" for KIND). */
static int is_list_title(const char *line, size_t len, const char *ph)
{
    size_t m = strlen(ph);
    if (len < m + 2 || line[0] == ' ' || line[len - 1] != ':')
        return 0;
    for (size_t i = 0; i + m < len; i++) {
        size_t k = 0;
        while (k < m && tolower((unsigned char)line[i + k]) == tolower((unsigned char)ph[k]))
            k++;
        if (k == m && tolower((unsigned char)line[i + m]) == 's')
            return 1;
    }
    return 0;
}

/* The first words of the indented lines under that title (deeper lines continue the one
 * before): figure's KIND takes the names its --help lists under "Kinds:". */
static void add_help_list(out *o, const char *help, const char *ph)
{
    const char *s = help;
    while (s && *s) {
        size_t len = strcspn(s, "\n");
        int title = is_list_title(s, len, ph);
        s = s[len] ? s + len + 1 : s + len;
        if (title)
            break;
    }
    while (s && s[0] == ' ') {
        size_t ind = strspn(s, " ");
        if (ind <= 4)
            add2(o, "", s + ind, strcspn(s + ind, " \n"));
        const char *nl = strchr(s, '\n');
        s = nl ? nl + 1 : "";
    }
}

static int is_listed(const char *name)
{
    for (size_t i = 0; i < commands_count(); i++)
        if (strcmp(commands_at(i)->name, name) == 0)
            return 1;
    return 0;
}

/* Whether word is one of the values the help lists for the placeholder. */
static int in_help_list(const char *help, const char *ph, const char *word)
{
    out list = {.prefix = word};
    add_help_list(&list, help, ph);
    int found = 0;
    for (size_t k = 0; k < list.n; k++) {
        found |= strcmp(list.words[k], word) == 0;
        free(list.words[k]);
    }
    free(list.words);
    return found;
}

/* Complete words[n-1] of "capsule words[0] ... words[n-1]" (n >= 2, words[0] a command). */
static void complete_args(out *o, const cmd_entry *c, char **words, int n)
{
    enum { MAXV = 160 };
    static view v[MAXV];
    char *help = c->groups ? NULL : commands_help_text(c);
    size_t nv = c->groups ? views_from_tables(c, v, MAXV) : views_from_help(help, v, 0, MAXV);
    /* figure KIND: once the kind is there, the options its own --help shows count too */
    char ph[32];
    positional_name(c, help, ph, sizeof ph);
    if (ph[0] && strcmp(ph, "PRESET") != 0 && n > 2 && words[1][0] != '-') {
        if (!help)
            help = commands_help_text(c);
        if (in_help_list(help, ph, words[1])) {
            char *own = commands_help_text_of(c, words[1]);
            nv = views_from_help(own, v, nv, MAXV);
            free(own);
        }
    }
    const char *cur = words[n - 1];
    int npos = 0, dashdash = 0;
    for (int i = 1; i < n - 1; i++) {
        const char *w = words[i];
        const view *s = NULL;
        int inline_value = 0;
        if (dashdash || w[0] != '-' || w[1] == '\0') {
            npos++;
            continue;
        }
        if (strcmp(w, "--") == 0) {
            dashdash = 1;
            continue;
        }
        if (w[1] == '-') {
            size_t len = strcspn(w + 2, "=");
            s = find_view(v, nv, w + 2, len);
            inline_value = w[2 + len] == '=';
        } else {
            for (size_t k = 0; k < nv && !s; k++)
                if (v[k].shortname == w[1])
                    s = &v[k];
            inline_value = s && w[2] != '\0';
        }
        int values = s ? s->nvalues - inline_value : 0;
        if (values > 0 && i + values >= n - 1) {
            /* the word being completed is one of this option's values */
            o->prefix = cur;
            add_values(o, s, n - 1 - i - 1 + inline_value, "", cur);
            free(help);
            return;
        }
        if (values > 0)
            i += values;
    }
    o->prefix = cur;
    if (!dashdash && strncmp(cur, "--", 2) == 0 && strchr(cur, '=')) {
        size_t len = strcspn(cur + 2, "=");
        const view *s = find_view(v, nv, cur + 2, len);
        if (s && s->nvalues > 0) {
            char pre[64];
            snprintf(pre, sizeof pre, "%.*s", (int)(len + 3), cur);
            add_values(o, s, 0, pre, cur + len + 3);
        }
    } else if (!dashdash && cur[0] == '-') {
        for (size_t k = 0; k < nv; k++)
            if (v[k].name[0])
                add2(o, "--", v[k].name, strlen(v[k].name));
        add(o, "--help");
    } else {
        if (ph[0] && npos == 0) {
            if (strcmp(ph, "PRESET") == 0) {
                add_presets(o, "", cur);
            } else {
                if (!help)
                    help = commands_help_text(c);
                add_help_list(o, help, ph);
            }
        } else if (!cur[0] && !dashdash) {
            for (size_t k = 0; k < nv; k++)
                if (v[k].name[0])
                    add2(o, "--", v[k].name, strlen(v[k].name));
        }
    }
    free(help);
}

static int complete_exec(int argc, char **argv)
{
    out o = {.prefix = argc > 1 ? argv[argc - 1] : "", .mode = MODE_WORDS};
    if (argc <= 2) {
        if (o.prefix[0] == '-') {
            add(&o, "--help");
            add(&o, "--version");
        } else {
            for (size_t i = 0; i < commands_count(); i++)
                add(&o, commands_at(i)->name);
        }
    } else if (is_listed(argv[1])) {
        complete_args(&o, commands_find(argv[1]), argv + 1, argc - 1);
    }
    static const char *const modes[] = {"words", "files", "dirs"};
    printf("%s\n", modes[o.mode]);
    for (size_t k = 0; k < o.n; k++) {
        printf("%s\n", o.words[k]);
        free(o.words[k]);
    }
    free(o.words);
    return EXIT_OK;
}

const cmd_entry cmd_complete_entry = {
    .name = "complete", .summary = "candidates for the shell completion", .exec = complete_exec};
