"""Per-run design figures of an S1 trajectory (docs/model.md section 9), for tools/design_study.py.

The S1 input table and the docs/model.md key figures (peak, 2 % settling time, steady values) come
from tests/python/util.py (owned by the FMU tests; imported, not copied). This module adds the
figures of the design study, all SI:

- p_crack   cracking pressure: P when the pilot poppet first lifts off its seat, y > Y_CRACK
            (1 um, 0.1 % of ymax), after the DCV starts closing (t > 0.1 s). The pilot sets
            the pressure of a pilot operated valve; the main stage's flow Qts is no good
            marker in S1's fast loading, where the compression flow into V1 through orifice 1
            lifts the main piston as soon as As (P - P1) exceeds the spring preload kx xoo
            (4.7 bar over As for the defaults, which open pilot first; a larger V1 or a
            narrower d1 lifts the main stage first: docs/defaults.md).
- p_crack_step  the rise of P over the output interval in which the cracking was seen: how
            well the sampled run resolves p_crack (P rises up to B Qp / V = 70 bar per ms once
            the DCV is shut; measured at 1 ms samples 9, 23, 40 and 15 bar at the set
            pressures p_set = 50, 100, 200 and 315 bar), so p_crack and override are good
            to that only: at the default p_set = 100 bar the override comes out negative
            (-5.8 bar) within a 23 bar resolution.
- p_rated   P at the rated flow, 30 L/min (S1's Qp), settled: P(0.9 s).
- override  p_rated - p_crack.
- overshoot (P_peak - P(0.9)) / P(0.9), P_peak the largest P in (0.1, 0.5) s.
- t_settle  2 % settling time (util.key_figures): last t in (0.1, 1.0) s with
            |P - P(0.9)| > 0.02 P(0.9); reported as time after the closure starts, t - 0.1.
- y_mean, y_std, y_crossings: the poppet lift y in the settled window 0.3-0.9 s: mean,
            standard deviation, and number of sign changes of dy/dt with a swing above the
            threshold below.
- chatter   True if std(y) > CHATTER_REL * |mean(y)| + CHATTER_ABS in that window (the poppet
            oscillates instead of settling), or if it hits its seat (y < 0) there while open.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
_TESTS = ROOT / "tests" / "python"
if str(_TESTS) not in sys.path:
    sys.path.insert(0, str(_TESTS))

import util  # noqa: E402  (tests/python/util.py: S1 input, key_figures)

if hasattr(util, "fix_fmpy_input_derivatives"):
    util.fix_fmpy_input_derivatives()  # fmpy 0.3.32's input-derivative buffer (see util.py)

T_CLOSE = util.T_CLOSE[0]
WINDOW = (0.3, 0.9)  # settled window for the chatter flag [s]
CHATTER_REL = 0.01  # std(y) above 1 % of mean(y) ...
CHATTER_ABS = 1e-8  # ... plus 10 nm (the integrator's noise floor is far below)
Y_CRACK = 1e-6  # pilot lift marking the cracking point [m]

#: outputs a design-study run records
OUTPUTS = ["P", "P1", "P2", "x", "y", "Qts", "Qtp"]
#: the figure columns, in table order
FIGURES = ["p_crack", "p_crack_step", "p_rated", "override", "p_peak", "overshoot", "t_settle",
           "y_mean", "y_std", "y_crossings", "chatter"]


def s1_input():
    """S1 as fmpy input (util.s1_input)."""
    return util.s1_input()


def design_figures(res, qp=util.QP) -> dict:
    """The design figures of an fmpy S1 result (structured array with time + OUTPUTS)."""
    t = np.asarray(res["time"], dtype=float)
    P = np.asarray(res["P"], dtype=float)
    y = np.asarray(res["y"], dtype=float)
    kf = util.key_figures(t, P, res["P1"], res["P2"], res["x"], y)
    after = t > T_CLOSE
    cracked = np.flatnonzero(after & (y > Y_CRACK))
    p_crack = float(P[cracked[0]]) if cracked.size else float("nan")
    p_crack_step = float(P[cracked[0]] - P[cracked[0] - 1]) if cracked.size else float("nan")
    w = (t >= WINDOW[0]) & (t <= WINDOW[1])
    yw = y[w]
    y_mean, y_std = float(np.mean(yw)), float(np.std(yw))
    dy = np.diff(yw)
    # sign changes of dy whose swing exceeds the threshold (ignores round-off wiggles)
    thr = CHATTER_REL * abs(y_mean) + CHATTER_ABS
    s = np.sign(dy[np.abs(dy) > 0])
    crossings = int(np.count_nonzero(np.diff(s) != 0)) if (yw.max() - yw.min()) > thr else 0
    chatter = bool(y_std > thr or (y_mean > CHATTER_ABS and yw.min() < 0.0))
    return dict(
        p_crack=p_crack,
        p_crack_step=p_crack_step,
        p_rated=kf.P_ss,
        override=kf.P_ss - p_crack,
        p_peak=kf.P_peak,
        overshoot=(kf.P_peak - kf.P_ss) / kf.P_ss,
        t_settle=kf.t_settle - T_CLOSE,
        y_mean=y_mean,
        y_std=y_std,
        y_crossings=crossings,
        chatter=chatter,
    )
