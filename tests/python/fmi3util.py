"""Helpers for the tests of the FMI 3.0 edition, target/fmu/fmi3/pilot_valve.fmu: its model
description and one extracted copy (once per session), a manual co-simulation loop over
fmpy's FMU3Slave (with an intermediate-update callback if asked), and a Model Exchange
instance over FMU3Model. Units SI as the FMU."""

from __future__ import annotations

import functools
import tempfile

import numpy as np

import util

FMU3 = util.ROOT / "target" / "fmu" / "fmi3" / "pilot_valve.fmu"

# the continuous states; the last, the friction's presliding displacement z, is no output
STATES = ["P", "P1", "P2", "x", "vx", "y", "vy", "z"]
OUTPUT_STATES = STATES[:7]
DERS = [f"der({s})" for s in STATES]
INPUTS = ["av", "Qp", "Pt"]
FLOWS = ["Q1", "Q2", "Qv", "Qts", "Qtp", "Ql", "Qrv"]
# the openings a user reads (0 at rest)
LIFTS = ["x_lift", "y_lift"]


def require():
    import pytest

    if not FMU3.is_file():
        pytest.fail(
            f"{FMU3} is missing. Build it first: `cargo run --release -p fmu-packaging` "
            "(./run-tests.sh does this before pytest).",
            pytrace=False,
        )
    return str(FMU3)


@functools.cache
def model_description():
    from fmpy import read_model_description

    return read_model_description(require(), validate=True)


@functools.cache
def unzipdir():
    from fmpy import extract

    return extract(require(), unzipdir=tempfile.mkdtemp(prefix="pilot_valve_fmi3_"))


class Log:
    """An fmi3LogMessageCallback that keeps every message."""

    def __init__(self):
        self.messages: list[tuple[int, str, str]] = []

    def __call__(self, env, status, category, message):
        self.messages.append(
            (int(status), (category or b"").decode(), (message or b"").decode())
        )

    def text(self):
        return "\n".join(f"[{s}] {c}: {m}" for s, c, m in self.messages)


class Slave3:
    """One FMU3Slave instance driven step by step. `intermediate_update(time) -> None or an
    early-return time` is called at every internal step of the FMU when given (the
    intermediate variables `required` may then be read and set through `self`)."""

    def __init__(self, name="pv3", intermediate_update=None, required=(), early_return=False,
                 logging=False):
        from fmpy.fmi3 import FMU3Slave

        md = model_description()
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU3Slave(guid=md.guid, unzipDirectory=unzipdir(),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.log = Log()
        callback = None
        if intermediate_update is not None:
            def callback(env, time, set_requested, get_allowed, finished, can_return_early,
                         early_requested, early_time):
                at = intermediate_update(time)
                if at is not None and can_return_early:
                    early_requested[0] = True
                    early_time[0] = at
                else:
                    early_requested[0] = False
        self.fmu.instantiate(loggingOn=logging, earlyReturnAllowed=early_return,
                             logMessage=self.log, intermediateUpdate=callback,
                             requiredIntermediateVariables=[self.vr[n] for n in required] or None)
        self.t = 0.0

    def refs(self, names):
        return [self.vr[n] for n in names]

    def set(self, **values):
        names = list(values)
        self.fmu.setFloat64(self.refs(names), [float(values[n]) for n in names])

    def get(self, *names):
        return self.fmu.getFloat64(self.refs(names))

    def init(self, t0=0.0, tolerance=None, stop=None, **start):
        if start:
            self.set(**start)
        self.fmu.enterInitializationMode(tolerance=tolerance, startTime=t0, stopTime=stop)
        self.fmu.exitInitializationMode()
        self.t = t0

    def step(self, h):
        """One fmi3DoStep from the current time; returns (earlyReturn, lastSuccessfulTime)."""
        _, _, early, last = self.fmu.doStep(currentCommunicationPoint=self.t,
                                            communicationStepSize=h)
        self.t = last
        return early, last

    def free(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()


class Model3:
    """One FMU3Model instance in ContinuousTimeMode (start values `reals` set before
    initialisation; `steady_init`)."""

    def __init__(self, steady_init=False, **reals):
        from fmpy.fmi3 import FMU3Model

        md = model_description()
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU3Model(guid=md.guid, unzipDirectory=unzipdir(),
                             modelIdentifier=md.modelExchange.modelIdentifier,
                             instanceName="me3")
        self.fmu.instantiate(logMessage=Log())
        if reals:
            self.fmu.setFloat64(self.refs(list(reals)), [float(v) for v in reals.values()])
        self.fmu.setBoolean([self.vr["steady_init"]], [steady_init])
        self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()
        assert not self.fmu.updateDiscreteStates()[0], "no event iteration needed"
        self.fmu.enterContinuousTimeMode()
        self.nx = len(STATES)

    def refs(self, names):
        return [self.vr[n] for n in names]

    def states(self):
        from fmpy.fmi3 import fmi3Float64

        x = (fmi3Float64 * self.nx)()
        self.fmu.getContinuousStates(x, self.nx)
        return np.array(x)

    def set_states(self, x):
        from fmpy.fmi3 import fmi3Float64

        self.fmu.setContinuousStates((fmi3Float64 * self.nx)(*x), self.nx)

    def derivatives(self):
        from fmpy.fmi3 import fmi3Float64

        dx = (fmi3Float64 * self.nx)()
        self.fmu.getContinuousStateDerivatives(dx, self.nx)
        return np.array(dx)

    def nominals(self):
        from fmpy.fmi3 import fmi3Float64

        n = (fmi3Float64 * self.nx)()
        self.fmu.getNominalsOfContinuousStates(n, self.nx)
        return np.array(n)

    def free(self):
        self.fmu.freeInstance()
