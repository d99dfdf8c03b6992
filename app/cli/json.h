/*
 * The JSON writer of every command's --json (app/cli/json.c): a streaming emitter that writes
 * each value as it is given, so nothing is held in memory whatever the size of the output.
 *
 * A container is opened with a layout: JSON_LINES puts each member on its own line, indented
 * two spaces per level, and the closing bracket on a line of its own; JSON_INLINE puts the
 * members on one line separated by ", " (and everything inside it too). Members of an object
 * are written with their key, elements of an array and the top-level value with key NULL.
 * Numbers are %.17g (they read back as the same double), null when not finite; strings are
 * escaped and any byte that is not UTF-8 becomes U+FFFD, so the output is always valid JSON.
 */
#ifndef CAPSULE_JSON_H
#define CAPSULE_JSON_H

#include <stddef.h>
#include <stdio.h>

#include "params.h"

enum json_layout { JSON_INLINE = 0, JSON_LINES = 1 };
#define JSON_MAX_DEPTH 16

typedef struct json_writer {
    FILE *f;
    int depth;                            /* open containers */
    size_t n[JSON_MAX_DEPTH];             /* members written so far in each */
    unsigned char lines[JSON_MAX_DEPTH];  /* 1: that container is JSON_LINES */
    unsigned char object[JSON_MAX_DEPTH]; /* 1: an object (its members need keys) */
    int values;                           /* top-level values written (a document has one) */
    int misuse; /* a key where none belongs, none where one does, too deep, an unmatched end */
} json_writer;

/* Start a document on f (nothing is written yet). */
void json_begin(json_writer *w, FILE *f);
/* End it with a newline: 0, or -1 when a container is still open, the writer was misused
 * or f has a write error. */
int json_finish(json_writer *w);

/* Open an object or array as member key (NULL in an array or at the top), with a layout. */
void json_object(json_writer *w, const char *key, int layout);
void json_array(json_writer *w, const char *key, int layout);
/* Close the innermost open container. */
void json_end(json_writer *w);

/* Values, as member key (NULL in an array or at the top). A NULL string is written null. */
void json_str(json_writer *w, const char *key, const char *s);
void json_num(json_writer *w, const char *key, double v);
void json_int(json_writer *w, const char *key, long long v);
void json_bool(json_writer *w, const char *key, int v);
void json_null(json_writer *w, const char *key);
/* An inline array of n numbers. */
void json_nums(json_writer *w, const char *key, const double *v, size_t n);
/* An inline object of the parameters: every table entry (choices by name), omega_n and the
 * period in tau. */
void json_params(json_writer *w, const char *key, const capsule_params *p);

/* The length of the UTF-8 sequence at s (1 to 4), or 0 if it is not one: a bad lead or
 * continuation byte, an overlong form, a surrogate or a code point above U+10FFFF. */
int json_utf8_length(const unsigned char *s);

#endif
