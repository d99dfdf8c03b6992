/*
 * File output that never leaves a half-written file and never replaces what it should not.
 *
 * A regular file (or a name that does not exist yet) is written under a temporary name in the
 * same directory, ".NAME.capsule-tmp.PID", and renamed over the target when complete; a failed
 * or interrupted write leaves the old file as it was. A symlink is followed: its target is
 * written, the link stays. A FIFO or a character device (/dev/null, a terminal) is written
 * through directly, never replaced; a directory, a block device or a socket is refused. A
 * path that is the process's own standard output or error (/dev/stdout, /proc/self/fd/1, or
 * the very file or pipe it is) is written through that stream: never renamed over, so a log
 * that stdout appends to keeps what it held, and a pipe works.
 * Temporaries left by a process that was killed inside the rename window are recognised by
 * their name and removed the next time a file is written in that directory.
 */
#ifndef CAPSULE_FILEIO_H
#define CAPSULE_FILEIO_H

#include <stdio.h>

typedef struct fileio_file {
    FILE *f;
    int direct;      /* writing straight into a FIFO or device: no temporary, no rename */
    int stream;      /* 1 or 2: f is stdout or stderr itself (kept open), else 0 */
    int err;         /* errno of the first failed write (fileio_failed), or 0 */
    char path[4096]; /* the target, symlinks resolved */
    char tmp[4200];
} fileio_file;

/* Open PATH for writing as above; returns 0, or -1 with errno set (fileio_strerror). */
int fileio_open(fileio_file *af, const char *path);
/* The temporary name for PATH's target (for writers that open files themselves, like Cairo);
 * stale temporaries of dead capsule processes in that directory are removed. */
void fileio_tmpname(const char *path, char *tmp, size_t len);
/* Put the finished temporary TMP in place of PATH (rename, or a copy into a FIFO or device);
 * 0, or -1 with errno set. The temporary is gone either way. */
int fileio_place(const char *tmp, const char *path);
/* 1 when a write to af->f has failed (ferror), keeping the first failure's errno for the
 * commit's error: a writer calls it to stop early. */
int fileio_failed(fileio_file *af);
/* Check every write, flush, close and put in place; returns 0, or -1 with errno set (ENOSPC,
 * EIO, ...) and nothing left under either name but the old target. */
int fileio_commit(fileio_file *af);
/* Close and remove the temporary (a FIFO or device is only closed). */
void fileio_abort(fileio_file *af);
/* Could PATH be written: not "", its directory exists and is writable, and it is not a
 * directory, block device or socket. 0, or -1 with errno set. Call it before long work. */
int fileio_check_writable(const char *path);
/* 1 when paths a and b name one file: the same device and inode where both exist (symlinks
 * followed), else the same directory (realpath) and name; 0 otherwise. */
int fileio_same_file(const char *a, const char *b);
/* The process's own standard output (1) or error (2) when PATH names it (/dev/stdout,
 * /proc/self/fd/2, or the file or pipe it is: the same device and inode), else 0. */
int fileio_std_stream(const char *path);
/* strerror, with the reasons of this module in words: "it is a directory", "it is not a
 * regular file, FIFO or character device", "the FIFO has no reader", "the name is empty". */
const char *fileio_strerror(int err);

#endif
