/*
 * capsule presets: list the shipped presets and the user's own, each with its description
 * (wrapped to the terminal's usual 100 columns) and, with --paths, the file it comes from;
 * control characters in them (a file name may hold any byte) are shown escaped, never sent to
 * the terminal.
 */
#include "cli.h"
#include "commands.h"

#include <stddef.h>
#include <string.h>

typedef struct lister {
    int paths;
    int n;
} lister;

static void print_wrapped(const char *text, int indent, int width)
{
    int col = indent;
    const char *s = text;
    while (*s) {
        while (*s == ' ')
            s++;
        const char *sp = strchr(s, ' ');
        int w = sp ? (int)(sp - s) : (int)strlen(s);
        if (w == 0)
            break;
        if (col > indent && col + 1 + w > width) {
            printf("\n%*s", indent, "");
            col = indent;
        } else if (col > indent) {
            putchar(' ');
            col++;
        }
        printf("%.*s", w, s);
        col += w;
        s += w;
    }
    putchar('\n');
}

/* in as a terminal may show it: control characters (newlines, escape sequences, the C1 range)
 * and bytes that are not UTF-8 written as \n, \t, \xNN or \uNNNN, the rest as it is. */
static void safe(const char *in, char *out, size_t len)
{
    const unsigned char *s = (const unsigned char *)in;
    size_t k = 0;
    while (*s && k + 8 < len) {
        int n = json_utf8_length(s);
        unsigned c1 = n == 2 && s[0] == 0xC2 && s[1] < 0xA0 ? s[1] : 0;
        if (n == 1 && (*s < 0x20 || *s == 0x7f))
            k += (size_t)snprintf(out + k, len - k,
                                  *s == '\n'   ? "\\n"
                                  : *s == '\t' ? "\\t"
                                               : "\\x%02x",
                                  *s);
        else if (n == 0 || c1)
            k += (size_t)snprintf(out + k, len - k, c1 ? "\\u%04x" : "\\x%02x", c1 ? c1 : *s);
        else {
            memcpy(out + k, s, (size_t)n);
            k += (size_t)n;
        }
        s += n ? n : 1;
    }
    out[k] = '\0';
}

static void one(void *user, const char *raw, const char *description, const char *path)
{
    lister *l = user;
    char name[1200];
    safe(raw, name, sizeof name);
    printf("%-14s", name);
    if (strlen(name) >= 14)
        printf("\n%14s", "");
    char text[1024], err[600];
    preset ps;
    preset_init(&ps);
    if (preset_load(path, &ps, err, sizeof err) == 0 && ps.figures[0])
        snprintf(text, sizeof text, "%s [paper: Fig. %s]", description, ps.figures);
    else
        snprintf(text, sizeof text, "%s",
                 description && *description ? description : "(no description)");
    preset_free(&ps);
    char shown[4096];
    safe(text, shown, sizeof shown);
    print_wrapped(shown, 14, 100);
    if (l->paths) {
        safe(path, shown, sizeof shown);
        printf("%14s%s\n", "", shown);
    }
    l->n++;
}

static void help_tail(FILE *f)
{
    char user[4096];
    if (preset_user_dir(user, sizeof user) == 0)
        fprintf(f, "Your own presets are saved in %s\n(capsule run --save-preset NAME).\n", user);
    else
        fprintf(f, "Your own presets have no directory: %s.\n", PRESET_NO_USER_DIR);
}

static const opt_spec presets_specs[] = {{.name = "paths",
                                          .type = OPT_FLAG,
                                          .offset = offsetof(lister, paths),
                                          .help = "show the file of each preset"},
                                         {0}};

static const opt_group presets_groups[] = {{NULL, presets_specs, 0, NULL}, {0}};

const cmd_entry cmd_presets_entry = {
    .name = "presets",
    .summary = "list the shipped presets and your own",
    .usage = "presets [--paths]",
    .about = "List the presets `--preset NAME` finds: the shipped ones (the paper's\n"
             "parameter sets) and your own.",
    .groups = presets_groups,
    .help_tail = help_tail,
    .exec = cmd_presets,
};

int cmd_presets(int argc, char **argv)
{
    lister l = {0, 0};
    int rc = opt_parse(&cmd_presets_entry, argc, argv, &l, NULL);
    if (rc != OPT_GO)
        return rc;
    preset_list(one, &l);
    if (l.n == 0) {
        cli_error("no presets found (set CAPSULE_PRESET_DIR to the presets/ directory)");
        return EXIT_FAIL;
    }
    return EXIT_OK;
}
