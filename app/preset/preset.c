/*
 * Presets: what a preset is (init, free, capture) and where preset files are (the search
 * directories, NAME.ini in them, the user's directory). Nothing here reads a file: reading
 * the INI text is app/preset/preset_parse.c, loading by name and listing app/preset/preset_list.c,
 * writing and saving app/preset/preset_write.c.
 */
#include "preset.h"
#include "stepper.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef PRESET_DIR
#define PRESET_DIR "/usr/local/share/capsule/presets"
#endif

void preset_init(preset *ps)
{
    memset(ps, 0, sizeof *ps);
    params_default(&ps->p);
    ps->transient = -1;
    ps->periods = -1;
    ps->converge = -1;
    ps->sweep_ic = SWEEP_FRESH;
}

void preset_free(preset *ps)
{
    timeline_free(&ps->timeline);
}

int preset_is_path(const char *s)
{
    size_t n = strlen(s);
    return strchr(s, '/') != NULL || (n >= 4 && strcmp(s + n - 4, ".ini") == 0);
}

int preset_user_dir(char *buf, size_t len)
{
    const char *x = getenv("XDG_DATA_HOME");
    if (x && x[0] == '/') {
        snprintf(buf, len, "%s/capsule/presets", x);
        return 0;
    }
    /* never a directory relative to wherever the command runs */
    const char *home = getenv("HOME");
    if (!home || home[0] != '/') {
        snprintf(buf, len, "%s", "");
        return PRESET_ENOTFOUND;
    }
    snprintf(buf, len, "%s/.local/share/capsule/presets", home);
    return 0;
}

/* The file whose place the presets are found from (preset_origin); NULL: the program. */
static char *origin;

void preset_origin(const char *file)
{
    free(origin);
    origin = file ? strdup(file) : NULL;
}

int preset_search_dirs(char dirs[][4096], int max)
{
    int n = 0;
    const char *env = getenv("CAPSULE_PRESET_DIR");
    if (env && *env && n < max)
        snprintf(dirs[n++], sizeof dirs[0], "%s", env);
    char exe[4096];
    ssize_t k = origin ? (ssize_t)snprintf(exe, sizeof exe, "%s", origin)
                       : readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (k > 0 && k < (ssize_t)sizeof exe && n < max) {
        exe[k] = '\0';
        char *s = strrchr(exe, '/');
        if (s) {
            *s = '\0';
            s = strrchr(exe, '/');
            if (s) {
                /* PREFIX/bin/capsule: ../presets (the source tree, for build/capsule), else
                 * the installed ../share/capsule/presets, wherever PREFIX or DESTDIR put it */
                struct stat st;
                *s = '\0';
                int w = snprintf(dirs[n], sizeof dirs[0], "%s/presets", exe);
                if (w < (int)sizeof dirs[0] && (stat(dirs[n], &st) != 0 || !S_ISDIR(st.st_mode)))
                    w = snprintf(dirs[n], sizeof dirs[0], "%s/share/capsule/presets", exe);
                if (w < (int)sizeof dirs[0])
                    n++;
            }
        }
    }
    if (n < max)
        snprintf(dirs[n++], sizeof dirs[0], "%s", PRESET_DIR);
    if (n < max && preset_user_dir(dirs[n], sizeof dirs[0]) == 0)
        n++;
    return n;
}

int preset_doc_find(const char *file, char *path, size_t len)
{
    char exe[4096];
    ssize_t k = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (k <= 0)
        return PRESET_ENOTFOUND;
    exe[k] = '\0';
    for (int up = 0; up < 2; up++) { /* PREFIX/bin/capsule: PREFIX */
        char *s = strrchr(exe, '/');
        if (!s)
            return PRESET_ENOTFOUND;
        *s = '\0';
    }
    /* the source tree (build/capsule: PATH), else the installed share/doc/capsule/BASENAME */
    const char *base = strrchr(file, '/') ? strrchr(file, '/') + 1 : file;
    static const char *const where[] = {"%s/%s", "%s/share/doc/capsule/%s"};
    for (size_t i = 0; i < sizeof where / sizeof where[0]; i++) {
        int w = snprintf(path, len, where[i], exe, i ? base : file);
        if (w >= 0 && (size_t)w < len && access(path, R_OK) == 0)
            return 0;
    }
    return PRESET_ENOTFOUND;
}

int preset_find(const char *name, char *path, size_t len)
{
    char dirs[4][4096];
    int n = preset_search_dirs(dirs, 4);
    for (int i = 0; i < n; i++) {
        int w = snprintf(path, len, "%s/%s.ini", dirs[i], name);
        if (w >= 0 && (size_t)w < len && access(path, R_OK) == 0)
            return 0;
    }
    return PRESET_ENOTFOUND;
}

int preset_capture(preset *out, const preset *base, const capsule_params *p, const run_config *rc,
                   const char *name)
{
    preset_init(out);
    if (base) {
        *out = *base;
        timeline_init(&out->timeline);
        out->has_final_state = 0; /* belongs to base's own recording */
        if (timeline_copy(&out->timeline, &base->timeline) != 0) {
            preset_free(out);
            return PRESET_ENOMEM;
        }
    }
    out->path[0] = '\0';
    if (name && *name) {
        const char *b = strrchr(name, '/');
        b = b ? b + 1 : name;
        size_t n = strlen(b);
        if (n > 4 && strcmp(b + n - 4, ".ini") == 0)
            n -= 4;
        snprintf(out->name, sizeof out->name, "%.*s", (int)(n < 127 ? n : 127), b);
    }
    out->p = *p;
    if (rc) {
        const stepper_type *m = rc->opt.method ? rc->opt.method : &stepper_dop853;
        snprintf(out->method, sizeof out->method, "%s", m->name);
        out->tol = m->adaptive && rc->opt.tol > 0 ? rc->opt.tol : 0;
        out->dt = !m->adaptive && rc->opt.dt > 0 ? rc->opt.dt : 0;
        out->transient = rc->transient;
        out->periods = rc->periods;
        out->converge = rc->converge != 0;
    }
    return 0;
}
