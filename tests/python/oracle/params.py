"""The valve's parameters for the oracle, by name, from the FMU's own modelDescription.xml start
values (docs/model.md section 8), so that the oracle follows the defaults when they change.
Nothing here is a default of its own: a parameter the equations need but the model description
lacks is an error naming it."""

from __future__ import annotations

import math


class Params:
    """The real-valued parameters (causality "parameter") of a model description, with
    `overrides` on top (the values a test sets before initialisation), as attributes by the
    FMU's name (`p.rho`, `p.yo`, ...), and the derived quantities of docs/model.md."""

    def __init__(self, values: dict[str, float]):
        self.values = dict(values)
        missing = sorted(NEEDED - set(self.values))
        if missing:
            raise KeyError(f"the model description lacks the parameters {missing}")
        # plain attributes: the RHS reads them thousands of times per run
        self.__dict__.update(self.values)
        # section 4: main piston area As and pilot seat area aP0 [m^2]
        self.As = math.pi * self.Ds**2 / 4
        self.aP0 = math.pi * self.dp**2 / 4
        # section 6, (8)-(9): squared equivalent diameter of the piston clearance [m^2]
        self.deq2 = 4 * self.a1 / math.pi
        # sections 6 and 7: damping of the stops, 2 zc sqrt(kc m) [N s/m]
        self.cx = 2 * self.zc * math.sqrt(self.kc * self.ms)
        self.cyc = 2 * self.zc * math.sqrt(self.kc * self.my)

    @classmethod
    def from_model_description(cls, md, **overrides) -> "Params":
        values = {
            v.name: float(v.start)
            for v in md.modelVariables
            if v.causality == "parameter" and v.type == "Real"
        }
        # yo is a calculated parameter (the FMU solves it from p_set and Q_set; no start
        # value): the caller gives it, the value read back from the FMU
        calculated = {v.name for v in md.modelVariables if v.causality == "calculatedParameter"}
        values.update({k: float(overrides.pop(k)) for k in list(overrides) if k in calculated})
        return cls(values).with_values(**overrides)

    def with_values(self, **overrides) -> "Params":
        """A copy with some parameters changed (names checked against the FMU's)."""
        unknown = set(overrides) - set(self.values)
        if unknown:
            raise KeyError(f"not parameters of the FMU: {sorted(unknown)}")
        return Params({**self.values, **{k: float(v) for k, v in overrides.items()}})


# every parameter docs/model.md's equations use (sections 3-7)
NEEDED = set(
    "rho nu B Ds ms kx xoo xmax dm alpha Cds Cc1 a1 Ls fc Fpr delta s1 d1 L1 d2 L2 dp beta my ky "
    "yo ymax Cdp Cc2 a2 cy V V1 V2 kl Cdv dptr kc zc".split()
)


# The project's first parameter set (docs/model.md section 9, "first set"), every value as in
# crates/valve/src/model/first_set.rs: a second valve at which the equations are checked.
FIRST_SET = dict(
    rho=870.0, nu=32e-6, B=1.4e9, Ds=20e-3, ms=0.1, kx=5000.0, xoo=10e-3, xmax=5e-3,
    dm=16e-3, alpha=math.pi / 4, Cds=0.62, Cc1=0.64, a1=6.3e-7, Ls=15e-3, fc=1e-6, Fpr=0.0,
    delta=1e-7, s1=2000.0, d1=1.0e-3, L1=3e-3, d2=0.8e-3, L2=2e-3, dp=3e-3, beta=math.pi / 6,
    my=5e-3, ky=35000.0, yo=2e-3, ymax=1e-3, Cdp=0.62, Cc2=0.64, a2=2.5e-7, cy=20.0, V=1e-4, V1=2e-5,
    V2=2e-6, kl=1e-13, Cdv=0.62, dptr=1e4, kc=1e8, zc=1.0,
)

# A third valve, changed from the defaults in its orifices, volumes, springs, masses, angles
# and coefficients (every value inside the rules of docs/model.md sections 4, 5 and 8), with a
# friction preload Fpr (0 in the defaults) and its own presliding delta and s1, so that every
# term of (14) is on: a setting of
# ky yo / aP0 = 150 bar.
VARIANT = dict(
    d1=1.1e-3, L1=4e-3, d2=1.5e-3, L2=2e-3, V=2e-4, V1=8e-6, V2=3e-6, kx=12000.0, xoo=16e-3,
    ky=60000.0, yo=150e5 * math.pi * 4e-3**2 / 4 / 60000.0, cy=30.0, ms=0.08, my=3e-3,
    Cds=0.7, Cdp=0.66, alpha=0.6, beta=0.45, dm=20e-3, Fpr=2.0, fc=2e-6, kl=3e-13, dptr=2e4,
    delta=2.3e-7, s1=900.0,
)
