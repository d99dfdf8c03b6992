/*
 * What the harnesses make of libFuzzer's bytes: a NUL-ended copy of them as text, or the
 * command-line arguments they hold, NUL-separated, after a command name.
 */
#ifndef CAPSULE_FUZZ_INPUT_H
#define CAPSULE_FUZZ_INPUT_H

#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define FUZZ_MAXARGS 64

/* The input as a NUL-ended string (malloc'ed; NULL when out of memory). */
static inline char *fuzz_text(const uint8_t *data, size_t size)
{
    char *buf = malloc(size + 1);
    if (buf) {
        memcpy(buf, data, size);
        buf[size] = '\0';
    }
    return buf;
}

/* argv[0] = name, then the input's NUL-separated strings (at most FUZZ_MAXARGS), argv[argc] =
 * NULL: argc, or 0 when out of memory. The strings live in *buf: free it. */
static inline int fuzz_argv(const uint8_t *data, size_t size, char *name, char **buf,
                            char *argv[FUZZ_MAXARGS + 2])
{
    if (!(*buf = fuzz_text(data, size)))
        return 0;
    int argc = 0;
    argv[argc++] = name;
    for (size_t k = 0; k < size && argc <= FUZZ_MAXARGS;) {
        argv[argc++] = *buf + k;
        k += strlen(*buf + k) + 1;
    }
    argv[argc] = NULL;
    return argc;
}

#endif
