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
    int has_sweep;
    char sweep_param[32];
    double sweep_from, sweep_to;
    int sweep_steps, sweep_ic, sweep_direction;
    timeline_entry *timeline;
    size_t ntimeline;
} preset;

/* A preset holding the defaults (Table 1 PS1), no timeline. */
void preset_init(preset *ps);
void preset_free(preset *ps);

/*
 * Load a preset by name (shipped or user) or by file path (anything with a '/' or ending in
 * .ini). On error returns non-zero and writes "FILE:LINE: what was wrong: 'text'" into err.
 */
int preset_load(const char *name_or_path, preset *ps, char *err, size_t errlen);
/*
 * Save atomically to path. Refuses (returns non-zero, err says so) if the file exists and
 * force is 0.
 */
int preset_save(const preset *ps, const char *path, int force, char *err, size_t errlen);
/* Append a timeline entry (keeps it sorted by tau). */
int preset_timeline_add(preset *ps, double tau, int param, double value);

/* List shipped and user presets: calls fn for each (name, description, path). */
void preset_list(void (*fn)(void *user, const char *name, const char *description,
                            const char *path),
                 void *user);
/* The directory for the user's own presets (created on demand by preset_save). */
void preset_user_dir(char *buf, size_t len);

#endif
