/*
 * Writing presets: the INI text of a preset (every primary parameter of the table with the
 * fewest digits that read back to the same double, so a saved preset loads back bit for bit;
 * texts with \\, \; and \# escaped and wrapped onto indented continuation lines, a word too
 * long for a line cut with a trailing backslash, so any text loads back as it was) and saving
 * it atomically, never over an existing file unless asked to.
 */
#include "preset.h"
#include "fileio.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The text as presets hold it: every run of white space one space, none at either end. */
static void canonical(const char *in, char *out, size_t len)
{
    size_t o = 0;
    int space = 0;
    for (const char *q = in; *q && o + 1 < len; q++) {
        if (isspace((unsigned char)*q)) {
            space = o > 0;
            continue;
        }
        if (space && o + 2 < len)
            out[o++] = ' ';
        space = 0;
        out[o++] = *q;
    }
    out[o] = '\0';
}

/* One character as the file spells it: \\, \; and \# escaped, so that no text can start a
 * comment or read back differently (app/preset/preset_parse.c unescapes). Returns its length. */
static int unit_of(char ch, char out[3])
{
    if (ch == '\\' || ch == ';' || ch == '#') {
        out[0] = '\\';
        out[1] = ch;
        out[2] = '\0';
        return 2;
    }
    out[0] = ch;
    out[1] = '\0';
    return 1;
}

#define LINE_MAX_COLS 96 /* well under inih's 198 characters */

/*
 * "key = text" for a text key, on as many lines as it takes: breaks go between words onto
 * indented continuation lines (read back as one space), and a word too long for a line is cut
 * between characters with a trailing backslash (read back as nothing).
 */
static void write_text(FILE *f, const char *key, const char *text)
{
    char buf[1024];
    canonical(text, buf, sizeof buf);
    if (!buf[0])
        return;
    int col = fprintf(f, "%s =", key), fresh = 1; /* fresh: nothing of the text on this line */
    for (const char *w = buf; *w;) {
        size_t n = strcspn(w, " ");
        int ew = 0;
        char u[3];
        for (size_t i = 0; i < n; i++)
            ew += unit_of(w[i], u);
        if (!fresh && col + 1 + ew > LINE_MAX_COLS) {
            fputs("\n  ", f);
            col = 2;
        }
        fputc(' ', f);
        col++;
        for (size_t i = 0; i < n; i++) {
            int k = unit_of(w[i], u);
            /* cut a long word between characters, not inside a UTF-8 one (at most three
             * continuation bytes): a longer run of them is no UTF-8 and is cut anyway */
            int inside = ((unsigned char)w[i] & 0xC0) == 0x80;
            if (i > 0 && col + k + 1 > LINE_MAX_COLS + (inside ? 4 : 0)) {
                fputs("\\\n   ", f);
                col = 3;
            }
            fputs(u, f);
            col += k;
        }
        fresh = 0;
        w += n;
        while (*w == ' ')
            w++;
    }
    fputc('\n', f);
}

/* The shortest of %.15g, %.16g, %.17g that reads back to the same double (bit exact). */
static void format_exact(double x, char *buf, size_t len)
{
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, len, "%.*g", prec, x);
        double back = strtod(buf, NULL);
        if (memcmp(&back, &x, sizeof x) == 0)
            return;
    }
}

/* "name = value ; help [unit]" for parameter i, the value exact (choices by name). */
static void write_param(FILE *f, const capsule_params *p, int i)
{
    const param_info *e = params_info((size_t)i);
    char v[64];
    if (e->kind == PK_CHOICE)
        params_format(p, i, v, sizeof v);
    else
        format_exact(params_get(p, i), v, sizeof v);
    char line[160];
    int n = snprintf(line, sizeof line, "%s = %s", e->name, v);
    fprintf(f, "%s%*s ; %s [%s]\n", line, n < 32 ? 32 - n : 0, "", e->help, e->unit);
}

/* Every primary parameter of the table, the initial state's or the model's. */
static void write_params(FILE *f, const capsule_params *p, int initial)
{
    for (size_t i = 0; i < params_count(); i++)
        if (params_is_primary((int)i) && (params_info(i)->kind == PK_INITIAL) == initial)
            write_param(f, p, (int)i);
}

/* format_exact into a 40-byte buffer, returned for use in printf. */
static const char *exact(double x, char *buf)
{
    format_exact(x, buf, 40);
    return buf;
}

int preset_write(FILE *f, const preset *ps)
{
    char b[40];
    const capsule_params *p = &ps->p;
    fputs("# capsule preset (INI). Comments start with # or ; and units follow the ';'.\n"
          "# Model parameters are dimensionless (docs/MODEL.md 1); lambda = M/m.\n",
          f);
    fputs("\n[preset]\n", f);
    write_text(f, "name", ps->name);
    write_text(f, "description", ps->description);
    write_text(f, "figures", ps->figures);
    fputs("\n[model]\n", f);
    write_params(f, p, 0);
    fputs("\n[initial]\n", f);
    write_params(f, p, 1);
    if (ps->method[0] || ps->tol > 0 || ps->dt > 0) {
        fputs("\n[solver]\n", f);
        if (ps->method[0])
            fprintf(f, "method = %s\n", ps->method);
        if (ps->tol > 0)
            fprintf(f, "tol = %s\n", exact(ps->tol, b));
        if (ps->dt > 0)
            fprintf(f, "dt = %s ; fixed step in tau\n", exact(ps->dt, b));
    }
    if (ps->transient >= 0 || ps->periods > 0 || ps->tau_end > 0 || ps->has_final_state ||
        ps->converge >= 0) {
        fputs("\n[run]\n", f);
        if (ps->transient >= 0)
            fprintf(f, "transient = %d ; periods discarded\n", ps->transient);
        if (ps->periods > 0)
            fprintf(f, "periods = %d ; periods recorded\n", ps->periods);
        if (ps->converge >= 0)
            fprintf(f, "converge = %s ; %s\n", ps->converge ? "yes" : "no",
                    ps->converge ? "the transient ends once converged" : "a fixed transient");
        if (ps->tau_end > 0)
            fprintf(f, "tau_end = %s ; replay ends here (tau)\n", exact(ps->tau_end, b));
        if (ps->has_final_state) {
            fputs("final_state =", f);
            for (int k = 0; k < 4; k++)
                fprintf(f, " %s", exact(ps->final_state[k], b));
            fputs(" ; theta theta' X X' the recording reached at tau_end\n", f);
        }
    }
    if (ps->has_sweep) {
        static const char *const dir[] = {"up", "up", "down", "both"};
        char b2[40];
        fprintf(
            f,
            "\n[sweep]\nparam = %s\nfrom = %s\nto = %s\nsteps = %d\nic = %s\n"
            "direction = %s\n",
            ps->sweep_param, exact(ps->sweep_from, b), exact(ps->sweep_to, b2), ps->sweep_steps,
            ps->sweep_ic == SWEEP_FOLLOW ? "follow" : "fresh",
            dir[ps->sweep_direction >= 0 && ps->sweep_direction <= 3 ? ps->sweep_direction : 0]);
    }
    if (ps->timeline.n) {
        fputs("\n[timeline]\n# change = TAU NAME VALUE: at tau, set NAME to VALUE\n", f);
        for (size_t k = 0; k < ps->timeline.n; k++) {
            const timeline_entry *t = &ps->timeline.entries[k];
            capsule_params s = *p;
            char v[40];
            if (params_info((size_t)t->param)->kind == PK_CHOICE) {
                params_set(&s, t->param, t->value);
                params_format(&s, t->param, v, sizeof v);
            } else {
                exact(t->value, v);
            }
            fprintf(f, "change = %s %s %s\n", exact(t->tau, b), params_info((size_t)t->param)->name,
                    v);
        }
    }
    return ferror(f) ? -1 : 0;
}

static int mkdir_p(const char *dir)
{
    char b[4096];
    snprintf(b, sizeof b, "%s", dir);
    for (char *s = b + 1; *s; s++) {
        if (*s != '/')
            continue;
        *s = '\0';
        if (mkdir(b, 0755) != 0 && errno != EEXIST)
            return -1;
        *s = '/';
    }
    if (mkdir(b, 0755) != 0 && errno != EEXIST)
        return -1;
    return 0;
}

int preset_save_path(const char *name_or_path, char *path, size_t len)
{
    if (preset_is_path(name_or_path)) {
        snprintf(path, len, "%s", name_or_path);
        return 0;
    }
    if (!*name_or_path)
        return PRESET_EINVAL;
    char user[4096];
    if (preset_user_dir(user, sizeof user) != 0)
        return PRESET_ENOTFOUND;
    snprintf(path, len, "%s/%s.ini", user, name_or_path);
    return 0;
}

/* Could dir be made (mkdir -p) and written: its nearest existing ancestor is a directory this
 * process may write in. 0, or -1 with errno. */
static int dir_writable(const char *dir)
{
    char b[4096];
    snprintf(b, sizeof b, "%s", dir);
    for (;;) {
        struct stat st;
        if (stat(b, &st) == 0) {
            if (!S_ISDIR(st.st_mode)) {
                errno = ENOTDIR;
                return -1;
            }
            return access(b, W_OK | X_OK);
        }
        if (errno != ENOENT)
            return -1;
        char *s = strrchr(b, '/');
        if (!s || s == b) {
            errno = ENOENT;
            return -1;
        }
        *s = '\0';
    }
}

int preset_save_check(const char *name_or_path, int force, char *err, size_t errlen)
{
    char path[4200];
    int st = preset_save_path(name_or_path, path, sizeof path);
    if (st == PRESET_ENOTFOUND) {
        snprintf(err, errlen,
                 "'%s': no directory for your own presets: %s (set one, or give a file path)",
                 name_or_path, PRESET_NO_USER_DIR);
        return PRESET_EINVAL;
    }
    if (st != 0) {
        snprintf(err, errlen, "'%s' is not a preset name or file", name_or_path);
        return PRESET_EINVAL;
    }
    if (!preset_is_path(name_or_path)) {
        /* a user preset named like a shipped one would never be found (shipped come first) */
        char found[4200], user[4096];
        preset_user_dir(user, sizeof user);
        size_t ul = strlen(user);
        if (preset_find(name_or_path, found, sizeof found) == 0 &&
            !(strncmp(found, user, ul) == 0 && found[ul] == '/')) {
            snprintf(err, errlen,
                     "'%s' is a shipped preset (%s); save under another name or to a path",
                     name_or_path, found);
            return PRESET_EEXIST;
        }
        if (dir_writable(user) != 0) {
            snprintf(err, errlen, "%s: cannot create or write the directory of your presets: %s",
                     user, fileio_strerror(errno));
            return PRESET_EIO;
        }
    }
    struct stat sd;
    char user[4096];
    int made = preset_is_path(name_or_path) ||
               (preset_user_dir(user, sizeof user) == 0 && stat(user, &sd) == 0);
    if (made && fileio_check_writable(path) != 0) { /* else the directory is yet to be made */
        snprintf(err, errlen, "%s: cannot write there: %s", path, fileio_strerror(errno));
        return errno == ENOENT || errno == ENOTDIR ? PRESET_EINVAL : PRESET_EIO;
    }
    if (!force && access(path, F_OK) == 0) {
        snprintf(err, errlen, "%s exists; not overwriting it (use --force to replace it)", path);
        return PRESET_EEXIST;
    }
    return 0;
}

int preset_save(const preset *ps, const char *name_or_path, int force, char *err, size_t errlen)
{
    char path[4200], user[4096];
    int st = preset_save_check(name_or_path, force, err, errlen);
    if (st != 0)
        return st;
    preset_save_path(name_or_path, path, sizeof path);
    if (!preset_is_path(name_or_path) && preset_user_dir(user, sizeof user) == 0 &&
        mkdir_p(user) != 0) {
        snprintf(err, errlen, "%s: cannot create the directory: %s", user, fileio_strerror(errno));
        return PRESET_EIO;
    }
    fileio_file af;
    if (fileio_open(&af, path) != 0) {
        snprintf(err, errlen, "%s: cannot write: %s", path, fileio_strerror(errno));
        return PRESET_EIO;
    }
    if (preset_write(af.f, ps) != 0 || fflush(af.f) != 0) {
        snprintf(err, errlen, "%s: write failed: %s", path, fileio_strerror(errno));
        fileio_abort(&af);
        return PRESET_EIO;
    }
    if (!force) {
        /* no-clobber: link(2) fails if the target appeared meanwhile */
        int bad = ferror(af.f);
        if (fclose(af.f) != 0)
            bad = 1;
        af.f = NULL;
        if (bad) {
            snprintf(err, errlen, "%s: write failed", path);
            remove(af.tmp);
            return PRESET_EIO;
        }
        if (link(af.tmp, path) != 0) {
            int e = errno;
            remove(af.tmp);
            if (e == EEXIST) {
                snprintf(err, errlen, "%s exists; not overwriting it (use --force to replace it)",
                         path);
                return PRESET_EEXIST;
            }
            /* file systems without hard links: fall back to rename after a last check */
            if (access(path, F_OK) == 0) {
                snprintf(err, errlen, "%s exists; not overwriting it", path);
                return PRESET_EEXIST;
            }
            if (fileio_open(&af, path) != 0 || preset_write(af.f, ps) != 0 ||
                fileio_commit(&af) != 0) {
                snprintf(err, errlen, "%s: cannot write: %s", path, fileio_strerror(e));
                return PRESET_EIO;
            }
            return 0;
        }
        remove(af.tmp);
        return 0;
    }
    if (fileio_commit(&af) != 0) {
        snprintf(err, errlen, "%s: write failed: %s", path, fileio_strerror(errno));
        return PRESET_EIO;
    }
    return 0;
}
