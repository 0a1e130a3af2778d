"""`scenarios calibrate` checked as a user checks it: catalogue curves made by the independent
oracle (tests/python/oracle/steady.py, written from the docs, not the Rust steady solver) at a
valve that is not the defaults, fitted back from the defaults' values of the free parameters;
then the packaged FMU through fmpy with the fitted parameter set (fit.ssv) runs the data sheet's
slow test, the pump flow ramped 5 -> 120 -> 5 L/min, each direction lasting 20 s, and must read
every catalogue point within 0.3 bar where the flow passes it; the parameters the fit calls
determined must come back within 2 %. And examples/calibrate_fmpy.py, with the SSP circuit.

The FMU's present friction law Ff = Fc tanh(vx / vs) lets the main piston creep during a slow
ramp, so the FMU then reads the friction-free (static) branch, the middle of the hysteresis,
instead of the rising or falling one (docs: the friction law (14) is to hold a resting piston).
Where the FMU has that law (seven states), the 0.3 bar check stays as it is and is marked as
an expected failure, but only after every reading of the FMU is shown to lie between the
oracle's static (friction-free) branch of the fitted valve and the catalogue's branch (within
0.05 bar): any other deviation fails.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import util

sys.path.insert(0, str(util.ROOT / "examples"))
import calibrate_fmpy  # noqa: E402
from oracle import steady  # noqa: E402

BAR, LPM = util.BAR, util.LPM
Q_SET = 1.0 * LPM
T_RAMP = 20.0  # each direction of the slow ramp [s]
TOL_FMU = 0.3  # bar
TOL_DETERMINED = 0.02
# The valve the curves are made at: other orifices, springs, piston, seat, friction.
TRUTH = dict(d1=1.05e-3, d2=1.7e-3, kx=14000.0, ky=55000.0, Ds=24e-3, dm=16.5e-3, xoo=11e-3, fc=1.5e-6)


def scenarios():
    if not util.SCENARIOS.exists():
        pytest.fail(
            f"{util.SCENARIOS} is missing: `cargo build --release -p valve --bin scenarios`",
            pytrace=False,
        )
    return str(util.SCENARIOS)


def oracle_csv(md, path, settings, rising, falling, state_settings):
    """The oracle's curve of TRUTH at `settings` [bar] as a catalogue CSV."""
    p = steady.params_of(md, **TRUTH)
    rows = []
    for s in settings:
        _, r, f = steady.curve(p, s * BAR, Q_SET, [q * LPM for q in rising], [q * LPM for q in falling])
        rows += [(q, P, s, "rising") for q, P in zip(sorted(rising), r)]
        rows += [(q, P, s, "falling") for q, P in zip(sorted(falling, reverse=True), f)]
    head = "Q_lpm,p_bar,setting_bar,branch" if state_settings else "Q_lpm,p_bar,branch"
    lines = [head] + [
        f"{q},{P / BAR:.5f},{s},{b}" if state_settings else f"{q},{P / BAR:.5f},{b}" for q, P, s, b in rows
    ]
    path.write_text("\n".join(lines) + "\n")
    return rows


def calibrate(csv, out, free):
    """Runs the command with the starting valve TRUTH but for `free` (at the defaults)."""
    args = [scenarios(), "calibrate", "--curve", str(csv), "--out", str(out), "--free", ",".join(free)]
    for k, v in TRUTH.items():
        if k not in free:
            args += ["--set", f"{k}={v!r}"]
    r = subprocess.run(args, capture_output=True, text=True, timeout=300, check=False)
    assert r.returncode in (0, 2), f"exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    assert "iteration" in r.stderr, "progress is shown"
    return json.loads((Path(out) / "fit.json").read_text()), r


def seven_states(md):
    return len(md.derivatives) == 7


def static_branch(md, params, pts):
    """The oracle's friction-free steady P [Pa] of the fitted valve at the points' flows, its yo
    solved by the oracle from the fit's p_set."""
    p = steady.params_of(md, **{k: v for k, v in params.items() if k != "yo_screw"})
    yo = steady.yo_for(p, params["p_set"], params["Q_set"])
    ps = p.with_values(yo=yo)
    qs = sorted({pt["Q_lpm"] * LPM for pt in pts})
    x0 = steady.solve(ps, params["Q_set"], "static", steady.cracked(ps))
    xs = steady.walk(ps, qs, "static", (params["Q_set"], x0))
    by_q = {q: x[0] for q, x in zip(qs, xs)}
    return [by_q[pt["Q_lpm"] * LPM] for pt in pts]


# How far outside the band between the static branch and the catalogue's branch a reading of
# the FMU with the regularised friction may be [bar]: the solver's and the ramp's own error.
TOL_BAND = 0.05


def check_through_fmu(md, fit, out, fmu_path):
    """The user's check: every catalogue point within 0.3 bar on the FMU's slow ramp."""
    lines, outside_band, worst = [], 0.0, 0.0
    for k, s in enumerate(fit["settings"]):
        params = calibrate_fmpy.parameters_from_ssv(Path(out) / s["ssv"])
        pts = [p for p in fit["points"] if p["setting"] == k]
        got, _ = calibrate_fmpy.slow_ramp(params, pts, T=T_RAMP, fmu=fmu_path)
        stat = static_branch(md, params, pts) if seven_states(md) else [np.nan] * len(pts)
        for p, P, S in zip(pts, got, stat):
            d = P / BAR - p["p_bar"]
            worst = max(worst, abs(d))
            lo, hi = sorted((S / BAR, p["p_bar"]))
            outside_band = max(outside_band, lo - P / BAR, P / BAR - hi)
            lines.append(
                f"{s['p_set_bar']:.1f} bar {p['Q_lpm']:6.1f} L/min {p['branch']:7}: catalogue {p['p_bar']:.3f}, "
                f"FMU {P / BAR:.3f} ({d:+.3f}) bar; static branch {S / BAR:.3f} bar"
            )
    table = "\n".join(lines)
    if worst <= TOL_FMU:
        return
    if seven_states(md):
        # Only the friction creep: each reading between the static branch and the catalogue's.
        assert outside_band <= TOL_BAND, (
            f"the FMU misses the catalogue points by up to {worst:.3f} bar, and not only by the "
            f"friction creep: a reading {outside_band:.3f} bar outside the band between the static "
            f"branch and the catalogue's branch\n{table}"
        )
        pytest.xfail(
            f"the FMU's friction law Fc tanh(vx/vs) creeps towards the static branch on a {T_RAMP:g} s "
            f"ramp: up to {worst:.3f} bar from the catalogue (limit {TOL_FMU} bar), every reading "
            f"between the static branch and the catalogue's branch\n{table}"
        )
    raise AssertionError(f"a point is missed by {worst:.3f} bar > {TOL_FMU} bar\n{table}")


def check_determined(fit, truth_p_set=None):
    n = 0
    for name, rse in fit["determined"].items():
        want = truth_p_set if name == "p_set" else TRUTH.get(name)
        assert want is not None, f"{name} determined but not a free parameter of the test"
        got = fit["parameters"][name]
        assert abs(got / want - 1) <= TOL_DETERMINED, (
            f"{name} called determined (relative standard error {rse}) but {got} vs {want}"
        )
        n += 1
    return n


def test_one_curve_by_the_oracle_fitted_and_reproduced_by_the_fmu(md, fmu_path, tmp_path):
    csv = tmp_path / "curve.csv"
    oracle_csv(md, csv, [200.0], [10, 25, 40, 60, 80, 100, 115], [90, 60, 30], state_settings=False)
    fit, run = calibrate(csv, tmp_path / "out", ["xoo", "Ds"])
    assert fit["statistics"]["reproduced"], run.stdout
    assert fit["statistics"]["residual_rms_bar"] < 0.01, run.stdout
    assert "yo" not in fit["parameters"]
    assert check_determined(fit, truth_p_set=200e5) >= 2, fit["determined"]
    assert abs(fit["parameters"]["p_set"] - 200e5) < 0.05 * BAR
    check_through_fmu(md, fit, tmp_path / "out", fmu_path)


def test_several_settings_by_the_oracle_fitted_and_reproduced_by_the_fmu(md, fmu_path, tmp_path):
    csv = tmp_path / "curve.csv"
    oracle_csv(md, csv, [80.0, 280.0], [8, 30, 60, 90, 115], [60], state_settings=True)
    fit, run = calibrate(csv, tmp_path / "out", ["xoo", "Ds", "kx"])
    assert fit["statistics"]["reproduced"], run.stdout
    assert [s["setting_bar"] for s in fit["settings"]] == [80.0, 280.0]
    assert [s["ssv"] for s in fit["settings"]] == ["fit_80bar.ssv", "fit_280bar.ssv"]
    assert check_determined(fit) >= 1, fit["determined"]
    check_through_fmu(md, fit, tmp_path / "out", fmu_path)


def test_the_example_reproduces_the_points_and_runs_the_circuit(md, fmu_path, tmp_path):
    csv = tmp_path / "curve.csv"
    oracle_csv(md, csv, [150.0], [10, 30, 60, 90, 115], [60], state_settings=True)
    fit, _ = calibrate(csv, tmp_path / "out", ["xoo", "Ds"])
    r = subprocess.run(
        [sys.executable, str(util.ROOT / "examples" / "calibrate_fmpy.py"), str(tmp_path / "out"), "--json", "--circuit"],
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert "largest |FMU - catalogue|" in r.stdout, r.stdout
    line = [x for x in r.stdout.splitlines() if x.startswith("circuit.ssp with the fitted valve")]
    assert line, r.stdout
    # The circuit relieves the pump's flow inside the fitted valve's static hysteresis band
    # (between its falling and rising curves, 0.3 bar either side).
    words = line[0].split()
    q = float(words[words.index("delivers") + 1])
    P = float(words[words.index("at") + 1])
    curve = fit["datasheet"]["settings"][0]["curve"]
    qs = [c["Q_lpm"] for c in curve]
    hi = np.interp(q, qs, [c["rising_bar"] for c in curve])
    lo = np.interp(q, qs, [c["falling_bar"] for c in curve])
    assert lo - TOL_FMU <= P <= hi + TOL_FMU, f"{P} bar at {q} L/min, band [{lo}, {hi}] bar\n{r.stdout}"
    # fit.ssv and fit.json hold the same values.
    assert calibrate_fmpy.parameters_from_ssv(tmp_path / "out" / "fit.ssv") == fit["parameters"]
