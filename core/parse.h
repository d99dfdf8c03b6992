/*
 * Text to numbers and choices, shared by everything that reads values a person typed: the
 * parameter table (params_set_text), the command-line options and the preset files. Every
 * function reads the whole text (no trailing characters) and, where it can fail with a
 * message, writes one sentence that starts with the caller's label and quotes the text.
 */
#ifndef CAPSULE_PARSE_H
#define CAPSULE_PARSE_H

#include <stddef.h>

/* What parse_number / parse_whole found wrong (0 = ok). */
enum { PARSE_OK = 0, PARSE_ESYNTAX, PARSE_ENONFINITE, PARSE_ERANGE, PARSE_EUNDERFLOW };
/* Why PARSE_EUNDERFLOW, for messages. */
#define PARSE_TINY "under 2.2e-308, the least normal double: read as 0 or losing digits"

/* The whole text as a finite double (strtod): PARSE_OK, PARSE_ESYNTAX, PARSE_ENONFINITE, or
 * PARSE_EUNDERFLOW for a number that is not 0 but would be read as 0 or a subnormal (1e-400,
 * 1e-310). */
int parse_number(const char *text, double *v);
/* The whole text as a base-10 long (strtol): PARSE_OK or PARSE_ESYNTAX (also on overflow). */
int parse_whole(const char *text, long *v);

/*
 * A finite double in [lo, hi] (lo excluded when lo_open). On error returns the PARSE_E* code
 * and writes "LABEL: 'TEXT' is not a number", "... is not a finite number", "... is too small to
 * hold (...)" or "LABEL: TEXT is out of range (must be in [lo, hi])" (or "must be >= lo", "must
 * be > lo and <= hi").
 */
int parse_double_in(const char *label, const char *text, double lo, int lo_open, double hi,
                    double *v, char *err, size_t errlen);
/* A whole number in [lo, hi]: "LABEL: 'TEXT' is not a whole number", "LABEL: N is out of range
 * (must be lo to hi)". */
int parse_int_in(const char *label, const char *text, long lo, long hi, int *v, char *err,
                 size_t errlen);

/* Index of text in choices "a|b|c", or -1. */
int parse_choice(const char *choices, const char *text);
/* Number of choices in "a|b|c". */
int parse_choice_count(const char *choices);
/* Choice k of "a|b|c" into buf ("" when k is out of range). */
void parse_choice_name(const char *choices, int k, char *buf, size_t len);
/* The choices as prose: "a, b or c". */
void parse_choice_list(const char *choices, char *buf, size_t len);

/* text for quoting in a message: itself when short, else its first 48 and last 8 characters
 * around "..." in buf (len >= 64). */
const char *parse_quote(const char *text, char *buf, size_t len);
/* Cut every run of more than 80 non-blank characters in msg to its first 48, "..." and its
 * last 8, in place, so that an error quoting a huge argument stays one readable line. */
void parse_shorten(char *msg);

#endif
