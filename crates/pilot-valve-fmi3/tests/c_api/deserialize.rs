//! fmi3DeserializeFMUState on the valve's own bytes with the checksum
//! recomputed after the corruption (the FMI 2.0 edition's
//! `tests/c_api/deserialize.rs` has the full set): non-finite states reach
//! the valve's validation, every truncation of the payload with its length
//! field made to match is refused, and 1,000 random resealed overwrites are
//! refused with a message or restore as a valid state; a refused one leaves
//! the live FMU state it was to overwrite, and the instance, as they were.

use crate::support::*;
use std::ptr::null_mut;

/// FNV-1a 64, from its definition.
fn sealed(mut body: Vec<u8>) -> Vec<u8> {
    let h = body.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &x| {
        (h ^ u64::from(x)).wrapping_mul(0x100_0000_01b3)
    });
    body.extend_from_slice(&h.to_le_bytes());
    body
}

/// (payload length field offset, payload range) of the serialized layout:
/// magic 8, version 4, identifier 2 + n, GUID 2 + n, length 8, payload, sum 8.
fn payload(b: &[u8]) -> (usize, std::ops::Range<usize>) {
    let u16_at = |i: usize| usize::from(u16::from_le_bytes([b[i], b[i + 1]]));
    let id_end = 14 + u16_at(12);
    let len_at = id_end + 2 + u16_at(id_end);
    let n = u64::from_le_bytes(b[len_at..len_at + 8].try_into().unwrap()) as usize;
    assert_eq!(len_at + 16 + n, b.len());
    (len_at, len_at + 8..len_at + 8 + n)
}

fn serialize(c: fmi3Instance, s: fmi3FMUState) -> Vec<u8> {
    let api = api();
    let mut n = 0usize;
    unsafe {
        assert_eq!((api.fmi3SerializedFMUStateSize)(c, s, &mut n), OK);
        let mut b = vec![0u8; n];
        assert_eq!((api.fmi3SerializeFMUState)(c, s, b.as_mut_ptr(), n), OK);
        b
    }
}

#[test]
fn resealed_corruptions_of_the_valves_bytes_are_refused_or_valid() {
    let api = api();
    let host = Host::new();
    let c = instantiate_cs(&host, "deser", None);
    assert!(!c.is_null());
    enter_init(c, 1e-6, None);
    assert_eq!(set(c, md::VR_av, 0.0), OK);
    exit_init(c);
    for k in 0..20 {
        assert_eq!(step(c, k as f64 * 1e-3, 1e-3).0, OK);
    }
    let mut other: fmi3FMUState = null_mut();
    assert_eq!(unsafe { (api.fmi3GetFMUState)(c, &mut other) }, OK);
    let (other_bytes, other_vals) = (serialize(c, other), get_all(c, &reals()));
    assert_eq!(step(c, 0.02, 1e-3).0, OK);
    let now = get_all(c, &reals());
    let good = other_bytes.clone();
    let (len_at, p) = payload(&good);
    let body = &good[..good.len() - 8];
    host.take();

    // Refused: `other` and the instance unchanged; accepted: `other` is restored.
    let try_bytes = |b: &[u8]| -> (fmi3Status, String) {
        let mut slot = other;
        let st = unsafe { (api.fmi3DeserializeFMUState)(c, b.as_ptr(), b.len(), &mut slot) };
        let msg = host
            .take()
            .iter()
            .map(|r| r.message.clone())
            .collect::<Vec<_>>()
            .join(" | ");
        assert_eq!(slot, other);
        if st == OK {
            assert_eq!(unsafe { (api.fmi3SetFMUState)(c, other) }, OK);
            let s = step(c, get(c, VR_TIME), 1e-3).0;
            assert!(s == OK || s == DISCARD || s == ERROR, "{s:?}");
            let g = &other_bytes;
            let st2 = unsafe { (api.fmi3DeserializeFMUState)(c, g.as_ptr(), g.len(), &mut slot) };
            assert_eq!(st2, OK);
        } else {
            assert_eq!(st, ERROR, "{msg}");
            assert!(
                msg.contains("fmi3DeserializeFMUState"),
                "no message: {msg:?}"
            );
            assert_eq!(get_all(c, &reals()), now, "the instance changed: {msg}");
        }
        // Back to where the test stands: `other` at 0.02 s, the instance at 0.021 s.
        assert_eq!(unsafe { (api.fmi3SetFMUState)(c, other) }, OK);
        assert_eq!(
            get_all(c, &reals()),
            other_vals,
            "the live state changed: {msg}"
        );
        assert_eq!(step(c, 0.02, 1e-3).0, OK);
        assert_eq!(get_all(c, &reals()), now);
        host.take();
        (st, msg)
    };

    for (i, &vr) in STATES.iter().enumerate() {
        let pat = other_vals[reals().iter().position(|&r| r == vr).unwrap()].to_le_bytes();
        let mut b = body.to_vec();
        let mut n = 0;
        for at in p.start..p.end - 7 {
            if b[at..at + 8] == pat {
                b[at..at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
                n += 1;
            }
        }
        assert!(n > 0, "state {i} not in the payload");
        let (st, msg) = try_bytes(&sealed(b));
        assert_eq!(st, ERROR, "state {i} = NaN accepted");
        assert!(msg.contains("restored model rejected"), "state {i}: {msg}");
    }
    for cut in 1..=p.len() {
        let mut b = body[..p.end - cut].to_vec();
        b[len_at..len_at + 8].copy_from_slice(&((p.len() - cut) as u64).to_le_bytes());
        assert_eq!(
            try_bytes(&sealed(b)).0,
            ERROR,
            "payload cut by {cut} accepted"
        );
    }
    let mut rng = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        rng
    };
    let specials = [f64::NAN, f64::INFINITY, -1.0, 1e300, 0.0, 5e-324];
    let (mut refused, mut by_validation) = (0, 0);
    for _ in 0..1000 {
        let mut b = body.to_vec();
        let at = p.start + (next() as usize) % (p.len() - 7);
        if next() % 2 == 0 {
            let x = specials[(next() as usize) % specials.len()];
            b[at..at + 8].copy_from_slice(&x.to_le_bytes());
        } else {
            b[at] = next() as u8;
        }
        let (st, msg) = try_bytes(&sealed(b));
        refused += usize::from(st == ERROR);
        by_validation += usize::from(msg.contains("restored model rejected"));
    }
    println!(
        "1000 resealed corruptions: {refused} refused, {by_validation} by the valve's validation"
    );
    assert!(
        refused > 500 && by_validation > 50,
        "{refused} {by_validation}"
    );
    unsafe { (api.fmi3FreeInstance)(c) };
}
