"""The tunable set pressure, independent instances, and FMU state save/restore/serialize (fmpy
FMU2Slave)."""

import numpy as np

import util
from util import BAR, MM

OUT = ["P", "P1", "P2", "x", "vx", "y", "vy", "Q1", "Q2", "Qrv"]
H = 1e-3


def drive_s1(s, k_from, k_to, record=True):
    """S1 in 1 ms steps from k_from to k_to (step indices), av ramps through input derivatives.
    Returns the outputs after every step (rows), exactly as read back."""
    vr_av = s.refs(["av"])
    vr_out = s.refs(OUT)
    rows = []
    for k in range(k_from, k_to):
        t = k * H
        av = float(util.av_s1(t))
        dav = float((util.av_s1(t + H) - util.av_s1(t)) / H)
        s.fmu.setReal(vr_av, [av])
        s.fmu.setRealInputDerivatives(vr_av, [1], [dav])
        s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        if record:
            rows.append(s.fmu.getReal(vr_out))
    s.t = k_to * H
    return np.array(rows)


def init_s1(s, **params):
    s.init(av=util.AV_OPEN, Qp=util.QP, Pt=0.0, **params)


def _mean_P(s, n=500, h=1e-4):
    """Mean, min and max of P over n steps of h (50 ms). A pilot in a limit cycle shows as
    max - min: the first parameter set's (crates/valve/src/model/first_set.rs) from yo ~ 2.5 mm
    rippled P by about 0.06 bar peak to peak at ~1.3 kHz; the defaults settle at every setting
    (docs/defaults.md T3: every perturbation decays)."""
    p = []
    for _ in range(n):
        s.step(h)
        p.append(s.get("P")[0])
    p = np.array(p)
    return p.mean(), p.min(), p.max()


def test_p_set_tuned_during_run_moves_the_relief_pressure(unzipdir, md):
    """Default inputs (DCV closed, 30 L/min). After settling at the default p_set = 100 bar,
    p_set := 200 bar (tunable, set between steps; the FMU solves yo at the call): P moves to the
    relief pressure of a fresh run at 200 bar (mean over 50 ms, to 0.01 bar), and yo to the
    fresh run's. The relief pressure moves by the step of p_set plus the change of the override
    between 1 and 30 L/min, a few per cent of it (data sheet: 5.1 % over 1 -> 120 L/min at 100
    bar, 3.6 % at 200 bar): within 5 % of 100 bar. The precompression moves by about the static
    pilot balance, aP0 / ky times the step (20 % band: flow forces and orifice drops). Before the
    change P is S1's relief pressure (tests/pinned/s1_default.json, 0.5 %). Both settled runs are
    steady: P varies by less than 0.01 bar over the 50 ms (a limit cycle like the first set's
    would ripple it by 0.06 bar)."""
    p_200 = 200 * BAR
    a = util.Slave(unzipdir, md, name="tuned")
    b = util.Slave(unzipdir, md, name="fresh200bar")
    try:
        a.init()
        yo_100 = a.get("yo")[0]
        for _ in range(300):
            a.step(H)
        p_100, lo1, hi1 = _mean_P(a)
        a.set(p_set=p_200)
        yo_tuned = a.get("yo")[0]
        for _ in range(300):
            a.step(H)
        p_tuned, lo_t, hi_t = _mean_P(a)
        b.init(p_set=p_200)
        yo_fresh = b.get("yo")[0]
        for _ in range(350):
            b.step(H)
        p_fresh, lo_f, hi_f = _mean_P(b)
    finally:
        a.free()
        b.free()
    d_balance = util.yo_of_balance(p_200 - util.P_SET)
    print(f"100 bar: {p_100 / BAR:.4f} bar (ripple {(hi1 - lo1) / BAR:.2e}, yo {yo_100 / MM:.5f} mm); "
          f"tuned to 200 bar: {p_tuned / BAR:.4f} bar (ripple {(hi_t - lo_t) / BAR:.2e}, yo "
          f"{yo_tuned / MM:.5f} mm); fresh 200 bar: {p_fresh / BAR:.4f} bar (ripple "
          f"{(hi_f - lo_f) / BAR:.2e}, yo {yo_fresh / MM:.5f} mm); aP0 dp_set / ky = {d_balance / MM:.4f} mm")
    # util.S1_P_SS is a regression pin (the model's own S1 figure; docs/CLAIMS.md)
    assert abs(p_100 - util.S1_P_SS) <= 0.005 * util.S1_P_SS
    # the same solve of the static equations (P_TOL 1e-3 Pa over ky / aP0 = 3.7e9 Pa/m: 3e-13 m)
    assert abs(yo_tuned - yo_fresh) <= 1e-12, (yo_tuned, yo_fresh)
    # Within the friction band at 200 bar, 30 L/min (the data sheet's rising minus falling
    # steady state): the piston rests where its friction holds it, which depends on how it came.
    assert abs(p_tuned - p_fresh) <= util.friction_band(200 * BAR, 30.0), (p_tuned / BAR, p_fresh / BAR)
    assert abs((p_tuned - p_100) - (p_200 - util.P_SET)) <= 0.05 * (p_200 - util.P_SET)
    assert 0.8 * d_balance <= yo_tuned - yo_100 <= 1.2 * d_balance
    for lo, hi in [(lo1, hi1), (lo_t, hi_t), (lo_f, hi_f)]:
        assert hi - lo < 0.01 * BAR, (hi - lo) / BAR


def test_two_instances_with_different_parameters(unzipdir, md):
    """Two instances in one process, stepped alternately: each reproduces, bit for bit, its own
    solo run (no shared state); their relief pressures differ as their set pressures do (80 and
    120 bar: by more than 30 bar, the step less the 30 L/min overrides' difference)."""
    def solo(p_set):
        s = util.Slave(unzipdir, md, name=f"solo{p_set}")
        try:
            init_s1(s, p_set=p_set)
            return drive_s1(s, 0, 300)
        finally:
            s.free()

    ref_a, ref_b = solo(80 * BAR), solo(120 * BAR)
    a = util.Slave(unzipdir, md, name="A")
    b = util.Slave(unzipdir, md, name="B")
    try:
        init_s1(a, p_set=80 * BAR)
        init_s1(b, p_set=120 * BAR)
        rows_a, rows_b = [], []
        for k in range(300):
            rows_a.append(drive_s1(a, k, k + 1)[0])
            rows_b.append(drive_s1(b, k, k + 1)[0])
    finally:
        a.free()
        b.free()
    rows_a, rows_b = np.array(rows_a), np.array(rows_b)
    print(f"P(0.3): A (p_set 80 bar) {rows_a[-1, 0] / BAR:.4f} bar, B (p_set 120 bar) {rows_b[-1, 0] / BAR:.4f} bar")
    assert np.array_equal(rows_a, ref_a)
    assert np.array_equal(rows_b, ref_b)
    assert rows_b[-1, 0] - rows_a[-1, 0] > 30 * BAR


def test_fmu_state_restore_reproduces_run_bit_for_bit(unzipdir, md):
    """Save the state in the middle of the closure ramp (t = 0.11 s), run to 0.3 s, restore,
    run again: identical outputs (==), also after a second save at 0.2 s and restore."""
    s = util.Slave(unzipdir, md, name="state")
    try:
        init_s1(s)
        drive_s1(s, 0, 110, record=False)
        st = s.fmu.getFMUstate()
        first = drive_s1(s, 110, 300)
        s.fmu.setFMUstate(st)
        again = drive_s1(s, 110, 300)
        s.fmu.setFMUstate(st)
        part = drive_s1(s, 110, 200)
        st2 = s.fmu.getFMUstate()
        drive_s1(s, 200, 250, record=False)
        s.fmu.setFMUstate(st2)
        rest = drive_s1(s, 200, 300)
        s.fmu.freeFMUstate(st)
        s.fmu.freeFMUstate(st2)
    finally:
        s.free()
    assert np.array_equal(first, again), np.max(np.abs(first - again), axis=0)
    assert np.array_equal(first, np.vstack([part, rest]))


def test_serialized_state_into_second_instance(unzipdir, md):
    """Serialize the state at t = 0.11 s (with the precompression set by the screw, yo = 2.5 mm),
    deserialize it into a fresh instance with default parameters: that instance continues
    exactly as the first, with the first one's yo."""
    a = util.Slave(unzipdir, md, name="src")
    b = util.Slave(unzipdir, md, name="dst")
    try:
        init_s1(a, **util.screw(2.5 * MM))
        drive_s1(a, 0, 110, record=False)
        st = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(st)
        a.fmu.freeFMUstate(st)
        ref = drive_s1(a, 110, 300)

        init_s1(b)
        st_b = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(st_b)
        b.fmu.freeFMUstate(st_b)
        assert b.get("yo")[0] == 2.5 * MM
        got = drive_s1(b, 110, 300)
    finally:
        a.free()
        b.free()
    print(f"serialized FMU state: {len(blob)} bytes")
    assert np.array_equal(ref, got), np.max(np.abs(ref - got), axis=0)


def test_corrupt_serialized_state_is_an_error(unzipdir, md):
    from fmpy.fmi1 import FMICallException
    import pytest

    log = util.LogCapture()
    a = util.Slave(unzipdir, md, name="corrupt", logger=log, debug_logging=True)
    try:
        init_s1(a)
        st = a.fmu.getFMUstate()
        blob = bytearray(a.fmu.serializeFMUstate(st))
        a.fmu.freeFMUstate(st)
        for bad in [bytes(blob[: len(blob) // 2]), bytes(b"\0" * len(blob)), bytes(blob[:-1])]:
            with pytest.raises(FMICallException) as e:
                a.fmu.deSerializeFMUstate(bad)
            assert e.value.status == 3  # fmi2Error
    finally:
        a.free()
    print(log.text())
    assert any(s == 3 for s, _, _ in log.messages)
