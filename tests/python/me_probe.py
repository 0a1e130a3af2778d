"""The FMU's own equations at given states: one Model Exchange instance (fmpy FMU2Model) in
continuous-time mode, fmi2SetContinuousStates + the inputs, then fmi2GetDerivatives and the
outputs. Used by the oracle tests to compare the FMU with docs/model.md point by point."""

from __future__ import annotations

import ctypes

import numpy as np

STATES = ["P", "P1", "P2", "x", "vx", "y", "vy", "z"]
INPUTS = ["av", "Qp", "Pt"]
FLOWS = ["Q1", "Q2", "Qv", "Qts", "Qtp", "Ql", "Qrv"]


class MEProbe:
    """A Model Exchange instance with the parameters `start` (set before initialisation; Real
    and Boolean ones, e.g. the screw route's set_by_screw)."""

    def __init__(self, unzipdir, md, start=None, name="probe"):
        from fmpy.fmi2 import FMU2Model

        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        order = [d.variable.derivative.name for d in md.derivatives]
        if order != STATES:
            raise AssertionError(f"the FMU's state order is {order}, the oracle's {STATES}")
        self.fmu = FMU2Model(
            guid=md.guid,
            unzipDirectory=str(unzipdir),
            modelIdentifier=md.modelExchange.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        if start:
            from util import split_start

            reals, bools = split_start(md, start)
            if bools:
                self.fmu.setBoolean([self.vr[k] for k in bools], list(bools.values()))
            if reals:
                self.fmu.setReal([self.vr[k] for k in reals], list(reals.values()))
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        while self.fmu.newDiscreteStates()[0]:  # newDiscreteStatesNeeded
            pass
        self.fmu.enterContinuousTimeMode()
        self._x = (ctypes.c_double * len(STATES))()
        self._dx = (ctypes.c_double * len(STATES))()

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def evaluate(self, states, inputs):
        """states (8, n), inputs (3, n) -> derivatives (8, n), flows (7, n) in FLOWS order."""
        n = states.shape[1]
        der = np.empty((len(STATES), n))
        out = np.empty((len(FLOWS), n))
        vr_in = [self.vr[k] for k in INPUTS]
        vr_out = [self.vr[k] for k in FLOWS]
        for i in range(n):
            self.fmu.setReal(vr_in, list(inputs[:, i]))
            self._x[:] = list(states[:, i])
            self.fmu.setContinuousStates(self._x, len(STATES))
            self.fmu.getDerivatives(self._dx, len(STATES))
            der[:, i] = self._dx[:]
            out[:, i] = self.fmu.getReal(vr_out)
        return der, out

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
