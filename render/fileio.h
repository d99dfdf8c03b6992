/*
 * Atomic file output: write to a temporary name beside the target, then rename, so a failed
 * run never leaves a half-written file and never clobbers a good one.
 */
#ifndef CAPSULE_FILEIO_H
#define CAPSULE_FILEIO_H

#include <stdio.h>

typedef struct fileio_file {
    FILE *f;
    char path[4096];
    char tmp[4200];
} fileio_file;

/* Open PATH.tmp.PID for writing; returns 0, or -1 with errno set. */
int fileio_open(fileio_file *af, const char *path);
/* Make a temporary name for PATH (for writers that open files themselves, like Cairo). */
void fileio_tmpname(const char *path, char *tmp, size_t len);
/* Flush, close and rename onto the target; returns 0, or -1 (temporary removed). */
int fileio_commit(fileio_file *af);
/* Close and remove the temporary. */
void fileio_abort(fileio_file *af);
/* Can a file be created at PATH (its directory exists and is writable)? 0 or -1/errno. */
int fileio_check_writable(const char *path);

#endif
