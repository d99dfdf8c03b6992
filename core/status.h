/* Status codes shared by every core module: 0 is success, the rest name what went wrong. */
#ifndef CAPSULE_STATUS_H
#define CAPSULE_STATUS_H

enum cap_status {
    CAP_OK = 0,
    CAP_EINVAL,    /* an argument or parameter is out of range */
    CAP_ENOMEM,    /* allocation failed */
    CAP_LIFTOFF,   /* normal force N <= 0: the capsule would leave the ground */
    CAP_DELTA,     /* the slip determinant Delta (docs/MODEL.md 2.1) vanished */
    CAP_NONFINITE, /* the state became NaN or infinite */
    CAP_STEPSIZE,  /* the adaptive step fell below its floor */
    CAP_CANCELLED, /* a caller-supplied callback asked to stop */
    CAP_GRAZING,   /* an event met its switching surface tangentially (no saltation matrix) */
    CAP_SINGULAR,  /* a linear system is singular to working precision */
    CAP_PAUSED,    /* a step observer asked for a pause (sim.h): not an error, not sticky */
    CAP_NOCONV,    /* an iteration (Newton's method for a periodic orbit) did not converge */
    CAP_EREMOTE    /* another process of a distributed run failed or disagreed (it said why) */
};

/* A one-word name for a status ("ok", "liftoff", "delta", "nonfinite", ...). */
const char *cap_status_name(int status);
/* A short English phrase for a status ("normal force vanished (lift-off)"). */
const char *cap_status_str(int status);

#endif
