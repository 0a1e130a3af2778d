"""The oracle's equations integrated by SciPy's Radau (an implicit Runge-Kutta method of order
5, independent of the FMU's Rodas4) over piecewise-linear inputs.

An input is given by breakpoints (t, value); a time written twice is a step (the value before,
then the value after). The run is split at every breakpoint, so that each solve_ivp call sees
inputs that are linear in t: a kink or a step is the start of a new solve, not something the
step-size control must find.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from . import valve

# Absolute tolerance per state at rtol = 1 [SI]: 1 bar on the pressures (S1 reaches 7 to 165
# bar), 0.1 mm on the lifts (the FMU's nominal; S1 lifts x to 0.14 mm, y to 0.05 mm) and 0.1 m/s
# on the velocities (S1's peaks: |vx| 0.03 m/s, |vy| 0.07 m/s with the first set): each at or
# above the state's size in S1, so that the absolute floor never loosens the relative control
# where the state matters; 1e-7 m (delta, its band) on the presliding displacement z.
ATOL_SCALE = np.array([1e5, 1e5, 1e5, 1e-4, 0.1, 1e-4, 0.1, 1e-7])


def segments(breakpoints):
    """[(t0, t1, v0, v1)] of a breakpoint list [(t, v)], one per interval of positive length;
    v0 is the value just after t0 and v1 just before t1."""
    out = []
    for (t0, v0), (t1, v1) in zip(breakpoints, breakpoints[1:]):
        if t1 > t0:
            out.append((t0, t1, v0, v1))
    return out


def run(p, av_breakpoints, Qp, Pt, t_eval, rtol=1e-8, s0=None):
    """Integrates docs/model.md's equations from the rest state (section 8: P = P1 = P2 = Pt,
    x = y = vx = vy = 0, z = 0) or s0, with av piecewise linear and Qp, Pt constant. Returns the
    states (8, len(t_eval)) at t_eval (which must lie inside the breakpoints' span) and the number
    of RHS evaluations."""
    s = np.array([Pt, Pt, Pt, 0.0, 0.0, 0.0, 0.0, 0.0] if s0 is None else s0, dtype=float)
    t_eval = np.asarray(t_eval, dtype=float)
    out = np.full((len(s), len(t_eval)), np.nan)
    nfev = 0
    for t0, t1, v0, v1 in segments(av_breakpoints):
        slope = (v1 - v0) / (t1 - t0)

        def f(t, z, t0=t0, v0=v0, slope=slope):
            u = (v0 + slope * (t - t0), Qp, Pt)
            if z.shape[1] == 1:  # one state: evaluated on floats (valve.py), 10x faster
                return np.array(valve.rhs([float(e) for e in z[:, 0]], u, p))[:, None]
            return valve.rhs(z, u, p)

        inside = (t_eval >= t0) & (t_eval < t1)
        te = np.append(t_eval[inside], t1)  # t1 last: the next segment starts from it
        sol = solve_ivp(
            f, (t0, t1), s, method="Radau", rtol=rtol, atol=rtol * ATOL_SCALE,
            t_eval=te, vectorized=True,
        )
        if sol.status != 0:
            raise RuntimeError(f"Radau failed on [{t0}, {t1}]: {sol.message}")
        out[:, inside] = sol.y[:, :-1]
        s = sol.y[:, -1]
        out[:, t_eval == t1] = s[:, None]
        nfev += sol.nfev
    return out, nfev
