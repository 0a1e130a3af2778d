"""Bad input: a NaN, a negative area, an illegal call order. Each is fmi2Error (fmpy raises
FMICallException with status 3), the FMU logs a message naming the problem, the stored value
stays unchanged, and the run continues from the last good state the way the standard allows
after fmi2Error: fmi2SetFMUstate back to a state saved before the error (FMI 2.0.4 section
2.1.3). The continued run must equal a run that never saw the bad call, bit for bit."""

import math

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import util

H = 1e-3
OUT = ["P", "P1", "P2", "x", "y"]
FMI2_ERROR = 3


def steps(s, k_from, k_to):
    vr = s.refs(OUT)
    rows = []
    for k in range(k_from, k_to):
        s.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        rows.append(s.fmu.getReal(vr))
    s.t = k_to * H
    return np.array(rows)


@pytest.fixture(scope="module")
def clean(unzipdir, md):
    """Default experiment (DCV closed) in 1 ms steps, 0 to 0.2 s, no bad call."""
    s = util.Slave(unzipdir, md, name="clean")
    try:
        s.init()
        return steps(s, 0, 200)
    finally:
        s.free()


def _run_with_bad_call(unzipdir, md, bad_call, expect_in_log):
    log = util.LogCapture()
    s = util.Slave(unzipdir, md, name="bad", logger=log, debug_logging=True)
    try:
        s.init()
        before = steps(s, 0, 100)
        av_before = s.get("av")[0]
        good = s.fmu.getFMUstate()
        log.clear()
        with pytest.raises(FMICallException) as e:
            bad_call(s)
        assert e.value.status == FMI2_ERROR, e.value
        text = log.text()
        print(f"logged: {text}")
        assert any(st == FMI2_ERROR for st, _, _ in log.messages), text
        for word in expect_in_log:
            assert word in text, (word, text)
        assert s.get("av")[0] == av_before  # fmi2GetReal is allowed after fmi2Error
        s.fmu.setFMUstate(good)
        s.fmu.freeFMUstate(good)
        after = steps(s, 100, 200)
    finally:
        s.free()
    return np.vstack([before, after])


def test_nan_input_rejected(unzipdir, md, clean):
    rows = _run_with_bad_call(unzipdir, md, lambda s: s.set(av=math.nan), ["av"])
    assert np.array_equal(rows, clean)


def test_nan_parameter_rejected(unzipdir, md, clean):
    rows = _run_with_bad_call(unzipdir, md, lambda s: s.set(p_set=math.nan), ["p_set", "finite"])
    assert np.array_equal(rows, clean)


def test_negative_area_rejected(unzipdir, md, clean):
    rows = _run_with_bad_call(unzipdir, md, lambda s: s.set(av=-1e-6), ["av"])
    assert np.array_equal(rows, clean)


def test_fixed_parameter_after_initialisation_rejected(unzipdir, md, clean):
    rows = _run_with_bad_call(unzipdir, md, lambda s: s.set(rho=900.0), ["rho"])
    assert np.array_equal(rows, clean)


def test_illegal_call_order_rejected(unzipdir, md, clean):
    """fmi2EnterInitializationMode while stepping is illegal in the standard's state machine."""
    rows = _run_with_bad_call(
        unzipdir,
        md,
        lambda s: s.fmu.enterInitializationMode(),
        ["illegal call sequence", "fmi2EnterInitializationMode"],
    )
    assert np.array_equal(rows, clean)


def test_dostep_before_initialisation_is_an_error(unzipdir, md):
    log = util.LogCapture()
    s = util.Slave(unzipdir, md, name="early", logger=log, debug_logging=True)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        with pytest.raises(FMICallException) as e:
            s.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
        assert e.value.status == FMI2_ERROR
    finally:
        s.fmu.freeInstance()
    print(log.text())
    assert "illegal call sequence" in log.text() and "fmi2DoStep" in log.text(), log.text()


def test_wrong_communication_point_and_step_size_are_errors(unzipdir, md):
    """DoStep from a time that is not the FMU's time, and a non-positive step size."""
    log = util.LogCapture()
    s = util.Slave(unzipdir, md, name="wrongt", logger=log, debug_logging=True)
    try:
        s.init()
        s.step(H)
        good = s.fmu.getFMUstate()
        for t, h in [(0.5, H), (H, -H), (H, 0.0)]:
            log.clear()
            with pytest.raises(FMICallException) as e:
                s.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            assert e.value.status == FMI2_ERROR
            print(f"DoStep(t={t}, h={h}): {log.text()}")
            assert log.messages, f"DoStep(t={t}, h={h}): no message logged"
            s.fmu.setFMUstate(good)
        s.fmu.freeFMUstate(good)
        s.step(H, t=H)  # the right call still works
    finally:
        s.free()
