//! A seeded call-sequence fuzzer over the FMI 3.0 binary's C API. Each
//! sequence instantiates a Co-Simulation (sometimes with an intermediate-update
//! callback that sets inputs, makes illegal re-entrant calls or asks for an
//! early return) or a Model Exchange instance, makes 1..40 random calls, legal
//! and illegal, with hostile values, and frees. A shadow of the FMI 3.0 state
//! machine (an independent transcription, by function, of the standard's
//! per-state lists for the functions called here) and of the layer's
//! documented policy (`crates/fmi3-layer/src/instance/`) predicts each status;
//! checked:
//! - no crash, no fmi3Fatal, no fmi3Warning but the documented ones (cavitation, a set
//!   pressure above the rating);
//! - illegal call sequence: fmi3Error, "illegal call sequence" logged;
//! - bad arguments: fmi3Error, and every output unchanged (bit for bit);
//! - a valid fmi3DoStep with ordinary inputs: fmi3OK at t + h (or at the
//!   requested early-return time); a discarded one leaves the time where it was;
//! - after any fmi3Error the instance keeps working (the next calls are checked too);
//! - every fmi3Error reached the logger with a message naming the function
//!   (errors are logged whatever the logging settings); with logging off,
//!   nothing else is ever logged.
//!
//! `FUZZ_SEED` (default 0x5eed3) and `FUZZ_SEQUENCES` (default 5000 in
//! release, 500 in debug) set the run; `FUZZ_TRACE` prints every call.

use crate::support::*;
use fmi_md::vars::{Causality, Start, VarType, Variability};
use std::ptr::{null, null_mut};
use std::sync::{Arc, Mutex};
use valve::scenario::AV_OPEN;

#[derive(Clone, Copy, Debug, PartialEq)]
enum S {
    Inst,
    Init,
    Step,
    Ev,
    Ct,
    Term,
}

/// The standard's legal states of the functions fuzzed here (Co-Simulation
/// without Event Mode, and Model Exchange). Columns: Instantiated,
/// InitializationMode, StepMode, EventMode, ContinuousTimeMode, Terminated.
fn legal(f: &str, s: S) -> bool {
    let row = match f {
        "fmi3SetDebugLogging"
        | "fmi3Reset"
        | "fmi3GetFMUState"
        | "fmi3SetFMUState"
        | "fmi3FreeFMUState"
        | "fmi3SerializedFMUStateSize"
        | "fmi3SerializeFMUState"
        | "fmi3DeserializeFMUState" => "xxxxxx",
        "fmi3EnterInitializationMode" => "x.....",
        "fmi3ExitInitializationMode" => ".x....",
        "fmi3GetFloat64" | "fmi3GetBoolean" | "fmi3GetInt32" | "fmi3GetFloat32" => "xxxxxx",
        "fmi3SetFloat64" => "xxxxx.",
        "fmi3SetBoolean" | "fmi3SetInt32" => "xxxx..",
        "fmi3DoStep" => "..x...",
        "fmi3Terminate" => "..xxx.",
        "fmi3EnterEventMode" => "..x.x.",
        "fmi3UpdateDiscreteStates" | "fmi3EnterContinuousTimeMode" => "...x..",
        "fmi3SetTime" | "fmi3SetContinuousStates" | "fmi3CompletedIntegratorStep" => "....x.",
        "fmi3GetContinuousStateDerivatives" | "fmi3GetContinuousStates" => ".x.xxx",
        "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => ".xxxxx",
        "fmi3GetOutputDerivatives" => "..x..x",
        "fmi3EnterConfigurationMode" => "x.xx..",
        _ => panic!("{f} not in the shadow table"),
    };
    let col = [S::Inst, S::Init, S::Step, S::Ev, S::Ct, S::Term]
        .iter()
        .position(|&x| x == s)
        .unwrap();
    row.as_bytes()[col] == b'x'
}

/// Functions of the other interface (an error whatever the state).
fn foreign(f: &str, me: bool) -> bool {
    let me_only = matches!(
        f,
        "fmi3UpdateDiscreteStates"
            | "fmi3EnterContinuousTimeMode"
            | "fmi3SetTime"
            | "fmi3SetContinuousStates"
            | "fmi3CompletedIntegratorStep"
            | "fmi3GetContinuousStateDerivatives"
            | "fmi3GetContinuousStates"
    );
    let cs_only = matches!(f, "fmi3DoStep" | "fmi3GetOutputDerivatives");
    (me && cs_only) || (!me && me_only)
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Expect {
    Ok,
    Error,
    /// Either (the shadow does not model the value's physics).
    OkOrError,
    /// fmi3DoStep with exotic inputs: the integrator may give up.
    OkOrDiscard,
}

#[derive(Clone, Debug)]
struct Shadow {
    s: S,
    me: bool,
    t: f64,
    stop: Option<f64>,
    /// Values set the shadow cannot judge (exotic but accepted).
    exotic: bool,
    /// A parameter was set: initialisation may refuse.
    maybe_bad_params: bool,
}

impl Shadow {
    fn new(me: bool) -> Self {
        Self {
            s: S::Inst,
            me,
            t: 0.0,
            stop: None,
            exotic: false,
            maybe_bad_params: false,
        }
    }
}

/// splitmix64.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len())]
    }
}

const NASTY: [f64; 9] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    -1.0,
    -1e-12,
    1e300,
    -1e300,
    f64::MAX,
    5e-324,
];

/// Outputs the shadow compares before and after a failed call.
fn outputs(c: fmi3Instance) -> Option<Vec<u64>> {
    let vrs: Vec<u32> = STATES
        .iter()
        .chain(&FLOWS)
        .chain(&[VR_TIME])
        .copied()
        .collect();
    let mut v = vec![0.0; vrs.len()];
    let s = unsafe { (api().fmi3GetFloat64)(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len()) };
    (s == OK).then(|| v.iter().map(|x| x.to_bits()).collect())
}

/// What the intermediate-update callback of an instance did wrong, if anything.
type Violations = Arc<Mutex<Vec<String>>>;

struct Fuzz {
    rng: Rng,
    calls: u64,
    by_status: [u64; 5],
}

impl Fuzz {
    fn vr_any(&mut self) -> u32 {
        if self.rng.chance(0.7) {
            md::VARIABLES[self.rng.below(md::VARIABLES.len())].vr
        } else {
            self.rng
                .pick(&[7, 99, 103, 300, 399, 401, VR_TIME, 1000, u32::MAX])
        }
    }

    /// A value for `vr` and what setting it should give in `sh`.
    fn value_for(&mut self, vr: u32, sh: &Shadow) -> (f64, Expect, bool, bool) {
        let ordinary = self.rng.chance(0.6);
        let x = match (vr, ordinary) {
            (v, true) if v == md::VR_av => self.rng.unit() * AV_OPEN,
            (v, true) if v == md::VR_Qp => self.rng.unit() * 1e-3,
            (v, true) if v == md::VR_Pt => self.rng.unit() * 1e5,
            _ => match md::variable(vr).map(|v| v.start) {
                Some(Start::Real(s)) if self.rng.chance(0.3) => s,
                _ => self.rng.pick(&NASTY),
            },
        };
        let Some(v) = md::variable(vr) else {
            return (x, Expect::Error, false, false);
        };
        if v.ty != VarType::Real {
            return (x, Expect::Error, false, false);
        }
        match v.causality {
            Causality::Input => {
                if !x.is_finite() || (vr == md::VR_av && x < 0.0) {
                    (x, Expect::Error, false, false)
                } else {
                    (x, Expect::Ok, !ordinary, false)
                }
            }
            Causality::Parameter => {
                let running = matches!(sh.s, S::Step | S::Ev | S::Ct);
                let fixed = v.variability != Variability::Tunable;
                let in_range =
                    x.is_finite() && v.min.is_none_or(|m| x >= m) && v.max.is_none_or(|m| x <= m);
                if (running && fixed) || !in_range || sh.s == S::Ct {
                    (x, Expect::Error, false, false)
                } else if matches!(v.start, Start::Real(s) if s == x) && !running {
                    (x, Expect::Ok, false, false)
                } else {
                    (x, Expect::OkOrError, true, true)
                }
            }
            _ => (x, Expect::Error, false, false),
        }
    }

    /// One call; returns false once the instance is freed.
    #[allow(clippy::too_many_lines)]
    fn step(
        &mut self,
        c: fmi3Instance,
        host: &Host,
        logging: bool,
        sh: &mut Shadow,
        states: &mut Vec<(fmi3FMUState, Shadow)>,
        ctx: &str,
    ) {
        let api = api();
        let before = outputs(c);
        host.take();
        let mut next = sh.clone();
        let (name, status, expect, changes): (&str, fmi3Status, Expect, bool);
        let mut note = String::new();
        unsafe {
            match self.rng.below(22) {
                0 => {
                    name = "fmi3EnterInitializationMode";
                    let tol = self.rng.pick(&[1e-6, 1e-4, 1e-8, 0.0, -1.0, f64::NAN, 2.0]);
                    let has_tol = self.rng.chance(0.8);
                    let start = self.rng.pick(&[0.0, 0.0, 1.0, -5.0, f64::NAN]);
                    let has_stop = self.rng.chance(0.5);
                    let stop = self.rng.pick(&[0.05, 0.2, 2.0, -1.0, f64::NAN])
                        + if start.is_finite() { start } else { 0.0 };
                    status = (api.fmi3EnterInitializationMode)(
                        c,
                        has_tol.into(),
                        tol,
                        start,
                        has_stop.into(),
                        stop,
                    );
                    let ok = (!has_tol || (tol > 0.0 && tol < 1.0))
                        && start.is_finite()
                        && (!has_stop || (stop.is_finite() && stop >= start));
                    expect = if ok { Expect::Ok } else { Expect::Error };
                    changes = true;
                    next.s = S::Init;
                    next.t = start;
                    next.stop = has_stop.then_some(stop);
                }
                1 | 2 => {
                    name = "fmi3ExitInitializationMode";
                    status = (api.fmi3ExitInitializationMode)(c);
                    expect = if sh.maybe_bad_params {
                        Expect::OkOrError
                    } else {
                        Expect::Ok
                    };
                    changes = true;
                    next.s = if sh.me { S::Ev } else { S::Step };
                }
                3..=5 => {
                    name = "fmi3SetFloat64";
                    let n = self.rng.pick(&[0usize, 1, 1, 1, 2, 3]);
                    let mut vrs = Vec::new();
                    let mut vals = Vec::new();
                    let mut e = Expect::Ok;
                    for _ in 0..n {
                        let vr = if self.rng.chance(0.6) {
                            self.rng.pick(&INPUTS)
                        } else {
                            self.vr_any()
                        };
                        let (x, this, exotic, bad) = self.value_for(vr, sh);
                        vrs.push(vr);
                        vals.push(x);
                        next.exotic |= exotic;
                        next.maybe_bad_params |= bad && matches!(sh.s, S::Inst | S::Init);
                        e = match (e, this) {
                            (Expect::Error, _) | (_, Expect::Error) => Expect::Error,
                            (Expect::OkOrError, _) | (_, Expect::OkOrError) => Expect::OkOrError,
                            _ => Expect::Ok,
                        };
                    }
                    let wrong_n = n > 0 && self.rng.chance(0.1);
                    status = (api.fmi3SetFloat64)(
                        c,
                        vrs.as_ptr(),
                        n,
                        vals.as_ptr(),
                        if wrong_n { n + 1 } else { n },
                    );
                    note = format!("{vrs:?} = {vals:?}");
                    expect = if wrong_n { Expect::Error } else { e };
                    changes = true;
                }
                6 | 7 => {
                    name = "fmi3GetFloat64";
                    let n = self.rng.pick(&[0usize, 1, 2]);
                    let vrs: Vec<u32> = (0..n).map(|_| self.vr_any()).collect();
                    let mut out = vec![0.0; n];
                    status = (api.fmi3GetFloat64)(
                        c,
                        if n == 0 { null() } else { vrs.as_ptr() },
                        n,
                        out.as_mut_ptr(),
                        n,
                    );
                    let ok = vrs.iter().all(|&r| {
                        r == VR_TIME || md::variable(r).is_some_and(|v| v.ty == VarType::Real)
                    });
                    expect = if !ok {
                        Expect::Error
                    } else if matches!(sh.s, S::Inst | S::Init)
                        && (sh.exotic || sh.maybe_bad_params)
                    {
                        Expect::OkOrError
                    } else {
                        Expect::Ok
                    };
                    changes = false;
                }
                8 => {
                    name = "fmi3SetBoolean";
                    let vr = if self.rng.chance(0.8) {
                        md::VR_steady_init
                    } else {
                        self.vr_any()
                    };
                    let b = fmi3Boolean(self.rng.pick(&[0u8, 1, 7]));
                    status = (api.fmi3SetBoolean)(c, &vr, 1, &b, 1);
                    let flag = vr == md::VR_steady_init
                        || vr == md::VR_set_by_screw
                        || vr == md::VR_realtime;
                    expect = if !flag || !matches!(sh.s, S::Inst | S::Init) {
                        Expect::Error
                    } else {
                        Expect::Ok
                    };
                    next.maybe_bad_params |= b.0 != 0;
                    changes = true;
                }
                9 => {
                    name = self.rng.pick(&["fmi3GetInt32", "fmi3GetFloat32"]);
                    let vr = self.vr_any();
                    let n = self.rng.pick(&[0usize, 1]);
                    status = if name == "fmi3GetInt32" {
                        let mut v = [0i32];
                        (api.fmi3GetInt32)(c, &vr, n, v.as_mut_ptr(), n)
                    } else {
                        let mut v = [0f32];
                        (api.fmi3GetFloat32)(c, &vr, n, v.as_mut_ptr(), n)
                    };
                    expect = if n == 0 { Expect::Ok } else { Expect::Error };
                    changes = false;
                }
                10..=12 => {
                    name = "fmi3DoStep";
                    let h = match self.rng.below(10) {
                        0 => self
                            .rng
                            .pick(&[0.0, -1e-3, f64::NAN, f64::INFINITY, 5e-324]),
                        _ => self.rng.pick(&[1e-3, 1e-4, 2e-3, 1e-5, 0.01]),
                    };
                    let mismatch = self.rng.chance(0.1);
                    let t = if mismatch {
                        sh.t + self.rng.pick(&[1e-3, -1e-3, f64::NAN, 1e9])
                    } else {
                        sh.t
                    };
                    let (mut ev, mut term, mut early, mut last) =
                        (fmi3True, fmi3True, fmi3True, f64::NAN);
                    status = (api.fmi3DoStep)(
                        c, t, h, fmi3True, &mut ev, &mut term, &mut early, &mut last,
                    );
                    note = format!("t {t:e} h {h:e} -> last {last:e} early {}", early.0);
                    let end = sh.t + h;
                    let bad = !(t.is_finite() && h.is_finite() && h > 0.0)
                        || (t - sh.t).abs() > 64.0 * f64::EPSILON * sh.t.abs() + 1e-9 * h
                        || end <= t
                        || sh
                            .stop
                            .is_some_and(|s| end > s + 64.0 * f64::EPSILON * s.abs() + 1e-9 * h);
                    expect = if bad {
                        Expect::Error
                    } else if sh.exotic || h < 1e-300 {
                        Expect::OkOrDiscard
                    } else {
                        Expect::Ok
                    };
                    // A documented warning (cavitation) is a completed step too.
                    if status == OK || status == fmi3Status::fmi3Warning {
                        assert_eq!((ev, term), (fmi3False, fmi3False), "{ctx}");
                        if early.is_true() {
                            assert!(last >= t && last < t + h, "{ctx}: early return at {last}");
                        } else {
                            assert_eq!(last, t + h, "{ctx}: lastSuccessfulTime");
                        }
                        next.t = last;
                    }
                    changes = true;
                }
                13 => {
                    name = "fmi3Terminate";
                    status = (api.fmi3Terminate)(c);
                    expect = Expect::Ok;
                    changes = true;
                    next.s = S::Term;
                }
                14 => {
                    name = "fmi3Reset";
                    status = (api.fmi3Reset)(c);
                    expect = Expect::Ok;
                    changes = true;
                    next = Shadow::new(sh.me);
                }
                15 => {
                    name =
                        self.rng
                            .pick(&["fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState"]);
                    let live = !states.is_empty() && self.rng.chance(0.8);
                    let mut p: fmi3FMUState = if live {
                        states[self.rng.below(states.len())].0
                    } else {
                        null_mut()
                    };
                    let orig = p;
                    status = match name {
                        "fmi3GetFMUState" => (api.fmi3GetFMUState)(c, &mut p),
                        "fmi3SetFMUState" => (api.fmi3SetFMUState)(c, p),
                        _ => (api.fmi3FreeFMUState)(c, &mut p),
                    };
                    expect = if name == "fmi3SetFMUState" && !live {
                        Expect::Error
                    } else {
                        Expect::Ok
                    };
                    changes = name == "fmi3SetFMUState";
                    if status == OK {
                        match name {
                            "fmi3GetFMUState" => match states.iter().position(|s| s.0 == p) {
                                Some(j) => states[j].1 = sh.clone(),
                                None => states.push((p, sh.clone())),
                            },
                            "fmi3SetFMUState" => {
                                next = states.iter().find(|s| s.0 == orig).unwrap().1.clone();
                            }
                            _ => {
                                assert!(p.is_null(), "{ctx}");
                                states.retain(|s| s.0 != orig);
                            }
                        }
                    }
                }
                16 => {
                    name = "fmi3DeserializeFMUState";
                    let mut bytes = Vec::new();
                    let mut of = None;
                    if !states.is_empty() {
                        let (p, s) = states[self.rng.below(states.len())].clone();
                        let mut size = 0usize;
                        assert_eq!(
                            (api.fmi3SerializedFMUStateSize)(c, p, &mut size),
                            OK,
                            "{ctx}"
                        );
                        bytes = vec![0u8; size];
                        assert_eq!(
                            (api.fmi3SerializeFMUState)(c, p, bytes.as_mut_ptr(), size),
                            OK,
                            "{ctx}"
                        );
                        of = Some(s);
                    }
                    let corrupt = self.rng.below(4);
                    match corrupt {
                        0 if !bytes.is_empty() => {
                            let n = self.rng.below(bytes.len());
                            bytes.truncate(n);
                        }
                        1 if !bytes.is_empty() => {
                            let i = self.rng.below(bytes.len());
                            bytes[i] ^= 1 << self.rng.below(8);
                        }
                        _ => {}
                    }
                    let intact = corrupt >= 2 && of.is_some();
                    let mut p: fmi3FMUState = null_mut();
                    status = (api.fmi3DeserializeFMUState)(
                        c,
                        if bytes.is_empty() {
                            null()
                        } else {
                            bytes.as_ptr()
                        },
                        bytes.len(),
                        &mut p,
                    );
                    expect = if intact { Expect::Ok } else { Expect::Error };
                    changes = false;
                    if status == OK {
                        states.push((p, of.unwrap()));
                    }
                }
                17 => {
                    name = self
                        .rng
                        .pick(&["fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative"]);
                    let unk = self
                        .rng
                        .pick(&[md::VR_Qv, md::VR_P, md::VR_der_P, md::VR_yo]);
                    let kn = self.rng.pick(&[md::VR_av, md::VR_P, md::VR_Qv]);
                    let seed = [self.rng.pick(&[1.0, -2.5, f64::NAN])];
                    let mut out = [0.0];
                    let f = if name == "fmi3GetAdjointDerivative" {
                        api.fmi3GetAdjointDerivative
                    } else {
                        api.fmi3GetDirectionalDerivative
                    };
                    status = f(c, &unk, 1, &kn, 1, seed.as_ptr(), 1, out.as_mut_ptr(), 1);
                    let unknown_ok =
                        unk == md::VR_Qv || unk == md::VR_P || (unk == md::VR_der_P && sh.me);
                    let known_ok = kn == md::VR_av || (kn == md::VR_P && sh.me);
                    expect = if !(unknown_ok && known_ok && seed[0].is_finite()) {
                        Expect::Error
                    } else if sh.s == S::Init && (sh.exotic || sh.maybe_bad_params) {
                        Expect::OkOrError
                    } else {
                        Expect::Ok
                    };
                    changes = false;
                }
                18 => {
                    name = "fmi3GetOutputDerivatives";
                    let vr = self.rng.pick(&[md::VR_P, md::VR_Qrv, md::VR_av, 9999]);
                    let order = self.rng.pick(&[1, 1, 0, 2]);
                    let mut v = [0.0];
                    status = (api.fmi3GetOutputDerivatives)(c, &vr, 1, &order, v.as_mut_ptr(), 1);
                    expect = if (vr == md::VR_P || vr == md::VR_Qrv) && order == 1 {
                        Expect::Ok
                    } else {
                        Expect::Error
                    };
                    changes = false;
                }
                19 => {
                    // Model Exchange's event iteration and continuous-time calls.
                    name = self.rng.pick(&[
                        "fmi3EnterEventMode",
                        "fmi3UpdateDiscreteStates",
                        "fmi3EnterContinuousTimeMode",
                        "fmi3CompletedIntegratorStep",
                        "fmi3GetContinuousStateDerivatives",
                    ]);
                    let (mut a, mut b, mut cc, mut d, mut e, mut t) =
                        (fmi3True, fmi3True, fmi3True, fmi3True, fmi3True, 0.0);
                    let mut dx = [0.0; NX];
                    status = match name {
                        "fmi3EnterEventMode" => (api.fmi3EnterEventMode)(c),
                        "fmi3UpdateDiscreteStates" => (api.fmi3UpdateDiscreteStates)(
                            c, &mut a, &mut b, &mut cc, &mut d, &mut e, &mut t,
                        ),
                        "fmi3EnterContinuousTimeMode" => (api.fmi3EnterContinuousTimeMode)(c),
                        "fmi3CompletedIntegratorStep" => {
                            (api.fmi3CompletedIntegratorStep)(c, fmi3True, &mut a, &mut b)
                        }
                        _ => (api.fmi3GetContinuousStateDerivatives)(c, dx.as_mut_ptr(), NX),
                    };
                    // Co-Simulation has no Event Mode: fmi3EnterEventMode is refused there.
                    expect = if name == "fmi3EnterEventMode" && !sh.me {
                        Expect::Error
                    } else if name == "fmi3GetContinuousStateDerivatives"
                        && sh.s == S::Init
                        && (sh.exotic || sh.maybe_bad_params)
                    {
                        Expect::OkOrError
                    } else {
                        Expect::Ok
                    };
                    match name {
                        "fmi3EnterEventMode" => next.s = S::Ev,
                        "fmi3EnterContinuousTimeMode" => next.s = S::Ct,
                        _ => {}
                    }
                    changes = name.starts_with("fmi3Enter");
                }
                20 => {
                    name = self.rng.pick(&["fmi3SetTime", "fmi3SetContinuousStates"]);
                    let bad = self.rng.chance(0.3);
                    if name == "fmi3SetTime" {
                        let t = if bad { f64::NAN } else { sh.t + 1e-4 };
                        status = (api.fmi3SetTime)(c, t);
                        if status == OK {
                            next.t = t;
                        }
                    } else {
                        let x = [
                            1e6,
                            1e6,
                            1e6,
                            0.0,
                            0.0,
                            0.0,
                            if bad { f64::NAN } else { 0.0 },
                        ];
                        status = (api.fmi3SetContinuousStates)(c, x.as_ptr(), NX);
                    }
                    expect = if bad { Expect::Error } else { Expect::Ok };
                    changes = true;
                }
                _ => {
                    name = self
                        .rng
                        .pick(&["fmi3SetDebugLogging", "fmi3EnterConfigurationMode"]);
                    if name == "fmi3SetDebugLogging" {
                        // Categories on only (logging stays as the sequence chose it).
                        let cats = [c"logStatusError".as_ptr(), c"logNothing".as_ptr()];
                        let i = self.rng.below(2);
                        status = if logging {
                            (api.fmi3SetDebugLogging)(c, fmi3True, 1, &cats[i])
                        } else {
                            (api.fmi3SetDebugLogging)(c, fmi3False, 1, &cats[i])
                        };
                        expect = if i == 1 { Expect::Error } else { Expect::Ok };
                    } else {
                        status = (api.fmi3EnterConfigurationMode)(c);
                        expect = Expect::Error;
                    }
                    changes = false;
                }
            }
        }
        self.calls += 1;
        self.by_status[status as usize] += 1;
        let records = host.take();
        let is_legal = legal(name, sh.s) && !foreign(name, sh.me);
        let ctx = format!("{ctx} call {name}({note}) in {:?} -> {status:?}", sh.s);
        if std::env::var_os("FUZZ_TRACE").is_some() {
            eprintln!("{ctx}");
        }
        assert!(status != FATAL, "{ctx}: {records:?}");
        let warning = fmi3Status::fmi3Warning;
        if !logging {
            assert!(
                records
                    .iter()
                    .all(|r| r.status == ERROR || r.status == warning),
                "{ctx}: logged with logging off: {records:?}"
            );
        }
        // The documented warnings (a call that succeeded): leaving the model's validity,
        // a set pressure above the rating. Otherwise the call is judged as fmi3OK.
        // With logging off FMI 3.0 passes on only errors, so a warning's message is
        // checked where logging is on.
        let status = if status == warning {
            assert!(
                !logging
                    || records.iter().any(|r| {
                        r.status == warning
                            && r.message.starts_with(name)
                            && (r.message.contains("cavitate")
                                || r.message.contains("rated pressure"))
                    }),
                "{ctx}: an undocumented warning: {records:?}"
            );
            OK
        } else {
            status
        };
        if status == ERROR {
            assert!(
                records
                    .iter()
                    .any(|r| r.status == ERROR && r.message.starts_with(name)),
                "{ctx}: no error message naming the function: {records:?}"
            );
        }
        if !is_legal {
            assert_eq!(status, ERROR, "{ctx}");
            if !foreign(name, sh.me) {
                assert!(
                    records
                        .iter()
                        .any(|r| r.message.contains("illegal call sequence")),
                    "{ctx}: {records:?}"
                );
            }
        } else {
            match expect {
                Expect::Ok => assert_eq!(status, OK, "{ctx}: {records:?}"),
                Expect::Error => assert_eq!(status, ERROR, "{ctx}"),
                Expect::OkOrError => assert!(status == OK || status == ERROR, "{ctx}"),
                Expect::OkOrDiscard => assert!(status == OK || status == DISCARD, "{ctx}"),
            }
        }
        if status == OK && is_legal && changes {
            *sh = next;
        }
        if status != OK || !changes {
            // A failed call (or one that changes nothing) leaves every output as it was.
            let after = outputs(c);
            if before.is_some() && after.is_some() {
                assert_eq!(before, after, "{ctx}: outputs changed");
            }
        }
    }
}

/// An intermediate-update closure that does random things to its instance,
/// recording every unexpected status in `violations`.
fn wild_callback(host: &Host, c: fmi3Instance, seed: u64, violations: Violations) {
    let p = Ptr(c);
    let mut rng = Rng(seed);
    host.on_update(move |u| {
        let p = p;
        let api = api();
        let bad = |what: &str, s: fmi3Status, want: fmi3Status| {
            if s != want {
                violations
                    .lock()
                    .unwrap()
                    .push(format!("{what}: {s:?}, expected {want:?}"));
            }
        };
        match rng.below(6) {
            0 => {
                let av = rng.unit() * AV_OPEN;
                bad("set av", set(p.0, md::VR_av, av), OK);
            }
            1 => bad("set av NaN", set(p.0, md::VR_av, f64::NAN), ERROR),
            2 => {
                let (mut e, mut t) = (fmi3False, 0.0);
                let s = unsafe {
                    (api.fmi3DoStep)(p.0, u.time, 1e-3, fmi3True, &mut e, &mut e, &mut e, &mut t)
                };
                bad("nested fmi3DoStep", s, ERROR);
            }
            3 => {
                let mut s: fmi3FMUState = null_mut();
                bad(
                    "fmi3GetFMUState",
                    unsafe { (api.fmi3GetFMUState)(p.0, &mut s) },
                    ERROR,
                );
            }
            4 if u.can_return_early => return Answer::ReturnEarly(u.time + rng.unit() * 1e-3),
            _ => {
                let mut x = [0.0];
                bad(
                    "get P",
                    unsafe { (api.fmi3GetFloat64)(p.0, &md::VR_P, 1, x.as_mut_ptr(), 1) },
                    OK,
                );
            }
        }
        Answer::Continue
    });
}

#[test]
fn random_call_sequences_keep_the_documented_policy() {
    let seed: u64 = std::env::var("FUZZ_SEED")
        .ok()
        .and_then(|s| u64::from_str_radix(s.trim_start_matches("0x"), 16).ok())
        .unwrap_or(0x5eed3);
    let n: usize = std::env::var("FUZZ_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(if cfg!(debug_assertions) { 500 } else { 5000 });
    let mut fz = Fuzz {
        rng: Rng(seed),
        calls: 0,
        by_status: [0; 5],
    };
    let mut updates = 0usize;
    for seq in 0..n {
        let host = Host::new();
        let me = fz.rng.chance(0.25);
        let logging = fz.rng.chance(0.8);
        let with_updates = !me && fz.rng.chance(0.4);
        let violations: Violations = Arc::default();
        let c = if me {
            let name = std::ffi::CString::new(format!("me{seq}")).unwrap();
            let token = std::ffi::CString::new(md::GUID).unwrap();
            unsafe {
                (api().fmi3InstantiateModelExchange)(
                    name.as_ptr(),
                    token.as_ptr(),
                    null(),
                    fmi3False,
                    logging.into(),
                    host.env(),
                    Some(Host::LOG),
                )
            }
        } else {
            let name = std::ffi::CString::new(format!("cs{seq}")).unwrap();
            let token = std::ffi::CString::new(md::GUID).unwrap();
            let required = [md::VR_av, md::VR_P];
            unsafe {
                (api().fmi3InstantiateCoSimulation)(
                    name.as_ptr(),
                    token.as_ptr(),
                    null(),
                    fmi3False,
                    logging.into(),
                    fmi3False,
                    with_updates.into(),
                    if with_updates {
                        required.as_ptr()
                    } else {
                        null()
                    },
                    if with_updates { 2 } else { 0 },
                    host.env(),
                    Some(Host::LOG),
                    with_updates.then_some(Host::UPDATE),
                )
            }
        };
        assert!(!c.is_null(), "sequence {seq}: {:?}", host.take());
        if with_updates {
            wild_callback(&host, c, fz.rng.next(), violations.clone());
        }
        let mut sh = Shadow::new(me);
        let mut states = Vec::new();
        let calls = 1 + fz.rng.below(40);
        for k in 0..calls {
            let ctx = format!(
                "seed {seed:#x} sequence {seq} ({}) call {k}",
                if me { "ME" } else { "CS" }
            );
            fz.step(c, &host, logging, &mut sh, &mut states, &ctx);
            let v = std::mem::take(&mut *violations.lock().unwrap());
            assert!(v.is_empty(), "{ctx}: inside the intermediate update: {v:?}");
        }
        updates += host.take_updates().len();
        unsafe { (api().fmi3FreeInstance)(c) };
    }
    println!(
        "{n} sequences, {} calls: OK {}, Discard {}, Error {}; {updates} intermediate updates",
        fz.calls, fz.by_status[0], fz.by_status[2], fz.by_status[3]
    );
    assert!(
        fz.by_status[0] > fz.calls / 4 && fz.by_status[3] > fz.calls / 10,
        "both paths exercised"
    );
}
