//! No call sequence, legal or not, crashes the cdylib or changes what a failed
//! call must leave alone: a seeded call-sequence fuzzer over its C API.
//! Each sequence instantiates (sometimes wrongly), makes 1..40 random calls,
//! legal and illegal, with hostile values, and frees. A shadow model of the
//! FMI 2.0 co-simulation state machine (an independent transcription of the
//! standard's table) and of the layer's documented policy
//! (`crates/fmi2-layer/src/instance/`) predicts each status; checked:
//! - no crash, no fmi2Fatal, no fmi2Warning but the documented ones (cavitation, a set pressure above the rating);
//! - illegal call sequence: fmi2Error, "illegal call sequence" logged;
//! - bad arguments: fmi2Error, and every output unchanged (bit for bit);
//! - a valid fmi2DoStep from a good state with ordinary inputs: fmi2OK, time t + h;
//! - after any fmi2Error the instance keeps working (the next calls are checked too);
//! - every fmi2Error, and every fmi2Discard when logStatusDiscard is on,
//!   reached the C logger with a message naming the function.
//!
//! `FUZZ_SEED` (default 0x5eed) and `FUZZ_SEQUENCES` (default 10000 in release, 2000 in debug) set the run.
use crate::support::*;
use fmi2_layer::types::*;
use fmi_md::vars::{Causality, VarType, Variability};
use std::ffi::{c_char, CString};
use std::ptr::{null, null_mut};
use valve::fmu::md;
use valve::scenario::AV_OPEN;

/// What a call does to the shadow's FMU states when it succeeds.
type OnSuccess = Box<dyn FnOnce(&mut Vec<(fmi2FMUstate, Shadow)>)>;

#[derive(Clone, Copy, Debug, PartialEq)]
enum S {
    Inst,
    Init,
    Done,
    Fail,
    Term,
    Err,
}

/// Columns: instantiated, initializationMode, stepComplete, stepFailed, terminated, error
/// (FMI 2.0.4 table 4.2.4; stepInProgress/stepCanceled never occur: steps are synchronous).
fn legal(f: &str, s: S) -> bool {
    let row = match f {
        "fmi2SetDebugLogging"
        | "fmi2Reset"
        | "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => "xxxxxx",
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => "x.....",
        "fmi2ExitInitializationMode" => ".x....",
        "fmi2Terminate" => "..xx..",
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => ".xxxxx",
        "fmi2SetReal"
        | "fmi2SetInteger"
        | "fmi2SetBoolean"
        | "fmi2SetString"
        | "fmi2SetRealInputDerivatives" => "xxx...",
        "fmi2GetRealOutputDerivatives" => "..xxxx",
        "fmi2DoStep" => "..x...",
        "fmi2CancelStep" => "......",
        "fmi2GetStatus" | "fmi2GetRealStatus" | "fmi2GetBooleanStatus" => "..xxx.",
        _ => panic!("{f} not in the shadow table"),
    };
    let col = [S::Inst, S::Init, S::Done, S::Fail, S::Term, S::Err]
        .iter()
        .position(|&x| x == s)
        .unwrap();
    row.as_bytes()[col] == b'x'
}

/// What the shadow allows for one call.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Expect {
    Ok,
    Error,
    /// Either (the shadow does not model the value's physics).
    OkOrError,
    /// fmi2DoStep with exotic inputs: the integrator may give up.
    OkOrDiscard,
}

#[derive(Clone, Debug)]
struct Shadow {
    s: S,
    /// The FMU's time as the shadow knows it.
    t: f64,
    start: f64,
    stop: Option<f64>,
    /// Inputs or parameters set that the shadow cannot judge (exotic but accepted values).
    exotic: bool,
    /// A parameter in range was set: fmi2ExitInitializationMode may refuse.
    maybe_bad_params: bool,
    /// fmi2Discard logged only with logStatusDiscard on.
    discard_logged: bool,
}

impl Shadow {
    fn new(logging_on: bool) -> Self {
        Self {
            s: S::Inst,
            t: 0.0,
            start: 0.0,
            stop: None,
            exotic: false,
            maybe_bad_params: false,
            discard_logged: logging_on,
        }
    }
    fn reset(&mut self) {
        let d = self.discard_logged;
        *self = Self::new(d);
    }
}

struct Fuzz {
    api: Api,
    rng: Rng,
    calls: u64,
    by_status: [u64; 5],
}

const NASTY: [f64; 12] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    -1.0,
    -1e-12,
    0.0,
    1e300,
    -1e300,
    1e-300,
    f64::MAX,
    f64::MIN_POSITIVE,
    5e-324,
];

fn real_vrs() -> Vec<u32> {
    md::VARIABLES
        .iter()
        .filter(|v| v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect()
}

impl Fuzz {
    fn vr_any(&mut self) -> u32 {
        let r = self.rng.below(10);
        if r < 7 {
            md::VARIABLES[self.rng.below(md::VARIABLES.len())].vr
        } else if r < 9 {
            self.rng
                .pick(&[7, 17, 99, 103, 300, 399, 401, 1000, u32::MAX, 233])
        } else {
            self.rng.next() as u32
        }
    }

    /// One call in `sh`: make it, predict, check. Returns false if the instance was freed.
    fn step(
        &mut self,
        c: fmi2Component,
        host: &Host,
        sh: &mut Shadow,
        states: &mut Vec<(fmi2FMUstate, Shadow)>,
        freed: &mut Vec<fmi2FMUstate>,
        ctx: &str,
    ) -> bool {
        let api = self.api;
        let before = if legal("fmi2GetReal", sh.s) {
            outputs(&api, c)
        } else {
            None
        };
        // In initialization mode the outputs are those of the initial state, which
        // with steady_init or odd parameters may not exist (fmi2Error, logged).
        if legal("fmi2GetReal", sh.s) && !(sh.s == S::Init && (sh.maybe_bad_params || sh.exotic)) {
            assert!(
                before.is_some(),
                "{ctx}: fmi2GetReal of the outputs failed in {:?}: {:?}",
                sh.s,
                host.take()
            );
        }
        host.take();
        let op = self.rng.below(24);
        let (name, status, expect, changes): (&str, fmi2Status, Expect, bool);
        let mut next = sh.clone();
        let mut note = String::new();
        let mut on_ok: Option<OnSuccess> = None;
        unsafe {
            match op {
                0 => {
                    name = "fmi2SetupExperiment";
                    let tol = self.rng.pick(&[1e-6, 1e-4, 1e-8, 0.0, -1.0, f64::NAN, 2.0]);
                    let start = self
                        .rng
                        .pick(&[0.0, 0.0, 1.0, -5.0, f64::NAN, f64::INFINITY]);
                    let has_stop = self.rng.chance(0.5);
                    let stop = self.rng.pick(&[0.05, 0.2, 2.0, -1.0, f64::NAN])
                        + if start.is_finite() { start } else { 0.0 };
                    status = (api.fmi2SetupExperiment)(c, 1, tol, start, i32::from(has_stop), stop);
                    let ok = tol > 0.0
                        && tol < 1.0
                        && start.is_finite()
                        && (!has_stop || (stop.is_finite() && stop >= start));
                    expect = if ok { Expect::Ok } else { Expect::Error };
                    changes = true;
                    next.t = start;
                    next.start = start;
                    next.stop = has_stop.then_some(stop);
                }
                1 => {
                    name = "fmi2EnterInitializationMode";
                    status = (api.fmi2EnterInitializationMode)(c);
                    expect = Expect::Ok;
                    changes = true;
                    next.s = S::Init;
                }
                2 | 3 => {
                    name = "fmi2ExitInitializationMode";
                    status = (api.fmi2ExitInitializationMode)(c);
                    expect = if sh.maybe_bad_params {
                        Expect::OkOrError
                    } else {
                        Expect::Ok
                    };
                    changes = true;
                    next.s = S::Done;
                }
                4..=6 => {
                    name = "fmi2SetReal";
                    let n = self.rng.pick(&[0usize, 1, 1, 1, 2, 3]);
                    let mut vrs = Vec::new();
                    let mut vals = Vec::new();
                    let mut e = Expect::Ok;
                    let mut exotic = false;
                    let mut maybe_bad = false;
                    for _ in 0..n {
                        let k = self.rng.below(10);
                        let (vr, x) = if k < 4 {
                            // ordinary inputs
                            let vr = self.rng.pick(&[md::VR_av, md::VR_Qp, md::VR_Pt]);
                            let x = match vr {
                                md::VR_av => self.rng.unit() * AV_OPEN,
                                md::VR_Qp => self.rng.unit() * 1e-3,
                                _ => self.rng.unit() * 1e5,
                            };
                            (vr, x)
                        } else if k < 6 {
                            (
                                self.rng.pick(&[md::VR_av, md::VR_Qp, md::VR_Pt]),
                                self.rng.pick(&NASTY),
                            )
                        } else {
                            let v = md::VARIABLES[self.rng.below(md::VARIABLES.len())];
                            let x = if self.rng.chance(0.3) {
                                match v.start {
                                    fmi_md::vars::Start::Real(s) => s,
                                    _ => 1.0,
                                }
                            } else if self.rng.chance(0.5) {
                                let lo = v.min.unwrap_or(-1e30);
                                let hi = v.max.unwrap_or(1e30);
                                if self.rng.chance(0.5) {
                                    lo - 1.0 - lo.abs()
                                } else {
                                    hi + 1.0 + hi.abs()
                                }
                            } else {
                                self.rng.pick(&NASTY)
                            };
                            (
                                if self.rng.chance(0.1) {
                                    self.vr_any()
                                } else {
                                    v.vr
                                },
                                x,
                            )
                        };
                        vrs.push(vr);
                        vals.push(x);
                        // Prediction for this element.
                        let this = match md::variable(vr) {
                            None => Expect::Error,
                            Some(v) if v.ty != VarType::Real => Expect::Error,
                            Some(v) => match v.causality {
                                Causality::Input => {
                                    if !x.is_finite() || (vr == md::VR_av && x < 0.0) {
                                        Expect::Error
                                    } else {
                                        let ordinary = match vr {
                                            md::VR_av => x <= AV_OPEN,
                                            md::VR_Qp => (0.0..=1e-3).contains(&x),
                                            _ => (0.0..=1e5).contains(&x),
                                        };
                                        exotic |= !ordinary;
                                        Expect::Ok
                                    }
                                }
                                Causality::Parameter => {
                                    let running = matches!(sh.s, S::Done);
                                    let fixed = v.variability != Variability::Tunable;
                                    let in_range = x.is_finite()
                                        && v.min.is_none_or(|m| x >= m)
                                        && v.max.is_none_or(|m| x <= m);
                                    if (running && fixed) || !in_range {
                                        Expect::Error
                                    } else if matches!(v.start, fmi_md::vars::Start::Real(s) if s == x)
                                        && !running
                                    {
                                        Expect::Ok
                                    } else {
                                        maybe_bad = true;
                                        exotic = true;
                                        Expect::OkOrError
                                    }
                                }
                                _ => Expect::Error,
                            },
                        };
                        e = match (e, this) {
                            (Expect::Error, _) | (_, Expect::Error) => Expect::Error,
                            (Expect::OkOrError, _) | (_, Expect::OkOrError) => Expect::OkOrError,
                            _ => Expect::Ok,
                        };
                    }
                    let null_arrays = n == 0 && self.rng.chance(0.5);
                    status = if null_arrays {
                        (api.fmi2SetReal)(c, null(), 0, null())
                    } else {
                        (api.fmi2SetReal)(c, vrs.as_ptr(), n, vals.as_ptr())
                    };
                    note = format!("{vrs:?} = {vals:?}");
                    expect = e;
                    changes = true;
                    next.exotic |= exotic;
                    next.maybe_bad_params |= maybe_bad && sh.s != S::Done;
                }
                7 => {
                    name = "fmi2SetRealInputDerivatives";
                    let vr = if self.rng.chance(0.8) {
                        self.rng.pick(&[md::VR_av, md::VR_Qp, md::VR_Pt])
                    } else {
                        self.vr_any()
                    };
                    let order = self.rng.pick(&[1, 1, 1, 0, 2, -1]);
                    let ordinary = self.rng.chance(0.7);
                    let x = if ordinary {
                        (self.rng.unit() - 0.5) * 1e-4
                    } else {
                        self.rng.pick(&NASTY)
                    };
                    status = (api.fmi2SetRealInputDerivatives)(c, &vr, 1, &order, &x);
                    let is_input = md::variable(vr)
                        .is_some_and(|v| v.ty == VarType::Real && v.causality == Causality::Input);
                    expect = if !is_input || order != 1 || !x.is_finite() {
                        Expect::Error
                    } else if ordinary {
                        Expect::Ok
                    } else {
                        next.exotic = true;
                        Expect::OkOrError
                    };
                    changes = true;
                }
                8 => {
                    name = "fmi2SetBoolean";
                    let vr = if self.rng.chance(0.7) {
                        md::VR_steady_init
                    } else {
                        self.vr_any()
                    };
                    let v = self.rng.pick(&[fmi2False, fmi2True, 7, -1]);
                    status = (api.fmi2SetBoolean)(c, &vr, 1, &v);
                    let flag = vr == md::VR_steady_init
                        || vr == md::VR_set_by_screw
                        || vr == md::VR_realtime;
                    expect = if !flag || sh.s == S::Done {
                        Expect::Error
                    } else {
                        Expect::Ok
                    };
                    if v != fmi2False {
                        next.maybe_bad_params = true;
                    }
                    changes = true;
                }
                9 => {
                    name = if self.rng.chance(0.5) {
                        "fmi2SetInteger"
                    } else {
                        "fmi2SetString"
                    };
                    let vr = self.vr_any();
                    let n = self.rng.pick(&[0usize, 1]);
                    status = if name == "fmi2SetInteger" {
                        let v = self.rng.next() as i32;
                        (api.fmi2SetInteger)(c, &vr, n, &v)
                    } else {
                        let s = c"x".as_ptr();
                        (api.fmi2SetString)(c, &vr, n, &s)
                    };
                    expect = if n == 0 { Expect::Ok } else { Expect::Error };
                    changes = true;
                }
                10 | 11 => {
                    let which = self.rng.below(4);
                    let n = self.rng.pick(&[0usize, 1, 2]);
                    let vrs: Vec<u32> = (0..n)
                        .map(|_| {
                            if self.rng.chance(0.7) {
                                self.rng.pick(&real_vrs())
                            } else {
                                self.vr_any()
                            }
                        })
                        .collect();
                    let nullp = n == 0 && self.rng.chance(0.5);
                    let vp = if nullp { null() } else { vrs.as_ptr() };
                    let ok_type = |ty: VarType| {
                        vrs.iter()
                            .all(|&r| md::variable(r).is_some_and(|v| v.ty == ty))
                    };
                    match which {
                        0 => {
                            name = "fmi2GetReal";
                            let mut out = vec![0.0; n];
                            status = (api.fmi2GetReal)(
                                c,
                                vp,
                                n,
                                if nullp { null_mut() } else { out.as_mut_ptr() },
                            );
                            let init_may_fail =
                                sh.s == S::Init && (sh.maybe_bad_params || sh.exotic);
                            expect = if !ok_type(VarType::Real) {
                                Expect::Error
                            } else if init_may_fail {
                                Expect::OkOrError
                            } else {
                                Expect::Ok
                            };
                        }
                        1 => {
                            name = "fmi2GetInteger";
                            let mut out = vec![0; n];
                            status = (api.fmi2GetInteger)(
                                c,
                                vp,
                                n,
                                if nullp { null_mut() } else { out.as_mut_ptr() },
                            );
                            expect = if n == 0 { Expect::Ok } else { Expect::Error };
                        }
                        2 => {
                            name = "fmi2GetBoolean";
                            let mut out = vec![0; n];
                            status = (api.fmi2GetBoolean)(
                                c,
                                vp,
                                n,
                                if nullp { null_mut() } else { out.as_mut_ptr() },
                            );
                            expect = if ok_type(VarType::Boolean) {
                                Expect::Ok
                            } else {
                                Expect::Error
                            };
                        }
                        _ => {
                            name = "fmi2GetString";
                            let mut out: Vec<*const c_char> = vec![null(); n];
                            status = (api.fmi2GetString)(
                                c,
                                vp,
                                n,
                                if nullp { null_mut() } else { out.as_mut_ptr() },
                            );
                            expect = if n == 0 { Expect::Ok } else { Expect::Error };
                        }
                    }
                    changes = false;
                }
                12 => {
                    // NULL arrays with nvr > 0: always an error.
                    name = "fmi2GetReal";
                    status = (api.fmi2GetReal)(c, null(), 2, null_mut());
                    expect = Expect::Error;
                    changes = false;
                }
                13..=16 => {
                    name = "fmi2DoStep";
                    let k = self.rng.below(10);
                    let h = match k {
                        0 => self.rng.pick(&[
                            0.0,
                            -1e-3,
                            f64::NAN,
                            f64::INFINITY,
                            -f64::INFINITY,
                            5e-324,
                        ]),
                        1 => self.rng.pick(&[1e300, f64::MAX]),
                        _ => self.rng.pick(&[1e-3, 1e-4, 2e-3, 1e-5, 0.01]),
                    };
                    let mismatch = self.rng.chance(0.15);
                    let t = if mismatch {
                        sh.t + self.rng.pick(&[1e-3, -1e-3, 1e-6, f64::NAN, 1e9])
                    } else {
                        sh.t
                    };
                    // A huge h without stopTime would be a valid request for years of simulated time.
                    let h = if k == 1 && sh.stop.is_none() { 1e-3 } else { h };
                    status = (api.fmi2DoStep)(c, t, h, fmi2True);
                    note = format!("t {t:e} h {h:e} (shadow t {:e})", sh.t);
                    let end = sh.t + h;
                    let tol = 64.0 * f64::EPSILON * sh.t.abs() + 1e-9 * h;
                    let bad = !(t.is_finite() && h.is_finite() && h > 0.0)
                        || (t - sh.t).abs() > tol
                        || end <= t
                        || sh
                            .stop
                            .is_some_and(|s| end > s + 64.0 * f64::EPSILON * s.abs() + 1e-9 * h);
                    // A denormal h (5e-324) is below what the integrator can resolve: it may give up.
                    expect = if bad {
                        Expect::Error
                    } else if sh.exotic || h < 1e-300 {
                        Expect::OkOrDiscard
                    } else {
                        Expect::Ok
                    };
                    changes = true;
                    next.t = t + h;
                }
                17 => {
                    name = "fmi2Terminate";
                    status = (api.fmi2Terminate)(c);
                    expect = Expect::Ok;
                    changes = true;
                    next.s = S::Term;
                }
                18 => {
                    name = "fmi2Reset";
                    status = (api.fmi2Reset)(c);
                    expect = Expect::Ok;
                    changes = true;
                    next.reset();
                }
                19 => {
                    name = "fmi2GetFMUstate";
                    let mut p: fmi2FMUstate = if !states.is_empty() && self.rng.chance(0.3) {
                        states[0].0
                    } else {
                        null_mut()
                    };
                    let overwrite = !p.is_null();
                    if !overwrite && !freed.is_empty() && self.rng.chance(0.2) {
                        p = freed[0];
                    }
                    let foreign = !overwrite && !p.is_null();
                    let foreign = foreign && !states.iter().any(|s| s.0 == p);
                    status = (api.fmi2GetFMUstate)(c, &mut p);
                    expect = if foreign { Expect::Error } else { Expect::Ok };
                    changes = false;
                    let snap = sh.clone();
                    on_ok = Some(Box::new(move |st: &mut Vec<(fmi2FMUstate, Shadow)>| {
                        // A freed address may have been reused by a live state: then
                        // the call overwrote that live state in place.
                        let _ = overwrite;
                        if !foreign {
                            match st.iter().position(|s| s.0 == p) {
                                Some(j) => st[j].1 = snap,
                                None => st.push((p, snap)),
                            }
                        }
                    }));
                }
                20 => {
                    name = "fmi2SetFMUstate";
                    let use_live = !states.is_empty() && self.rng.chance(0.8);
                    let i = if use_live {
                        self.rng.below(states.len())
                    } else {
                        0
                    };
                    let p = if use_live {
                        states[i].0
                    } else if !freed.is_empty() {
                        freed[freed.len() - 1]
                    } else {
                        null_mut()
                    };
                    let live = states.iter().any(|s| s.0 == p);
                    status = (api.fmi2SetFMUstate)(c, p);
                    expect = if live { Expect::Ok } else { Expect::Error };
                    changes = true;
                    if live {
                        let j = states.iter().position(|s| s.0 == p).unwrap();
                        let d = next.discard_logged;
                        next = states[j].1.clone();
                        next.discard_logged = d;
                    }
                }
                21 => {
                    name = "fmi2FreeFMUstate";
                    let r = self.rng.below(4);
                    let mut p = if r < 2 && !states.is_empty() {
                        states[self.rng.below(states.len())].0
                    } else if r == 2 && !freed.is_empty() {
                        freed[self.rng.below(freed.len())]
                    } else {
                        null_mut()
                    };
                    let live = states.iter().any(|s| s.0 == p);
                    let orig = p;
                    status = (api.fmi2FreeFMUstate)(c, &mut p);
                    expect = if live || orig.is_null() {
                        Expect::Ok
                    } else {
                        Expect::Error
                    };
                    changes = false;
                    if status == OK && live {
                        assert!(
                            p.is_null(),
                            "{ctx}: fmi2FreeFMUstate did not clear the pointer"
                        );
                        states.retain(|s| s.0 != orig);
                        freed.push(orig);
                    }
                }
                22 => {
                    name = "fmi2DeSerializeFMUstate";
                    // Serialize a live state (or none), corrupt it sometimes, deserialize.
                    let mut bytes: Vec<u8> = Vec::new();
                    let mut shadow_of = None;
                    if !states.is_empty() {
                        let p = states[self.rng.below(states.len())].0;
                        let mut size = 0usize;
                        assert_eq!(
                            (api.fmi2SerializedFMUstateSize)(c, p, &mut size),
                            OK,
                            "{ctx}"
                        );
                        bytes = vec![0u8; size];
                        assert_eq!(
                            (api.fmi2SerializeFMUstate)(c, p, bytes.as_mut_ptr().cast(), size),
                            OK,
                            "{ctx}"
                        );
                        shadow_of = states.iter().find(|s| s.0 == p).map(|s| s.1.clone());
                        // a wrong size is an error
                        let mut small = vec![0u8; size.saturating_sub(1)];
                        assert_eq!(
                            (api.fmi2SerializeFMUstate)(
                                c,
                                p,
                                small.as_mut_ptr().cast(),
                                small.len()
                            ),
                            ERROR,
                            "{ctx}"
                        );
                    }
                    let corrupt = self.rng.below(5);
                    match corrupt {
                        0 if !bytes.is_empty() => {
                            let n = self.rng.below(bytes.len());
                            bytes.truncate(n);
                        }
                        1 if !bytes.is_empty() => {
                            for _ in 0..1 + self.rng.below(4) {
                                let i = self.rng.below(bytes.len());
                                bytes[i] ^= 1 << self.rng.below(8);
                            }
                        }
                        2 => {
                            bytes = (0..self.rng.below(300))
                                .map(|_| self.rng.next() as u8)
                                .collect();
                        }
                        _ => {}
                    }
                    let intact = corrupt >= 3 && shadow_of.is_some();
                    let mut p: fmi2FMUstate = null_mut();
                    status = (api.fmi2DeSerializeFMUstate)(
                        c,
                        if bytes.is_empty() {
                            null()
                        } else {
                            bytes.as_ptr().cast()
                        },
                        bytes.len(),
                        &mut p,
                    );
                    // A bit flip can land in a float and still decode (a different valid state).
                    expect = if intact {
                        Expect::Ok
                    } else if corrupt == 1 {
                        Expect::OkOrError
                    } else {
                        Expect::Error
                    };
                    changes = false;
                    if status == OK {
                        assert!(!p.is_null(), "{ctx}");
                        let snap = shadow_of.clone().map(|mut s| {
                            if !intact {
                                s.exotic = true;
                                s.maybe_bad_params = true;
                            }
                            s
                        });
                        if let Some(s) = snap {
                            states.push((p, s));
                        } else {
                            panic!("{ctx}: random bytes deserialized");
                        }
                    }
                }
                23 => {
                    let r = self.rng.below(5);
                    match r {
                        0 => {
                            name = "fmi2GetRealStatus";
                            let mut v = f64::NAN;
                            let kind = self.rng.pick(&[
                                fmi2StatusKind::fmi2LastSuccessfulTime,
                                fmi2StatusKind::fmi2DoStepStatus,
                                fmi2StatusKind(77),
                            ]);
                            status = (api.fmi2GetRealStatus)(c, kind, &mut v);
                            expect = if kind == fmi2StatusKind::fmi2LastSuccessfulTime {
                                Expect::Ok
                            } else {
                                Expect::Error
                            };
                            if status == OK && sh.s != S::Fail && !sh.exotic {
                                assert_eq!(v, sh.t, "{ctx}: fmi2LastSuccessfulTime");
                            }
                        }
                        1 => {
                            name = "fmi2GetStatus";
                            let mut v = FATAL;
                            status =
                                (api.fmi2GetStatus)(c, fmi2StatusKind::fmi2DoStepStatus, &mut v);
                            expect = Expect::Ok;
                            if status == OK {
                                assert_eq!(v, if sh.s == S::Fail { DISCARD } else { OK }, "{ctx}");
                            }
                        }
                        2 => {
                            name = "fmi2CancelStep";
                            status = (api.fmi2CancelStep)(c);
                            expect = Expect::Error;
                        }
                        3 => {
                            name = "fmi2SetDebugLogging";
                            let on = self.rng.chance(0.5);
                            let cats = [
                                c"logStatusDiscard".as_ptr(),
                                c"logNothing".as_ptr(),
                                c"logAll".as_ptr(),
                                c"logStatusError".as_ptr(),
                            ];
                            let i = self.rng.below(4);
                            let n = self.rng.below(2);
                            status = (api.fmi2SetDebugLogging)(
                                c,
                                i32::from(on),
                                n,
                                if n == 0 { null() } else { &cats[i] },
                            );
                            expect = if n == 1 && i == 1 {
                                Expect::Error
                            } else {
                                Expect::Ok
                            };
                            next.discard_logged = on && (n == 0 || i == 0 || i == 2);
                        }
                        _ => {
                            name = "fmi2GetRealOutputDerivatives";
                            let vr = self.rng.pick(&[md::VR_P, md::VR_x, 9999]);
                            let order = self.rng.pick(&[1, 0, 3]);
                            let mut v = 0.0;
                            status = (api.fmi2GetRealOutputDerivatives)(c, &vr, 1, &order, &mut v);
                            expect = Expect::OkOrError;
                        }
                    }
                    changes = name == "fmi2SetDebugLogging";
                }
                _ => unreachable!(),
            }
        }
        self.calls += 1;
        self.by_status[status as usize] += 1;
        let records = host.take();
        let is_legal = legal(name, sh.s);
        let ctx = format!("{ctx} call {name}({note}) in {:?} -> {status:?}", sh.s);
        if std::env::var_os("FUZZ_TRACE").is_some() {
            eprintln!("{ctx}");
        }
        assert!(status != FATAL, "{ctx}: {records:?}");
        let named = |st: fmi2Status| {
            records
                .iter()
                .any(|r| r.status == st as i32 && r.message.contains(name))
        };
        // The documented warnings (a call that succeeded): leaving the model's validity,
        // a set pressure above the rating. Otherwise the call is judged as fmi2OK.
        let status = if status == fmi2Status::fmi2Warning {
            assert!(
                named(fmi2Status::fmi2Warning)
                    && records.iter().any(|r| {
                        r.message.contains("cavitate") || r.message.contains("rated pressure")
                    }),
                "{ctx}: an undocumented warning: {records:?}"
            );
            OK
        } else {
            status
        };
        if status == ERROR {
            assert!(
                named(ERROR),
                "{ctx}: no error message naming {name}: {records:?}"
            );
        }
        if status == DISCARD && sh.discard_logged {
            assert!(
                named(DISCARD),
                "{ctx}: no discard message naming {name}: {records:?}"
            );
        }
        if !is_legal {
            assert_eq!(status, ERROR, "{ctx}: illegal call accepted");
            assert!(
                records
                    .iter()
                    .any(|r| r.message.contains("illegal call sequence")),
                "{ctx}: {records:?}"
            );
        } else {
            match expect {
                Expect::Ok => assert_eq!(status, OK, "{ctx}: {records:?}"),
                Expect::Error => assert_eq!(status, ERROR, "{ctx}: {records:?}"),
                Expect::OkOrError => assert!(status == OK || status == ERROR, "{ctx}: {records:?}"),
                Expect::OkOrDiscard => {
                    assert!(status == OK || status == DISCARD, "{ctx}: {records:?}")
                }
            }
        }
        if status == OK {
            if changes {
                *sh = next;
            }
            if let Some(f) = on_ok {
                f(states);
            }
        } else if status == DISCARD {
            sh.s = S::Fail;
            let mut t = f64::NAN;
            assert_eq!(
                unsafe {
                    (api.fmi2GetRealStatus)(c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut t)
                },
                OK,
                "{ctx}"
            );
            assert!(
                t.is_finite() && t >= sh.t && t <= next.t,
                "{ctx}: last successful time {t}"
            );
            sh.t = t;
        } else {
            // Error: nothing changed.
            if let Some(b) = &before {
                let after = outputs(&api, c)
                    .unwrap_or_else(|| panic!("{ctx}: outputs unreadable after an error"));
                let same = b
                    .iter()
                    .zip(&after)
                    .all(|(x, y)| x.to_bits() == y.to_bits());
                assert!(
                    same,
                    "{ctx}: outputs changed by a failed call: {b:?} -> {after:?}"
                );
            }
        }
        true
    }

    fn sequence(&mut self, host: &Host, seq: u64) {
        let api = self.api;
        let ctx = format!("seq {seq}");
        // Bad instantiations: NULL, with a message naming fmi2Instantiate where a logger exists.
        if self.rng.chance(0.1) {
            let guid = CString::new(md::GUID).unwrap();
            let r = self.rng.below(5);
            let c = unsafe {
                match r {
                    0 => (api.fmi2Instantiate)(
                        c"x".as_ptr(),
                        fmi2Type::fmi2CoSimulation,
                        c"{wrong}".as_ptr(),
                        null(),
                        &host.callbacks,
                        0,
                        0,
                    ),
                    1 => (api.fmi2Instantiate)(
                        null(),
                        fmi2Type::fmi2CoSimulation,
                        guid.as_ptr(),
                        null(),
                        &host.callbacks,
                        0,
                        0,
                    ),
                    2 => (api.fmi2Instantiate)(
                        c"x".as_ptr(),
                        fmi2Type::fmi2CoSimulation,
                        guid.as_ptr(),
                        null(),
                        null(),
                        0,
                        0,
                    ),
                    3 => (api.fmi2Instantiate)(
                        c"x".as_ptr(),
                        fmi2Type(5),
                        guid.as_ptr(),
                        null(),
                        &host.callbacks,
                        0,
                        0,
                    ),
                    _ => (api.fmi2Instantiate)(
                        c"x".as_ptr(),
                        fmi2Type::fmi2CoSimulation,
                        null(),
                        null(),
                        &host.callbacks,
                        0,
                        0,
                    ),
                }
            };
            assert!(
                c.is_null(),
                "{ctx}: bad fmi2Instantiate {r} gave an instance"
            );
            if r != 2 {
                let rec = host.take();
                assert!(
                    rec.iter()
                        .any(|x| x.status == ERROR as i32 && x.message.contains("fmi2Instantiate")),
                    "{ctx}: {rec:?}"
                );
            }
            return;
        }
        let logging_on = self.rng.chance(0.3);
        let c = host.instantiate(&api, &format!("fuzz{seq}"), logging_on);
        assert!(!c.is_null(), "{ctx}");
        let mut sh = Shadow::new(logging_on);
        let mut states = Vec::new();
        let mut freed = Vec::new();
        // Bias towards a running instance: often initialise first.
        if self.rng.chance(0.6) {
            unsafe {
                assert_eq!((api.fmi2SetupExperiment)(c, 1, 1e-6, 0.0, 0, 0.0), OK);
                assert_eq!((api.fmi2EnterInitializationMode)(c), OK);
                assert_eq!((api.fmi2ExitInitializationMode)(c), OK);
            }
            sh.s = S::Done;
        }
        let n = 1 + self.rng.below(40);
        for i in 0..n {
            let ctx = format!("{ctx} (seed {:#x}) step {i}", self.rng.0);
            self.step(c, host, &mut sh, &mut states, &mut freed, &ctx);
        }
        unsafe { (api.fmi2FreeInstance)(c) };
        host.take();
    }
}

/// 10,000 in release (the CI run); fewer in an unoptimised build.
const DEFAULT_SEQUENCES: u64 = if cfg!(debug_assertions) {
    2_000
} else {
    10_000
};

#[test]
fn random_call_sequences_get_the_documented_statuses() {
    let seed = std::env::var("FUZZ_SEED").ok().map_or(0x5eed, |s| {
        let s = s.trim();
        s.strip_prefix("0x").map_or_else(
            || s.parse().unwrap(),
            |h| u64::from_str_radix(h, 16).unwrap(),
        )
    });
    let sequences: u64 = std::env::var("FUZZ_SEQUENCES")
        .ok()
        .map_or(DEFAULT_SEQUENCES, |s| s.parse().unwrap());
    println!("FUZZ_SEED={seed:#x} FUZZ_SEQUENCES={sequences}");
    let mut f = Fuzz {
        api: api(),
        rng: Rng(seed),
        calls: 0,
        by_status: [0; 5],
    };
    let host = Host::new();
    let t0 = std::time::Instant::now();
    for seq in 0..sequences {
        f.sequence(&host, seq);
    }
    let dt = t0.elapsed().as_secs_f64();
    println!(
        "{sequences} sequences, {} calls in {dt:.2} s ({:.0} sequences/s); OK {} Warning {} Discard {} Error {} Fatal {}",
        f.calls, sequences as f64 / dt, f.by_status[0], f.by_status[1], f.by_status[2], f.by_status[3], f.by_status[4]
    );
    assert!(f.by_status[0] > 0 && f.by_status[3] > 0);
}
