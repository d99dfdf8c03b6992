/* Human-readable names for the core status codes. */
#include "status.h"

const char *cap_status_str(int status)
{
    switch (status) {
    case CAP_OK:
        return "ok";
    case CAP_EINVAL:
        return "invalid argument";
    case CAP_ENOMEM:
        return "out of memory";
    case CAP_LIFTOFF:
        return "normal force N <= 0 (the capsule would lift off)";
    case CAP_DELTA:
        return "slip determinant Delta <= 0";
    case CAP_NONFINITE:
        return "state became non-finite (diverged)";
    case CAP_STEPSIZE:
        return "step size fell below its floor";
    case CAP_CANCELLED:
        return "cancelled";
    case CAP_GRAZING:
        return "an event grazed its switching surface (no saltation matrix)";
    case CAP_SINGULAR:
        return "singular linear system";
    case CAP_PAUSED:
        return "paused";
    case CAP_NOCONV:
        return "Newton's method did not converge to a periodic orbit";
    case CAP_EREMOTE:
        return "another process of the distributed run failed";
    }
    return "unknown status";
}

const char *cap_status_name(int status)
{
    static const char *names[] = {"ok",        "invalid",  "nomem",     "liftoff", "delta",
                                  "nonfinite", "stepsize", "cancelled", "grazing", "singular",
                                  "paused",    "noconv",   "remote"};
    return status >= 0 && status <= CAP_EREMOTE ? names[status] : "unknown";
}
