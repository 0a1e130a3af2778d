//! fmi2DeSerializeFMUstate fuzzed on the valve's own bytes, with the
//! checksum recomputed after every corruption (FNV-1a 64, written out here
//! from its definition) so that the corruption reaches the header checks, the
//! payload decoder and the valve's `validate_restored`: NaN, infinite and
//! out-of-range numbers in the state, the inputs, the parameters and the
//! tolerance; wrong length fields; a wrong GUID or model identifier; every
//! truncation of the payload; random overwrites. Each must be fmi2Error with
//! a message naming fmi2DeSerializeFMUstate, leave the live FMU state it was
//! to overwrite as it was, and leave the instance where it was; a mutated
//! state that is accepted must behave as a valid one (steps, restores).

use crate::support::*;

/// FNV-1a 64 of `b` (offset basis 14695981039346656037, prime 1099511628211).
fn fnv(b: &[u8]) -> u64 {
    b.iter().fold(0xcbf2_9ce4_8422_2325, |h, &x| {
        (h ^ u64::from(x)).wrapping_mul(0x100_0000_01b3)
    })
}

/// `body` (everything before the checksum) with its checksum appended.
fn sealed(mut body: Vec<u8>) -> Vec<u8> {
    let s = fnv(&body);
    body.extend_from_slice(&s.to_le_bytes());
    body
}

/// The serialized layout: magic (8), version (4), identifier (2 + n),
/// GUID (2 + n), payload length (8), payload, checksum (8).
struct Layout {
    id: std::ops::Range<usize>,
    guid: std::ops::Range<usize>,
    len_at: usize,
    payload: std::ops::Range<usize>,
}

fn layout(b: &[u8]) -> Layout {
    let u16_at = |i: usize| usize::from(u16::from_le_bytes([b[i], b[i + 1]]));
    let id = 14..14 + u16_at(12);
    let guid = id.end + 2..id.end + 2 + u16_at(id.end);
    let len_at = guid.end;
    let n = u64::from_le_bytes(b[len_at..len_at + 8].try_into().unwrap()) as usize;
    let payload = len_at + 8..len_at + 8 + n;
    assert_eq!(payload.end + 8, b.len(), "layout of the valve's bytes");
    Layout {
        id,
        guid,
        len_at,
        payload,
    }
}

struct Cs {
    host: Host,
    c: fmi2Component,
}

impl Drop for Cs {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// A Co-Simulation valve run through S1 to `t_end` at 1 ms steps.
fn cs_at(t_end: f64) -> Cs {
    let host = Host::new();
    let c = instantiate(&host, fmi2Type::fmi2CoSimulation);
    assert!(!c.is_null());
    let h = 1e-3;
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 1, 1e-6, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        for k in 0..(t_end / h).round() as usize {
            let u = valve::scenario::s1_inputs(k as f64 * h);
            let v = [u.av, u.Qp, u.Pt];
            assert_eq!(fmi2SetReal(c, INPUTS.as_ptr(), 3, v.as_ptr()), OK);
            assert_eq!(fmi2DoStep(c, k as f64 * h, h, fmi2True), OK);
        }
    }
    Cs { host, c }
}

fn serialize(c: fmi2Component, s: fmi2FMUstate) -> Vec<u8> {
    let mut n = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(c, s, &mut n) }, OK);
    let mut b = vec![0u8; n];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(c, s, b.as_mut_ptr().cast(), n) },
        OK
    );
    b
}

/// Every place in `b[range]` holding the bytes of `x`.
fn places(b: &[u8], range: &std::ops::Range<usize>, x: f64) -> Vec<usize> {
    let pat = x.to_le_bytes();
    (range.start..range.end - 7)
        .filter(|&i| b[i..i + 8] == pat)
        .collect()
}

/// The harness: an instance in Step Mode at 0.15 s (valve moving), its good
/// bytes, and a live FMU state `other` (taken at 0.1 s) that a failed
/// deserialisation into it must leave alone.
struct Rig {
    cs: Cs,
    good: Vec<u8>,
    lay: Layout,
    other: fmi2FMUstate,
    other_bytes: Vec<u8>,
    other_reals: Vec<u64>,
    now_reals: Vec<u64>,
}

fn rig() -> Rig {
    let cs = cs_at(0.1);
    let c = cs.c;
    let mut other: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(c, &mut other) }, OK);
    let other_reals = all_reals(c);
    let other_bytes = serialize(c, other);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        for k in 100..150 {
            let u = valve::scenario::s1_inputs(k as f64 * 1e-3);
            let v = [u.av, u.Qp, u.Pt];
            assert_eq!(fmi2SetReal(c, INPUTS.as_ptr(), 3, v.as_ptr()), OK);
            assert_eq!(fmi2DoStep(c, k as f64 * 1e-3, 1e-3, fmi2True), OK);
        }
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
    }
    let good = serialize(c, s);
    assert_eq!(unsafe { fmi2FreeFMUstate(c, &mut s) }, OK);
    let lay = layout(&good);
    let now_reals = all_reals(c);
    cs.host.take();
    Rig {
        cs,
        good,
        lay,
        other,
        other_bytes,
        other_reals,
        now_reals,
    }
}

impl Rig {
    /// Deserialises `bytes` into the live state `other`: the status and the
    /// logged message. On error, checks that `other` and the instance are as
    /// they were.
    fn try_bytes(&mut self, bytes: &[u8]) -> (fmi2Status, String) {
        let c = self.cs.c;
        let mut slot = self.other;
        let st =
            unsafe { fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut slot) };
        let log = self.cs.host.take();
        let msg = log
            .iter()
            .map(|r| r.message.clone())
            .collect::<Vec<_>>()
            .join(" | ");
        assert_eq!(slot, self.other, "the handle changed");
        if st == OK {
            return (st, msg);
        }
        assert_eq!(st, ERROR, "{msg}");
        assert!(
            log.iter()
                .any(|r| r.status == ERROR as i32
                    && r.message.starts_with("fmi2DeSerializeFMUstate: ")),
            "no error logged: {log:?}"
        );
        assert_eq!(all_reals(c), self.now_reals, "the instance changed: {msg}");
        // The state it was to overwrite holds what it held.
        assert_eq!(unsafe { fmi2SetFMUstate(c, self.other) }, OK);
        assert_eq!(
            all_reals(c),
            self.other_reals,
            "the live state changed: {msg}"
        );
        self.back_to_now();
        (st, msg)
    }

    fn back_to_now(&mut self) {
        let c = self.cs.c;
        let mut now: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe {
                fmi2DeSerializeFMUstate(c, self.good.as_ptr().cast(), self.good.len(), &mut now)
            },
            OK
        );
        assert_eq!(unsafe { fmi2SetFMUstate(c, now) }, OK);
        assert_eq!(unsafe { fmi2FreeFMUstate(c, &mut now) }, OK);
        assert_eq!(all_reals(c), self.now_reals);
        self.cs.host.take();
    }

    /// `good` with `x` written at every place in the payload that holds `was`.
    fn with_value(&self, was: f64, x: f64) -> (Vec<u8>, usize) {
        let mut b = self.good[..self.good.len() - 8].to_vec();
        let at = places(&b, &self.lay.payload, was);
        for &i in &at {
            b[i..i + 8].copy_from_slice(&x.to_le_bytes());
        }
        (sealed(b), at.len())
    }

    fn must_reject(&mut self, bytes: &[u8], what: &str, needle: &str) {
        let (st, msg) = self.try_bytes(bytes);
        assert_eq!(st, ERROR, "{what}: accepted");
        assert!(msg.contains(needle), "{what}: {msg:?} lacks {needle:?}");
    }
}

const INPUTS: [u32; 3] = [md::VR_av, md::VR_Qp, md::VR_Pt];
const BAD: [f64; 3] = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];

#[test]
fn non_finite_states_inputs_and_parameters_reach_the_validation() {
    let mut r = rig();
    let c = r.cs.c;
    // The state, the pump flow and the tolerance: every copy replaced.
    let mut named: Vec<(String, f64)> = STATES
        .iter()
        .map(|&vr| (md::variable(vr).unwrap().name.to_string(), get(c, vr)))
        .collect();
    named.push(("Qp".into(), get(c, md::VR_Qp)));
    for (name, was) in &named {
        for x in BAD {
            let (b, n) = r.with_value(*was, x);
            assert!(n > 0, "{name} = {was} not found in the payload");
            r.must_reject(&b, &format!("{name} = {x}"), "restored model rejected");
        }
    }
    // The tolerance 1e-6 (the valve's and the integrator's copies; fc = 1e-6 m2
    // has the same bytes): the integrator's options are checked as they are decoded.
    for x in BAD.into_iter().chain([0.0, -1e-6, 2.0]) {
        let (b, n) = r.with_value(1e-6, x);
        assert!(n >= 2, "rtol: {n} copies");
        r.must_reject(&b, &format!("rtol = {x}"), "fmi2DeSerializeFMUstate");
    }
    // A non-finite parameter is refused by the parameters' own decoder; a
    // valid one that differs from the simulation's by the valve's check.
    let rho = get(c, md::VR_rho);
    for x in BAD.into_iter().chain([-1.0, 0.0]) {
        let (b, n) = r.with_value(rho, x);
        assert!(n >= 2, "rho: {n} copies");
        r.must_reject(&b, &format!("rho = {x}"), "fmi2DeSerializeFMUstate");
    }
    let mut b = r.good[..r.good.len() - 8].to_vec();
    let at = places(&b, &r.lay.payload, rho)[0];
    b[at..at + 8].copy_from_slice(&900.0f64.to_le_bytes());
    r.must_reject(&sealed(b), "one copy of rho = 900", "parameters differ");
    // A negative pump flow is a valid input; a negative DCV area is not: av is
    // 0 at 0.15 s, so write -1e-5 over the first copy of the inputs [av, Qp, Pt].
    let qp = places(&r.good, &r.lay.payload, get(c, md::VR_Qp))[0];
    let mut b = r.good[..r.good.len() - 8].to_vec();
    assert_eq!(b[qp - 8..qp], 0.0f64.to_le_bytes(), "av before Qp");
    b[qp - 8..qp].copy_from_slice(&(-1e-5f64).to_le_bytes());
    r.must_reject(&sealed(b), "av = -1e-5", "restored model rejected");
}

#[test]
fn wrong_identity_and_lengths_with_a_valid_checksum_are_rejected() {
    let mut r = rig();
    let body = r.good[..r.good.len() - 8].to_vec();
    let (id, guid, len_at) = (r.lay.id.clone(), r.lay.guid.clone(), r.lay.len_at);
    let mut b = body.clone();
    b[guid.start + 3] ^= 0x01;
    r.must_reject(&sealed(b), "GUID", "GUID");
    let mut b = body.clone();
    b[id.start] ^= 0x20;
    r.must_reject(&sealed(b), "model identifier", "model identifier");
    let mut b = body.clone();
    b[8] = 2;
    r.must_reject(&sealed(b), "version 2", "version");
    for d in [1u64, u64::MAX, 8] {
        let mut b = body.clone();
        let n = u64::from_le_bytes(b[len_at..len_at + 8].try_into().unwrap());
        b[len_at..len_at + 8].copy_from_slice(&n.wrapping_add(d).to_le_bytes());
        r.must_reject(
            &sealed(b),
            &format!("payload length {n} + {d}"),
            "payload length",
        );
    }
    for at in [12, guid.start - 2] {
        let mut b = body.clone();
        b[at] = b[at].wrapping_add(1);
        r.must_reject(
            &sealed(b),
            &format!("length field at {at}"),
            "fmi2DeSerializeFMUstate",
        );
    }
    // Every truncation of the payload, with its length field made to match;
    // and one byte too many.
    let p = r.lay.payload.clone();
    for cut in 1..=p.len() {
        let mut b = body[..p.end - cut].to_vec();
        let n = (p.len() - cut) as u64;
        b[len_at..len_at + 8].copy_from_slice(&n.to_le_bytes());
        r.must_reject(
            &sealed(b),
            &format!("payload cut by {cut}"),
            "payload does not decode",
        );
    }
    let mut b = body.clone();
    b.push(0);
    let n = (p.len() + 1) as u64;
    b[len_at..len_at + 8].copy_from_slice(&n.to_le_bytes());
    r.must_reject(&sealed(b), "a byte too many", "undecoded bytes");
}

/// Seeded random overwrites of the payload (special numbers at any offset,
/// random bytes), resealed. Rejected ones are checked by `try_bytes`; an
/// accepted one must restore and step like a valid state.
#[test]
fn random_resealed_corruptions_are_rejected_or_valid() {
    let mut r = rig();
    let c = r.cs.c;
    let specials = [
        f64::NAN,
        f64::INFINITY,
        -1.0,
        1e300,
        -1e300,
        0.0,
        5e-324,
        1e9,
    ];
    let mut rng = 0x5eed_1234_u64;
    let mut next = move || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        rng
    };
    let p = r.lay.payload.clone();
    let (mut rejected, mut accepted, mut by_validation) = (0, 0, 0);
    for _ in 0..3000 {
        let mut b = r.good[..r.good.len() - 8].to_vec();
        for _ in 0..1 + next() % 3 {
            if next() % 2 == 0 {
                let at = p.start + (next() as usize) % (p.len() - 7);
                let x = specials[(next() as usize) % specials.len()];
                b[at..at + 8].copy_from_slice(&x.to_le_bytes());
            } else {
                let at = p.start + (next() as usize) % p.len();
                b[at] = next() as u8;
            }
        }
        let (st, msg) = r.try_bytes(&sealed(b));
        if st == ERROR {
            rejected += 1;
            by_validation += usize::from(msg.contains("restored model rejected"));
            continue;
        }
        accepted += 1;
        // Accepted: a state the setters could have made; it restores and steps.
        assert_eq!(unsafe { fmi2SetFMUstate(c, r.other) }, OK);
        let t = {
            let mut t = f64::NAN;
            let k = fmi2StatusKind::fmi2LastSuccessfulTime;
            assert_eq!(unsafe { fmi2GetRealStatus(c, k, &mut t) }, OK);
            t
        };
        assert!(t.is_finite());
        let s = unsafe { fmi2DoStep(c, t, 1e-3, fmi2True) };
        assert!(
            s == OK || s == fmi2Status::fmi2Discard || s == ERROR,
            "{s:?}: {:?}",
            r.cs.host.take()
        );
        // Put the good state back into `other` and the instance.
        let mut slot = r.other;
        let g = r.other_bytes.clone();
        assert_eq!(
            unsafe { fmi2DeSerializeFMUstate(c, g.as_ptr().cast(), g.len(), &mut slot) },
            OK
        );
        r.back_to_now();
    }
    println!("3000 resealed corruptions: {rejected} rejected ({by_validation} by the valve's validation), {accepted} accepted");
    assert!(
        rejected > 2000 && by_validation > 100,
        "{rejected} {by_validation}"
    );
}
