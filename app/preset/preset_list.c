/*
 * Loading presets by name or file and listing them: a name is looked up in the search
 * directories (preset_find), the file read whole and handed to preset_parse; the listing
 * walks every directory, sorted, a name found earlier hiding the same name further down.
 */
#include "preset.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Open a preset file for reading: never blocking (a FIFO opened plainly waits for a writer
 * forever), and only a regular file (anything else fails with ENOTSUP, or EISDIR). */
static FILE *open_regular(const char *path)
{
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return NULL;
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        int e = S_ISDIR(st.st_mode) ? EISDIR : ENOTSUP;
        close(fd);
        errno = e;
        return NULL;
    }
    int fl = fcntl(fd, F_GETFL);
    if (fl != -1)
        fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    FILE *f = fdopen(fd, "rb");
    if (!f)
        close(fd);
    return f;
}

static int read_all(const char *path, char **out, size_t *len)
{
    FILE *f = open_regular(path);
    if (!f)
        return -1;
    size_t cap = 4096, n = 0;
    char *b = malloc(cap);
    if (!b) {
        fclose(f);
        return -1;
    }
    size_t k;
    while ((k = fread(b + n, 1, cap - n, f)) > 0) {
        n += k;
        if (n == cap) {
            if (cap > (1u << 24)) {
                free(b);
                fclose(f);
                errno = EFBIG;
                return -1;
            }
            char *nb = realloc(b, cap *= 2);
            if (!nb) {
                free(b);
                fclose(f);
                return -1;
            }
            b = nb;
        }
    }
    int bad = ferror(f);
    fclose(f);
    if (bad) {
        free(b);
        errno = EIO;
        return -1;
    }
    *out = b;
    *len = n;
    return 0;
}

static int load_file(const char *path, preset *ps, char *err, size_t errlen)
{
    char *buf;
    size_t len;
    if (read_all(path, &buf, &len) != 0) {
        snprintf(err, errlen, "%s: cannot read: %s", path,
                 errno == ENOTSUP ? "it is not a regular file" : strerror(errno));
        return errno == ENOENT ? PRESET_ENOTFOUND : PRESET_EIO;
    }
    preset tmp;
    preset_init(&tmp);
    int r = preset_parse(path, buf, len, &tmp, err, errlen);
    free(buf);
    if (r)
        return r;
    snprintf(tmp.path, sizeof tmp.path, "%s", path);
    if (!tmp.name[0]) {
        const char *b = strrchr(path, '/');
        b = b ? b + 1 : path;
        size_t n = strlen(b);
        if (n > 4 && strcmp(b + n - 4, ".ini") == 0)
            n -= 4;
        snprintf(tmp.name, sizeof tmp.name, "%.*s", (int)(n < 127 ? n : 127), b);
    }
    preset_free(ps);
    *ps = tmp;
    return 0;
}

int preset_load(const char *name_or_path, preset *ps, char *err, size_t errlen)
{
    if (preset_is_path(name_or_path))
        return load_file(name_or_path, ps, err, errlen);
    char path[4200];
    if (!*name_or_path || preset_find(name_or_path, path, sizeof path) != 0) {
        char user[4096];
        if (preset_user_dir(user, sizeof user) != 0)
            snprintf(user, sizeof user, "no user presets: %s", PRESET_NO_USER_DIR);
        snprintf(err, errlen,
                 "no preset named '%s' (shipped presets or %s; `capsule presets` lists them)",
                 name_or_path, user);
        return PRESET_ENOTFOUND;
    }
    return load_file(path, ps, err, errlen);
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

void preset_list(void (*fn)(void *user, const char *name, const char *description,
                            const char *path),
                 void *user)
{
    char dirs[4][4096];
    int nd = preset_search_dirs(dirs, 4);
    char **seen = NULL;
    size_t nseen = 0;
    for (int d = 0; d < nd; d++) {
        /* the same directory reached twice (CAPSULE_PRESET_DIR = source tree) */
        char real[PATH_MAX];
        if (!realpath(dirs[d], real))
            continue;
        int dup = 0;
        for (int e = 0; e < d; e++) {
            char r2[PATH_MAX];
            if (realpath(dirs[e], r2) && strcmp(r2, real) == 0)
                dup = 1;
        }
        if (dup)
            continue;
        DIR *dir = opendir(dirs[d]);
        if (!dir)
            continue;
        char **names = NULL;
        size_t nn = 0;
        struct dirent *de;
        while ((de = readdir(dir))) {
            size_t n = strlen(de->d_name);
            if (n <= 4 || strcmp(de->d_name + n - 4, ".ini") != 0 || de->d_name[0] == '.')
                continue;
            char **nn2 = realloc(names, (nn + 1) * sizeof *names);
            if (!nn2)
                break;
            names = nn2;
            names[nn] = strndup(de->d_name, n - 4);
            if (names[nn])
                nn++;
        }
        closedir(dir);
        qsort(names, nn, sizeof *names, cmp_str);
        for (size_t i = 0; i < nn; i++) {
            int shadow = 0;
            for (size_t k = 0; k < nseen; k++)
                if (strcmp(seen[k], names[i]) == 0)
                    shadow = 1;
            if (!shadow) {
                char path[4200], err[600];
                if (snprintf(path, sizeof path, "%s/%s.ini", dirs[d], names[i]) >=
                    (int)sizeof path) {
                    free(names[i]);
                    continue;
                }
                preset ps;
                preset_init(&ps);
                if (load_file(path, &ps, err, sizeof err) == 0)
                    fn(user, names[i], ps.description, path);
                else
                    fn(user, names[i], err, path);
                preset_free(&ps);
                char **s2 = realloc(seen, (nseen + 1) * sizeof *seen);
                if (s2) {
                    seen = s2;
                    seen[nseen++] = names[i];
                    names[i] = NULL;
                }
            }
            free(names[i]);
        }
        free(names);
    }
    for (size_t k = 0; k < nseen; k++)
        free(seen[k]);
    free(seen);
}
