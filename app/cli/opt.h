/*
 * Declarative command-line options: every command is one cmd_entry with tables of options
 * (in the spirit of tmux's cmd_entry), read by one parser built on getopt_long, so that
 * `--name value` and `--name=value` work for every option and `--help`, the man page and the
 * shell completion come from the same tables.
 *
 * An option stores its value at an offset inside the command's argument struct (the group's
 * `base` plus the option's `offset`), or calls a function with the group's part of that struct.
 * Errors are one line on stderr naming the option and what was wrong ("capsule: --tol: 'x' is
 * not a number").
 */
#ifndef CAPSULE_OPT_H
#define CAPSULE_OPT_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

enum opt_type {
    OPT_FLAG,   /* int set to 1; takes no value */
    OPT_INT,    /* int, a whole number in [lo, hi] */
    OPT_DOUBLE, /* double, finite, in [lo, hi] (lo excluded when lo_open) */
    OPT_STRING, /* const char *, pointing into argv */
    OPT_CHOICE, /* int: the index of the value in choices "a|b|c" (or choice_values[index]) */
    OPT_CALL    /* fn(target + offset, "--name", values, ...) with nvalues values (0: a flag) */
};

/* An OPT_CALL handler: 0, or -1 with one sentence in err (it names the option itself; an
 * empty err means the handler printed its error already). */
typedef int (*opt_fn)(void *target, const char *opt, const char *const *values, char *err,
                      size_t errlen);

typedef struct opt_spec {
    const char *name;         /* long name without the dashes: "csv" for --csv */
    char shortname;           /* 'o' for -o, or 0 */
    int type;                 /* enum opt_type */
    const char *arg;          /* placeholder for --help ("FILE"); NULL for a flag */
    size_t offset;            /* where the value goes (OPT_CALL: what fn gets), from the group's
                                 target */
    double lo, hi;            /* OPT_INT, OPT_DOUBLE: the allowed range */
    int lo_open;              /* OPT_DOUBLE: lo itself is not allowed */
    const char *choices;      /* OPT_CHOICE: "dense|bisect" */
    const int *choice_values; /* OPT_CHOICE: stored instead of the index when not NULL */
    opt_fn fn;                /* OPT_CALL */
    int nvalues;              /* OPT_CALL: values taken (0, 1 or 2) */
    unsigned given;           /* bits or-ed into the parse's given mask when it appears */
    const char *help;         /* help text; '\n' starts a continuation line */
} opt_spec;

typedef struct opt_group {
    const char *title;           /* help heading ("Run options"); NULL: the command's own */
    const opt_spec *specs;       /* ends with an entry whose name is NULL */
    size_t base;                 /* offset of the group's target inside the argument struct */
    void (*help_extra)(FILE *f); /* printed after the group's options in --help, or NULL */
} opt_group;

typedef struct cmd_entry {
    const char *name;        /* "run" */
    const char *summary;     /* one line for `capsule --help` */
    const char *usage;       /* after "usage: capsule ": "run [run options] [--json]" */
    const char *about;       /* paragraph under the usage line */
    const opt_group *groups; /* ends with an entry whose specs is NULL */
    /* A non-option argument (figure KIND, replay PRESET); NULL: none is allowed. */
    int (*positional)(void *args, const char *arg, char *err, size_t errlen);
    void (*help_tail)(FILE *f);         /* printed at the end of --help, or NULL */
    int (*exec)(int argc, char **argv); /* the command; argv[0] is its name */
} cmd_entry;

/* What opt_parse returns: go on, or stop with the given exit code. */
enum { OPT_GO = -1 };

/*
 * Parse argv[1..argc-1] (argv[0] is the command's name) into args by c's tables. --help and -h
 * print the help on stdout and return 0; an error is printed and returns 2; otherwise returns
 * OPT_GO. given (may be NULL) collects the given bits of the options that appeared.
 */
int opt_parse(const cmd_entry *c, int argc, char **argv, void *args, unsigned *given);
/* The help text of a command: usage, about, every group's options, the tail. */
void opt_help(FILE *f, const cmd_entry *c);
/* The number parsers of the options, for values an option handler takes apart (NAME:FROM:TO:N):
 * 0, or -1 with "capsule: OPT: 'TEXT' is not a number" (or out of range) printed. A double
 * must be finite and in [lo, hi] (lo excluded when lo_open; -HUGE_VAL and HUGE_VAL for none). */
int opt_int(const char *opt, const char *text, long lo, long hi, int *v);
int opt_double(const char *opt, const char *text, double lo, int lo_open, double hi, double *v);
/* Print "capsule: " + the message + newline on stderr, every huge word in it cut
 * (parse_shorten), so an argument of any length is echoed in a line (cli_error is this). */
void opt_verror(const char *fmt, va_list ap);
/* Send this thread's error messages (without "capsule: ") to fn(user, message) instead of
 * stderr, until opt_error_sink(NULL, NULL): libcapsule keeps them as the call's error. */
void opt_error_sink(void (*fn)(void *user, const char *msg), void *user);
/* Only the option groups of that text. */
void opt_help_groups(FILE *f, const cmd_entry *c);
/* "--name ARG" as --help shows it, into buf. */
void opt_spec_text(const opt_spec *s, char *buf, size_t len);

#endif
