/*
 * What an MPI rank receives (app/mpi/mpi_wire.c), checked without MPI: a hello survives its
 * bytes and bytes that are not one are refused (length, marker, state, code, a text without its
 * NUL, a control character, padding that is not zero); the verdict over the ranks' hellos
 * names the first rank that differs (configuration, items, engine), stopped (with its code and
 * message) or sent something else, and lets every rank go on when all agree or none runs an
 * engine; a rank's results are stored item by item, and refused when an index is out of range
 * or sent twice, a length runs past the end, bytes trail, the marker or status is wrong or the
 * engine's unpack refuses an item.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "mpi_wire.h"
#include "status.h"

static mpi_hello enter(uint64_t config)
{
    mpi_hello h = {.state = MPI_WIRE_ENTER, .items = 7, .config = config};
    strcpy(h.kind, "sweep");
    return h;
}

static void hello_round_trip_and_refusals(void **state)
{
    (void)state;
    unsigned char b[MPI_HELLO_LEN];
    mpi_hello h = enter(0x0123456789abcdefull), g;
    mpi_hello_encode(&h, b);
    assert_int_equal(mpi_hello_decode(b, sizeof b, &g), 0);
    assert_int_equal(g.state, MPI_WIRE_ENTER);
    assert_true(g.items == 7 && g.config == 0x0123456789abcdefull);
    assert_string_equal(g.kind, "sweep");
    assert_int_equal(mpi_hello_decode(b, sizeof b - 1, &g), -1);
    const size_t kind = 12, msg = 28 + MPI_WIRE_KIND;
    struct {
        size_t at;
        unsigned char v;
    } bad[] = {{0, 'X'},        /* the marker */
               {4, 3},          /* a state */
               {9, 1},          /* a code above 255 */
               {kind + 6, 'x'}, /* padding after the kind's NUL */
               {msg, '\n'},     /* a control character */
               {msg + 1, 0x7f}};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        unsigned char c[MPI_HELLO_LEN];
        memcpy(c, b, sizeof c);
        if (bad[k].at >= msg) /* a message to spoil */
            c[msg] = c[msg + 1] = 'a';
        c[bad[k].at] = bad[k].v;
        assert_int_equal(mpi_hello_decode(c, sizeof c, &g), -1);
    }
    unsigned char c[MPI_HELLO_LEN];
    memcpy(c, b, sizeof c);
    memset(c + kind, 'k', MPI_WIRE_KIND); /* a kind without its NUL */
    assert_int_equal(mpi_hello_decode(c, sizeof c, &g), -1);
    /* a message with a newline and an escape goes out printable, cut to its field */
    mpi_hello s = {.state = MPI_WIRE_STOPPED, .rc = 2};
    memset(s.msg, 'm', sizeof s.msg - 1);
    s.msg[3] = '\n';
    s.msg[4] = '\033';
    mpi_hello_encode(&s, b);
    assert_int_equal(mpi_hello_decode(b, sizeof b, &g), 0);
    assert_int_equal(g.msg[3], '?');
    assert_int_equal(g.msg[4], '?');
    assert_int_equal(strlen(g.msg), MPI_WIRE_MSG - 1);
}

/* The verdict over np hellos; msg must name `want` when it is a rank. */
static int verdict(const mpi_hello *h, int np, int *rc, char *msg)
{
    unsigned char all[4 * MPI_HELLO_LEN];
    for (int r = 0; r < np; r++)
        mpi_hello_encode(&h[r], all + (size_t)r * MPI_HELLO_LEN);
    return mpi_hello_agree(all, (size_t)np * MPI_HELLO_LEN, np, msg, 600, rc);
}

static void the_verdict_names_the_rank(void **state)
{
    (void)state;
    char msg[600];
    int rc;
    mpi_hello h[3] = {enter(42), enter(42), enter(42)};
    assert_int_equal(verdict(h, 3, &rc, msg), -1);
    h[2].config = 43;
    assert_int_equal(verdict(h, 3, &rc, msg), 2);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(msg, "rank 2's sweep differs from rank 0's"));
    h[2] = enter(42);
    h[2].items = 8;
    assert_int_equal(verdict(h, 3, &rc, msg), 2);
    assert_non_null(strstr(msg, "8 work items against 7"));
    h[2] = enter(42);
    strcpy(h[1].kind, "map");
    assert_int_equal(verdict(h, 3, &rc, msg), 1);
    assert_non_null(strstr(msg, "rank 1 runs map, rank 0 sweep"));
    h[1] = (mpi_hello){.state = MPI_WIRE_STOPPED, .rc = 2};
    strcpy(h[1].msg, "sweep: unknown option '--bogus'");
    assert_int_equal(verdict(h, 3, &rc, msg), 1);
    assert_int_equal(rc, 2);
    assert_non_null(strstr(msg, "rank 1 stopped before the sweep (exit 2): sweep: unknown option"));
    h[1].rc = 0; /* a rank that ran no engine and said nothing wrong: still a usage error */
    assert_int_equal(verdict(h, 3, &rc, msg), 1);
    assert_int_equal(rc, 2);
    /* nobody runs an engine: each rank's own code stands */
    mpi_hello none[2] = {{.state = MPI_WIRE_STOPPED, .rc = 1}, {.state = MPI_WIRE_STOPPED}};
    assert_int_equal(verdict(none, 2, &rc, msg), -1);
    assert_int_equal(rc, 0);
    /* bytes that are not a hello, and a length that is not np of them */
    unsigned char all[2 * MPI_HELLO_LEN];
    mpi_hello_encode(&h[0], all);
    memset(all + MPI_HELLO_LEN, 0xff, MPI_HELLO_LEN);
    assert_int_equal(mpi_hello_agree(all, sizeof all, 2, msg, sizeof msg, &rc), 1);
    assert_non_null(strstr(msg, "rank 1 sent a hello that is not one"));
    assert_int_equal(mpi_hello_agree(all, sizeof all - 1, 2, msg, sizeof msg, &rc), 0);
}

/* A job of 6 items whose results are 8 bytes each: item i's are the value 2 i + 1. */
typedef struct toy {
    uint64_t v[6];
} toy;

static size_t toy_pack(void *user, size_t i, unsigned char *buf, size_t cap)
{
    toy *t = user;
    if (buf && cap >= 8)
        memcpy(buf, &t->v[i], 8);
    return 8;
}

static int toy_unpack(void *user, size_t i, const unsigned char *buf, size_t len)
{
    toy *t = user;
    uint64_t v;
    if (len != 8)
        return CAP_EINVAL;
    memcpy(&v, buf, 8);
    if (v != 2 * i + 1)
        return CAP_EINVAL;
    t->v[i] = v;
    return CAP_OK;
}

static void results_checked_item_by_item(void **state)
{
    (void)state;
    toy from = {{1, 3, 5, 7, 9, 11}}, to = {{0}};
    runner_job out = {.n = 6, .pack = toy_pack, .unpack = toy_unpack, .user = &from};
    runner_job in = {.n = 6, .pack = toy_pack, .unpack = toy_unpack, .user = &to};
    const size_t items[2] = {1, 4};
    size_t n = mpi_results_encode(&out, items, 2, CAP_CANCELLED, 15, NULL, 0);
    assert_int_equal(n, 20 + 2 * (16 + 8));
    unsigned char buf[128], c[128];
    assert_int_equal(mpi_results_encode(&out, items, 2, CAP_CANCELLED, 15, buf, n), n);
    unsigned char seen[6] = {0};
    int st, sig;
    char msg[300];
    assert_int_equal(mpi_results_take(&in, buf, n, seen, &st, &sig, msg, sizeof msg), 0);
    assert_true(st == CAP_CANCELLED && sig == 15);
    assert_true(seen[1] && seen[4] && !seen[0] && !seen[2]);
    assert_true(to.v[1] == 3 && to.v[4] == 9 && to.v[0] == 0);
    /* the same items again: there twice */
    assert_int_equal(mpi_results_take(&in, buf, n, seen, &st, &sig, msg, sizeof msg), -1);
    assert_non_null(strstr(msg, "there twice"));
    /* each spoiled copy is refused */
    struct {
        size_t at;
        unsigned char v;
    } bad[] = {{0, 'X'},   /* the marker */
               {4, 99},    /* the status */
               {8, 65},    /* the signal */
               {12, 3},    /* three items announced */
               {20, 6},    /* the first index out of range */
               {27, 0x80}, /* the first index far out of range */
               {28, 200},  /* a length past the end */
               {36, 4}};   /* the first item's value: its unpack refuses */
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        memset(seen, 0, sizeof seen);
        memcpy(c, buf, n);
        c[bad[k].at] = bad[k].v;
        assert_int_equal(mpi_results_take(&in, c, n, seen, &st, &sig, msg, sizeof msg), -1);
    }
    memset(seen, 0, sizeof seen);
    assert_int_equal(mpi_results_take(&in, buf, n - 1, seen, &st, &sig, msg, sizeof msg), -1);
    memset(seen, 0, sizeof seen);
    memcpy(c, buf, n);
    c[n] = 0;
    assert_int_equal(mpi_results_take(&in, c, n + 1, seen, &st, &sig, msg, sizeof msg), -1);
    assert_non_null(strstr(msg, "after the last item"));
    assert_int_equal(mpi_results_take(&in, buf, 10, seen, &st, &sig, msg, sizeof msg), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(hello_round_trip_and_refusals),
        cmocka_unit_test(the_verdict_names_the_rank),
        cmocka_unit_test(results_checked_item_by_item),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
