"""S1 (docs/model.md section 9) through the packaged FMU with as little Python per step as possible,
for tools/design_study.py.

One worker process extracts the FMU once, creates one fmi2 Co-Simulation instance and reuses it
for every run: fmi2Reset, fmi2SetupExperiment, the parameters, initialisation, then 1,500
fmi2DoStep calls of 1 ms. What a run does per step is fixed before the loop:

- the inputs are piecewise linear (tools/figures.s1_input); their values u(t_k) and slopes over
  each step are computed once, vectorised, and fmi2SetReal + fmi2SetRealInputDerivatives are
  called only at the steps where an input is not constant over the step or starts a new
  segment (42 of 1,500 steps for S1), so the DCV ramps are followed exactly inside each step
  as with fmpy's set_input_derivatives=True;
- each step is one fmi2DoStep and one fmi2GetReal of only the five outputs the figures need,
  written by the FMU straight into row k of a preallocated numpy array; both C functions are
  called without ctypes argument conversion (argtypes None), with ctypes objects made once per
  worker: the times and step sizes of the grid, the row addresses, the value references;
- the figures are computed from the arrays afterwards (tools/figures.design_figures).

The parameters of a run may be Real (fmi2SetReal) or Boolean (fmi2SetBoolean, e.g. the screw
route's set_by_screw); the pilot precompression yo the FMU calculated is read back after
initialisation (Worker.yo).

Calls other than the two per step go through fmpy's FMU2Slave, so a failing call raises
fmpy's FMICallException naming the function, and the FMU's messages are kept for the row.
"""

from __future__ import annotations

import ctypes
import hashlib
import io
import os
import tempfile
import zipfile

import numpy as np

#: outputs recorded at every communication point (what tools/figures.design_figures reads)
RECORDED = ["P", "P1", "P2", "x", "y"]


def input_schedule(signals, names, h, n):
    """From an fmpy-style input table (structured array: time + one column per input) the
    steps at which inputs must be set: a list of (k, values, slopes) with values u(t_k) and
    slopes (u(t_k+1) - u(t_k)) / h, exact for breakpoints on the grid t_k = k h.

    Step 0 is always listed; a later step is listed when any input's slope differs from the
    previous step's, or is non-zero (the value at t_k is then set again, as an importer that
    holds no state between steps would)."""
    t = np.arange(n + 1) * h
    tb = np.asarray(signals["time"], dtype=float)
    u = np.stack([np.interp(t, tb, np.asarray(signals[c], dtype=float)) for c in names], axis=1)
    du = np.diff(u, axis=0) / h
    change = np.zeros(n, dtype=bool)
    change[0] = True
    change[1:] |= np.any(du[1:] != du[:-1], axis=1)
    change |= np.any(du != 0.0, axis=1)
    return [(int(k), u[k].tolist(), du[k].tolist()) for k in np.flatnonzero(change)]


class Worker:
    """The FMU extracted and instantiated once in this process."""

    def __init__(self, fmu_bytes: bytes, key: str):
        from ctypes import byref

        from fmpy import calloc, free, read_model_description
        from fmpy.fmi2 import (
            FMU2Slave,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )
        from fmpy.logging import addLoggerProxy

        d = os.path.join(tempfile.gettempdir(), f"s1_runner_{os.getpid()}_{key}")
        if not os.path.isdir(d):
            with zipfile.ZipFile(io.BytesIO(fmu_bytes)) as z:
                z.extractall(d)
        md = read_model_description(d)
        self.md = md
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.parameters = {v.name for v in md.modelVariables if v.causality == "parameter"}
        self.booleans = {v.name for v in md.modelVariables if v.type == "Boolean"}
        #: the pilot precompression [m] of the last run, read back after initialisation (the
        #: FMU calculates it from p_set and Q_set, or takes yo_screw by the screw route)
        self.yo = float("nan")
        self.messages: list[str] = []

        def log(component, instance, status, category, message):
            if status >= 2:  # discard, error, fatal
                self.messages.append((message or b"").decode("utf-8", "replace"))

        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self._callbacks))
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=d,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName="s1")
        self.fmu.instantiate(callbacks=self._callbacks)
        # The two per-step functions without argument conversion: every argument is passed as
        # a ctypes object of the C type. Item access gives new function objects; fmpy's own
        # (with their argtypes) stay as they are.
        self._do_step = self.fmu.dll["fmi2DoStep"]
        self._do_step.argtypes, self._do_step.restype = None, ctypes.c_int
        self._get_real = self.fmu.dll["fmi2GetReal"]
        self._get_real.argtypes, self._get_real.restype = None, ctypes.c_int
        self._component = ctypes.c_void_p(self.fmu.component)
        self._buffers: dict = {}

    def buffers(self, n: int, h: float):
        """Per grid: the output array (n + 1 rows) and its row addresses, the value references,
        the times t_k = k h (computed, never accumulated) and the steps t_k+1 - t_k (so that
        the FMU's time lands on each point exactly, as fmpy steps), as ctypes objects."""
        b = self._buffers.get((n, h))
        if b is None:
            out = np.empty((n + 1, len(RECORDED)))
            rows = [ctypes.c_void_p(out.ctypes.data + k * out.strides[0]) for k in range(n + 1)]
            vrs = (ctypes.c_uint * len(RECORDED))(*[self.vr[c] for c in RECORDED])
            ts = [k * h for k in range(n + 1)]
            steps = [(ctypes.c_double(a), ctypes.c_double(b - a)) for a, b in zip(ts, ts[1:])]
            b = self._buffers[(n, h)] = (out, rows, vrs, np.array(ts), steps)
        return b

    def run(self, params: dict, signals, h: float, t_end: float):
        """One run from t = 0 at communication step h; returns (t, {output: array}) views of
        this worker's buffers (valid until the next run)."""
        fmu = self.fmu
        n = int(round(t_end / h))
        out, rows, vrs, t, steps = self.buffers(n, h)
        names = [c for c in signals.dtype.names if c != "time"]
        in_vr = [self.vr[c] for c in names]
        schedule = input_schedule(signals, names, h, n)
        self.messages.clear()
        self.yo = float("nan")
        fmu.reset()
        tol = self.md.defaultExperiment.tolerance if self.md.defaultExperiment else None
        fmu.setupExperiment(tolerance=None if tol is None else float(tol), startTime=0.0, stopTime=t_end)
        flags = {k: bool(v) for k, v in params.items() if k in self.booleans}
        reals = {k: float(v) for k, v in params.items() if k not in self.booleans}
        if flags:
            fmu.setBoolean([self.vr[k] for k in flags], list(flags.values()))
        if reals:
            fmu.setReal([self.vr[k] for k in reals], list(reals.values()))
        fmu.enterInitializationMode()
        _, u0, _ = schedule[0]
        fmu.setReal(in_vr, u0)
        fmu.exitInitializationMode()
        self.yo = fmu.getReal([self.vr["yo"]])[0]
        comp = self._component
        do_step, get_real = self._do_step, self._get_real
        nout, true = ctypes.c_size_t(len(RECORDED)), ctypes.c_int(1)
        if get_real(comp, vrs, nout, rows[0]):
            raise RuntimeError("fmi2GetReal failed at t = 0" + self._tail())
        bounds = [k for k, _, _ in schedule] + [n]
        for (k0, u, du), k1 in zip(schedule, bounds[1:]):
            if k0 > 0:
                fmu.setReal(in_vr, u)
            fmu.setRealInputDerivatives(in_vr, [1] * len(in_vr), du)
            for k in range(k0, k1):
                tk, hk = steps[k]
                if do_step(comp, tk, hk, true):
                    raise RuntimeError(f"fmi2DoStep failed at t = {t[k]:g} s" + self._tail())
                get_real(comp, vrs, nout, rows[k + 1])
        return t, {c: out[:, i] for i, c in enumerate(RECORDED)}

    def _tail(self):
        return (" | FMU: " + " | ".join(self.messages[-3:])) if self.messages else ""

    def close(self):
        try:
            self.fmu.freeInstance()
        except Exception:  # noqa: BLE001 - the process is going away anyway
            pass


_WORKERS: dict = {}  # per process: content hash -> Worker


def key_of(fmu_bytes: bytes) -> str:
    return hashlib.sha256(fmu_bytes).hexdigest()[:16]


def worker(fmu_bytes: bytes) -> Worker:
    key = key_of(fmu_bytes)
    w = _WORKERS.get(key)
    if w is None:
        w = _WORKERS[key] = Worker(fmu_bytes, key)
    return w


def drop(fmu_bytes: bytes):
    w = _WORKERS.pop(key_of(fmu_bytes), None)
    if w is not None:
        w.close()
