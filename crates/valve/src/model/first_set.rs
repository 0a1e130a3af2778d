//! The first parameter set of the model, kept as a reference case: a consistent
//! size-10 valve guessed before the data sheet existed, with known weaknesses
//! (an override of 28 % at 100 bar, an unstable pilot mode at high flow, the main
//! stage lifting before the pilot in S1). An independent solution of S1 with it
//! gives the figures of `docs/model.md` section 9, which the scenario tests check;
//! the defaults (`docs/defaults.md`) replace it.

use super::ParamValues;
use std::f64::consts::FRAC_PI_4;

/// The first set (SI), every parameter spelled out.
pub const FIRST_SET: ParamValues = ParamValues {
    rho: 870.0,
    nu: 32e-6,
    B: 1.4e9,
    Ds: 20e-3,
    ms: 0.1,
    kx: 5000.0,
    xoo: 10e-3,
    xmax: 5e-3,
    dm: 16e-3,
    alpha: FRAC_PI_4,
    Cds: 0.62,
    Cc1: 0.64,
    a1: 6.3e-7,
    Ls: 15e-3,
    fc: 1e-6,
    Fpr: 0.0,
    delta: 1e-7,
    d1: 1.0e-3,
    L1: 3e-3,
    d2: 0.8e-3,
    L2: 2e-3,
    dp: 3e-3,
    beta: 0.5235987755982988,
    my: 5e-3,
    ky: 35000.0,
    yo: 2e-3,
    ymax: 1e-3,
    Cdp: 0.62,
    Cc2: 0.64,
    a2: 2.5e-7,
    cy: 20.0,
    V: 1e-4,
    V1: 2e-5,
    V2: 2e-6,
    kl: 1e-13,
    Cdv: 0.62,
    dptr: 1e4,
    kc: 1e8,
    zc: 1.0,
    // Set by the screw (yo above): the set-pressure pair is not used for it.
    p_set: 100e5,
    Q_set: super::Q_SET_DEFAULT,
    yo_screw: 2e-3,
    s1: 2000.0,
};
