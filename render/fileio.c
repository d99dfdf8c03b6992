/* Atomic file output through a temporary name and rename(2). */
#include "fileio.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

void fileio_tmpname(const char *path, char *tmp, size_t len)
{
    snprintf(tmp, len, "%s.tmp.%ld", path, (long)getpid());
}

int fileio_open(fileio_file *af, const char *path)
{
    memset(af, 0, sizeof *af);
    if (strlen(path) >= sizeof af->path) {
        errno = ENAMETOOLONG;
        return -1;
    }
    strcpy(af->path, path);
    fileio_tmpname(path, af->tmp, sizeof af->tmp);
    af->f = fopen(af->tmp, "w");
    return af->f ? 0 : -1;
}

int fileio_commit(fileio_file *af)
{
    int bad = ferror(af->f);
    if (fclose(af->f) != 0)
        bad = 1;
    af->f = NULL;
    if (bad || rename(af->tmp, af->path) != 0) {
        int e = errno ? errno : EIO;
        remove(af->tmp);
        errno = e;
        return -1;
    }
    return 0;
}

void fileio_abort(fileio_file *af)
{
    if (af->f)
        fclose(af->f);
    af->f = NULL;
    remove(af->tmp);
}

int fileio_check_writable(const char *path)
{
    char dir[4096];
    const char *slash = strrchr(path, '/');
    if (!slash)
        strcpy(dir, ".");
    else if (slash == path)
        strcpy(dir, "/");
    else
        snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
    return access(dir, W_OK);
}
