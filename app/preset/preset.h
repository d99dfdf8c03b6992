/*
 * Presets: plain-text INI files (parsed with libinih) holding every parameter, the initial
 * state, the method and tolerance, optional run and sweep settings and a replay timeline.
 * Shipped presets live in presets/ (found beside the binary, in the source tree, or in the
 * installed share directory); the user's own in $XDG_DATA_HOME/capsule/presets, else
 * ~/.local/share/capsule/presets. app/preset/preset.c knows where they are,
 * app/preset/preset_list.c loads and lists them, app/preset/preset_parse.c reads one (its key table
 * is the file format), app/preset/preset_write.c writes and saves one.
 */
#ifndef CAPSULE_PRESET_H
#define CAPSULE_PRESET_H

#include <stddef.h>
#include <stdio.h>

#include "analysis.h"
#include "params.h"
#include "sweep.h"
#include "timeline.h"

typedef struct preset {
    char name[128];
    char description[512];
    char figures[128];
    char path[4096]; /* the file it came from ("" if built in memory) */
    capsule_params p;
    char method[32];        /* stepper name */
    double tol, dt;         /* 0 = default */
    int transient, periods; /* -1 = not given */
    int converge;           /* [run] converge = no|yes: -1 not given; no: the transient is the
                             * fixed count, yes: it ends once converged (run_config.converge) */
    double tau_end;         /* replay: end of the run in tau (0 = not given) */
    int has_final_state;    /* final_state holds the recorded state at tau_end */
    double final_state[4];  /* [run] final_state: what a replay to tau_end must reach */
    int has_sweep;
    char sweep_param[32];
    double sweep_from, sweep_to;
    int sweep_steps, sweep_ic, sweep_direction; /* enum sweep_ic, sweep_dir (0 = up) */
    timeline timeline; /* [timeline]: changes to play back (core/timeline.h) */
} preset;

/* Status codes of the functions below (0 = ok). */
enum {
    PRESET_OK = 0,
    PRESET_ENOTFOUND, /* no preset of that name, or the file does not exist */
    PRESET_EIO,       /* reading or writing failed */
    PRESET_EPARSE,    /* the file is not a valid preset (err names file, line, text) */
    PRESET_EEXIST,    /* preset_save: the file exists and force was 0 */
    PRESET_EINVAL,    /* a bad argument */
    PRESET_ENOMEM
};

/* A preset holding the defaults (Table 1 PS1), no timeline. */
void preset_init(preset *ps);
void preset_free(preset *ps);

/*
 * Load a preset by name (shipped or user) or by file path (anything with a '/' or ending in
 * .ini). On error returns non-zero and writes "FILE:LINE: what was wrong: 'text'" into err.
 */
int preset_load(const char *name_or_path, preset *ps, char *err, size_t errlen);
/* Parse preset text (file names it in messages); ps is only changed on success. */
int preset_parse(const char *file, const char *text, size_t len, preset *ps, char *err,
                 size_t errlen);
/*
 * Save atomically to a path, or to the user's directory as NAME.ini for a bare name (the
 * directory is created). Refuses with PRESET_EEXIST (err says so) if the file exists and
 * force is 0: the explorer then asks and calls again with force = 1. Every primary parameter
 * is written with %.17g, so loading the file gives back the same parameters bit for bit.
 */
int preset_save(const preset *ps, const char *name_or_path, int force, char *err, size_t errlen);
/* 1 if s names a file (it has a '/' or ends in .ini), 0 if it is a preset name. */
int preset_is_path(const char *s);
/* The file preset_save would write for name_or_path; 0, PRESET_EINVAL for "" or
 * PRESET_ENOTFOUND for a name without a user directory (preset_user_dir). */
int preset_save_path(const char *name_or_path, char *path, size_t len);
/* What preset_save checks before it writes, for a command to refuse before its work: a name
 * or path, a user directory for a name (not a shipped preset's name), a place that can be
 * written (the directory, or where it would be created), and with force 0 no file there yet.
 * 0, or a PRESET_E* code with one sentence in err. */
int preset_save_check(const char *name_or_path, int force, char *err, size_t errlen);
/* Write the preset as INI text to f (what preset_save puts in the file). */
int preset_write(FILE *f, const preset *ps);

/* The directories searched for NAME.ini, in order: $CAPSULE_PRESET_DIR, ../presets beside
 * the binary (else ../share/capsule/presets, where make install puts them), the configured
 * PRESET_DIR, the user's directory. Returns how many (<= max). */
int preset_search_dirs(char dirs[][4096], int max);
/* A document of the source tree (PATH, as docs/MODEL.md) found from this binary's own path as
 * the presets are: PREFIX/bin/capsule reads PREFIX/PATH (the source tree) or the installed
 * PREFIX/share/doc/capsule/BASENAME; 0 with the path, or PRESET_ENOTFOUND. */
int preset_doc_find(const char *file, char *path, size_t len);
/* Find the presets from file's place instead of the program's (libcapsule: from PREFIX/lib/
 * libcapsule.so.0 as the program does from PREFIX/bin/capsule); NULL: the program's again. */
void preset_origin(const char *file);
/* Find NAME.ini in those directories: 0 and the path, or PRESET_ENOTFOUND. */
int preset_find(const char *name, char *path, size_t len);

/*
 * A preset of parameters p and run settings rc (method, tol or dt, transient, periods; rc may
 * be NULL) on top of base (its description, figures, sweep and timeline are copied; base may
 * be NULL). name (a name or a file path) gives the preset's name. Free with preset_free.
 */
int preset_capture(preset *out, const preset *base, const capsule_params *p, const run_config *rc,
                   const char *name);

/* List shipped and user presets: calls fn for each (name, description, path). */
void preset_list(void (*fn)(void *user, const char *name, const char *description,
                            const char *path),
                 void *user);
/* The directory for the user's own presets (created on demand by preset_save):
 * $XDG_DATA_HOME/capsule/presets, else $HOME/.local/share/capsule/presets; 0, or
 * PRESET_ENOTFOUND and "" when neither is set to an absolute path. */
int preset_user_dir(char *buf, size_t len);
/* Why there is no user directory, for messages. */
#define PRESET_NO_USER_DIR "neither HOME nor XDG_DATA_HOME is set to an absolute path"

#endif
