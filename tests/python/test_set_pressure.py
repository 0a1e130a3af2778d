"""The set pressure through fmpy, the way a user sets the valve (FMI 2.0 Co-Simulation and Model
Exchange, FMI 3.0).

p_set [Pa] is the static inlet pressure (gauge, Pt = 0) at which the valve passes Q_set [m3/s]
on the rising branch; the FMU solves the pilot precompression yo [m] from the pair (a calculated
parameter: readable, never set), before initialisation and at the call that changes the pair
during a run. An unreachable or out-of-range p_set is fmi2Error / fmi3Error with a message that
names the range, and changes nothing; above the rated 315 bar p_set is accepted with a warning
(status fmi2Warning, a logStatusWarning message). The screw route (set_by_screw, yo_screw) sets
yo directly and ignores p_set.

The checks of "P at Q_set is p_set" run at p_set = 315 bar unless said otherwise: there the main
stage is still on its seat at Q_set (x < 0, the data sheet and the runs agree), so the main
piston's Coulomb friction plays no part in the steady state and a run from rest settles on the
rising branch's pressure. At lower set pressures the main piston is lifted by a fraction of a
micrometre at Q_set, and today's friction law (Fc tanh(vx / vs)) lets it creep to the
friction-free middle of its hysteresis band; the data-sheet test at the end measures that.

Units SI as the FMU; BAR, LPM, MM convert for messages and tolerances.
"""

from __future__ import annotations

import csv
import ctypes
import re

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import fmi3util
import util
from util import BAR, LPM, MM

OK, WARNING, ERROR = 0, 1, 3  # fmi2Status / fmi3Status
P_TOP = util.P_RATED  # 315 bar: the rated pressure and the top setting of the data sheet
H = 1e-3  # communication step [s]
DATASHEET = util.ROOT / "target" / "fmu" / "datasheet" / "pq_curves.csv"
RANGE = re.compile(r"passes Q_set at ([0-9.]+) bar \(yo = 0\) to ([0-9.]+) bar")


def md_start(md):
    """Every parameter (causality "parameter") at its start value, typed."""
    out = {}
    for v in md.modelVariables:
        if v.causality != "parameter":
            continue
        out[v.name] = (str(v.start).lower() == "true") if v.type == "Boolean" else float(v.start)
    return out


# ------------------------------------------------------------------ raw calls (their status)

def set_real_status(s, **values):
    """fmi2SetReal of `values` on the util.Slave `s` in one call; its status (0 OK, 1 warning;
    fmpy raises FMICallException for an error)."""
    names = list(values)
    vr = (ctypes.c_uint * len(names))(*s.refs(names))
    val = (ctypes.c_double * len(names))(*[float(values[n]) for n in names])
    return s.fmu.fmi2SetReal(s.fmu.component, vr, len(names), val)


def set_float64_status(s, **values):
    """fmi3SetFloat64 of `values` on the fmi3util.Slave3 `s`; its status."""
    names = list(values)
    vr = (ctypes.c_uint * len(names))(*s.refs(names))
    val = (ctypes.c_double * len(names))(*[float(values[n]) for n in names])
    return s.fmu.fmi3SetFloat64(s.fmu.component, vr, len(names), val, len(names))


def errors(log):
    return [m for st, _, m in log.messages if st == ERROR]


def warnings(log):
    return [m for st, _, m in log.messages if st == WARNING]


def stepped(s, n, h=H):
    """n steps of h on a util.Slave or fmi3util.Slave3; P, x after each."""
    out = []
    for _ in range(n):
        s.step(h)
        out.append(s.get("P", "x"))
    return np.array(out)


# ------------------------------------------------------------------ p_set before initialisation

def simulate_at_q_set(kind, p_set, stop=1.0, **extra):
    """From rest with the DCV closed and Qp = Q_set (Pt = 0), p_set set before initialisation.
    kind: 'fmi2 CS', 'fmi2 ME', 'fmi3 CS', 'fmi3 ME'. Co-Simulation at rtol 1e-9, outputs every
    1 ms; Model Exchange by fmpy's CVode at rtol 1e-8, outputs every 0.1 ms (fmpy allows CVode
    500 steps per output interval, and from rest it needs more within the first 1 ms)."""
    from fmpy import simulate_fmu

    version, iface = kind.split()
    me = iface == "ME"
    if version == "fmi2":
        where = dict(filename=str(util.FMU))
    else:
        where = dict(filename=fmi3util.unzipdir(), model_description=fmi3util.model_description())
    return simulate_fmu(
        **where,
        fmi_type={"CS": "CoSimulation", "ME": "ModelExchange"}[iface],
        start_time=0.0,
        stop_time=stop,
        output_interval=1e-4 if me else 1e-3,
        relative_tolerance=1e-8 if me else 1e-9,
        start_values={"p_set": p_set, "av": 0.0, "Qp": util.Q_SET, "Pt": 0.0, **extra},
        output=["P", "x", "y", "Qrv", "yo", "p_set"],
    )


KINDS = ["fmi2 CS", "fmi2 ME", "fmi3 CS", "fmi3 ME"]


@pytest.fixture(scope="module")
def at_q_set():
    return {k: simulate_at_q_set(k, P_TOP) for k in KINDS}


@pytest.mark.parametrize("kind", KINDS)
def test_p_set_before_initialisation_gives_p_at_q_set(at_q_set, kind):
    """p_set = 315 bar set before initialisation; from rest at Qp = Q_set the valve settles at
    P = p_set (0.01 bar), its
    main stage closed (x <= 1 um) and its relief flow Q_set; yo, read back, stays constant over
    the run and lies in (0, 20 mm). (0.01 bar: the solver's P_TOL is 1e-3 Pa, the integrators
    run at rtol 1e-9 or 1e-8.)"""
    r = at_q_set[kind]
    t, P = r["time"], r["P"]
    last = t >= 0.5
    yo = r["yo"][0]
    print(f"{kind}: yo = {yo / MM:.6f} mm; P(1 s) = {P[-1] / BAR:.5f} bar (p_set {P_TOP / BAR:.0f}), "
          f"over [0.5, 1] s {P[last].min() / BAR:.5f} .. {P[last].max() / BAR:.5f} bar; x {r['x'][-1] * 1e6:.4f} um, "
          f"Qrv {r['Qrv'][-1] / LPM:.5f} L/min")
    assert np.all(r["p_set"] == P_TOP)
    assert np.all(r["yo"] == yo) and 0 < yo < 20 * MM
    assert np.all(np.abs(P[last] - P_TOP) <= 0.01 * BAR), (P[last].min() / BAR, P[last].max() / BAR)
    assert np.all(r["x"][last] <= 1e-6)
    assert abs(r["Qrv"][-1] - util.Q_SET) <= 1e-3 * util.Q_SET


def test_every_interface_solves_the_same_yo(at_q_set):
    """The four interfaces share one solver of the static equations: the same yo to the bit."""
    yo = {k: at_q_set[k]["yo"][0] for k in KINDS}
    assert len(set(yo.values())) == 1, yo


def test_yo_follows_the_pair_before_initialisation(unzipdir, md):
    """In initialisation mode (fmi2GetReal is not allowed before it) yo is the precompression
    of the pair set so far: the default's, then p_set = 200 bar's (the same as a fresh
    instance's), larger than the default's by about the static pilot balance aP0 dp_set / ky
    (20 %); a larger Q_set at the same p_set needs less precompression (the rising curve climbs
    with the flow); exiting initialisation keeps the value."""
    s = util.Slave(unzipdir, md, name="before")
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
        yo_default = s.get("yo")[0]
        s.set(p_set=200 * BAR)
        yo_200 = s.get("yo")[0]
        s.set(Q_set=10 * LPM)
        yo_200_10 = s.get("yo")[0]
        s.set(Q_set=util.Q_SET)
        assert s.get("yo")[0] == yo_200
        s.fmu.exitInitializationMode()
        yo_run = s.get("yo")[0]
    finally:
        s.free()
    fresh = util.solved_yo(unzipdir, md, p_set=200 * BAR)
    balance = util.yo_of_balance(100 * BAR)
    print(f"yo: default {yo_default / MM:.5f} mm, 200 bar {yo_200 / MM:.5f} mm (fresh {fresh / MM:.5f}), "
          f"200 bar at 10 L/min {yo_200_10 / MM:.5f} mm; aP0 100 bar / ky = {balance / MM:.4f} mm")
    assert yo_200 == fresh == yo_run
    assert 0.8 * balance <= yo_200 - yo_default <= 1.2 * balance
    assert yo_200_10 < yo_200


def test_p_set_in_display_units_through_fmpy():
    """fmpy's start value with the display unit, (315, 'bar'), is p_set = 315e5 Pa (fmpy divides
    by the unit's factor 1e-5: to the last bit or two), the same valve as p_set given in Pa:
    yo to 1e-12 m, P to 1e-6 bar."""
    r = simulate_at_q_set("fmi2 CS", (P_TOP / BAR, "bar"), stop=0.3)
    ref = simulate_at_q_set("fmi2 CS", P_TOP, stop=0.3)
    assert r["p_set"][0] == pytest.approx(P_TOP, rel=1e-15)
    assert abs(r["yo"][0] - ref["yo"][0]) <= 1e-12
    assert np.max(np.abs(r["P"] - ref["P"])) <= 1e-6 * BAR


# ------------------------------------------------------------------ p_set during a run

def t_in_band(t, P, target, rel=0.02):
    """The first time after which P stays within rel of target (2 %: the S1 settling band)."""
    out = np.abs(P - target) > rel * target
    if not out.any():
        return t[0]
    i = int(np.flatnonzero(out)[-1])
    return t[i + 1] if i + 1 < len(t) else np.inf


def run_changed(make, before, after, t_change=0.3, t_end=0.7):
    """Default inputs (DCV closed, 30 L/min) from rest at p_set = before, p_set := after at
    t_change (between steps), on to t_end; and a fresh run at `after` to t_end. `make(name)`
    gives an initialised-ready slave (util.Slave or fmi3util.Slave3). Returns (t, P) after the
    change at 0.1 ms, the fresh run's mean P over its last 50 ms, and yo before/after/fresh."""
    a, b = make("changed"), make("fresh")
    try:
        a.init(p_set=before)
        yo_before = a.get("yo")[0]
        stepped(a, int(round(t_change / H)))
        a.set(p_set=after)
        yo_after = a.get("yo")[0]
        n = int(round((t_end - t_change) / 1e-4))
        P = stepped(a, n, 1e-4)[:, 0]
        t = t_change + 1e-4 * np.arange(1, n + 1)
        b.init(p_set=after)
        yo_fresh = b.get("yo")[0]
        stepped(b, int(round((t_end - 0.05) / H)))
        p_fresh = stepped(b, 500, 1e-4)[:, 0].mean()
    finally:
        a.free()
        b.free()
    return t, P, p_fresh, (yo_before, yo_after, yo_fresh)


MAKERS = {
    "fmi2 CS": lambda unzipdir, md: (lambda name: util.Slave(unzipdir, md, name=name)),
    "fmi3 CS": lambda unzipdir, md: (lambda name: fmi3util.Slave3(name=name)),
}


@pytest.mark.parametrize("kind", list(MAKERS))
@pytest.mark.parametrize("before,after", [(100 * BAR, 200 * BAR), (200 * BAR, 100 * BAR)])
def test_p_set_changed_during_a_run(unzipdir, md, kind, before, after):
    """Relieving 30 L/min at one set pressure, p_set is changed between two steps: yo becomes
    at once the fresh run's, and P enters the 2 % band around a fresh run's relief pressure at
    the new p_set within 30 ms (the settling window of docs/model.md section 10, T5) and stays
    there; 0.35 s after the change it rests within the friction band of the fresh run (the
    piston's Coulomb friction holds it where its motion stopped: a valve arriving from another
    setting rests elsewhere in the band than one loaded from rest), the band being the data
    sheet's rising minus falling steady state at 30 L/min."""
    t, P, p_fresh, (yo_b, yo_a, yo_f) = run_changed(MAKERS[kind](unzipdir, md), before, after)
    settle = t_in_band(t, P, p_fresh) - 0.3
    end = P[-500:].mean()
    print(f"{kind} {before / BAR:.0f} -> {after / BAR:.0f} bar: yo {yo_b / MM:.5f} -> {yo_a / MM:.5f} mm "
          f"(fresh {yo_f / MM:.5f}); in the 2 % band {settle * 1e3:.2f} ms after the change; P at the end "
          f"{end / BAR:.4f} bar, fresh {p_fresh / BAR:.4f} bar")
    assert abs(yo_a - yo_f) <= 1e-12, (yo_a, yo_f)
    assert settle <= 0.030, settle
    band = friction_band(after, 30.0)
    assert abs(end - p_fresh) <= band, (end / BAR, p_fresh / BAR, band / BAR)


friction_band = util.friction_band


class ME2:
    """An FMI 2.0 Model Exchange instance integrated by SciPy's Radau (rtol 1e-8, atol 1e-8
    times the FMU's nominals): parameters set in event mode, as an importer must."""

    def __init__(self, unzipdir, md, name="me2", logger=None, **start):
        from fmpy.fmi2 import FMU2Model

        self.md = md
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Model(guid=md.guid, unzipDirectory=str(unzipdir),
                             modelIdentifier=md.modelExchange.modelIdentifier, instanceName=name)
        callbacks, self._key = (None, None) if logger is None else util.logged_callbacks(logger)
        self.fmu.instantiate(callbacks=callbacks, loggingOn=logger is not None)
        self.fmu.setupExperiment(startTime=0.0)
        reals, bools = util.split_start(md, start)
        if bools:
            self.fmu.setBoolean([self.vr[k] for k in bools], list(bools.values()))
        if reals:
            self.fmu.setReal([self.vr[k] for k in reals], list(reals.values()))
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self._event_iteration()
        self.fmu.enterContinuousTimeMode()
        self.n = md.numberOfContinuousStates
        self.t = 0.0
        self.x = self._states()
        nom = (ctypes.c_double * self.n)()
        self.fmu.getNominalsOfContinuousStates(nom, self.n)
        self.atol = 1e-8 * np.array(nom)

    def _event_iteration(self):
        while self.fmu.newDiscreteStates()[0]:
            pass

    def _states(self):
        x = (ctypes.c_double * self.n)()
        self.fmu.getContinuousStates(x, self.n)
        return np.array(x)

    def rhs(self, t, x):
        self.fmu.setTime(t)
        self.fmu.setContinuousStates((ctypes.c_double * self.n)(*x), self.n)
        dx = (ctypes.c_double * self.n)()
        self.fmu.getDerivatives(dx, self.n)
        return np.array(dx)

    def run(self, t_end, t_eval):
        from scipy.integrate import solve_ivp

        sol = solve_ivp(self.rhs, (self.t, t_end), self.x, method="Radau", rtol=1e-8, atol=self.atol,
                        t_eval=t_eval)
        assert sol.success, sol.message
        self.t, self.x = t_end, sol.y[:, -1]
        self.rhs(self.t, self.x)
        self.fmu.completedIntegratorStep()
        return sol.t, sol.y

    def set_in_event_mode(self, **values):
        self.fmu.enterEventMode()
        try:
            self.fmu.setReal([self.vr[k] for k in values], [float(v) for v in values.values()])
        finally:
            self._event_iteration()
            self.fmu.enterContinuousTimeMode()
        self.x = self._states()

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        if self._key is not None:
            util.release_logger(self._key)


def test_model_exchange_takes_p_set_in_event_mode(unzipdir, md):
    """FMI 2.0 ME, from the steady state at 30 L/min and p_set = 100 bar (steady_init): in
    continuous-time mode p_set is refused (only inputs may change there) and nothing changes;
    set in event mode at t = 10 ms it is taken, and the integrated P enters the 2 % band of the
    200 bar steady state (a fresh instance's steady_init) within 30 ms, and is that steady state
    within 0.01 bar 0.35 s after the change."""
    log = util.LogCapture()
    a = ME2(unzipdir, md, name="me_changed", logger=log, steady_init=True)
    b = ME2(unzipdir, md, name="me_fresh", steady_init=True, p_set=200 * BAR)
    try:
        p_fresh, yo_fresh = b.get("P", "yo")
        a.run(0.01, None)
        with pytest.raises(FMICallException) as e:
            a.fmu.setReal([a.vr["p_set"]], [200 * BAR])
        assert e.value.status == ERROR
        assert any("p_set" in m and "event mode" in m for m in errors(log)), log.text()
        assert a.get("p_set")[0] == util.P_SET
        a.set_in_event_mode(p_set=200 * BAR)
        assert a.get("yo")[0] == yo_fresh
        t_eval = np.round(0.01 + np.arange(1, 3601) * 1e-4, 12)
        t, y = a.run(t_eval[-1], t_eval)
    finally:
        a.free()
        b.free()
    P = y[0]
    settle = t_in_band(t, P, p_fresh) - 0.01
    print(f"ME: in the 2 % band {settle * 1e3:.2f} ms after the change; P(0.37 s) {P[-1] / BAR:.4f} bar, "
          f"steady state at 200 bar {p_fresh / BAR:.4f} bar")
    assert settle <= 0.030, settle
    # Within the friction band of the steady state (a valve arriving from 100 bar rests where
    # its friction holds it, not on the rising branch's equilibrium).
    assert abs(P[-1] - p_fresh) <= friction_band(200 * BAR, 30.0), (P[-1] / BAR, p_fresh / BAR)


# ------------------------------------------------------------------ the screw route

def test_the_screw_route_is_the_same_valve_and_ignores_p_set(unzipdir, md):
    """set_by_screw with yo_screw = the yo a p_set instance solved for 150 bar: the S1-like run
    (default inputs, DCV closed, 30 L/min) equals the p_set instance's bit for bit, while its
    p_set stays at an unreachable 2 bar (ignored by the screw route, no error at
    initialisation). During the run p_set is still ignored (2 -> 400 bar: no warning, yo and
    the run unchanged); yo_screw is tunable: +0.5 mm raises the relief pressure by about the
    static pilot balance ky dyo / aP0 = 18.3 bar (20 %); set_by_screw is fixed (an error)."""
    yo_150 = util.solved_yo(unzipdir, md, p_set=150 * BAR)
    log = util.LogCapture()
    ref = util.Slave(unzipdir, md, name="by_p_set")
    s = util.Slave(unzipdir, md, name="by_screw", logger=log, debug_logging=True)
    try:
        ref.init(p_set=150 * BAR)
        s.init(p_set=2 * BAR, **util.screw(yo_150))
        assert s.get("yo")[0] == yo_150 and ref.get("yo")[0] == yo_150
        a, b = stepped(ref, 300), stepped(s, 300)
        assert np.array_equal(a, b)
        log.clear()
        assert set_real_status(s, p_set=400 * BAR) == OK
        assert warnings(log) == [] and s.get("yo")[0] == yo_150
        a, b = stepped(ref, 50), stepped(s, 50)
        assert np.array_equal(a, b)
        p_before = stepped(s, 50, 1e-4)[:, 0].mean()
        s.set(yo_screw=yo_150 + 0.5 * MM)
        assert s.get("yo")[0] == yo_150 + 0.5 * MM
        stepped(s, 300)
        p_after = stepped(s, 500, 1e-4)[:, 0].mean()
        log.clear()
        with pytest.raises(FMICallException) as e:
            s.fmu.setBoolean([s.vr["set_by_screw"]], [False])
        assert e.value.status == ERROR and any("set_by_screw" in m for m in errors(log)), log.text()
        with pytest.raises(FMICallException):
            s.set(yo_screw=0.03)  # above yo_screw's 20 mm
        assert s.get("yo")[0] == yo_150 + 0.5 * MM
    finally:
        ref.free()
        s.free()
    rise = util.pilot_balance(0.5 * MM)
    print(f"yo_screw +0.5 mm: relief {p_before / BAR:.4f} -> {p_after / BAR:.4f} bar (+{(p_after - p_before) / BAR:.3f}); "
          f"ky dyo / aP0 = {rise / BAR:.3f} bar")
    assert 0.8 * rise <= p_after - p_before <= 1.2 * rise


def test_the_screw_route_in_fmi3():
    """The same route in FMI 3.0: set_by_screw + yo_screw give yo = yo_screw, p_set ignored."""
    s = fmi3util.Slave3(name="screw3")
    try:
        s.fmu.setBoolean([s.vr["set_by_screw"]], [True])
        s.init(yo_screw=3 * MM, p_set=2 * BAR)
        assert s.get("yo")[0] == 3 * MM
        P = stepped(s, 300)[:, 0]
    finally:
        s.free()
    assert np.all(np.isfinite(P)) and P[-1] > 50 * BAR


# ------------------------------------------------------------------ refused values

@pytest.mark.parametrize("value,bound", [(0.0, "> 0"), (-1 * BAR, "> 0"), (700 * BAR, "6.3e7")])
def test_p_set_out_of_its_range_is_an_error(unzipdir, md, value, bound):
    """0, negative and above 630 bar: fmi2Error at the call, before initialisation and during a
    run, with a message naming p_set and the bound it violates; p_set and yo unchanged, and the
    run goes on as if the call had not been made (bit for bit)."""
    log = util.LogCapture()
    s = util.Slave(unzipdir, md, name="range", logger=log, debug_logging=True)
    ref = util.Slave(unzipdir, md, name="range_ref")
    try:
        s.fmu.setupExperiment(startTime=0.0)
        with pytest.raises(FMICallException) as e:
            s.set(p_set=value)
        assert e.value.status == ERROR
        (msg,) = errors(log)
        print(msg)
        assert "p_set" in msg and bound in msg, msg
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        ref.init()
        assert s.get("p_set", "yo") == ref.get("p_set", "yo")
        assert np.array_equal(stepped(s, 100), stepped(ref, 100))
        log.clear()
        with pytest.raises(FMICallException) as e:
            s.set(p_set=value)
        assert e.value.status == ERROR and any("p_set" in m and bound in m for m in errors(log)), log.text()
        assert s.get("p_set", "yo") == ref.get("p_set", "yo")
        assert np.array_equal(stepped(s, 100), stepped(ref, 100))
    finally:
        s.free()
        ref.free()


def reachable_range(msg):
    m = RANGE.search(msg)
    assert m, msg
    return float(m.group(1)) * BAR, float(m.group(2)) * BAR


def test_an_unreachable_p_set_fails_initialisation_naming_the_range(unzipdir, md):
    """p_set = 2 bar is accepted by fmi2SetReal before initialisation (the pair may still
    change) and refused by fmi2ExitInitializationMode with a message naming the range the valve
    reaches at Q_set (yo = 0 to the largest yo). The range is the valve's: in the same instance,
    still in initialisation mode, 0.05 bar below its lower end is refused again, 0.05 bar above
    it initialises (a precompression near 0) and the instance then runs as a fresh one at that
    p_set, bit for bit."""
    log = util.LogCapture()
    s = util.Slave(unzipdir, md, name="unreachable", logger=log, debug_logging=True)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        s.set(p_set=2 * BAR)
        s.fmu.enterInitializationMode()
        with pytest.raises(FMICallException) as e:
            s.fmu.exitInitializationMode()
        assert e.value.status == ERROR
        (msg,) = errors(log)
        print(msg)
        assert "p_set" in msg and "2.000 bar" in msg and "below the reachable range" in msg, msg
        lo, hi = reachable_range(msg)
        assert 2 * BAR < lo < util.P_SET < util.P_SET_MAX < hi, (lo, hi)
        s.set(p_set=lo - 0.05 * BAR)
        log.clear()
        with pytest.raises(FMICallException):
            s.fmu.exitInitializationMode()
        assert any("below the reachable range" in m for m in errors(log)), log.text()
        s.set(p_set=lo + 0.05 * BAR)
        s.fmu.exitInitializationMode()
        yo = s.get("yo")[0]
        got = stepped(s, 100)
    finally:
        s.free()
    print(f"p_set {lo / BAR + 0.05:.2f} bar: yo = {yo / MM:.5f} mm")
    assert 0 <= yo < 0.1 * MM, yo
    fresh = util.Slave(unzipdir, md, name="fresh")
    try:
        fresh.init(p_set=lo + 0.05 * BAR)
        assert np.array_equal(got, stepped(fresh, 100))
    finally:
        fresh.free()


def test_an_unreachable_p_set_during_a_run_changes_nothing(unzipdir, md):
    """p_set = 2 bar during a run: fmi2Error naming the reachable range; p_set and yo keep the
    last good pair, and the run goes on as if the call had not been made (bit for bit). A
    multi-value set of p_set and Q_set is checked as a pair: 20 bar at 60 L/min is reachable
    (taken), 2 bar at 1 L/min is not (refused at the call, the last good pair stays)."""
    log = util.LogCapture()
    s = util.Slave(unzipdir, md, name="run_unreachable", logger=log, debug_logging=True)
    ref = util.Slave(unzipdir, md, name="run_ref")
    try:
        s.init()
        ref.init()
        stepped(s, 100), stepped(ref, 100)
        log.clear()
        with pytest.raises(FMICallException) as e:
            s.set(p_set=2 * BAR)
        assert e.value.status == ERROR
        (msg,) = errors(log)
        lo, hi = reachable_range(msg)
        assert lo > 2 * BAR, msg
        assert s.get("p_set", "Q_set", "yo") == ref.get("p_set", "Q_set", "yo")
        assert np.array_equal(stepped(s, 100), stepped(ref, 100))
        s.fmu.setReal(s.refs(["p_set", "Q_set"]), [20 * BAR, 60 * LPM])
        pair = s.get("p_set", "Q_set", "yo")
        assert pair[:2] == [20 * BAR, 60 * LPM] and 0 < pair[2] < util.solved_yo(unzipdir, md)
        log.clear()
        with pytest.raises(FMICallException):
            s.fmu.setReal(s.refs(["p_set", "Q_set"]), [2 * BAR, util.Q_SET])
        assert any("reachable range" in m for m in errors(log)), log.text()
        assert s.get("p_set", "Q_set", "yo") == pair
        stepped(s, 10)
    finally:
        s.free()
        ref.free()


def test_an_unreachable_p_set_in_fmi3():
    """FMI 3.0: 2 bar during a run is fmi3Error naming the range; p_set and yo unchanged; the
    instance steps on."""
    s = fmi3util.Slave3(name="unreachable3", logging=True)
    try:
        s.init()
        stepped(s, 50)
        before = s.get("p_set", "yo")
        s.log.messages.clear()
        with pytest.raises(FMICallException):
            s.fmu.setFloat64(s.refs(["p_set"]), [2 * BAR])
        assert any(st == ERROR and RANGE.search(m) for st, _, m in s.log.messages), s.log.text()
        assert s.get("p_set", "yo") == before
        assert np.all(np.isfinite(stepped(s, 50)))
    finally:
        s.free()


# ------------------------------------------------------------------ above the rating

def test_p_set_above_the_rating_warns_and_runs(unzipdir, md):
    """400 bar: fmi2SetReal returns fmi2Warning and logs a logStatusWarning naming 400 and the
    rated 315 bar, before initialisation and during a run; 315 bar returns fmi2OK without a
    message, 630 bar (the largest) warns. The run goes on: from rest (DCV closed, 30 L/min) it
    relieves above 400 bar, P settled within 0.01 bar over its last 50 ms."""
    log = util.LogCapture()
    s = util.Slave(unzipdir, md, name="rated", logger=log, debug_logging=True)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        for p, want in [(P_TOP, OK), (630 * BAR, WARNING), (400 * BAR, WARNING)]:
            log.clear()
            assert set_real_status(s, p_set=p) == want, p
            w = warnings(log)
            if want == OK:
                assert w == [], w
            else:
                (w,) = w
                assert f"{p / BAR:.2f} bar" in w and "315 bar" in w and "rated" in w, w
        s.fmu.enterInitializationMode()
        s.fmu.exitInitializationMode()
        assert errors(log) == []
        stepped(s, 300)
        P = stepped(s, 500, 1e-4)[:, 0]
        log.clear()
        assert set_real_status(s, p_set=401 * BAR) == WARNING
        assert len(warnings(log)) == 1 and "401.00 bar" in warnings(log)[0], log.text()
        assert np.all(np.isfinite(stepped(s, 10)))
    finally:
        s.free()
    print(f"p_set 400 bar: relief {P.mean() / BAR:.3f} bar")
    assert P.min() > 400 * BAR and P.max() - P.min() < 0.01 * BAR


def test_p_set_above_the_rating_warns_in_fmi3_and_model_exchange(unzipdir, md):
    """FMI 3.0 (fmi3Warning, with logging on) and FMI 2.0 Model Exchange (fmi2Warning, in event
    mode during a run) warn as Co-Simulation does."""
    s = fmi3util.Slave3(name="rated3", logging=True)
    try:
        assert set_float64_status(s, p_set=400 * BAR) == WARNING
        assert any(st == WARNING and "400.00 bar" in m for st, _, m in s.log.messages), s.log.text()
        s.init()
        assert np.all(np.isfinite(stepped(s, 20)))
    finally:
        s.free()
    log = util.LogCapture()
    me = ME2(unzipdir, md, name="rated_me", logger=log)
    try:
        me.fmu.enterEventMode()
        vr = (ctypes.c_uint * 1)(me.vr["p_set"])
        assert me.fmu.fmi2SetReal(me.fmu.component, vr, 1, (ctypes.c_double * 1)(400 * BAR)) == WARNING
        me._event_iteration()
        me.fmu.enterContinuousTimeMode()
        assert any(st == WARNING and "400.00 bar" in m for st, _, m in log.messages), log.text()
    finally:
        me.free()


# ------------------------------------------------------------------ yo is calculated

def test_setting_yo_is_refused_everywhere(unzipdir, md):
    """yo is calculated: fmi2SetReal of it is fmi2Error in every state (instantiated, in
    initialisation, running), the message naming both routes (p_set, yo_screw); yo unchanged.
    The same in FMI 3.0."""
    log = util.LogCapture()
    s = util.Slave(unzipdir, md, name="yo", logger=log, debug_logging=True)
    try:
        s.fmu.setupExperiment(startTime=0.0)
        for state in ("instantiated", "initialisation", "running"):
            if state == "initialisation":
                s.fmu.enterInitializationMode()
            elif state == "running":
                s.fmu.exitInitializationMode()
            before = s.get("yo")[0] if state != "instantiated" else None
            log.clear()
            with pytest.raises(FMICallException) as e:
                s.set(yo=3 * MM)
            assert e.value.status == ERROR, state
            (msg,) = errors(log)
            assert "yo" in msg and "p_set" in msg and "yo_screw" in msg, (state, msg)
            if before is not None:
                assert s.get("yo")[0] == before
    finally:
        s.free()
    s = fmi3util.Slave3(name="yo3", logging=True)
    try:
        s.init()
        before = s.get("yo")[0]
        with pytest.raises(FMICallException):
            s.fmu.setFloat64(s.refs(["yo"]), [3 * MM])
        assert any(st == ERROR and "yo_screw" in m for st, _, m in s.log.messages), s.log.text()
        assert s.get("yo")[0] == before
    finally:
        s.free()


# ------------------------------------------------------------------ every parameter written

@pytest.mark.parametrize("kind", KINDS)
def test_writing_every_parameter_initialises_and_changes_nothing(md, kind):
    """An importer that writes every parameter (each causality="parameter" variable, Real and
    Boolean, at its start value: p_set, Q_set, yo_screw and set_by_screw among them) before
    initialisation: no error, and the default experiment is the one without them, bit for bit."""
    from fmpy import simulate_fmu

    version, iface = kind.split()
    fmi_type = {"CS": "CoSimulation", "ME": "ModelExchange"}[iface]
    if version == "fmi2":
        where, start = dict(filename=str(util.FMU)), md_start(md)
    else:
        where = dict(filename=fmi3util.unzipdir(), model_description=fmi3util.model_description())
        start = md_start(fmi3util.model_description())
    assert "yo" not in start and {"p_set", "Q_set", "yo_screw", "set_by_screw"} <= set(start)
    # Model Exchange by fmpy's CVode: outputs every 0.1 ms (500 CVode steps per interval at most)
    grid = dict(output_interval=1e-4) if iface == "ME" else {}
    got = simulate_fmu(**where, fmi_type=fmi_type, start_values=start, output=["P", "x", "y", "yo"], **grid)
    ref = simulate_fmu(**where, fmi_type=fmi_type, output=["P", "x", "y", "yo"], **grid)
    print(f"{kind}: {len(start)} parameters written; P(end) {got['P'][-1] / BAR:.4f} bar")
    for n in ("P", "x", "y", "yo"):
        assert np.array_equal(got[n], ref[n]), n


# ------------------------------------------------------------------ the data sheet at Q_set

T_HOLD, T_RAMP = 1.0, 12.0  # [s]: Qp held at 0.5 L/min, then ramped 0.5 -> 2 L/min
Q_LO, Q_HI = 0.5 * LPM, 2 * LPM
T_AT_Q_SET = T_HOLD + T_RAMP * (util.Q_SET - Q_LO) / (Q_HI - Q_LO)  # 5 s, on the 1 ms grid


def ramp_input():
    bps = [0.0, T_HOLD, T_HOLD + T_RAMP]
    return util._signal_table(bps, {
        "av": lambda t: np.zeros_like(t),
        "Qp": lambda t: np.interp(t, bps, [Q_LO, Q_LO, Q_HI]),
        "Pt": lambda t: np.zeros_like(t),
    })


@pytest.fixture(scope="module")
def ramps(unzipdir, md):
    """{p_set [bar]: (P, x, Qp) at the instant Qp = Q_set on the slow rising ramp}: DCV closed,
    Pt = 0, the ramp followed inside the steps (input derivatives), rtol 1e-9."""
    from fmpy import simulate_fmu

    out = {}
    for s in util.SETTINGS_BAR:
        r = simulate_fmu(unzipdir, model_description=md, start_time=0.0, stop_time=T_AT_Q_SET + 0.1,
                         output_interval=1e-3, input=ramp_input(), set_input_derivatives=True,
                         relative_tolerance=1e-9, start_values={"p_set": s * BAR},
                         output=["P", "x", "Qp", "vx"])
        i = int(np.argmin(np.abs(r["time"] - T_AT_Q_SET)))
        assert abs(r["time"][i] - T_AT_Q_SET) < 1e-9
        out[s] = (r["P"][i], r["x"][i], r["Qp"][i], r["vx"][i])
    return out


@pytest.fixture(scope="module")
def datasheet():
    """The packaged data sheet's p-Q rows at Q_set: {p_set [bar]: {branch: row}} (display
    units, as written: bar, L/min, mm)."""
    if not DATASHEET.is_file():
        pytest.fail(f"{DATASHEET} is missing: cargo run --release -p fmu-packaging writes it", pytrace=False)
    rows = {}
    with open(DATASHEET) as fh:
        for row in csv.DictReader(fh):
            if abs(float(row["Qp_L_min"]) - util.Q_SET / LPM) < 1e-9:
                rows.setdefault(round(float(row["setting_bar"])), {})[row["branch"]] = row
    return rows


# The data sheet's set pressures.
SETTING_PARAMS = util.SETTINGS_BAR


@pytest.mark.parametrize("setting", SETTING_PARAMS)
def test_the_data_sheet_setting_is_what_fmpy_measures_at_q_set(ramps, datasheet, setting):
    """The data sheet's row at Q_set on the rising branch is p_set itself (its definition), and
    fmpy measures it: Qp ramped slowly up through Q_set (0.5 -> 2 L/min over 12 s, DCV closed,
    Pt = 0, rtol 1e-9), P at the instant Qp = Q_set is p_set and the data sheet's row within
    0.1 bar. The ramp's own lag (V / B dP/dt of compression flow over the local slope of the
    curve) is below 0.02 bar at 315 bar, the steepest (measured 0.014 bar)."""
    P, x, qp, vx = ramps[setting]
    row = float(datasheet[setting]["rising"]["P_bar"]) * BAR
    print(f"p_set {setting} bar: fmpy P(Q_set) {P / BAR:.4f} bar ({(P - setting * BAR) / BAR:+.4f}), data sheet "
          f"{row / BAR:.4f} bar; x {x * 1e6:.4f} um, vx {vx:.2e} m/s; Qp {qp / LPM:.6f} L/min")
    assert qp == pytest.approx(util.Q_SET, rel=1e-12)
    assert abs(row - setting * BAR) <= 0.1 * BAR
    assert abs(P - setting * BAR) <= 0.1 * BAR
    assert abs(P - row) <= 0.1 * BAR


@pytest.mark.parametrize("setting", util.SETTINGS_BAR)
def test_the_slow_ramp_reads_inside_the_friction_band(ramps, datasheet, setting):
    """Whatever the friction law, the pressure the slow ramp reads at Q_set lies within the
    data sheet's hysteresis band there, from the falling to the rising branch (0.02 bar for the
    ramp's lag)."""
    P = ramps[setting][0]
    lo = float(datasheet[setting]["falling"]["P_bar"]) * BAR
    hi = float(datasheet[setting]["rising"]["P_bar"]) * BAR
    print(f"p_set {setting} bar: falling {lo / BAR:.4f}, fmpy {P / BAR:.4f}, rising {hi / BAR:.4f} bar")
    assert lo - 0.02 * BAR <= P <= hi + 0.02 * BAR


@pytest.mark.parametrize("setting", util.SETTINGS_BAR)
def test_the_main_stage_is_closed_at_q_set(ramps, datasheet, setting):
    """At Q_set = 1 L/min the main stage is still closed: its lift at most 1 um, in the data
    sheet's row and in the fmpy run."""
    x = ramps[setting][1]
    x_sheet = float(datasheet[setting]["rising"]["x_mm"]) * MM
    print(f"p_set {setting} bar: x at Q_set {x * 1e6:.4f} um (fmpy), {x_sheet * 1e6:.4f} um (data sheet)")
    assert x <= 1e-6 and x_sheet <= 1e-6
