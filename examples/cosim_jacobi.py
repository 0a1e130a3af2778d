#!/usr/bin/env python3
"""The valve in a circuit: a Jacobi co-simulation master over fmpy's FMU2Slave.

Two FMUs, coupled as docs/PUMP.md section 6 describes:

    pump_circuit.fmu  --Q  (hose flow, a state)------->  pilot_valve.fmu input Qp
    pump_circuit.fmu  <-P  (inlet pressure, a state)---  pilot_valve.fmu output P

Both exchanged outputs are states (no direct feedthrough), so there is no algebraic loop: at
every communication point t_k = k h the master reads P(t_k) and Q(t_k), sets them as the other
FMU's inputs (held over the step), sets the DCV area av(t_k) and its slope (the valve FMU can
interpolate inputs), then calls doStep(t_k, h) on both (Jacobi: neither waits for the other).

Scenario C1 (docs/PUMP.md section 5): DCV open (av = 2e-5 m2), motor at 1500 rpm with the
pump's 0.05 s start-up ramp, DCV closing over 0.1-0.12 s and reopening over 1.0-1.02 s, 0-1.5 s.

    python examples/cosim_jacobi.py [--valve FMU] [--pump FMU | --pump-standin] [--h 1e-4]
                                    [--t-end 1.5] [--csv out.csv] [--png out.png] [--hold-av]
                                    [--p-set 200]

`--p-set` sets the valve by its set pressure [bar] (the FMU solves its pilot precompression yo
from it; yo itself is calculated and cannot be set).

`--pump-standin` replaces pump_circuit.fmu by a Python object with the same variables
(PumpStandIn: the equations (P0)-(P3) of docs/PUMP.md integrated with RK4 substeps), so the
master can be exercised before the pump FMU exists.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
VALVE_FMU = ROOT / "target" / "fmu" / "pilot_valve.fmu"
PUMP_FMU = ROOT / "target" / "fmu" / "pump_circuit.fmu"

AV_OPEN = 2e-5  # DCV area when open [m2]
N_1500 = 1500.0 * math.pi / 30.0  # motor speed [rad/s]
T_END = 1.5

# docs/PUMP.md section 3 defaults (the stand-in's parameters)
PUMP_DEFAULTS = dict(Dp=3.183e-6, kleak=1e-12, Vh=5e-4, Bh=1e9, Lh=1.5385e7, Rh=1.094e8, t_ramp=0.05)

COLUMNS = ["time", "P", "P1", "P2", "x", "y", "Qp", "Ph", "Q", "av"]


def ramp(t, t0, t1, a, b):
    """docs/model.md's ramp(t, t0, t1, a, b)."""
    if t <= t0:
        return a
    if t >= t1:
        return b
    return a + (b - a) * (t - t0) / (t1 - t0)


def av_c1(t):
    """The DCV area of C1 (docs/model.md S1's av(t)) [m2]."""
    return ramp(t, 0.1, 0.12, AV_OPEN, 0.0) if t < 0.5 else ramp(t, 1.0, 1.02, 0.0, AV_OPEN)


class FmuSlave:
    """One FMU2Slave instance with name-based get/set."""

    def __init__(self, path, name):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.md = read_model_description(str(path))
        self.unzipdir = extract(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        caps = self.md.coSimulation
        self.can_interpolate = bool(getattr(caps, "canInterpolateInputs", False))

    def setup(self, t0, t_end, tolerance=None):
        self.fmu.setupExperiment(tolerance=tolerance, startTime=t0, stopTime=t_end)

    def enter_init(self):
        self.fmu.enterInitializationMode()

    def exit_init(self):
        self.fmu.exitInitializationMode()

    def set(self, **values):
        names = list(values)
        self.fmu.setReal([self.vr[n] for n in names], [float(values[n]) for n in names])

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def set_slope(self, name, slope):
        self.fmu.setRealInputDerivatives([self.vr[name]], [1], [float(slope)])

    def do_step(self, t, h):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def free(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()


class PumpStandIn:
    """pump_circuit.fmu's variables and equations in Python (docs/PUMP.md (P0)-(P3)).

    Inputs n, P, Pt are held over a step; the step is integrated with `substeps` RK4 steps
    (the model is linear; its fastest mode, sqrt(Bh/(Vh Lh)) ~ 360 rad/s alone, gives an RK4
    error below 1e-12 relative at 2.5e-5 s substeps). t_ramp should lie on the grid.
    """

    can_interpolate = False

    def __init__(self, substeps=4, **params):
        self.p = dict(PUMP_DEFAULTS, **params)
        self.u = dict(n=N_1500, P=0.0, Pt=0.0)
        self.x = np.array([0.0, 0.0])  # Ph, Q
        self.substeps = substeps

    def setup(self, t0, t_end, tolerance=None):
        pass

    def enter_init(self):
        pass

    def exit_init(self):
        self.x = np.array([self.u["Pt"], 0.0])

    def set(self, **values):
        for k, v in values.items():
            if k in self.u:
                self.u[k] = float(v)
            else:
                self.p[k] = float(v)

    def _neff(self, t):
        tr = self.p["t_ramp"]
        return self.u["n"] * (1.0 if tr == 0.0 else min(max(t / tr, 0.0), 1.0))

    def _f(self, t, x):
        p, u = self.p, self.u
        Ph, Q = x
        qpump = p["Dp"] * self._neff(t) - p["kleak"] * (Ph - u["Pt"])
        return np.array([p["Bh"] / p["Vh"] * (qpump - Q), (Ph - u["P"] - p["Rh"] * Q) / p["Lh"]])

    def get(self, *names):
        Ph, Q = self.x
        vals = dict(Ph=Ph, Q=Q, n=self.u["n"], P=self.u["P"], Pt=self.u["Pt"])
        return [vals[n] for n in names]

    def do_step(self, t, h):
        dt = h / self.substeps
        x = self.x
        for i in range(self.substeps):
            ti = t + i * dt
            k1 = self._f(ti, x)
            k2 = self._f(ti + dt / 2, x + dt / 2 * k1)
            k3 = self._f(ti + dt / 2, x + dt / 2 * k2)
            k4 = self._f(ti + dt, x + dt * k3)
            x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        self.x = x

    def free(self):
        pass


def run_jacobi(valve_fmu=VALVE_FMU, pump=PUMP_FMU, h=1e-4, t_end=T_END, av_slopes=True,
               valve_params=None, pump_params=None, tolerance=None):
    """C1 as a Jacobi co-simulation. `pump`: a path to pump_circuit.fmu or an object with the
    FmuSlave interface (e.g. PumpStandIn()). Returns a structured array with COLUMNS at
    t_k = k h, k = 0..n (SI units); the values at t_k are those the master exchanged there.
    `av_slopes`: give the valve the slope of av over each step (fmi2SetRealInputDerivatives),
    so it follows the DCV ramps exactly; False holds av over each step."""
    valve = FmuSlave(valve_fmu, "valve")
    pump = FmuSlave(pump, "pump") if isinstance(pump, (str, Path)) else pump
    n = int(round(t_end / h))
    out = np.zeros(n + 1, dtype=[(c, np.float64) for c in COLUMNS])
    try:
        for s in (valve, pump):
            s.setup(0.0, t_end, tolerance)
        if valve_params:
            valve.set(**valve_params)
        if pump_params:
            pump.set(**pump_params)
        # start values: inputs at t = 0 (Q(0) = 0: the pump at rest; P(0) = 0: valve at rest)
        valve.set(av=av_c1(0.0), Qp=0.0, Pt=0.0)
        pump.set(n=N_1500, P=0.0, Pt=0.0)
        for s in (valve, pump):
            s.enter_init()
        for s in (valve, pump):
            s.exit_init()
        use_slopes = av_slopes and valve.can_interpolate
        if av_slopes and not valve.can_interpolate:
            print("warning: the valve FMU cannot interpolate inputs; av is held", file=sys.stderr)
        for k in range(n + 1):
            t = k * h  # never accumulated
            # 1. outputs at t_k (both states: no direct feedthrough, any order)
            P, P1, P2, x, y = valve.get("P", "P1", "P2", "x", "y")
            Ph, Q = pump.get("Ph", "Q")
            av = av_c1(t)
            out[k] = (t, P, P1, P2, x, y, Q, Ph, Q, av)
            if k == n:
                break
            # 2. inputs for [t_k, t_k + h]
            valve.set(Qp=Q, av=av)
            if use_slopes:
                valve.set_slope("av", (av_c1(t + h) - av) / h)
            pump.set(P=P)
            # 3. Jacobi: both step from t_k with the inputs of t_k
            valve.do_step(t, h)
            pump.do_step(t, h)
    finally:
        valve.free()
        pump.free()
    return out


def write_csv(data, path):
    np.savetxt(path, data.view((np.float64, len(COLUMNS))), delimiter=",", header=",".join(COLUMNS),
               comments="", fmt="%.10e")


def plot(data, path, title="C1 through the Jacobi master"):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = data["time"]
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(9, 8))
    ax[0].plot(t, data["P"] / 1e5, label="P (valve inlet)")
    ax[0].plot(t, data["Ph"] / 1e5, label="Ph (pump end)", lw=0.8)
    ax[0].plot(t, data["P1"] / 1e5, label="P1", lw=0.8)
    ax[0].plot(t, data["P2"] / 1e5, label="P2", lw=0.8)
    ax[0].set_ylabel("bar")
    ax[0].legend(loc="upper right")
    ax[1].plot(t, data["Q"] * 6e4, label="Q (hose flow)")
    ax[1].set_ylabel("L/min")
    ax[1].legend(loc="upper right")
    ax[2].plot(t, data["x"] * 1e3, label="x (main)")
    ax[2].plot(t, data["y"] * 1e3, label="y (pilot)")
    ax[2].set_ylabel("mm")
    ax[2].set_xlabel("t [s]")
    ax[2].legend(loc="upper right")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--valve", default=str(VALVE_FMU))
    ap.add_argument("--pump", default=str(PUMP_FMU))
    ap.add_argument("--pump-standin", action="store_true", help="use the Python stand-in pump")
    ap.add_argument("--h", type=float, default=1e-4, help="communication step [s]")
    ap.add_argument("--t-end", type=float, default=T_END)
    ap.add_argument("--hold-av", action="store_true", help="hold av over each step")
    ap.add_argument("--p-set", type=float, default=None,
                    help="the valve's set pressure p_set [bar] (at its Q_set, 1 L/min; the FMU solves the "
                         "pilot precompression yo from it; default: the FMU's, 100 bar)")
    ap.add_argument("--csv", default="cosim_jacobi.csv")
    ap.add_argument("--png", default="cosim_jacobi.png")
    a = ap.parse_args(argv)
    pump = PumpStandIn() if a.pump_standin else a.pump
    if not a.pump_standin and not Path(a.pump).is_file():
        sys.exit(f"{a.pump} is missing (cargo run --release -p fmu-packaging builds it); try --pump-standin")
    t0 = time.perf_counter()
    valve_params = None if a.p_set is None else {"p_set": a.p_set * 1e5}
    data = run_jacobi(a.valve, pump, a.h, a.t_end, av_slopes=not a.hold_av, valve_params=valve_params)
    el = time.perf_counter() - t0
    write_csv(data, a.csv)
    plot(data, a.png)
    t, P = data["time"], data["P"]
    i9 = int(round(0.9 / a.h)) if a.t_end >= 0.9 else len(t) - 1
    loaded = (t > 0.1) & (t < 0.5)
    ip = np.flatnonzero(loaded)[np.argmax(P[loaded])] if loaded.any() else 0
    print(f"{len(t) - 1} Jacobi steps of {a.h:g} s in {el:.2f} s")
    print(f"P open (0.1 s) {P[int(round(0.1 / a.h))] / 1e5:.4f} bar; peak {P[ip] / 1e5:.4f} bar at {t[ip]:.4f} s")
    print(f"at {t[i9]:.2f} s: P {P[i9] / 1e5:.4f} bar, Ph {data['Ph'][i9] / 1e5:.4f} bar, Q {data['Q'][i9] * 6e4:.4f} L/min")
    print(f"wrote {a.csv}, {a.png}")


if __name__ == "__main__":
    main()
