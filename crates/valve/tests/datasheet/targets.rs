//! The design targets of a size-10 catalogue valve, asserted on the engine's
//! figures for the candidate set (each limit stated here, not taken from the
//! engine).

use super::candidate::candidate;
use super::common::{sheet, BAR, LPM};
use std::f64::consts::PI;
use valve::datasheet::equilibrium::yo_for_setting;
use valve::model::idx;

#[test]
fn t1_settings_50_to_315_bar_within_10_mm_of_screw() {
    let v = candidate();
    let (lo, hi) = (
        yo_for_setting(&v, 50.0 * BAR).expect("50 bar reachable"),
        yo_for_setting(&v, 315.0 * BAR).expect("315 bar reachable"),
    );
    println!("yo for 50 / 315 bar: {:.3} / {:.3} mm", lo * 1e3, hi * 1e3);
    assert!(lo >= 0.0 && hi <= 10e-3);
    for c in &sheet().characteristics {
        assert!(c.complete(), "{} bar: {:?}", c.setting / BAR, c.failures);
        let (x, y) = c.lift_max();
        assert!(
            y < v.ymax,
            "pilot inside its stroke at {} bar: y {y}",
            c.setting / BAR
        );
        assert!(
            x < v.xmax,
            "main stage inside its stroke at {} bar: x {x}",
            c.setting / BAR
        );
    }
    let settings: Vec<f64> = sheet()
        .characteristics
        .iter()
        .map(|c| c.setting / BAR)
        .collect();
    assert_eq!(settings, [50.0, 100.0, 200.0, 315.0]);
}

#[test]
fn t2_override_and_rated_flow_inside_the_stroke() {
    let s = sheet();
    for (setting, limit) in [(100.0, 0.06), (200.0, 0.05), (315.0, 0.05)] {
        let c = s.at_setting(setting * BAR).expect("setting");
        let (a, b) = (&c.rising[0], c.rated().expect("rated"));
        assert!(
            (a.Qp - LPM).abs() < 1e-12 && (b.Qp - 120.0 * LPM).abs() < 1e-12,
            "1 and 120 L/min"
        );
        let o = (b.P() - a.P()) / (setting * BAR);
        println!("override at {setting} bar: {:.2} %", 100.0 * o);
        assert!(o <= limit, "override {o} at {setting} bar above {limit}");
    }
    let v = candidate();
    for c in &s.characteristics {
        let x = c.rated().expect("rated").x[idx::X];
        println!(
            "lift at 120 L/min, {} bar: {:.3} of {:.3} mm",
            c.setting / BAR,
            x * 1e3,
            v.xmax * 1e3
        );
        assert!(x > 0.0 && x < v.xmax);
    }
}

#[test]
fn t3_damping_ratio_at_least_0_08_and_perturbations_decay() {
    let s = sheet();
    assert_eq!(s.t3.len(), 48, "6 settings x 8 flows");
    for p in &s.t3 {
        let z = p.zeta();
        assert!(
            z >= 0.08,
            "damping ratio {z} at {} bar, {} L/min",
            p.setting / BAR,
            p.Qp / LPM
        );
    }
    let w = s.t3_worst().expect("worst");
    println!(
        "least damping ratio {:.4} at {} bar, {} L/min",
        w.zeta(),
        w.setting / BAR,
        w.Qp / LPM
    );
    assert!(s.nonlinear.len() >= 48);
    for c in &s.nonlinear {
        assert!(
            c.decayed,
            "1 % perturbation does not decay at {} bar, {} L/min: {c:?}",
            c.setting / BAR,
            c.Qp / LPM
        );
    }
}

#[test]
fn t4_pilot_lifts_before_the_main_stage_in_s1() {
    let t = sheet().s1.as_ref().expect("S1 runs");
    let (p, m) = (
        t.pilot.expect("pilot lifts"),
        t.main.expect("main stage lifts"),
    );
    println!(
        "pilot at {:.4} ms ({:.2} bar), main stage at {:.4} ms ({:.2} bar)",
        (p.t - 0.1) * 1e3,
        p.P / BAR,
        (m.t - 0.1) * 1e3,
        m.P / BAR
    );
    assert!(p.t > 0.1 && p.t < m.t);
}

#[test]
fn t5_overshoot_at_most_20_percent_and_settled_within_30_ms() {
    let t = sheet().s1.as_ref().expect("S1 runs");
    println!(
        "overshoot {:.2} %, settled {:.2} ms after the DCV is shut",
        100.0 * t.overshoot,
        (t.t_settle - 0.12) * 1e3
    );
    assert!(t.p_peak / t.p_steady - 1.0 <= 0.20);
    assert!(t.t_settle - 0.12 <= 0.030);
}

#[test]
fn t6_default_setting_is_100_bar_and_the_default_run_relieves_a_little_above() {
    let v = candidate();
    // The default set pressure, and the default yo is the one that gives it.
    assert_eq!(v.p_set, 100.0 * BAR);
    let setting = sheet().setting;
    assert!(
        (setting / BAR - 100.0).abs() < 1e-6,
        "set pressure {setting}"
    );
    let t = sheet().s1.as_ref().expect("S1 runs");
    println!("S1 relieves at {:.2} bar", t.p_steady / BAR);
    assert!(t.p_steady > setting && t.p_steady < 1.10 * setting);
}

/// Ranges of a size-10 valve, each in SI units.
#[test]
fn t7_every_value_within_a_size_10_valve() {
    let v = candidate();
    let as_ = PI * v.Ds * v.Ds / 4.0;
    let checks = [
        ("main piston diameter Ds", v.Ds, 16e-3, 28e-3),
        ("main seat diameter dm", v.dm, 10e-3, 18e-3),
        ("seat smaller than the piston dm/Ds", v.dm / v.Ds, 0.5, 0.9),
        ("main stroke xmax", v.xmax, 2e-3, 6e-3),
        ("main piston mass ms", v.ms, 0.02, 0.3),
        ("main spring kx", v.kx, 1e3, 5e4),
        ("main spring precompression xoo", v.xoo, 3e-3, 30e-3),
        (
            "main spring preload across the piston kx xoo / As",
            v.kx * v.xoo / as_,
            2e5,
            8e5,
        ),
        ("orifice 1 diameter d1", v.d1, 0.5e-3, 2e-3),
        ("orifice 2 diameter d2", v.d2, 0.5e-3, 2e-3),
        ("orifice 1 length L1", v.L1, 0.5e-3, 10e-3),
        ("orifice 2 length L2", v.L2, 0.5e-3, 10e-3),
        ("first cavity V1", v.V1, 1e-6, 20e-6),
        ("second cavity V2", v.V2, 0.5e-6, 5e-6),
        ("pilot seat dp", v.dp, 1.5e-3, 4e-3),
        ("pilot poppet mass my", v.my, 2e-3, 20e-3),
        ("pilot spring ky", v.ky, 1e4, 2e5),
        ("pilot stroke ymax", v.ymax, 0.3e-3, 2e-3),
        ("added pilot damping cy", v.cy, 0.0, 100.0),
        ("piston clearance area a1", v.a1, 1e-7, 3e-6),
    ];
    for (what, x, lo, hi) in checks {
        println!("{what}: {x:e} in [{lo:e}, {hi:e}]");
        assert!((lo..=hi).contains(&x), "{what} = {x} outside [{lo}, {hi}]");
    }
}
