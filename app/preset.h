/*
 * Presets: plain-text INI files (parsed with libinih) holding every parameter, the initial
 * state, the method and tolerance, optional run and sweep settings and a replay timeline.
 * Shipped presets live in presets/ (found beside the binary, in the source tree, or in the
 * installed share directory); the user's own in $XDG_DATA_HOME/capsule/presets, else
 * ~/.local/share/capsule/presets.
 */
#ifndef CAPSULE_PRESET_H
#define CAPSULE_PRESET_H

#include <stddef.h>
#include <stdio.h>

#include "analysis.h"
#include "params.h"
#include "sweep.h"

/* One timeline entry: at tau, set parameter `param` (table index) to value. */
typedef struct timeline_entry {
    double tau;
    int param;
    double value;
} timeline_entry;

typedef struct preset {
    char name[128];
    char description[512];
    char figures[128];
    char path[4096]; /* the file it came from ("" if built in memory) */
    capsule_params p;
    char method[32];        /* stepper name */
    double tol, dt;         /* 0 = default */
    int transient, periods; /* -1 = not given */
    double tau_end;         /* replay: end of the run in tau (0 = not given) */
    int has_final_state;    /* final_state holds the recorded state at tau_end */
    double final_state[4];  /* [run] final_state: what a replay to tau_end must reach */
    int has_sweep;
    char sweep_param[32];
    double sweep_from, sweep_to;
    int sweep_steps, sweep_ic, sweep_direction; /* enum sweep_ic, sweep_dir (0 = up) */
    timeline_entry *timeline;
    size_t ntimeline;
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
/* The file preset_save would write for name_or_path. */
int preset_save_path(const char *name_or_path, char *path, size_t len);
/* Write the preset as INI text to f (what preset_save puts in the file). */
int preset_write(FILE *f, const preset *ps);
/* Append a timeline entry (keeps it sorted by tau; after entries with the same tau). */
int preset_timeline_add(preset *ps, double tau, int param, double value);

/* The directories searched for NAME.ini, in order: $CAPSULE_PRESET_DIR, ../presets beside
 * the binary (else ../share/capsule/presets, where make install puts them), the configured
 * PRESET_DIR, the user's directory. Returns how many (<= max). */
int preset_search_dirs(char dirs[][4096], int max);
/* Find NAME.ini in those directories: 0 and the path, or PRESET_ENOTFOUND. */
int preset_find(const char *name, char *path, size_t len);

/*
 * Timeline playback. preset_change() sets one parameter of a running simulation and carries
 * on from the current state: the explorer calls it for a live change (and records it with
 * preset_timeline_add(ps, sim_tau(s), param, value)), playback calls it for each entry.
 * preset_play() integrates s to tau_end, first advancing to each entry's tau (tau <= tau_end)
 * exactly and applying it; it integrates through the sim's stop grid (sim_advance_quantum),
 * as the explorer does, so a timeline the explorer recorded replays to the same bits; *next is the
 * index of the next entry (start at 0), so repeated calls (one per frame) play a timeline piece by
 * piece. Entries before the current tau are applied at once. Returns 0 or the status that stopped
 * the run.
 */
int preset_change(sim *s, int param, double value);
int preset_play(const preset *ps, size_t *next, sim *s, double tau_end, const sim_observer *obs);
/* One piece of playback for the explorer's frame loop: the next entry if it falls before the
 * next grid stop (applied there), else one quantum (sim_advance_quantum). */
int preset_play_step(const preset *ps, size_t *next, sim *s, const sim_observer *obs);
/* The parameters after every entry with tau <= tau_end has been applied to start. */
void preset_final_params(const preset *ps, const capsule_params *start, double tau_end,
                         capsule_params *out);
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
/* The directory for the user's own presets (created on demand by preset_save). */
void preset_user_dir(char *buf, size_t len);

#endif
