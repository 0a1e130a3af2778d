"""The FMU's equations against the independent oracle (tests/python/oracle/, docs/model.md
written again in Python) point by point: at thousands of random states and inputs, the FMU's
own fmi2GetDerivatives (Model Exchange) and its flow outputs must equal the oracle's.

The samples (oracle/samples.py) cover the seat and stroke contact regions of both lifts
(x < 0, x > xmax, y < 0, y > ymax, and exactly on them), both signs of both velocities over six
decades (and exactly 0), every pressure above and below its neighbours, pressure differences
within a few dptr (the regularisation of the turbulent orifices and the jet forces), and the
presliding displacement z of the friction inside its band and on its bounds.

Tolerance, 1e-9 relative to the size of the summed terms. Each derivative is
factor * (t1 + t2 + ...) (oracle.valve.Terms). Its value is only defined to the rounding of
its largest term: the FMU may add the terms in another order, or write one in an equivalent
form (section 6 gives the jet force two), and where the terms cancel (near every equilibrium)
the sum's relative error is unbounded. So the error is measured against
|factor| * (|t1| + |t2| + ...), the scale at which rounding is ~1e-16: 1e-9 leaves a million
ulps for libm and rearrangements, and a wrong coefficient in a term shows as that coefficient's
relative error times the term's share of the scale. `test_every_term_is_seen` makes sure each
term has a share of at least SHARE = 1e-3 somewhere in the samples, so that an error of 1e-6 of
any one term (or more) exceeds 1e-9 of the scale: no term hides below the tolerance.
The flows are compared with their own size (Qrv with |Qts| + |Qtp| + |Ql|).
"""

from __future__ import annotations

import numpy as np
import pytest

import util
from me_probe import FLOWS, MEProbe
from oracle import samples, valve
from oracle.params import FIRST_SET, VARIANT, Params

N = 5000  # samples per parameter set
REL = 1e-9
SHARE = 1e-3
STATES = ["P", "P1", "P2", "x", "vx", "y", "vy", "z"]
CASES = {"defaults": {}, "first_set": FIRST_SET, "variant": VARIANT}


@pytest.fixture(scope="module", params=list(CASES))
def case(request, unzipdir, md):
    """(name, oracle parameters, states, inputs, FMU derivatives, FMU flows) of one set."""
    name = request.param
    start = util.by_screw(CASES[name])  # a yo the valve is defined by: the screw route
    probe = MEProbe(unzipdir, md, start=start, name=f"oracle_{name}")
    # the oracle takes the yo the FMU uses (solved from p_set for the defaults)
    p = Params.from_model_description(md, **{**CASES[name], "yo": probe.get(["yo"])[0]})
    try:
        s, u = samples.random_points(p, N, seed=16)
        der, out = probe.evaluate(s, u)
    finally:
        probe.free()
    return name, p, s, u, der, out


def test_samples_cover_the_contact_regions_and_signs(case):
    """The comparison below is only as good as its samples: each region must be there."""
    _, p, s, u, _, _ = case
    P, P1, P2, x, vx, y, vy, z = s
    av, _, Pt = u
    need = {
        "x < 0": x < 0, "x > xmax": x > p.xmax, "x = 0": x == 0, "0 < x < xmax": (x > 0) & (x < p.xmax),
        "y < 0": y < 0, "y > ymax": y > p.ymax, "y = 0": y == 0, "0 < y < ymax": (y > 0) & (y < p.ymax),
        "vx < 0": vx < 0, "vx > 0": vx > 0, "vy < 0": vy < 0, "vy > 0": vy > 0,
        "z = -delta": z == -p.delta, "z = delta": z == p.delta, "z = 0": z == 0,
        "|z| < delta": np.abs(z) < p.delta, "vx = 0": vx == 0,
        "P < P1": P < P1, "P > P1": P > P1, "P1 < P2": P1 < P2, "P1 > P2": P1 > P2,
        "P < Pt": P < Pt, "P2 < Pt": P2 < Pt, "P1 < 0": P1 < 0,
        "|P - P1| < dptr": np.abs(P - P1) < p.dptr, "|P1 - P2| < dptr": np.abs(P1 - P2) < p.dptr,
        "|P - Pt| < dptr": np.abs(P - Pt) < p.dptr, "|P2 - Pt| < dptr": np.abs(P2 - Pt) < p.dptr,
        "av = 0": av == 0, "av > 0": av > 0,
    }
    counts = {k: int(v.sum()) for k, v in need.items()}
    print(counts)
    assert min(counts.values()) >= 50, counts


def test_every_term_is_seen(case):
    """Each term of each derivative carries >= SHARE of its equation's scale at some sample,
    so that an error of 1e-6 of it is seen at 1e-9 of the scale."""
    _, p, s, u, _, _ = case
    shares = []
    for j, t in enumerate(valve.derivative_terms(s, u, p)):
        scale = np.maximum(t.scale(), 1e-300)
        for k, term in enumerate(t.terms):
            share = np.max(np.abs(t.factor * np.broadcast_to(term, scale.shape)) / scale)
            shares.append((STATES[j], k, float(share)))
    print("smallest largest share:", min(shares, key=lambda e: e[2]))
    weak = [e for e in shares if e[2] < SHARE]
    assert not weak, f"terms never above {SHARE} of their equation: {weak}"


def fmt(v):
    return "(" + ", ".join(f"{e:.4g}" for e in v) + ")"


def test_derivatives_equal_the_oracle(case):
    name, p, s, u, der, _ = case
    terms = valve.derivative_terms(s, u, p)
    worst = []
    for j, t in enumerate(terms):
        ref = t.value()
        err = np.abs(der[j] - ref) / np.maximum(t.scale(), 1e-300)
        i = int(np.argmax(err))
        worst.append((STATES[j], float(err[i])))
        print(f"{name}: d{STATES[j]}/dt max error {err[i]:.2e} of the scale "
              f"(FMU {der[j, i]:.6e}, oracle {ref[i]:.6e}, at {fmt(s[:, i])}, inputs {fmt(u[:, i])})")
    assert max(e for _, e in worst) <= REL, worst


def test_flows_equal_the_oracle(case):
    name, p, s, u, _, out = case
    q = valve.flows(s, u, p)
    size = {n: np.abs(q[n]) for n in FLOWS}
    size["Qrv"] = np.abs(q["Qts"]) + np.abs(q["Qtp"]) + np.abs(q["Ql"])
    worst = []
    for k, n in enumerate(FLOWS):
        err = np.abs(out[k] - q[n]) / np.maximum(size[n], 1e-300)
        i = int(np.argmax(err))
        worst.append((n, float(err[i])))
        print(f"{name}: {n} max error {err[i]:.2e} relative (FMU {out[k, i]:.6e}, oracle {q[n][i]:.6e})")
    assert max(e for _, e in worst) <= REL, worst


def test_one_state_on_floats_equals_the_array_evaluation(case):
    """The integrator evaluates the oracle on Python floats (math), this file on numpy arrays:
    the same formulas, so the two agree to rounding (1e-12 of the scale) at every sample."""
    _, p, s, u, _, _ = case
    k = range(0, N, 10)
    ref = valve.rhs(s[:, k], u[:, k], p)
    scale = np.maximum(valve.rhs_scales(s[:, k], u[:, k], p), 1e-300)
    one = np.array([valve.rhs([float(e) for e in s[:, i]], [float(e) for e in u[:, i]], p)
                    for i in k]).T
    err = np.abs(one - ref) / scale
    print(f"floats vs arrays: max {err.max():.2e} of the scale")
    assert err.max() <= 1e-12
