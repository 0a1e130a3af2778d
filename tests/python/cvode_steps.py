"""CVode's work on the packaged FMUs' Model Exchange interface, with and without the event
indicators: the default experiment (0 to 0.5 s, no input, output every 1 ms, rtol 1e-8 and
the FMU's default tolerance) and S1 as tests/python/test_model_exchange.py runs it.

"Without" is the same FMU with numberOfEventIndicators = 0 in the model description fmpy is
given: CVode then finds no roots, fmpy raises no state events. fmpy allows 500 steps per
output interval; `--mxstep N` raises that (to measure the runs that fail at 500).

    source tests/python/venv.sh; ensure_venv $PWD
    .venv/bin/python tests/python/cvode_steps.py [--mxstep N] [--fmi3]
"""

from __future__ import annotations

import argparse
import copy
import ctypes
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

import fmpy.sundials as sundials  # noqa: E402
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.sundials.libraries import sundials_cvode  # noqa: E402

import util  # noqa: E402

# fmpy binds only what it calls: the two counters from its own CVODE library.
CVodeGetNumSteps = sundials_cvode.CVodeGetNumSteps
CVodeGetNumSteps.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_long)]
CVodeGetNumRhsEvals = sundials_cvode.CVodeGetNumRhsEvals
CVodeGetNumRhsEvals.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_long)]

COUNT = {"steps": 0, "rhs": 0, "reinit": 0}
MXSTEP = [500]


class CountingCVode(sundials.CVodeSolver):
    """fmpy's CVodeSolver, summing CVode's counters over its re-initialisations (CVodeReInit
    resets them)."""

    def __init__(self, *a, **k):
        k["maxNumSteps"] = MXSTEP[0]
        super().__init__(*a, **k)
        self.live = self

    def _take(self):
        n = ctypes.c_long(0)
        CVodeGetNumSteps(self.cvode_mem, ctypes.byref(n))
        COUNT["steps"] += n.value
        CVodeGetNumRhsEvals(self.cvode_mem, ctypes.byref(n))
        COUNT["rhs"] += n.value

    def reset(self, t):
        self._take()
        COUNT["reinit"] += 1
        super().reset(t)

    def __del__(self):
        self._take()
        super().__del__()


sundials.CVodeSolver = CountingCVode


def run(fmu, md, **kw):
    for k in COUNT:
        COUNT[k] = 0
    t0 = time.perf_counter()
    err = None
    try:
        r = simulate_fmu(fmu, model_description=md, fmi_type="ModelExchange", solver="CVode", **kw)
        end = r["time"][-1]
        p = r["P"][-1] / util.BAR
    except Exception as e:  # CVode's mxstep: report where
        err = str(e).splitlines()[0][:160]
        end, p = float("nan"), float("nan")
    import gc

    gc.collect()
    return dict(COUNT, wall=time.perf_counter() - t0, end=end, P_end=p, error=err)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mxstep", type=int, default=500)
    ap.add_argument("--fmi3", action="store_true")
    ap.add_argument("--only", choices=["default", "s1"], default=None)
    a = ap.parse_args()
    MXSTEP[0] = a.mxstep
    fmu = str(util.ROOT / "target" / "fmu" / ("fmi3" if a.fmi3 else "") / "pilot_valve.fmu")
    md = read_model_description(fmu)
    off = copy.deepcopy(md)
    off.numberOfEventIndicators = 0
    print(f"{fmu}: {md.numberOfEventIndicators} event indicators; CVode maxNumSteps {a.mxstep}")
    cases = []
    if a.only in (None, "default"):
        for rtol in (1e-8, None):
            cases.append((f"default experiment, rtol {rtol or 'default'}, 1 ms",
                          dict(relative_tolerance=rtol, output_interval=1e-3, output=["P"])))
    if a.only in (None, "s1"):
        from test_model_exchange import ME_OUTPUT_INTERVAL, ME_RTOL, s1_input_held_every_ms

        cases.append((f"S1 (rtol {ME_RTOL:g}, output {ME_OUTPUT_INTERVAL:g} s, input events 1 ms)",
                      dict(relative_tolerance=ME_RTOL, start_time=0.0, stop_time=util.T_END,
                           output_interval=ME_OUTPUT_INTERVAL, input=s1_input_held_every_ms(),
                           output=["P"])))
    for name, kw in cases:
        for label, m in (("with", md), ("without", off)):
            r = run(fmu, m, **kw)
            state = f"ERROR {r['error']}" if r["error"] else f"to t = {r['end']:.4f} s, P = {r['P_end']:.3f} bar"
            print(f"{name:55s} {label:8s}: steps {r['steps']:7d}  rhs {r['rhs']:8d}  "
                  f"re-inits {r['reinit']:5d}  {r['wall']:6.2f} s  {state}", flush=True)


if __name__ == "__main__":
    main()
