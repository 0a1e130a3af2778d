"""Partial derivatives of the FMI 3.0 edition through fmpy: fmi3GetDirectionalDerivative
(columns) and fmi3GetAdjointDerivative (rows) of the Model Exchange Jacobian against central
finite differences of fmi3GetContinuousStateDerivatives / fmi3GetFloat64; the two transposes of
each other; in Co-Simulation the inputs-to-outputs Jacobian; and fmi3GetOutputDerivatives
against differences of the outputs along the FMU's own trajectory."""

import numpy as np

import fmi3util
from fmi3util import DERS, FLOWS, INPUTS, OUTPUT_STATES, STATES

INPUT_SCALE = {"av": 1e-5, "Qp": 5e-4, "Pt": 1e5}


def values(m, names):
    d = dict(zip(DERS, m.derivatives()))
    return np.array([d[n] if n in d else m.fmu.getFloat64([m.vr[n]])[0] for n in names])


def fd_column(m, unknowns, known, h):
    x0 = m.states()
    if known in STATES:
        k = STATES.index(known)

        def at(delta):
            x = x0.copy()
            x[k] += delta
            m.set_states(x)
            return values(m, unknowns)
        plus, minus = at(h), at(-h)
        m.set_states(x0)
        return (plus - minus) / (2 * h)
    v0 = m.fmu.getFloat64([m.vr[known]])[0]
    lo = 0.0 if (known == "av" and v0 == 0.0) else -h  # av cannot go negative
    m.fmu.setFloat64([m.vr[known]], [v0 + h])
    plus = values(m, unknowns)
    m.fmu.setFloat64([m.vr[known]], [v0 + lo])
    minus = values(m, unknowns)
    m.fmu.setFloat64([m.vr[known]], [v0])
    return (plus - minus) / ((v0 + h) - (v0 + lo))


def check(m, unknowns, knowns, scales, rel=1e-5):
    """Exact Jacobian both ways against finite differences (entries scaled by the knowns' sizes,
    each within rel of the larger of its size and 1e-6 of its row's largest)."""
    uv, kv = m.refs(unknowns), m.refs(knowns)
    cols = np.array([m.fmu.getDirectionalDerivative(uv, kv, list(np.eye(len(kv))[j]))
                     for j in range(len(kv))]).T
    rows = np.array([m.fmu.getAdjointDerivative(uv, kv, list(np.eye(len(uv))[i]), len(kv))
                     for i in range(len(uv))])
    assert np.array_equal(cols, rows), "the adjoint is the transpose of the directional derivative"
    scale = np.array(scales)
    exact = cols * scale
    fd = np.array([fd_column(m, unknowns, k, 1e-6 * s) for k, s in zip(knowns, scales)]).T * scale
    row_max = np.max(np.abs(exact), axis=1, keepdims=True)
    bound = rel * np.maximum(np.abs(exact), 1e-6 * row_max)
    bad = (np.abs(exact - fd) > bound) & ~((exact == 0) & (fd == 0))
    assert not bad.any(), [(unknowns[i], knowns[j], exact[i, j], fd[i, j]) for i, j in zip(*np.nonzero(bad))]
    worst = np.max(np.where(exact != 0, np.abs(exact - fd) / np.maximum(np.abs(exact), 1e-6 * row_max), 0))
    return worst


def test_model_exchange_jacobian_both_ways_against_finite_differences():
    for label, kw, x in [
        ("moving", dict(av=2e-6, Pt=1e5), [95e5, 93e5, 92e5, 1.2e-3, 0.02, 1.5e-4, -3e-3, 0.5e-7]),
        ("open steady", dict(steady_init=True), None),
    ]:
        m = fmi3util.Model3(**kw)
        try:
            if x is not None:
                m.set_states(x)
            knowns = STATES + INPUTS
            scales = list(m.nominals()) + [INPUT_SCALE[n] for n in INPUTS]
            worst = check(m, DERS + STATES + FLOWS, knowns, scales)
            print(f"\n{label}: {len(DERS + STATES + FLOWS)} x {len(knowns)} Jacobian, worst scaled relative deviation {worst:.1e}")
        finally:
            m.free()


def test_co_simulation_jacobian_and_output_derivatives():
    s = fmi3util.Slave3(name="cs-jac")
    try:
        # A transient: 60 ms with the DCV half open, then half as much (a jump) and 1 ms on.
        s.init(tolerance=1e-10, av=1e-5)
        for _ in range(60):
            s.step(1e-3)
        s.set(av=5e-6)
        s.step(1e-3)
        outs = OUTPUT_STATES + FLOWS
        # Inputs to outputs (the states held): both ways, against differences of fmi3GetFloat64.
        uv, kv = s.refs(outs), s.refs(INPUTS)
        cols = np.array([s.fmu.getDirectionalDerivative(uv, kv, list(np.eye(3)[j])) for j in range(3)]).T
        rows = np.array([s.fmu.getAdjointDerivative(uv, kv, list(np.eye(len(uv))[i]), 3) for i in range(len(uv))])
        assert np.array_equal(cols, rows)
        for j, name in enumerate(INPUTS):
            v0 = s.get(name)[0]
            h = 1e-6 * INPUT_SCALE[name]
            s.set(**{name: v0 + h})
            plus = np.array(s.get(*outs))
            s.set(**{name: v0 - h})
            minus = np.array(s.get(*outs))
            s.set(**{name: v0})
            fd = (plus - minus) / (2 * h)
            assert np.allclose(cols[:, j], fd, rtol=1e-5, atol=1e-12 * np.max(np.abs(fd))), name
        # dy/dt at the communication point against the trajectory over two tiny steps.
        dt = 1e-6
        ym = np.array(s.get(*outs))
        s.step(dt)
        dy = np.array(s.fmu.getOutputDerivatives(uv, [1] * len(uv)))
        s.step(dt)
        yp = np.array(s.get(*outs))
        fd = (yp - ym) / (2 * dt)
        # What differences over 2 dt resolve: the change, and rounding of the values.
        scale = np.abs(yp - ym) / dt + 1e-9 * np.abs(yp) / dt
        assert np.all(np.abs(dy - fd) <= 1e-3 * scale), list(zip(outs, dy, fd))
        assert abs(dy[0]) > 1e5, f"P moves ({dy[0]:.3g} Pa/s): the check is not of a steady state"
        print(f"\ndy/dt vs trajectory: worst {np.max(np.abs(dy - fd) / np.maximum(scale, 1e-300)):.1e} of the change")
    finally:
        s.free()
