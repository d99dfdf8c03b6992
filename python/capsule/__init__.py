"""The vibro-driven capsule robot (Liu, Yu & Cang 2018) from Python, over libcapsule.

Every function takes the parameters and run options as keyword arguments, as the command line
takes --preset, --set NAME=VALUE and the run options:

    import capsule
    r = capsule.run(preset='table2-ps2', nu=1.3)          # capsule run --json, as a dict
    s = capsule.sweep('nu', 0.5, 1.5, 11, preset='table2-ps2')  # arrays, one per column
    m = capsule.map('nu:0.5:1.5:20', 'omega:1:2:20')      # 2-D arrays (ny, nx)

preset names a preset; a keyword that is a run option (method, tol, dt, transient, periods,
samples, locate, ic, direction, threads, no_work_limit) sets it; any other keyword is a
parameter (nu=1.3, friction='exact'; lambda as **{'lambda': 2}). The numbers are the command
line's, bit for bit: run() returns the JSON text capsule run --json prints, parsed. Errors (a
value out of range, an unknown name, a run refused) raise CapsuleError with the library's
message.

The library is found through $CAPSULE_LIB, else beside this package as make install lays it
out (PREFIX/lib/python3/dist-packages/capsule -> PREFIX/lib/libcapsule.so.0), else in the
source tree's build/ (PYTHONPATH=python), else by the system's loader.
"""

import ctypes
import json
import os

import numpy as np

__all__ = ['CapsuleError', 'run', 'trajectory', 'sweep', 'map', 'basins', 'stability',
           'continuation', 'version']

OPTIONS = ('method', 'tol', 'dt', 'transient', 'periods', 'samples', 'locate', 'ic',
           'direction', 'threads', 'no_work_limit')


class CapsuleError(Exception):
    """An error of libcapsule: the message names the input and what was wrong."""


class _Energy(ctypes.Structure):
    _fields_ = [('valid', ctypes.c_int), ('W_in', ctypes.c_double),
                ('W_damp', ctypes.c_double), ('W_fric', ctypes.c_double),
                ('balance', ctypes.c_double), ('power_W', ctypes.c_double),
                ('cost', ctypes.c_double), ('speed_m_s', ctypes.c_double)]


class _Point(ctypes.Structure):
    _fields_ = [('x', ctypes.c_double), ('y', ctypes.c_double),
                ('direction', ctypes.c_int), ('status', ctypes.c_int),
                ('avg_progression', ctypes.c_double), ('avg_progression_cm', ctypes.c_double),
                ('theta_min', ctypes.c_double), ('theta_max', ctypes.c_double),
                ('stick_fraction', ctypes.c_double), ('period', ctypes.c_int),
                ('transient', ctypes.c_int), ('cycle', ctypes.c_int),
                ('residual', ctypes.c_double), ('energy', _Energy)]


class _Cell(ctypes.Structure):
    _fields_ = [('x', ctypes.c_double), ('y', ctypes.c_double), ('status', ctypes.c_int),
                ('attractor', ctypes.c_int), ('period', ctypes.c_int),
                ('avg_progression', ctypes.c_double), ('lyapunov', ctypes.c_double)]


class _Sample(ctypes.Structure):
    _fields_ = [('tau', ctypes.c_double), ('theta', ctypes.c_double),
                ('dtheta', ctypes.c_double), ('X', ctypes.c_double), ('dX', ctypes.c_double),
                ('phase', ctypes.c_int), ('N', ctypes.c_double), ('D', ctypes.c_double),
                ('F', ctypes.c_double)]


class _Event(ctypes.Structure):
    _fields_ = [('tau', ctypes.c_double), ('phase', ctypes.c_int)]


class _Floquet(ctypes.Structure):
    _fields_ = [('status', ctypes.c_int), ('period', ctypes.c_int),
                ('orbit', ctypes.c_double * 4), ('residual', ctypes.c_double),
                ('re', ctypes.c_double * 3), ('im', ctypes.c_double * 3),
                ('mod', ctypes.c_double * 3), ('stable', ctypes.c_int),
                ('progression', ctypes.c_double)]


class _OrbitPoint(ctypes.Structure):
    _fields_ = [('branch', ctypes.c_int), ('period', ctypes.c_int), ('value', ctypes.c_double),
                ('state', ctypes.c_double * 4), ('re', ctypes.c_double * 3),
                ('im', ctypes.c_double * 3), ('mod', ctypes.c_double * 3),
                ('stable', ctypes.c_int), ('progression', ctypes.c_double),
                ('stick_fraction', ctypes.c_double), ('energy', _Energy)]


def _find_library():
    env = os.environ.get('CAPSULE_LIB')
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    for rel in ('../../../libcapsule.so.0', '../../build/libcapsule.so.0'):
        path = os.path.normpath(os.path.join(here, rel))
        if os.path.exists(path):
            return path
    return 'libcapsule.so.0'


def _load():
    lib = ctypes.CDLL(_find_library())
    P, S, D, I = ctypes.c_void_p, ctypes.c_char_p, ctypes.c_double, ctypes.c_int
    size = ctypes.c_size_t
    sigs = {
        'capsule_version': (S, []), 'capsule_status_name': (S, [I]),
        'capsule_new': (P, []), 'capsule_free': (None, [P]), 'capsule_error': (S, [P]),
        'capsule_preset': (I, [P, S]), 'capsule_set': (I, [P, S, S]),
        'capsule_option': (I, [P, S, S]), 'capsule_get': (I, [P, S, ctypes.POINTER(D)]),
        'capsule_run_json': (P, [P]),
        'capsule_trajectory': (I, [P, ctypes.POINTER(ctypes.POINTER(_Sample)),
                                   ctypes.POINTER(size), ctypes.POINTER(ctypes.POINTER(_Event)),
                                   ctypes.POINTER(size)]),
        'capsule_sweep': (I, [P, S, D, D, I, ctypes.POINTER(ctypes.POINTER(_Point)),
                              ctypes.POINTER(size)]),
        'capsule_map': (I, [P, S, S, ctypes.POINTER(ctypes.POINTER(_Point)),
                            ctypes.POINTER(size)]),
        'capsule_basins': (I, [P, S, S, ctypes.POINTER(ctypes.POINTER(_Cell)),
                               ctypes.POINTER(size), ctypes.POINTER(I)]),
        'capsule_stability': (I, [P, I, ctypes.POINTER(_Floquet)]),
        'capsule_continue': (I, [P, S, D, D, ctypes.POINTER(ctypes.POINTER(_OrbitPoint)),
                                 ctypes.POINTER(size)]),
        'capsule_release': (None, [P]),
    }
    for name, (res, args) in sigs.items():
        fn = getattr(lib, name)
        fn.restype = res
        fn.argtypes = args
    return lib


_lib = _load()


def version():
    """libcapsule's version."""
    return _lib.capsule_version().decode()


def _text(v):
    if isinstance(v, bool):
        return None if v else False
    if isinstance(v, float):
        return repr(v)  # the shortest text that reads back as the same double
    return str(v)


class _Handle:
    """A libcapsule handle with the preset, parameters and options of one call."""

    def __init__(self, preset, kw):
        self.h = _lib.capsule_new()
        if not self.h:
            raise MemoryError('capsule_new')
        if preset is not None:
            self.check(_lib.capsule_preset(self.h, str(preset).encode()))
        for name, value in kw.items():
            if name in OPTIONS:
                text = _text(value)
                if text is False:
                    continue  # a flag given as False
                self.check(_lib.capsule_option(self.h, name.replace('_', '-').encode(),
                                               None if text is None else text.encode()))
            else:
                self.check(_lib.capsule_set(self.h, name.encode(), _text(value).encode()))

    def check(self, rc):
        if rc != 0:
            raise CapsuleError(_lib.capsule_error(self.h).decode(errors='replace'))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        _lib.capsule_free(self.h)
        self.h = None


_SCALARS = {ctypes.c_int: 'i4', ctypes.c_double: 'f8'}


def _dtype(st):
    """The numpy dtype of a ctypes structure, with its C offsets and size."""
    names, formats, offsets = [], [], []
    for name, t in st._fields_:
        names.append(name)
        offsets.append(getattr(st, name).offset)
        if t in _SCALARS:
            formats.append(_SCALARS[t])
        elif issubclass(t, ctypes.Structure):
            formats.append(_dtype(t))
        else:  # an array of doubles
            formats.append((_SCALARS[t._type_], t._length_))
    return np.dtype({'names': names, 'formats': formats, 'offsets': offsets,
                     'itemsize': ctypes.sizeof(st)})


def _array(ptr, n, st):
    """A copy of the n structures st at ptr as a numpy structured array; ptr is released."""
    try:
        if n == 0:
            return np.zeros(0, dtype=_dtype(st))
        buf = (ctypes.c_char * (n * ctypes.sizeof(st))).from_address(
            ctypes.addressof(ptr.contents))
        return np.frombuffer(buf, dtype=_dtype(st), count=n).copy()
    finally:
        _lib.capsule_release(ctypes.cast(ptr, ctypes.c_void_p))


def _columns(a, skip=()):
    """The fields of a structured array as a dict of arrays, nested energy fields flattened."""
    out = {}
    for name in a.dtype.names:
        if name in skip:
            continue
        if a.dtype[name].names:
            for sub in a.dtype[name].names:
                out[sub if sub != 'valid' else 'energy_valid'] = a[name][sub].copy()
        else:
            out[name] = a[name].copy()
    return out


def _status_names(codes):
    return np.array([_lib.capsule_status_name(int(k)).decode() for k in codes])


def run(preset=None, trajectory=False, **kw):
    """The steady state, as `capsule run --json`: a dict with its keys (avg_progression,
    period, energy, poincare, params, ...); with trajectory=True also 'trajectory' and
    'events', as capsule.trajectory returns them (a second run that samples the orbit)."""
    with _Handle(preset, kw) as h:
        ptr = _lib.capsule_run_json(h.h)
        if not ptr:
            h.check(-1)
        try:
            out = json.loads(ctypes.string_at(ptr).decode())
        finally:
            _lib.capsule_release(ptr)
    if trajectory:
        t = globals()['trajectory'](preset, **kw)
        out['trajectory'] = t['samples']
        out['events'] = t['events']
    return out


def trajectory(preset=None, **kw):
    """The recorded periods of a run, sampled `samples` times a period (100): {'samples': dict
    of arrays tau, theta, dtheta, X, dX, phase (-1 back, 0 stuck, 1 forward), N, D, F;
    'events': dict of arrays tau, phase (the phase from that tau on)}."""
    with _Handle(preset, kw) as h:
        sp, ep = ctypes.POINTER(_Sample)(), ctypes.POINTER(_Event)()
        n, ne = ctypes.c_size_t(), ctypes.c_size_t()
        h.check(_lib.capsule_trajectory(h.h, ctypes.byref(sp), ctypes.byref(n),
                                        ctypes.byref(ep), ctypes.byref(ne)))
        samples = _array(sp, n.value, _Sample)
        events = _array(ep, ne.value, _Event)
    return {'samples': _columns(samples), 'events': _columns(events)}


def sweep(param, start, stop, steps, preset=None, **kw):
    """capsule sweep --param PARAM --from START --to STOP --steps STEPS: a dict of arrays, one
    per value (upward values first): value, direction (+1, -1), status, avg_progression,
    avg_progression_cm, theta_min, theta_max, stick_fraction, period, transient, cycle,
    residual and the energy per period (W_in, W_damp, W_fric, balance, power_W, cost,
    speed_m_s)."""
    with _Handle(preset, kw) as h:
        ptr, n = ctypes.POINTER(_Point)(), ctypes.c_size_t()
        h.check(_lib.capsule_sweep(h.h, str(param).encode(), float(start), float(stop),
                                   int(steps), ctypes.byref(ptr), ctypes.byref(n)))
        a = _array(ptr, n.value, _Point)
    out = _columns(a, skip=('x', 'y'))
    out = {'value': a['x'].copy(), **out}
    out['status'] = _status_names(a['status'])
    return out


def map(x, y, preset=None, **kw):
    """capsule map --x X --y Y, each axis 'NAME:FROM:TO:N': {'x': the nx values, 'y': the ny
    values, and every column of sweep() as an (ny, nx) array}."""
    with _Handle(preset, kw) as h:
        ptr, n = ctypes.POINTER(_Point)(), ctypes.c_size_t()
        h.check(_lib.capsule_map(h.h, str(x).encode(), str(y).encode(), ctypes.byref(ptr),
                                 ctypes.byref(n)))
        a = _array(ptr, n.value, _Point)
    nx = int(str(x).rsplit(':', 1)[1])
    a = a.reshape(-1, nx)
    out = _columns(a, skip=('x', 'y', 'direction'))
    out['status'] = _status_names(a['status'].ravel()).reshape(a.shape)
    return {'x': a['x'][0].copy(), 'y': a['y'][:, 0].copy(), **out}


def basins(x, y, preset=None, **kw):
    """capsule basins --x X --y Y: {'x', 'y', and (ny, nx) arrays attractor (its index among
    the n_attractors found, -1 none), period, avg_progression, lyapunov, status}."""
    with _Handle(preset, kw) as h:
        ptr, n, na = ctypes.POINTER(_Cell)(), ctypes.c_size_t(), ctypes.c_int()
        h.check(_lib.capsule_basins(h.h, str(x).encode(), str(y).encode(), ctypes.byref(ptr),
                                    ctypes.byref(n), ctypes.byref(na)))
        a = _array(ptr, n.value, _Cell)
    nx = int(str(x).rsplit(':', 1)[1])
    a = a.reshape(-1, nx)
    out = _columns(a, skip=('x', 'y'))
    out['status'] = _status_names(a['status'].ravel()).reshape(a.shape)
    return {'x': a['x'][0].copy(), 'y': a['y'][:, 0].copy(), 'n_attractors': na.value, **out}


def stability(preset=None, period=0, **kw):
    """capsule stability: the periodic orbit of the steady state and its Floquet multipliers
    (of the reduced state theta, theta', X'): {'period', 'orbit' (theta, theta', X, X' at
    tau = 0 mod T), 'multipliers' (complex, largest modulus first), 'stable', 'residual',
    'progression'}."""
    with _Handle(preset, kw) as h:
        f = _Floquet()
        h.check(_lib.capsule_stability(h.h, int(period), ctypes.byref(f)))
    return {'period': f.period, 'orbit': np.array(f.orbit[:]),
            'multipliers': np.array(f.re[:]) + 1j * np.array(f.im[:]),
            'stable': bool(f.stable), 'residual': f.residual, 'progression': f.progression}


def continuation(param, start, stop, preset=None, **kw):
    """capsule continue --param PARAM --from START --to STOP: the branches of periodic orbits
    from the steady state at START, a dict of arrays, one per point in branch order: branch,
    period, value, state (n x 4: theta, theta', X = 0, X' at tau = nT), mod and multipliers (n x 3,
    complex, largest modulus first), stable, progression, stick_fraction and the energy per
    period (W_in, ..., power_W, cost, speed_m_s)."""
    with _Handle(preset, kw) as h:
        ptr, n = ctypes.POINTER(_OrbitPoint)(), ctypes.c_size_t()
        h.check(_lib.capsule_continue(h.h, str(param).encode(), float(start), float(stop),
                                      ctypes.byref(ptr), ctypes.byref(n)))
        a = _array(ptr, n.value, _OrbitPoint)
    out = _columns(a, skip=('re', 'im'))
    out['multipliers'] = a['re'] + 1j * a['im']
    out['stable'] = a['stable'].astype(bool)
    return out
