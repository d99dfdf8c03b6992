/*
 * Writing roff for man pages: a writer that escapes text and knows where its line starts,
 * and the pieces app/cmd/manpage.c builds capsule(1) from.
 */
#ifndef CAPSULE_ROFF_H
#define CAPSULE_ROFF_H

#include <stddef.h>
#include <stdio.h>

typedef struct roff {
    FILE *f;
    int bol;  /* at the beginning of an output line */
    int bold; /* inside `...` */
} roff;

/* n bytes of text, escaped; fill: newlines become spaces and leading blanks are dropped
 * (roff re-fills the text), else lines are kept (.nf blocks). */
void roff_put_n(roff *r, const char *text, size_t n, int fill);
/* The same for a NUL-ended text. */
void roff_put(roff *r, const char *text, int fill);
/* A macro line (".SH NAME"; arg may be NULL), on a line of its own. */
void roff_req(roff *r, const char *macro, const char *arg);
/* End the output line if one is open. */
void roff_endline(roff *r);
/* n bytes of text in font ft ('B' bold, 'I' italic), then roman again. */
void roff_font(roff *r, char ft, const char *text, size_t n);
/* A usage line or a placeholder: options bold, capitals and "run options" italic, lower-case
 * words bold when lower_literal (choice values), else italic. */
void roff_synopsis(roff *r, const char *s, int lower_literal);
/* A paragraph of text, re-filled, and the end of its line. */
void roff_paragraph(roff *r, const char *text);
/* A block of text kept line by line, indented. */
void roff_verbatim(roff *r, const char *text);
/* Help text laid out as --help prints it (two columns, indented continuations) as .TP items,
 * paragraphs and nested option items; line by line when it has no common second column. */
void roff_help_block(roff *r, const char *text);
/* What fn prints (a help_tail, a help_extra), as roff_help_block. */
void roff_help_fn(roff *r, void (*fn)(FILE *));

#endif
