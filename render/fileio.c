/*
 * Safe file output (fileio.h). Every writer resolves the target first: symlinks are followed
 * by hand (readlink, up to 40 levels, so a dangling link names the file to create), then the
 * target's type decides. A regular file or a new name gets a temporary beside it that is
 * renamed over it at the end, with the old file's permissions; a FIFO or a character device
 * is opened directly (a FIFO without O_NONBLOCK would block until a reader comes: with it,
 * no reader is an error), so /dev/null stays a device even for root. A path that is the
 * process's own standard output or error (/dev/stdout, /proc/self/fd/2, the log that stdout
 * appends to: the same device and inode) is written through that stream, in order with what
 * else goes there and at its offset. The temporary's name, ".NAME.capsule-tmp.PID" (cut, with
 * a hash, where that would be too long a name), lets a later writer find those of dead
 * processes and remove them.
 */
#include "fileio.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#define TMP_TAG ".capsule-tmp."

const char *fileio_strerror(int err)
{
    switch (err) {
    case EISDIR:
        return "it is a directory";
    case ENOTSUP:
        return "it is not a regular file, FIFO or character device";
    case ENXIO:
        return "the FIFO has no reader";
    case EINVAL:
        return "the file name is empty";
    default:
        return strerror(err);
    }
}

int fileio_std_stream(const char *path)
{
    struct stat st, fs;
    if (!path || !*path || stat(path, &st) != 0)
        return 0;
    for (int fd = 1; fd <= 2; fd++)
        if (fstat(fd, &fs) == 0 && fs.st_dev == st.st_dev && fs.st_ino == st.st_ino)
            return fd;
    return 0;
}

/* PATH with its symlinks followed (a dangling one gives the name it points to) into out. */
static int resolve(const char *path, char *out, size_t len)
{
    if (!path || !*path) {
        errno = EINVAL;
        return -1;
    }
    if (strlen(path) >= len) {
        errno = ENAMETOOLONG;
        return -1;
    }
    strcpy(out, path);
    for (int depth = 0; depth < 40; depth++) {
        struct stat st;
        if (lstat(out, &st) != 0 || !S_ISLNK(st.st_mode))
            return 0;
        char link[4096];
        ssize_t n = readlink(out, link, sizeof link - 1);
        if (n < 0)
            return -1;
        link[n] = '\0';
        if (link[0] == '/') {
            if ((size_t)n >= len) {
                errno = ENAMETOOLONG;
                return -1;
            }
            strcpy(out, link);
        } else {
            char *slash = strrchr(out, '/');
            size_t dl = slash ? (size_t)(slash - out) + 1 : 0;
            if (dl + (size_t)n >= len) {
                errno = ENAMETOOLONG;
                return -1;
            }
            memmove(out + dl, link, (size_t)n + 1);
        }
    }
    errno = ELOOP;
    return -1;
}

/* The directory part of path ("." when none) into dir. */
static void dir_of(const char *path, char *dir, size_t len)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(dir, len, ".");
    else if (slash == path)
        snprintf(dir, len, "/");
    else
        snprintf(dir, len, "%.*s", (int)(slash - path), path);
}

/* Remove ".*.capsule-tmp.PID" in dir whose PID is not a running process. */
static void remove_stale(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *de;
    pid_t me = getpid();
    while ((de = readdir(d))) {
        const char *tag = de->d_name[0] == '.' ? strstr(de->d_name, TMP_TAG) : NULL;
        if (!tag)
            continue;
        char *end = NULL;
        long pid = strtol(tag + strlen(TMP_TAG), &end, 10);
        if (!end || *end || pid <= 0 || pid == (long)me)
            continue;
        if (kill((pid_t)pid, 0) == 0 || errno != ESRCH)
            continue;
        char p[4400];
        if (snprintf(p, sizeof p, "%s/%s", dir, de->d_name) < (int)sizeof p)
            unlink(p);
    }
    closedir(d);
}

/* ".NAME.capsule-tmp.PID" beside target; when that is longer than a file name may be
 * (NAME_MAX, 255 bytes), NAME is cut and a hash of it added, ".NAM~1a2b3c4d.capsule-tmp.PID",
 * so that every name that fits has a temporary that fits. */
static void tmp_for(const char *target, char *tmp, size_t len)
{
    const char *slash = strrchr(target, '/');
    const char *base = slash ? slash + 1 : target;
    int dl = slash ? (int)(slash - target) + 1 : 0;
    char tag[32];
    int tl = snprintf(tag, sizeof tag, TMP_TAG "%ld", (long)getpid());
    size_t bl = strlen(base);
    if (1 + bl + (size_t)tl <= NAME_MAX) {
        snprintf(tmp, len, "%.*s.%s%s", dl, target, base, tag);
        return;
    }
    unsigned long h = 2166136261u; /* FNV-1a */
    for (const char *c = base; *c; c++)
        h = ((h ^ (unsigned char)*c) * 16777619u) & 0xffffffffu;
    int keep = NAME_MAX - 1 - 9 - tl;
    snprintf(tmp, len, "%.*s.%.*s~%08lx%s", dl, target, keep, base, h, tag);
}

void fileio_tmpname(const char *path, char *tmp, size_t len)
{
    char target[4096], dir[4096];
    if (fileio_std_stream(path)) { /* copied into the stream by fileio_place */
        const char *d = getenv("TMPDIR");
        snprintf(target, sizeof target, "%s/capsule-stream", d && *d ? d : "/tmp");
        dir_of(target, dir, sizeof dir);
        remove_stale(dir);
        tmp_for(target, tmp, len);
        return;
    }
    if (resolve(path, target, sizeof target) != 0)
        snprintf(target, sizeof target, "%s", path ? path : "");
    dir_of(target, dir, sizeof dir);
    remove_stale(dir);
    tmp_for(target, tmp, len);
}

/* What kind of target: 0 absent or regular, 1 FIFO or character device, -1 refused. */
static int target_kind(const char *target, struct stat *st)
{
    if (stat(target, st) != 0)
        return errno == ENOENT ? 0 : -1;
    if (S_ISREG(st->st_mode))
        return 0;
    if (S_ISFIFO(st->st_mode) || S_ISCHR(st->st_mode))
        return 1;
    errno = S_ISDIR(st->st_mode) ? EISDIR : ENOTSUP;
    return -1;
}

/* Open a FIFO or device for writing without blocking on a FIFO that has no reader. */
static int open_direct(const char *target)
{
    int fd = open(target, O_WRONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        return -1;
    int fl = fcntl(fd, F_GETFL);
    if (fl != -1)
        fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    return fd;
}

int fileio_open(fileio_file *af, const char *path)
{
    memset(af, 0, sizeof *af);
    if ((af->stream = fileio_std_stream(path)) != 0) {
        snprintf(af->path, sizeof af->path, "%s", path);
        af->direct = 1;
        af->f = af->stream == 1 ? stdout : stderr;
        return 0;
    }
    if (resolve(path, af->path, sizeof af->path) != 0)
        return -1;
    struct stat st;
    int kind = target_kind(af->path, &st);
    if (kind < 0)
        return -1;
    int fd;
    if (kind == 1) {
        af->direct = 1;
        fd = open_direct(af->path);
    } else {
        fileio_tmpname(af->path, af->tmp, sizeof af->tmp);
        unlink(af->tmp);
        fd = open(af->tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0 && stat(af->path, &st) == 0)
            fchmod(fd, st.st_mode & 07777);
    }
    if (fd < 0)
        return -1;
    af->f = fdopen(fd, "w");
    if (!af->f) {
        int e = errno;
        close(fd);
        if (!af->direct)
            unlink(af->tmp);
        errno = e;
        return -1;
    }
    return 0;
}

/* Copy the file src into the open descriptor fd; 0 or -1 with errno. */
static int copy_into(const char *src, int fd)
{
    int in = open(src, O_RDONLY | O_CLOEXEC);
    if (in < 0)
        return -1;
    char buf[65536];
    ssize_t n;
    int bad = 0;
    while (!bad && (n = read(in, buf, sizeof buf)) != 0) {
        if (n < 0) {
            if (errno == EINTR)
                continue;
            bad = 1;
            break;
        }
        for (ssize_t off = 0; off < n;) {
            ssize_t w = write(fd, buf + off, (size_t)(n - off));
            if (w < 0 && errno == EINTR)
                continue;
            if (w <= 0) {
                if (w == 0)
                    errno = EIO;
                bad = 1;
                break;
            }
            off += w;
        }
    }
    int e = errno;
    close(in);
    errno = e;
    return bad ? -1 : 0;
}

int fileio_place(const char *tmp, const char *path)
{
    char target[4096];
    struct stat st;
    int fd = fileio_std_stream(path);
    if (fd) { /* after what the stream holds, at its own offset (a log opened >> stays) */
        fflush(fd == 1 ? stdout : stderr);
        int r = copy_into(tmp, fd), e = errno;
        unlink(tmp);
        errno = e;
        return r;
    }
    int st_ok = resolve(path, target, sizeof target) == 0;
    int kind = st_ok ? target_kind(target, &st) : -1;
    int e = errno, r = -1;
    if (kind == 0) {
        r = rename(tmp, target);
        e = errno;
    } else if (kind == 1) {
        int fd = open_direct(target);
        if (fd >= 0) {
            r = copy_into(tmp, fd);
            e = errno;
            if (close(fd) != 0 && r == 0) {
                r = -1;
                e = errno;
            }
        } else {
            e = errno;
        }
    }
    if (r != 0 || kind == 1)
        unlink(tmp);
    errno = e;
    return r;
}

int fileio_failed(fileio_file *af)
{
    if (!ferror(af->f))
        return 0;
    if (!af->err)
        af->err = errno ? errno : EIO;
    return 1;
}

int fileio_commit(fileio_file *af)
{
    int bad = fileio_failed(af), e = af->err;
    if (fflush(af->f) != 0) {
        bad = 1;
        e = e ? e : errno;
    }
    if (af->stream) { /* the process's own stream stays open */
        af->f = NULL;
        if (!bad)
            return 0;
        errno = e ? e : EIO;
        return -1;
    }
    if (fclose(af->f) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    af->f = NULL;
    if (bad) {
        if (!af->direct)
            unlink(af->tmp);
        errno = e ? e : EIO;
        return -1;
    }
    if (af->direct)
        return 0;
    if (rename(af->tmp, af->path) != 0) {
        e = errno;
        unlink(af->tmp);
        errno = e;
        return -1;
    }
    return 0;
}

void fileio_abort(fileio_file *af)
{
    if (af->f && !af->stream)
        fclose(af->f);
    af->f = NULL;
    if (!af->direct && af->tmp[0])
        unlink(af->tmp);
}

/* target's canonical name: its directory through realpath, then its last part (lexically
 * when the directory does not exist either). */
static void canonical(const char *target, char *out, size_t len)
{
    char dir[4096], real[PATH_MAX];
    const char *slash = strrchr(target, '/');
    const char *base = slash ? slash + 1 : target;
    dir_of(target, dir, sizeof dir);
    if (realpath(dir, real))
        snprintf(out, len, "%s/%s", strcmp(real, "/") ? real : "", base);
    else
        snprintf(out, len, "%s", target);
}

int fileio_same_file(const char *a, const char *b)
{
    char ta[4096], tb[4096], ca[4200], cb[4200];
    struct stat sa, sb;
    int ea = stat(a, &sa) == 0, eb = stat(b, &sb) == 0;
    if (ea || eb)
        return ea && eb && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    if (resolve(a, ta, sizeof ta) != 0 || resolve(b, tb, sizeof tb) != 0)
        return 0;
    canonical(ta, ca, sizeof ca);
    canonical(tb, cb, sizeof cb);
    return strcmp(ca, cb) == 0;
}

int fileio_check_writable(const char *path)
{
    char target[4096], dir[4096];
    int fd = fileio_std_stream(path);
    if (fd) {
        int fl = fcntl(fd, F_GETFL);
        if (fl != -1 && (fl & O_ACCMODE) != O_RDONLY)
            return 0;
        errno = EBADF;
        return -1;
    }
    if (resolve(path, target, sizeof target) != 0)
        return -1;
    struct stat st;
    int kind = target_kind(target, &st);
    if (kind < 0)
        return -1;
    if (kind == 1)
        return access(target, W_OK);
    dir_of(target, dir, sizeof dir);
    if (stat(dir, &st) != 0)
        return -1;
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return access(dir, W_OK | X_OK);
}
