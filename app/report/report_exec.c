/*
 * The commands report.md quotes, run as they are quoted (report.h): every number a section
 * gives is read from the output of the command printed beside it, run by this binary as a child
 * process (/proc/self/exe, so the same program and the same presets), its standard output and
 * error captured through a pipe, its CPU time from wait4. A command run twice is run once: the
 * outputs are kept in the report's cache by the command's text, and a task that asks for a
 * command another task is running waits for it (report_pool.c runs the tasks at once). A
 * figure's -o FILE and a table's --csv FILE are written into the report's directory. The
 * scanners read a value from the first (or the
 * k-th) line of an output that matches a scanf format, so a section names what it reads by the
 * words the command prints beside it.
 */
#include "report.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <spawn.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

/* The children's environment: the report's, with CAPSULE_PARENT=its pid (main.c: a child
 * whose report dies, even by SIGKILL, is sent SIGTERM); NULL when out of memory. */
static char **child_env(char *own, size_t len)
{
    size_t n = 0;
    while (environ[n])
        n++;
    char **env = malloc((n + 2) * sizeof *env);
    if (!env)
        return NULL;
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (strncmp(environ[i], CAPSULE_PARENT_ENV "=", sizeof CAPSULE_PARENT_ENV) != 0)
            env[k++] = environ[i];
    snprintf(own, len, "%s=%ld", CAPSULE_PARENT_ENV, (long)getpid());
    env[k++] = own;
    env[k] = NULL;
    return env;
}

/* Split a command line into words as a POSIX shell splits words of single quotes, backslashes
 * and plain characters (fig_spec_command's quoting); argv is argv0 and the words, NULL-ended,
 * all in one malloc'd block; the number of words, or -1. */
static int split_words(const char *argv0, const char *line, char ***out)
{
    size_t n = strlen(line), cap = n / 2 + 3;
    char **argv = malloc(cap * sizeof *argv + strlen(argv0) + n + 2 + n);
    if (!argv)
        return -1;
    char *w = (char *)(argv + cap);
    strcpy(w, argv0);
    int argc = 0;
    argv[argc++] = w;
    w += strlen(argv0) + 1;
    const char *p = line;
    while (*p) {
        while (*p == ' ')
            p++;
        if (!*p)
            break;
        argv[argc++] = w;
        while (*p && *p != ' ') {
            if (*p == '\'') {
                for (p++; *p && *p != '\''; p++)
                    *w++ = *p;
                if (*p)
                    p++;
            } else if (*p == '\\' && p[1]) {
                *w++ = p[1];
                p += 2;
            } else {
                *w++ = *p++;
            }
        }
        *w++ = '\0';
    }
    argv[argc] = NULL;
    *out = argv;
    return argc;
}

/* Run the binary with args, its output into *text (malloc'd), its CPU time into *cpu; the
 * exit status, or -1. The pipe is made close-on-exec under the spawn lock, so that a child
 * another task starts at the same time does not inherit its write end (the reader would then
 * wait for that child too). */
static int spawn_capture(mtx_t *spawn, const char *args, char **text, double *cpu)
{
    char self[4096];
    ssize_t k = readlink("/proc/self/exe", self, sizeof self - 1);
    char **argv = NULL;
    int fd[2];
    *text = NULL;
    if (k <= 0 || split_words("capsule", args, &argv) < 0)
        return -1;
    self[k] = '\0';
    mtx_lock(spawn);
    if (pipe(fd) != 0) {
        mtx_unlock(spawn);
        free(argv);
        return -1;
    }
    fcntl(fd[0], F_SETFD, FD_CLOEXEC);
    fcntl(fd[1], F_SETFD, FD_CLOEXEC);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fd[1], 1);
    posix_spawn_file_actions_adddup2(&fa, fd[1], 2);
    posix_spawn_file_actions_addclose(&fa, fd[0]);
    posix_spawn_file_actions_addclose(&fa, fd[1]);
    pid_t pid;
    char own[64];
    char **env = child_env(own, sizeof own);
    int e = posix_spawn(&pid, self, &fa, NULL, argv, env ? env : environ);
    posix_spawn_file_actions_destroy(&fa);
    free(env);
    free(argv);
    close(fd[1]);
    mtx_unlock(spawn);
    if (e != 0) {
        close(fd[0]);
        return -1;
    }
    size_t len = 0, cap = 4096;
    char *buf = malloc(cap);
    for (ssize_t r = 1; buf && r > 0;) {
        if (cap - len < 2048) {
            char *nb = realloc(buf, cap *= 2);
            if (!nb) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = nb;
        }
        r = read(fd[0], buf + len, cap - len - 1);
        if (r > 0)
            len += (size_t)r;
        else if (r < 0 && errno == EINTR)
            r = 1;
    }
    close(fd[0]);
    int status = 0;
    struct rusage ru;
    memset(&ru, 0, sizeof ru);
    while (wait4(pid, &status, 0, &ru) < 0 && errno == EINTR)
        ;
    *cpu = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
    if (!buf)
        return -1;
    buf[len] = '\0';
    *text = buf;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* The line quoted: "capsule CMD --preset P[ the user's --set] EXTRA". */
static int command_line(const report_ctx *c, char *buf, size_t len, const char *cmd,
                        const char *preset, const char *extra)
{
    int n = snprintf(buf, len, "%s", cmd);
    if (preset)
        n += snprintf(buf + n, len > (size_t)n ? len - (size_t)n : 0, " --preset %s", preset);
    for (int k = 0; k < c->nsets && preset; k++)
        n += snprintf(buf + n, len > (size_t)n ? len - (size_t)n : 0, " --set %s", c->sets[k]);
    if (extra && *extra)
        n += snprintf(buf + n, len > (size_t)n ? len - (size_t)n : 0, " %s", extra);
    return n > 0 && (size_t)n < len ? 0 : -1;
}

/* "DIR/FILE" into buf as one word of split_words: a backslash before each space, quote and
 * backslash, so that any directory name reaches the child as it is (truncated when too long). */
static void quote_path(char *buf, size_t len, const char *dir, const char *file)
{
    size_t n = 0;
    for (int part = 0; part < 2; part++)
        for (const char *p = part ? file : dir; *p && n + 3 < len; p++) {
            if (*p == ' ' || *p == '\'' || *p == '\\')
                buf[n++] = '\\';
            buf[n++] = *p;
            if (!part && !p[1] && n + 1 < len)
                buf[n++] = '/';
        }
    if (len)
        buf[n < len ? n : len - 1] = '\0';
}

/* The entry of line in the cache, or a new one (*mine set: the caller runs it); waits while
 * another task runs it. NULL when the cache is full. */
static report_out *cache_entry(report_cache *k, const char *line, int *mine)
{
    mtx_lock(&k->lock);
    report_out *o = NULL;
    for (int i = 0; i < k->nouts && !o; i++)
        if (strcmp(k->outs[i].cmd, line) == 0)
            o = &k->outs[i];
    *mine = !o && k->nouts < REPORT_OUTS;
    if (*mine) {
        o = &k->outs[k->nouts];
        memset(o, 0, sizeof *o);
        snprintf(o->cmd, sizeof o->cmd, "%s", line);
        k->nouts++;
    }
    while (o && !*mine && !o->done)
        cnd_wait(&k->ran, &k->lock);
    mtx_unlock(&k->lock);
    return o;
}

const report_out *report_run_line(report_ctx *c, const char *line, const char *out_dir)
{
    int mine;
    report_out *o = cache_entry(c->cache, line, &mine);
    if (!o || !mine)
        return o;
    char run[REPORT_CMD + 4200];
    /* a figure's -o FILE and a table's --csv FILE are written into the report's directory */
    const char *dash_o = strstr(line, " -o "), *csv = strstr(line, " --csv ");
    const char *at = dash_o ? dash_o : csv;
    size_t skip = dash_o ? 4 : 7;
    if (out_dir && at) {
        int n =
            snprintf(run, sizeof run, "%.*s %s ", (int)(at - line), line, dash_o ? "-o" : "--csv");
        quote_path(run + n, sizeof run - (size_t)n, out_dir, at + skip);
    } else {
        snprintf(run, sizeof run, "%s", line);
    }
    char *text = NULL;
    double cpu = 0;
    int status = spawn_capture(&c->cache->spawn, run, &text, &cpu);
    if (c->tty)
        fprintf(stderr, "report: capsule %s (%.1f s CPU)\n", line, cpu);
    mtx_lock(&c->cache->lock);
    o->text = text ? text : strdup("");
    o->status = o->text ? status : -1;
    o->cpu = cpu;
    o->done = 1;
    cnd_broadcast(&c->cache->ran);
    mtx_unlock(&c->cache->lock);
    return o;
}

const report_out *report_exec(report_ctx *c, const char *cmd, const char *preset, const char *fmt,
                              ...)
{
    char extra[2048] = "", line[REPORT_CMD];
    if (fmt) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(extra, sizeof extra, fmt, ap);
        va_end(ap);
    }
    if (command_line(c, line, sizeof line, cmd, preset, extra) != 0)
        return NULL;
    return report_run_line(c, line, c->dir);
}

/* Line k (from 0) of text that vsscanf(fmt) reads n values from; 0, or -1. */
static int scan_lines(const char *text, int k, int n, const char *fmt, va_list ap)
{
    for (const char *p = text; p && *p;) {
        const char *e = strchr(p, '\n');
        size_t len = e ? (size_t)(e - p) : strlen(p);
        char line[4096];
        snprintf(line, sizeof line, "%.*s", (int)(len < sizeof line ? len : sizeof line - 1), p);
        va_list aq;
        va_copy(aq, ap);
        int got = vsscanf(line, fmt, aq);
        va_end(aq);
        if (got == n && k-- == 0)
            return 0;
        p = e ? e + 1 : NULL;
    }
    return -1;
}

int report_scan(const report_out *o, int k, int n, const char *fmt, ...)
{
    if (!o || o->status != 0)
        return -1;
    va_list ap;
    va_start(ap, fmt);
    int st = scan_lines(o->text, k, n, fmt, ap);
    va_end(ap);
    return st;
}

int report_specials(const report_out *o, const char *param, report_special *sp, int max)
{
    char fmt[96];
    snprintf(fmt, sizeof fmt, " %%31s %s = %%lf %%399[^\n]", param);
    int n = 0;
    for (int k = 0; n < max; k++) {
        report_special *s = &sp[n];
        if (report_scan(o, k, 3, fmt, s->kind, &s->value, s->text) != 0)
            break;
        const char *c = strstr(s->text, " l/period, ");
        s->cm = c ? strtod(c + 11, NULL) : NAN;
        n++;
    }
    return n;
}

const report_out *report_branch(report_ctx *c, FILE *f, const char *preset, const char *args,
                                const char *intro, const char *param, report_special *sp, int max,
                                int *n)
{
    const report_out *cont = report_exec(c, "continue", preset, "%s", args);
    char q[REPORT_CMD + 16];
    fprintf(f, "%s (%s).\n\n", intro, report_q(q, sizeof q, cont));
    *n = report_specials(cont, param, sp, max);
    return cont;
}

int report_special_find(const report_special *sp, int n, const char *kind, int from)
{
    for (int i = from < 0 ? 0 : from; i < n; i++)
        if (strcmp(sp[i].kind, kind) == 0)
            return i;
    return -1;
}

int report_ctx_init(report_ctx *c)
{
    c->cache = calloc(1, sizeof *c->cache);
    if (!c->cache)
        return -1;
    if (mtx_init(&c->cache->lock, mtx_plain) != thrd_success) {
        free(c->cache);
        c->cache = NULL;
        return -1;
    }
    if (mtx_init(&c->cache->spawn, mtx_plain) != thrd_success) {
        mtx_destroy(&c->cache->lock);
        free(c->cache);
        c->cache = NULL;
        return -1;
    }
    if (cnd_init(&c->cache->ran) != thrd_success) {
        mtx_destroy(&c->cache->spawn);
        mtx_destroy(&c->cache->lock);
        free(c->cache);
        c->cache = NULL;
        return -1;
    }
    return 0;
}

void report_ctx_free(report_ctx *c)
{
    if (!c->cache)
        return;
    for (int i = 0; i < c->cache->nouts; i++)
        free(c->cache->outs[i].text);
    cnd_destroy(&c->cache->ran);
    mtx_destroy(&c->cache->spawn);
    mtx_destroy(&c->cache->lock);
    free(c->cache);
    c->cache = NULL;
}
