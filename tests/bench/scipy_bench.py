#!/usr/bin/env python3
"""The capsule with exact stick-slip events in SciPy: solve_ivp(DOP853) integrates one phase
(slip forward, slip backward, stick) until a terminal event (X' = 0 in slip; the holding force
leaving the friction band while stuck), switches phase by the rules of docs/MODEL.md 2.2 and goes
on. Table 2 PS2 at nu = 1.3, 100 + 100 periods, rtol = atol = TOL (argv[1], default 1e-11).
Prints avg_progression, rhs evaluations, events and the integration time."""
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

RHO, NU, H, OM, MU = 0.9, 1.3, 1.0, 1.7, 0.01
LAM = 3.6  # the printed lambda, the program's Table 2 PS2
L1 = LAM + 1.0
T = 2 * math.pi / OM
TOL = float(sys.argv[1]) if len(sys.argv) > 1 else 1e-11
NEVAL = 0


def accel(t, y, ph):
    th, w = y[0], y[1]
    s, c = math.sin(th), math.cos(th)
    ct = math.cos(OM * t)
    P = s - RHO * th - NU * w + H * ct
    if ph == 0:
        return P, 0.0
    mus = MU * ph
    a = c + mus * s
    delta = L1 - c * a
    num = a * (s + H * ct) - (RHO * th + NU * w) * c - (s - mus * c) * w * w - mus * L1
    xdd = num / delta
    return c * xdd + P, xdd


def margins(t, y):
    """Stick band at X' = 0: lo = D + mu N, hi = mu N - D (paper normal force)."""
    th, w = y[0], y[1]
    s, c = math.sin(th), math.cos(th)
    P, _ = accel(t, y, 0)
    N = L1 - s * P - c * w * w - (RHO * th + NU * w) * s
    D = c * P - s * w * w
    return D + MU * N, MU * N - D


def rest_phase(t, y):
    lo, hi = margins(t, y)
    if lo >= 0 and hi >= 0:
        return 0
    ph = 1 if hi < 0 else -1
    _, xdd = accel(t, y, ph)
    return 0 if ph * xdd < 0 else ph


def make_rhs(ph):
    def f(t, y):
        global NEVAL
        NEVAL += 1
        thdd, xdd = accel(t, y, ph)
        return [y[1], thdd, y[3] if ph else 0.0, xdd]
    return f


def slip_end(ph):
    def g(t, y):
        return ph * y[3]
    g.terminal, g.direction = True, -1
    return g


def band(k):
    def g(t, y):
        return margins(t, y)[k]
    g.terminal, g.direction = True, -1
    return g


def integrate(t0, t1, y, ph, nev):
    while t0 < t1:
        ev = [slip_end(ph)] if ph else [band(0), band(1)]
        sol = solve_ivp(make_rhs(ph), (t0, t1), y, method="DOP853", rtol=TOL, atol=TOL,
                        events=ev, max_step=T / 10)
        y = sol.y[:, -1].copy()
        t0 = sol.t[-1]
        if sol.status == 1:
            nev += 1
            if ph:
                y[3] = 0.0
                ph = rest_phase(t0, y)
            else:
                hit = [k for k in range(len(ev)) if len(sol.t_events[k])]
                ph = -1 if hit[0] == 0 else 1
        elif sol.status < 0:
            raise RuntimeError(sol.message)
    return y, ph, nev


def main():
    y = np.array([math.pi / 3, 0.0, 0.0, 0.0])
    ph = rest_phase(0.0, y)
    t = time.perf_counter()
    y100, ph, nev = integrate(0.0, 100 * T, y, ph, 0)
    y200, ph, nev = integrate(100 * T, 200 * T, y100, ph, nev)
    el = time.perf_counter() - t
    print("avg_progression %.17g" % ((y200[2] - y100[2]) / 100))
    print("rhs_evals %d" % NEVAL)
    print("events %d" % nev)
    print("time_s %.4f" % el)


main()
