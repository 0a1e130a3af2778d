"""docs/model.md's equations (sections 3-7), written from the text alone.

Every function takes numpy arrays and broadcasts, so one call evaluates many states; or Python
floats (one state), evaluated with `math` (the integrator's calls: ~10x faster than numpy on
one-element arrays; test_oracle_rhs checks that both give the same values).
A state `s` is the sequence (P, P1, P2, x, vx, y, vy, z) (each an array of the same shape, or
the rows of an (8, n) array; z is the presliding displacement of the friction (14)); the inputs
`u` are (av, Qp, Pt); `p` is an `oracle.params.Params`.

Each equation is returned as its list of terms (`Terms`), so that a test can compare the sum
with the FMU against the size of what was summed: a sum of terms is only defined to the rounding
of its largest term, whichever order the FMU adds them in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# docs/model.md section 3: the turbulent limit of the short-tube coefficient, Cd = 1/sqrt(2.28)
# (the paper's form for orifice 2); the same constant is in the damping force (8)-(9).
TUBE_TURBULENT = 2.28
# and its laminar term, 64 L / (d Re) (Hagen-Poiseuille's friction factor 64 / Re).
TUBE_LAMINAR = 64.0


class _Floats:
    """numpy's elementwise functions used below, for Python floats."""

    sqrt = staticmethod(math.sqrt)
    abs = staticmethod(abs)
    maximum = staticmethod(max)
    minimum = staticmethod(min)

    @staticmethod
    def where(c, a, b):
        return a if c else b


def _ops(v):
    """numpy for arrays, _Floats for a float."""
    return np if isinstance(v, np.ndarray) else _Floats


# ---- section 3: flow laws -------------------------------------------------------------------


def turb(Cd, a, dp, p):
    """Regularised turbulent orifice (section 3; (3), (4), (18)):
    Cd a sqrt(2/rho) dp / (dp^2 + dptr^2)^(1/4)."""
    m = _ops(dp)
    return Cd * a * math.sqrt(2.0 / p.rho) * dp / m.sqrt(m.sqrt(dp * dp + p.dptr**2))


def tube(d, L, dp, p):
    """Short-tube damping orifice in closed form (section 3; (2), (16)): the root of
    Q = Cd A sqrt(2 |dp| / rho) with Cd = 1 / sqrt(2.28 + 64 L / (d Re)), Re = |Q| d / (A nu):
    (4 A dp / rho) / (K + sqrt(K^2 + 8 * 2.28 |dp| / rho)), A = pi d^2 / 4, K = 64 L nu / d^2."""
    m = _ops(dp)
    A = math.pi * d**2 / 4
    K = TUBE_LAMINAR * L * p.nu / d**2
    return (4 * A * dp / p.rho) / (K + m.sqrt(K * K + 8 * TUBE_TURBULENT * m.abs(dp) / p.rho))


# ---- section 4: geometry --------------------------------------------------------------------


def x_clamped(x, p):
    """xs = clamp(x, 0, xmax): the lift the areas see (section 4)."""
    m = _ops(x)
    return m.minimum(m.maximum(x, 0.0), p.xmax)


def y_clamped(y, p):
    """ys = clamp(y, 0, ymax) (section 4)."""
    m = _ops(y)
    return m.minimum(m.maximum(y, 0.0), p.ymax)


def area_main(x, p):
    """Main opening as(x) = pi dm sin(alpha) xs - pi sin^2(alpha) cos(alpha) xs^2, the cone-seat
    form of (22) on the main seat (section 4)."""
    xs = x_clamped(x, p)
    sa, ca = math.sin(p.alpha), math.cos(p.alpha)
    return math.pi * p.dm * sa * xs - math.pi * sa**2 * ca * xs**2


def area_pilot(y, p):
    """Pilot opening app(y) = pi dp sin(beta) ys - pi sin^2(beta) cos(beta) ys^2, (22)."""
    ys = y_clamped(y, p)
    sb, cb = math.sin(p.beta), math.cos(p.beta)
    return math.pi * p.dp * sb * ys - math.pi * sb**2 * cb * ys**2


def area_p2(y, p):
    """Area on which P2 pushes the poppet, aP(y) = pi (dp/2 - ys sin(beta) cos(beta))^2, (23)."""
    ys = y_clamped(y, p)
    return math.pi * (p.dp / 2 - ys * math.sin(p.beta) * math.cos(p.beta)) ** 2


def areas(s, p):
    """The three areas of section 4 at the state s [m^2], computed once per evaluation."""
    x, y = s[3], s[5]
    return {"as": area_main(x, p), "app": area_pilot(y, p), "aP": area_p2(y, p)}


# ---- section 3: the flows -------------------------------------------------------------------


def flows(s, u, p, a=None):
    """The flows of section 3 [m^3/s] and Qrv = Qts + Qtp + Ql (section 2), by output name;
    `a` the areas(s, p) if already known."""
    P, P1, P2, _x, _vx, _y, _vy, _z = s
    av, _Qp, Pt = u
    a = areas(s, p) if a is None else a
    Qts = turb(p.Cds, a["as"], P - Pt, p)  # (4)
    Qtp = turb(p.Cdp, a["app"], P2 - Pt, p)  # (18)
    Ql = p.kl * (P - Pt)  # (5)
    return {
        "Q1": tube(p.d1, p.L1, P - P1, p),  # (2)
        "Q2": tube(p.d2, p.L2, P1 - P2, p),  # (16)
        "Qv": turb(p.Cdv, av, P - Pt, p),  # (3)
        "Qts": Qts,
        "Qtp": Qtp,
        "Ql": Ql,
        "Qrv": Qts + Qtp + Ql,
    }


# ---- sections 6 and 7: forces ---------------------------------------------------------------


def stop(q, v, lo, hi, k, c):
    """Seat and stroke stops (section 6): max(0, -k (q - lo) - c v) for q < lo,
    min(0, -k (q - hi) - c v) for q > hi, 0 for lo <= q <= hi (on a stop too): a stop pushes
    back and never pulls."""
    m = _ops(q)
    below = m.maximum(0.0, -k * (q - lo) - c * v)
    above = m.minimum(0.0, -k * (q - hi) - c * v)
    return m.where(q < lo, below, m.where(q > hi, above, 0.0))


def jet(Cd, Cc, angle, area, dp, p):
    """Jet force in the form of (21): 2 (Cd^2 / Cc) cos(angle) area dp^2 / sqrt(dp^2 + dptr^2),
    closing for either sign of dp (sections 6 and 7)."""
    m = _ops(dp)
    return 2 * (Cd**2 / Cc) * math.cos(angle) * area * dp * dp / m.sqrt(dp * dp + p.dptr**2)


def forces_main(s, u, p, a=None):
    """The forces on the main piston in (7) [N], each with the sign it has in
    ms dvx/dt = Fp - Fs - Fx - Ff - Fjx + Frx."""
    P, P1, _P2, x, vx, _y, _vy, z = s
    _av, _Qp, Pt = u
    a = areas(s, p) if a is None else a
    m = _ops(vx)
    Fc = p.Fpr + p.fc * m.maximum(P1, 0.0)  # (14)
    return {
        "Fp": p.As * (P - P1),  # pressure difference on the piston area
        "Fs": p.kx * (x + p.xoo),  # spring with its precompression
        # (8)-(9): the clearance flow As vx through a1 with the Reynolds-dependent coefficient
        "Fx": p.rho * p.As**3 / (2 * p.a1**2)
        * (TUBE_TURBULENT * vx * m.abs(vx) + TUBE_LAMINAR * p.Ls * p.nu * p.a1 * vx / (p.As * p.deq2)),
        # (14), Coulomb friction by the presliding state z: Fc z / delta + s1 dz/dt
        "Ff": Fc * z / p.delta + p.s1 * dz(vx, z, p),
        "Fjx": jet(p.Cds, p.Cc1, p.alpha, a["as"], P - Pt, p),
        "Frx": stop(x, vx, 0.0, p.xmax, p.kc, p.cx),
    }


def forces_pilot(s, u, p, a=None):
    """The forces on the pilot poppet in (19) [N], each with the sign it has in
    my dvy/dt = Fp2 - Fsy - Fy - Fjy + Fry."""
    _P, _P1, P2, _x, _vx, y, vy, _z = s
    _av, _Qp, Pt = u
    a = areas(s, p) if a is None else a
    aP = a["aP"]
    m = _ops(vy)
    return {
        "Fp2": (P2 - Pt) * aP,  # (23): P2 on aP(y), tank pressure on the back
        "Fsy": p.ky * (y + p.yo),
        "Fy": p.rho * aP**3 / (2 * p.Cdp**2 * p.a2**2) * vy * m.abs(vy) + p.cy * vy,  # (20)
        "Fjy": jet(p.Cdp, p.Cc2, p.beta, a["app"], P2 - Pt, p),  # (21)
        "Fry": stop(y, vy, 0.0, p.ymax, p.kc, p.cyc),
    }


def dz(vx, z, p):
    """The presliding rate of (14), section 6: dz/dt = vx - |vx| z / delta [m/s]."""
    return vx - _ops(vx).abs(vx) * z / p.delta


# ---- sections 5-7: the eight derivatives ----------------------------------------------------


@dataclass
class Terms:
    """One derivative as factor * sum(terms): its value, and the scale to which a sum in any
    order is defined, factor * sum(|terms|)."""

    factor: object
    terms: list

    def value(self):
        return self.factor * sum(self.terms)

    def scale(self):
        return np.abs(self.factor) * sum(np.abs(t) for t in self.terms)


def derivative_terms(s, u, p):
    """The right-hand side of (1), (15), (17), (7), (19) and (14) as `Terms`, in state order
    (dP, dP1, dP2, dx, dvx, dy, dvy, dz)."""
    _P, _P1, _P2, x, vx, y, vy, z = s
    _av, Qp, _Pt = u
    a = areas(s, p)
    q = flows(s, u, p, a)
    fm = forces_main(s, u, p, a)
    fp = forces_pilot(s, u, p, a)
    return [
        # (1): the inlet cavity, volume V + As x
        Terms(p.B / (p.V + p.As * x), [Qp, -q["Q1"], -q["Qv"], -q["Qts"], -q["Ql"], -p.As * vx]),
        # (15): the first cavity, volume V1 - As x
        Terms(p.B / (p.V1 - p.As * x), [q["Q1"], p.As * vx, -q["Q2"]]),
        # (17): the pilot chamber, volume V2 + aP0 y
        Terms(p.B / (p.V2 + p.aP0 * y), [q["Q2"], -q["Qtp"], -p.aP0 * vy]),
        Terms(1.0, [vx]),  # dx/dt = vx
        # (7)
        Terms(1.0 / p.ms, [fm["Fp"], -fm["Fs"], -fm["Fx"], -fm["Ff"], -fm["Fjx"], fm["Frx"]]),
        Terms(1.0, [vy]),  # dy/dt = vy
        # (19)
        Terms(1.0 / p.my, [fp["Fp2"], -fp["Fsy"], -fp["Fy"], -fp["Fjy"], fp["Fry"]]),
        # (14): the presliding displacement
        Terms(1.0, [vx, -_ops(vx).abs(vx) * z / p.delta]),
    ]


def rhs(s, u, p):
    """ds/dt (8 rows) of docs/model.md's equations at the state s and inputs u."""
    return np.array([t.value() for t in derivative_terms(s, u, p)])


def rhs_scales(s, u, p):
    """For each derivative, factor * sum(|terms|): the size of what its equation adds."""
    return np.array([t.scale() for t in derivative_terms(s, u, p)])
