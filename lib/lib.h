/*
 * What the files of libcapsule share (lib/capsule.c, lib/capsule_orbit.c); none of it is
 * exported (the library is built with -fvisibility=hidden, only CAPSULE_API functions are).
 */
#ifndef CAPSULE_LIB_H
#define CAPSULE_LIB_H

#include <capsule/capsule.h>

#include "cli.h"

#define LIB_ERR_LEN 1024

struct capsule {
    char **argv; /* argv[0] "capsule", then the options in order */
    int argc, cap;
    char err[LIB_ERR_LEN];
};

/* The arguments of every call: the run options, and the grid axes of map and basins. */
typedef struct lib_args {
    cli_run r;
    map_axis x, y;
} lib_args;

/* The option groups every call takes: the sweep options and the run options of a cli_run at
 * lib_args.r. */
extern const opt_group lib_run_groups[];

/* Start a call on c (NULL: c is NULL): clear its error and catch the commands' messages. */
capsule *lib_enter(capsule *c);
/* End it with rc (0 or -1): stop catching; an error without a message gets one. Returns rc. */
int lib_leave(capsule *c, int rc);
/* Keep the call's error (the first one given is kept). */
void lib_fail(capsule *c, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Parse c's options and n more (extra) as command cmd into a (cli_start): 0 when the work may
 * start, else -1 with the error kept; the caller frees a->r (cli_run_free) in either case. */
int lib_start(capsule *c, const cli_command *cmd, lib_args *a, const char *const *extra, int n);
/* The public energy of e (every value NAN when e is not valid). */
void lib_energy(const energy_period *e, capsule_energy *o);

#endif
