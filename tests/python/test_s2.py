"""S2 (docs/model.md section 9): DCV closed, Qp ramped 0 -> 60 L/min over 2 s and back over 2 s, at
the data sheet's set pressures p_set = 50, 100, 200 and 315 bar (at Q_set = 1 L/min), through
fmpy with input derivatives. The FMU solves each run's pilot precompression yo from p_set; the
test reads it back.

Cracking pressure: P at the first instant on the rising ramp at which the relief flow
Qrv = Qts + Qtp + Ql exceeds 0.5 L/min (0.83 % of the 60 L/min rated flow; the leakage kl P alone
is 0.19 L/min at 315 bar, so the threshold is crossed by the pilot, not by leakage). Linearly
interpolated between the 1 ms samples.

Expected: below each p_set (0.5 L/min is less than Q_set), increasing with it, and linear in
the solved yo, the pilot balance P2 aP0 ~ ky yo giving a slope near ky / aP0 = 36.6 bar/mm.
Tolerances: residual of a straight-line fit within 2 % of the span of the four cracking
pressures; slope within 10 % of ky / aP0 (the jet force, the area aP(y) and the drops across
the damping orifices at the crossing make the rest).
"""

import numpy as np
import pytest

import util
from util import BAR, LPM, MM

THRESHOLD = 0.5 * LPM
SETTINGS = [50, 100, 200, 315]  # [bar]


def crack(res):
    t, P, Q = res["time"], res["P"], res["Qrv"]
    rising = t <= 2.0
    i = int(np.flatnonzero(rising & (Q > THRESHOLD))[0])
    w = (THRESHOLD - Q[i - 1]) / (Q[i] - Q[i - 1])
    return float(P[i - 1] + w * (P[i] - P[i - 1])), float(t[i - 1] + w * (t[i] - t[i - 1]))


@pytest.fixture(scope="module")
def s2_runs(unzipdir, md):
    from fmpy import simulate_fmu

    runs = {}
    for s_bar in SETTINGS:
        runs[s_bar] = simulate_fmu(
            unzipdir,
            model_description=md,
            start_time=0.0,
            stop_time=4.0,
            output_interval=1e-3,
            input=util.s2_input(),
            set_input_derivatives=True,
            start_values={"p_set": s_bar * BAR},
            output=["P", "P2", "x", "y", "Qrv", "Qp", "yo"],
        )
    return runs


def test_s2_cracking_pressure_increasing_and_linear_in_yo(s2_runs):
    yo = np.array([s2_runs[s]["yo"][0] for s in SETTINGS])
    # yo is a parameter: the same value over the whole run
    assert all(np.all(s2_runs[s]["yo"] == s2_runs[s]["yo"][0]) for s in SETTINGS)
    pc, tc = zip(*(crack(s2_runs[s]) for s in SETTINGS))
    pc = np.array(pc)
    for s, k, p, t in zip(SETTINGS, yo, pc, tc):
        r = s2_runs[s]
        i_max = int(np.argmin(np.abs(r["time"] - 2.0)))
        i_30u = int(np.argmin(np.abs(r["time"] - 1.0)))
        i_30d = int(np.argmin(np.abs(r["time"] - 3.0)))
        print(
            f"p_set {s} bar (yo = {k / MM:.4f} mm): cracking {p / BAR:7.2f} bar (t = {t:.4f} s, Qp = "
            f"{30 * t:.2f} L/min); P at 60 L/min {r['P'][i_max] / BAR:7.2f} bar; "
            f"at 30 L/min rising {r['P'][i_30u] / BAR:7.2f}, falling {r['P'][i_30d] / BAR:7.2f} bar"
        )
    assert np.all(np.diff(pc) > 0), pc / BAR
    # 0.5 L/min is below Q_set = 1 L/min on the same rising branch: cracking below p_set
    assert np.all(pc < np.array(SETTINGS) * BAR), pc / BAR
    a, b, resid = util.linear_fit(yo, pc)
    span = pc[-1] - pc[0]
    slope_ref = util.KY / util.ap0()
    print(
        f"linear fit: slope {b * MM / BAR:.2f} bar/mm (ky/aP0 = {slope_ref * MM / BAR:.2f}), "
        f"max residual {resid / BAR:.3f} bar = {100 * resid / span:.2f} % of the span"
    )
    assert resid <= 0.02 * span
    assert abs(b - slope_ref) <= 0.10 * slope_ref


def test_s2_relieves_the_pump_flow_at_the_top(s2_runs):
    """At the top of the ramp (60 L/min) the valve passes the whole pump flow: Qrv ~ Qp."""
    for k, r in s2_runs.items():
        i = int(np.argmin(np.abs(r["time"] - 2.0)))
        assert abs(r["Qrv"][i] - r["Qp"][i]) < 0.02 * r["Qp"][i], (k, r["Qrv"][i], r["Qp"][i])
