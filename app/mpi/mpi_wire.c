/*
 * The bytes between the ranks (mpi_wire.h). Integers go little-endian whatever the host's
 * order, each at its fixed place; a text is its field's bytes up to a NUL, then zeros. Every
 * reader checks the marker that starts a message, every count against the bytes left and
 * every index against the job before it touches anything, and hands an item's bytes to the
 * engine's unpack, which checks its own fields.
 */
#include "mpi_wire.h"
#include "status.h"

#include <stdio.h>
#include <string.h>

#define HELLO_MARK   0x31485043u /* "CPH1" */
#define RESULTS_MARK 0x31525043u /* "CPR1" */
#define RESULTS_HEAD (4 + 4 + 4 + 8)

static void put32(unsigned char *p, uint32_t v)
{
    for (int k = 0; k < 4; k++)
        p[k] = (unsigned char)(v >> (8 * k));
}

static void put64(unsigned char *p, uint64_t v)
{
    for (int k = 0; k < 8; k++)
        p[k] = (unsigned char)(v >> (8 * k));
}

static uint32_t get32(const unsigned char *p)
{
    uint32_t v = 0;
    for (int k = 0; k < 4; k++)
        v |= (uint32_t)p[k] << (8 * k);
    return v;
}

static uint64_t get64(const unsigned char *p)
{
    uint64_t v = 0;
    for (int k = 0; k < 8; k++)
        v |= (uint64_t)p[k] << (8 * k);
    return v;
}

static int printable(unsigned char c)
{
    return c >= 0x20 && c != 0x7f;
}

/* s into a field of n bytes: at most n - 1 of them, a control character as '?', then zeros. */
static void put_text(unsigned char *p, size_t n, const char *s)
{
    memset(p, 0, n);
    for (size_t i = 0; s && i + 1 < n && s[i]; i++)
        p[i] = printable((unsigned char)s[i]) ? (unsigned char)s[i] : '?';
}

/* A field of n bytes into s (n bytes): 0 when it is printable text ended by a NUL and zeros. */
static int get_text(const unsigned char *p, size_t n, char *s)
{
    const unsigned char *end = memchr(p, 0, n);
    if (!end)
        return -1;
    for (const unsigned char *q = p; q < end; q++)
        if (!printable(*q))
            return -1;
    for (const unsigned char *q = end; q < p + n; q++)
        if (*q)
            return -1;
    memcpy(s, p, n);
    return 0;
}

void mpi_hello_encode(const mpi_hello *h, unsigned char *out)
{
    put32(out, HELLO_MARK);
    put32(out + 4, (uint32_t)h->state);
    put32(out + 8, (uint32_t)h->rc);
    put_text(out + 12, MPI_WIRE_KIND, h->kind);
    put64(out + 12 + MPI_WIRE_KIND, h->items);
    put64(out + 20 + MPI_WIRE_KIND, h->config);
    put_text(out + 28 + MPI_WIRE_KIND, MPI_WIRE_MSG, h->msg);
}

int mpi_hello_decode(const unsigned char *buf, size_t len, mpi_hello *h)
{
    memset(h, 0, sizeof *h);
    if (len != MPI_HELLO_LEN || get32(buf) != HELLO_MARK)
        return -1;
    uint32_t state = get32(buf + 4), rc = get32(buf + 8);
    if ((state != MPI_WIRE_ENTER && state != MPI_WIRE_STOPPED) || rc > 255)
        return -1;
    h->state = (int)state;
    h->rc = (int)rc;
    h->items = get64(buf + 12 + MPI_WIRE_KIND);
    h->config = get64(buf + 20 + MPI_WIRE_KIND);
    if (get_text(buf + 12, MPI_WIRE_KIND, h->kind) ||
        get_text(buf + 28 + MPI_WIRE_KIND, MPI_WIRE_MSG, h->msg))
        return -1;
    return 0;
}

int mpi_hello_agree(const unsigned char *all, size_t len, int np, char *msg, size_t mlen, int *rc)
{
    *rc = 2;
    if (np < 1 || len != (size_t)np * MPI_HELLO_LEN) {
        snprintf(msg, mlen, "the ranks' hellos came to %zu bytes, not %d of %d", len, np,
                 MPI_HELLO_LEN);
        return 0;
    }
    mpi_hello h0, h;
    int entering = 0;
    for (int r = 0; r < np; r++) {
        if (mpi_hello_decode(all + (size_t)r * MPI_HELLO_LEN, MPI_HELLO_LEN, &h)) {
            snprintf(msg, mlen,
                     "rank %d sent a hello that is not one (is every rank the same "
                     "program?)",
                     r);
            return r;
        }
        entering += h.state == MPI_WIRE_ENTER;
    }
    if (!entering) { /* no engine anywhere: nothing to agree on, each rank's code stands */
        *rc = 0;
        return -1;
    }
    for (int r = 0; r < np; r++) {
        mpi_hello_decode(all + (size_t)r * MPI_HELLO_LEN, MPI_HELLO_LEN, &h);
        if (r == 0)
            h0 = h;
        if (h.state == MPI_WIRE_STOPPED) {
            if (h.rc != 0)
                *rc = h.rc;
            snprintf(msg, mlen, "rank %d stopped before %s%s (exit %d)%s%s", r,
                     h0.state == MPI_WIRE_ENTER ? "the " : "its engine",
                     h0.state == MPI_WIRE_ENTER ? h0.kind : "", h.rc, h.msg[0] ? ": " : "", h.msg);
            return r;
        }
        if (strcmp(h.kind, h0.kind) != 0) {
            snprintf(msg, mlen,
                     "rank %d runs %s, rank 0 %s: every rank must run the same "
                     "command with the same options",
                     r, h.kind, h0.kind);
            return r;
        }
        if (h.items != h0.items || h.config != h0.config) {
            snprintf(
                msg, mlen,
                "rank %d's %s differs from rank 0's (%llu work items against %llu, configuration "
                "%016llx against %016llx): every rank must read the same presets and options "
                "(a preset or CAPSULE_PRESET_DIR that differs between nodes?)",
                r, h.kind, (unsigned long long)h.items, (unsigned long long)h0.items,
                (unsigned long long)h.config, (unsigned long long)h0.config);
            return r;
        }
    }
    return -1;
}

size_t mpi_results_encode(const runner_job *job, const size_t *items, size_t n, int status, int sig,
                          unsigned char *out, size_t cap)
{
    size_t at = RESULTS_HEAD, count = 0;
    for (size_t k = 0; k < n; k++) {
        size_t want = job->pack(job->user, items[k], NULL, 0);
        if (!want)
            continue;
        if (want > SIZE_MAX / 4 - at)
            return 0;
        if (out && at + 16 + want <= cap) {
            put64(out + at, items[k]);
            put64(out + at + 8, want);
            job->pack(job->user, items[k], out + at + 16, want);
        }
        at += 16 + want;
        count++;
    }
    if (out && cap >= RESULTS_HEAD) {
        put32(out, RESULTS_MARK);
        put32(out + 4, (uint32_t)status);
        put32(out + 8, (uint32_t)sig);
        put64(out + 12, count);
    }
    return at;
}

int mpi_results_take(runner_job *job, const unsigned char *buf, size_t len, unsigned char *seen,
                     int *status, int *sig, char *msg, size_t mlen)
{
    if (len < RESULTS_HEAD || get32(buf) != RESULTS_MARK) {
        snprintf(msg, mlen, "not results (%zu bytes)", len);
        return -1;
    }
    uint32_t st = get32(buf + 4), sg = get32(buf + 8);
    uint64_t count = get64(buf + 12);
    if ((st != CAP_OK && st != CAP_CANCELLED && st != CAP_ENOMEM) || sg > 64) {
        snprintf(msg, mlen, "a status %u or signal %u out of range", (unsigned)st, (unsigned)sg);
        return -1;
    }
    size_t at = RESULTS_HEAD;
    for (uint64_t k = 0; k < count; k++) {
        if (len - at < 16) {
            snprintf(msg, mlen, "%llu items announced, %llu there", (unsigned long long)count,
                     (unsigned long long)k);
            return -1;
        }
        uint64_t item = get64(buf + at), n = get64(buf + at + 8);
        at += 16;
        if (item >= job->n || seen[item]) {
            snprintf(msg, mlen, "item %llu is %s", (unsigned long long)item,
                     item >= job->n ? "out of range" : "there twice");
            return -1;
        }
        if (n > len - at) {
            snprintf(msg, mlen, "item %llu has %llu bytes, %zu left", (unsigned long long)item,
                     (unsigned long long)n, len - at);
            return -1;
        }
        if (job->unpack(job->user, (size_t)item, buf + at, (size_t)n) != CAP_OK) {
            snprintf(msg, mlen, "item %llu's %llu bytes are not its results",
                     (unsigned long long)item, (unsigned long long)n);
            return -1;
        }
        seen[item] = 1;
        at += (size_t)n;
    }
    if (at != len) {
        snprintf(msg, mlen, "%zu bytes after the last item", len - at);
        return -1;
    }
    *status = (int)st;
    *sig = (int)sg;
    return 0;
}
