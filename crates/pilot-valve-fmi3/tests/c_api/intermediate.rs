//! Intermediate updates through the FMI 3.0 binary, with a master's callback
//! that calls back into the instance: a passive callback changes nothing (the
//! landing integration, bit for bit), outputs are readable at every internal step, an `av` ramp set at
//! the internal steps is followed inside one communication step, and early
//! return lands on the requested time.

use crate::support::*;
use std::sync::{Arc, Mutex};
use valve::scenario::AV_OPEN;

fn initialised(host: &Host, required: Option<&[u32]>, av: f64) -> fmi3Instance {
    let c = instantiate_cs(host, "iu", required);
    assert!(!c.is_null(), "{:?}", host.take());
    enter_init(c, 1e-6, None);
    assert_eq!(set(c, md::VR_av, av), OK);
    exit_init(c);
    c
}

/// 150 ms of S1 (the DCV closing at 0.1-0.12 s), inputs held per 1 ms step.
fn run(c: fmi3Instance) -> Vec<u64> {
    let mut bits = Vec::new();
    for k in 0..150 {
        let t = k as f64 * 1e-3;
        assert_eq!(set(c, md::VR_av, valve::scenario::s1_inputs(t).av), OK);
        assert_eq!(step(c, t, 1e-3), (OK, false, t + 1e-3));
        bits.extend(get_all(c, &STATES).iter().map(|x| x.to_bits()));
    }
    bits
}

/// [`run`] by the library: `ValveSim` at the FMU's defaults, landing on every
/// communication point (`advance_to_with`).
fn landing_run(av0: f64) -> Vec<u64> {
    use valve::model::{Inputs, Params};
    let u0 = Inputs {
        av: av0,
        ..Inputs::default()
    };
    let mut sim = valve::simulator::ValveSim::new(Params::default(), u0, 0.0, 1e-6).unwrap();
    let mut bits = Vec::new();
    for k in 0..150 {
        let t = k as f64 * 1e-3;
        sim.set_inputs(Inputs {
            av: valve::scenario::s1_inputs(t).av,
            ..sim.inputs()
        });
        sim.advance_to_with(t + 1e-3, |_, _| {}).unwrap();
        bits.extend(sim.state().iter().map(|x| x.to_bits()));
    }
    bits
}

#[test]
fn a_passive_callback_changes_nothing_and_sees_every_internal_step() {
    let host = Host::new();
    let plain = initialised(&host, None, AV_OPEN);
    let watched = initialised(&host, Some(&[md::VR_P, md::VR_av]), AV_OPEN);
    let seen = Arc::new(Mutex::new(Vec::new()));
    let (p, s) = (Ptr(watched), seen.clone());
    host.on_update(move |u| {
        let p = p;
        s.lock().unwrap().push((u.time, get(p.0, md::VR_P)));
        Answer::Continue
    });
    let (plain_bits, watched_bits) = (run(plain), run(watched));
    // With a callback no step goes past a communication point (the master's
    // intermediate inputs act from the step's start): the watched run is the
    // library's landing integration of the same inputs, bit for bit; the plain
    // one may step past and interpolate, within the integration error.
    assert_eq!(watched_bits, landing_run(AV_OPEN), "bit for bit");
    for (a, b) in plain_bits.iter().zip(&watched_bits).step_by(7) {
        let (a, b) = (f64::from_bits(*a), f64::from_bits(*b));
        assert!((a - b).abs() < 1e-3 * 1e5, "P: {a} vs {b} Pa");
    }
    let seen = seen.lock().unwrap();
    let updates = host.take_updates();
    assert_eq!(seen.len(), updates.len());
    assert!(
        seen.len() > 150 * 2,
        "more than one internal step per communication step: {}",
        seen.len()
    );
    assert!(seen.windows(2).all(|w| w[1].0 > w[0].0), "increasing times");
    assert!(updates
        .iter()
        .all(|u| u.set_requested && u.get_allowed && u.step_finished && u.can_return_early));
    // The last internal step of each communication step is the communication point.
    let at_points: Vec<f64> = seen
        .iter()
        .filter(|(t, _)| ((t * 1e3).round() * 1e-3 - t).abs() < 1e-15)
        .map(|(_, p)| *p)
        .collect();
    assert_eq!(at_points.len(), 150);
    assert_eq!(
        at_points.last().unwrap().to_bits(),
        get(watched, md::VR_P).to_bits()
    );
    unsafe {
        (api().fmi3FreeInstance)(plain);
        (api().fmi3FreeInstance)(watched);
    }
}

/// `av` closing along a ramp over 20 ms: one communication step whose
/// callback sets av(t) at every internal step ends within 1 % of the
/// difference a held `av` makes from the reference (2,000 steps of 10 us with
/// the ramp held per step).
#[test]
fn an_av_ramp_is_followed_inside_one_communication_step() {
    let ramp = |t: f64| (AV_OPEN * (1.0 - t / 0.02)).clamp(0.0, AV_OPEN);
    let host = Host::new();
    let fine = initialised(&host, None, AV_OPEN);
    for k in 0..2000 {
        let t = k as f64 * 1e-5;
        assert_eq!(set(fine, md::VR_av, ramp(t)), OK);
        assert_eq!(step(fine, t, 1e-5).0, OK);
    }
    let coarse = initialised(&host, Some(&[md::VR_av]), AV_OPEN);
    let p = Ptr(coarse);
    host.on_update(move |u| {
        let p = p;
        assert_eq!(set(p.0, md::VR_av, ramp(u.time)), OK);
        Answer::Continue
    });
    assert_eq!(step(coarse, 0.0, 0.02), (OK, false, 0.02));
    let held = initialised(&host, None, AV_OPEN);
    assert_eq!(step(held, 0.0, 0.02).0, OK);
    let (pf, pc, ph) = (
        get(fine, md::VR_P),
        get(coarse, md::VR_P),
        get(held, md::VR_P),
    );
    println!("P(20 ms): reference {:.3} bar, one step with intermediate updates {:.3} bar, av held {:.3} bar", pf / 1e5, pc / 1e5, ph / 1e5);
    assert!(
        (pc - pf).abs() < 0.01 * (ph - pf).abs(),
        "{pc} vs {pf} (held {ph})"
    );
    assert_eq!(get(coarse, md::VR_av), 0.0, "the last value set remains");
    unsafe {
        (api().fmi3FreeInstance)(fine);
        (api().fmi3FreeInstance)(coarse);
        (api().fmi3FreeInstance)(held);
    }
}

/// (A request at the last internal step of a step cannot go back: the step
/// then ends at t + h, without early return.)
#[test]
fn early_return_lands_on_the_requested_time() {
    let host = Host::new();
    let c = initialised(&host, Some(&[md::VR_P]), AV_OPEN);
    for k in 0..100 {
        assert_eq!(step(c, k as f64 * 1e-3, 1e-3).0, OK);
    }
    // The DCV jumps half closed: the integrator restarts with small steps, the
    // first internal step ends well before the requested time.
    assert_eq!(set(c, md::VR_av, 1e-5), OK);
    let at = 0.1 + 3.7e-4;
    host.take_updates();
    host.on_update(move |_| Answer::ReturnEarly(at));
    assert_eq!(step(c, 0.1, 1e-3), (OK, true, at));
    assert_eq!(get(c, VR_TIME), at);
    assert!(
        host.take_updates().len() > 1,
        "internal steps up to the requested time"
    );
    host.on_update(|_| Answer::Continue);
    assert_eq!(step(c, at, 0.101 - at), (OK, false, 0.101));
    unsafe { (api().fmi3FreeInstance)(c) };
}
