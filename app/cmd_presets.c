/*
 * capsule presets: list the shipped presets and the user's own, each with its description
 * (wrapped to the terminal's usual 100 columns) and, with --paths, the file it comes from.
 */
#include "cli.h"
#include "commands.h"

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

static void one(void *user, const char *name, const char *description, const char *path)
{
    lister *l = user;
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
    print_wrapped(text, 14, 100);
    if (l->paths)
        printf("%14s%s\n", "", path);
    l->n++;
}

int cmd_presets(int argc, char **argv)
{
    lister l = {0, 0};
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--paths") == 0) {
            l.paths = 1;
        } else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            char user[4096];
            preset_user_dir(user, sizeof user);
            printf("usage: capsule presets [--paths]\n"
                   "List the presets `--preset NAME` finds: the shipped ones (the paper's\n"
                   "parameter sets) and your own, saved in %s\n"
                   "(capsule run --save-preset NAME). --paths shows each file.\n",
                   user);
            return EXIT_OK;
        } else {
            cli_error("presets: unknown option '%s' (try capsule presets --help)", argv[i]);
            return EXIT_USAGE;
        }
    }
    preset_list(one, &l);
    if (l.n == 0) {
        cli_error("no presets found (set CAPSULE_PRESET_DIR to the presets/ directory)");
        return EXIT_FAIL;
    }
    return EXIT_OK;
}
