"""Steady states of the oracle's equations with the DCV closed, and the set pressure: written
from docs/model.md (sections 3-7, 10) and the model contract's set pressure (p_set: the static
inlet pressure at which the valve passes Q_set on the rising branch), not from the Rust solver.

A steady state has vx = vy = 0 and the other derivatives zero. The Coulomb friction of (14),
Fc = Fpr + fc max(P1, 0), holds the piston with the sign of the motion that led there: on the
rising branch (flow increasing, piston opening) it closes, Ff = +Fc, the presliding state at
z = +delta; on the falling branch it opens, Ff = -Fc, z = -delta ("static": z = 0, no friction).

Solved by scipy.optimize.root (MINPACK's hybrid Powell method) in scaled unknowns, each flow from
the state at the previous one (continuation in the flow).
"""

from __future__ import annotations


import numpy as np
from scipy.optimize import brentq, root

from . import valve

# "static": no friction (z = 0), the friction-free middle of the two branches
SIGN = {"rising": 1.0, "falling": -1.0, "static": 0.0}
# unknown scales: pressures in 100 bar, lifts in 0.1 mm
_SCALE = np.array([1e7, 1e7, 1e7, 1e-4, 1e-4])


def _residual(z, Q, p, sign):
    P, P1, P2, x, y = z * _SCALE
    # the presliding state of (14) at the branch's end of its band: Ff = sign Fc
    s = (P, P1, P2, x, 0.0, y, 0.0, sign * p.delta)
    f = valve.rhs(s, (0.0, Q, 0.0), p)
    qs = abs(Q) + 1e-5
    return np.array(
        [
            f[0] * p.V / p.B / qs,
            f[1] * p.V1 / p.B / qs,
            f[2] * p.V2 / p.B / qs,
            f[4] * p.ms / (p.As * 1e7),
            f[6] * p.my / (p.aP0 * 1e7),
        ]
    )


def solve(p, Q, branch, guess):
    """The steady state (P, P1, P2, x, y) [Pa, Pa, Pa, m, m] at the pump flow Q [m3/s] on
    `branch` ("rising" or "falling") from `guess`; raises RuntimeError if none is found."""
    sign = SIGN[branch]
    sol = root(_residual, np.asarray(guess, dtype=float) / _SCALE, args=(Q, p, sign), method="hybr", tol=1e-13)
    r = np.abs(_residual(sol.x, Q, p, sign)).max()
    if not sol.success and r > 1e-9:
        raise RuntimeError(f"no {branch} steady state at {Q * 6e4:.3f} L/min: {sol.message} (residual {r:.2e})")
    return sol.x * _SCALE


def cracked(p):
    """A guess: the valve just cracked at its static pilot balance ky yo / aP0."""
    s = p.ky * p.yo / p.aP0
    return np.array([s, s, s, 0.0, 1e-6])


def walk(p, flows, branch, start):
    """The steady states at `flows` [m3/s] in the given order, each from the previous one; a
    flow step the solver cannot take is split in two (up to 6 times)."""
    out = []
    q0, x0 = start
    for q in flows:
        x0 = _step(p, q0, x0, q, branch, 6)
        q0 = q
        out.append(x0)
    return out


def _step(p, q0, x0, q1, branch, depth):
    try:
        return solve(p, q1, branch, x0)
    except RuntimeError:
        if depth == 0:
            raise
        qm = 0.5 * (q0 + q1)
        xm = _step(p, q0, x0, qm, branch, depth - 1)
        return _step(p, qm, xm, q1, branch, depth - 1)


def pressure_at(p, Q):
    """The rising steady state at Q [m3/s] with p's own yo: from the valve just cracked, or
    walked up from 0.2 L/min where that guess is too far."""
    try:
        return solve(p, Q, "rising", cracked(p))
    except RuntimeError:
        q_lo = min(Q, 0.2 / 6e4)
        x = solve(p, q_lo, "rising", cracked(p))
        return walk(p, [Q], "rising", (q_lo, x))[0]


def yo_for(p, p_set, Q_set):
    """The precompression yo [m] at which the rising steady state at Q_set has P = p_set
    (Brent's method on yo, bracketed around the static balance p_set aP0 / ky)."""
    yo0 = p_set * p.aP0 / p.ky

    def g(yo):
        return pressure_at(p.with_values(yo=yo), Q_set)[0] - p_set

    # p_set differs from the static balance by the flow forces and orifice drops at Q_set: a few %
    lo, hi = 0.85 * yo0, 1.15 * yo0
    return brentq(g, lo, hi, xtol=1e-12, rtol=1e-12)


def curve(p, p_set, Q_set, rising_flows, falling_flows=()):
    """The catalogue curve of the valve p set to p_set [Pa] at Q_set [m3/s]: P [Pa] at the
    rising flows (ascending, from the set point) and at the falling flows (descending, from the
    rising state at the highest flow of either list). Returns (yo, rising P list, falling P list)."""
    yo = yo_for(p, p_set, Q_set)
    ps = p.with_values(yo=yo)
    x_set = pressure_at(ps, Q_set)
    rising = sorted(rising_flows)
    xr = walk(ps, rising, "rising", (Q_set, x_set))
    falling = sorted(falling_flows, reverse=True)
    xf = []
    if falling:
        top = max(list(rising) + list(falling))
        last = (rising[-1], xr[-1]) if rising else (Q_set, x_set)
        x_top = walk(ps, [top], "rising", last)[0]
        xf = walk(ps, falling, "falling", (top, x_top))
    return yo, [x[0] for x in xr], [x[0] for x in xf]


def friction_band(p, P1):
    """Half the static hysteresis the Coulomb friction gives, Fc / As [Pa], at P1 [Pa]."""
    return (p.Fpr + p.fc * max(P1, 0.0)) / p.As


__all__ = ["solve", "walk", "yo_for", "curve", "friction_band", "cracked", "params_of"]


def params_of(md, **overrides):
    """The oracle's Params from a model description's start values, with `overrides` on top.
    The calculated precompression yo has no start value (the FMU solves it from p_set): it is
    0 here until `yo_for` solves it."""
    from .params import Params

    values = {
        v.name: float(v.start)
        for v in md.modelVariables
        if v.causality in ("parameter", "calculatedParameter") and v.type == "Real" and v.start is not None
    }
    values.setdefault("yo", 0.0)
    return Params(values).with_values(**overrides)
