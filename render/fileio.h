/*
 * Atomic file output: write to a temporary name beside the target, then rename, so a failed
 * run never leaves a half-written file and never clobbers a good one.
 */
#ifndef CAPSULE_FILEIO_H
#define CAPSULE_FILEIO_H

#include <stdio.h>

typedef struct atomic_file {
    FILE *f;
    char path[4096];
    char tmp[4200];
} atomic_file;

/* Open PATH.tmp.PID for writing; returns 0, or -1 with errno set. */
int atomic_open(atomic_file *af, const char *path);
/* Make a temporary name for PATH (for writers that open files themselves, like Cairo). */
void atomic_tmpname(const char *path, char *tmp, size_t len);
/* Flush, close and rename onto the target; returns 0, or -1 (temporary removed). */
int atomic_commit(atomic_file *af);
/* Close and remove the temporary. */
void atomic_abort(atomic_file *af);
/* Can a file be created at PATH (its directory exists and is writable)? 0 or -1/errno. */
int atomic_check_writable(const char *path);

#endif
