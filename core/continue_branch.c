/*
 * A branch's storage (continue_impl.h): its points and special points in arrays that double
 * as they fill, a point inserted in its place with the specials' indices kept right.
 */
#include "continue_impl.h"

#include <stdlib.h>
#include <string.h>

void *cont_grow(void *p, size_t *cap, size_t n, size_t size)
{
    if (n < *cap)
        return p;
    size_t c = *cap ? 2 * *cap : 64;
    void *q = realloc(p, c * size);
    if (q)
        *cap = c;
    return q;
}

int cont_branch_add_point(cont_branch *b, const cont_point *pt)
{
    cont_point *q = cont_grow(b->pts, &b->cap, b->npts, sizeof *q);
    if (!q || b->npts >= b->cap)
        return -1;
    b->pts = q;
    b->pts[b->npts] = *pt;
    return (int)b->npts++;
}

int cont_branch_insert_point(cont_branch *b, size_t i, const cont_point *pt)
{
    if (i > b->npts || cont_branch_add_point(b, pt) < 0)
        return -1;
    memmove(&b->pts[i + 1], &b->pts[i], (b->npts - 1 - i) * sizeof *b->pts);
    b->pts[i] = *pt;
    for (size_t k = 0; k < b->nsp; k++)
        if (b->sp[k].point >= (int)i)
            b->sp[k].point++;
    return 0;
}

int cont_branch_add_special(cont_branch *b, const cont_special *sp)
{
    cont_special *q = cont_grow(b->sp, &b->spcap, b->nsp, sizeof *q);
    if (!q || b->nsp >= b->spcap)
        return -1;
    b->sp = q;
    b->sp[b->nsp] = *sp;
    return (int)b->nsp++;
}
