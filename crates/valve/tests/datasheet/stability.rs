//! Eigenvalues against the simulated ringing of the nonlinear model; the
//! nonlinear check's limit cycle against a run from another start; the damping
//! ratio's definition.

use super::candidate::{candidate, first_set};
use super::common::{first_sheet, sheet, BAR, LPM};
use super::ringing;
use super::statics;
use nalgebra::Complex;
use valve::datasheet::equilibrium::{self, SetBy};
use valve::datasheet::stability::{self, Mode};
use valve::datasheet::{nonlinear, StabilityPoint};
use valve::model::{self, idx, ParamValues, Params, State, N_STATES};
use valve::simulator::ValveSim;

/// The steady state (no friction force: `z = 0`) of `v` at `q` from the independent solver.
fn steady(v: &ParamValues, q: f64) -> State {
    let s = statics::solve(v, q, 0.0);
    State::from([s.P, s.P1, s.P2, s.x, 0.0, s.y, 0.0, 0.0])
}

/// The displacement of a ringing test along its mode, of the state's scale [1]: small
/// enough that the presliding friction stays linear (the mode moves `z` with `x`, and
/// `|vx| z / delta` is of the order of the amplitude over `delta` against `vx`: at
/// 1e-4 the ringing at 100 bar, 30 L/min was 1.9 % off the eigenvalue's frequency),
/// large enough to stand above the integrator's noise (at 1e-6 the 5 cycles of that
/// ringing gave the frequency to 0.3 %).
const RINGING_REL: f64 = 3e-6;

fn grid_point(pts: &[StabilityPoint], setting: f64, q: f64) -> &StabilityPoint {
    pts.iter()
        .find(|s| (s.setting - setting).abs() < 1.0 && (s.Qp - q).abs() < 1e-9)
        .expect("grid point")
}

/// The valve a frictionless copy ([`free`]) was made from: the test sets' friction
/// (both sets have the same) put back.
fn modelled(v0: &ParamValues) -> ParamValues {
    if (v0.fc, v0.Fpr, v0.s1) == (0.0, 0.0, 0.0) {
        let c = candidate();
        ParamValues {
            fc: c.fc,
            Fpr: c.Fpr,
            s1: c.s1,
            ..*v0
        }
    } else {
        *v0
    }
}

/// The precompression of `v0` at `setting` [Pa]: the first set is screw-set (its
/// settings are pilot balances), the others are set by their set pressure; a
/// frictionless copy takes the precompression of the valve it was made from, as the
/// engine's `frictionless` does.
fn yo_at(v0: &ParamValues, setting: f64) -> f64 {
    let m = modelled(v0);
    by_of(&m).yo(&m, setting).expect("a reachable setting")
}

/// What a setting of `v0` is (see [`yo_at`]).
fn by_of(v0: &ParamValues) -> SetBy {
    if modelled(v0) == first_set() {
        SetBy::PilotBalance
    } else {
        SetBy::Pressure
    }
}

/// At `setting`, `q`: the engine's least damped mode of the steady state
/// against the ringing of the model displaced along that mode by `rel` (of the
/// state's scale). Returns the engine's mode, or `None` (and says so) if that
/// is damped so strongly (zeta > 0.25) that it rings too few cycles above the
/// integrator's noise to be measured to 0.2 %.
fn check_ringing(v0: &ParamValues, setting: f64, q: f64, rel: f64) -> Option<Mode> {
    let v = ParamValues {
        yo: yo_at(v0, setting),
        ..*v0
    };
    let p = Params::new(v).expect("valid");
    let x = steady(&v, q);
    let u = equilibrium::inputs(q);
    let m = stability::mode_at(&p, &x, q).expect("eigenvalues");
    let l = m.lambda;
    if m.zeta > 0.25 {
        println!(
            "{} bar, {} L/min: least damped {l:.2} (zeta {:.3}) too strongly damped to measure",
            setting / BAR,
            q / LPM,
            m.zeta
        );
        return None;
    }
    assert!(
        l.im > 1.0,
        "the least damped mode at {} bar, {} L/min is real: {l}",
        setting / BAR,
        q / LPM
    );
    let w = l.norm();
    let scale = [
        x[idx::P],
        x[idx::P1],
        x[idx::P2],
        1e-4,
        1e-4 * w,
        1e-4,
        1e-4 * w,
        1e-4,
    ];
    let e = ringing::eigenvector(&model::jacobian(&p, &x, &u).dfdx, l, &scale);
    let k = (0..N_STATES)
        .max_by(|&a, &b| (e[a].norm() / scale[a]).total_cmp(&(e[b].norm() / scale[b])))
        .expect("component");
    let dx = State::from_fn(|i, _| rel * e[i].re / (e[k].norm() / scale[k]));
    let f = l.im / std::f64::consts::TAU;
    // Half a cycle for what else the nonlinear model excites to fade; then 5 to
    // 40 cycles while the ringing decays by e^8 (it starts ~e^14 above the
    // integrator's noise), or grows by e^4 (staying linear).
    let t_len = if l.re < 0.0 {
        (8.0 / -l.re).clamp(5.0 / f, 40.0 / f)
    } else {
        4.0 / l.re
    };
    let r = ringing::measure(&p, &u, &x, &dx, k, 0.5 / f, t_len, 1.0 / (f * 200.0));
    println!(
        "{} bar, {} L/min: least damped {l:.2} ({f:.2} Hz, zeta {:.4}); simulated on state {k}: {:.2} Hz, decay {:.2} 1/s, zeta {:.4} over {} cycles",
        setting / BAR,
        q / LPM,
        m.zeta,
        r.freq,
        r.sigma,
        r.zeta(),
        r.cycles
    );
    // Fewer than 5 full cycles above the integrator's noise (a damping ratio near the
    // limit above) resolve the damping ratio too coarsely for the 0.2 % asked below.
    if r.cycles < 5 {
        println!("  only {} full cycles: not measurable to 0.2 %", r.cycles);
        return None;
    }
    // The engine's reported frequency, damping ratio and decay rate are the ringing's.
    assert!(
        (r.freq / m.freq - 1.0).abs() < 0.002,
        "frequency {} Hz vs the engine's {} Hz",
        r.freq,
        m.freq
    );
    assert!(
        (r.zeta() - m.zeta).abs() < 0.002 * m.zeta.abs().max(0.05),
        "damping ratio {} vs the engine's {}",
        r.zeta(),
        m.zeta
    );
    assert!(
        (r.sigma + l.re).abs() < 0.02 * l.re.abs() + 2.0,
        "decay rate {} 1/s vs eigenvalue {}",
        r.sigma,
        -l.re
    );
    Some(m)
}

/// `v` with the Coulomb friction removed (the main piston free), as the engine's
/// `frictionless`: no Coulomb force, no presliding damping.
fn free(v: ParamValues) -> ParamValues {
    ParamValues {
        fc: 0.0,
        Fpr: 0.0,
        s1: 0.0,
        ..v
    }
}

/// The least damped point of the candidate's target grid: the engine's figure
/// (the worst of the rising and falling states, friction as modelled and removed)
/// is the damping ratio and frequency of the ringing of the model it came from.
#[test]
fn least_damped_point_of_the_candidate_matches_its_ringing() {
    let s = sheet();
    let worst = s.t3_worst().expect("target grid");
    let (m, f, a) = (
        worst.worst().expect("mode"),
        worst.free.expect("free"),
        worst.modelled.expect("modelled"),
    );
    let v = if f.zeta <= a.zeta {
        free(candidate())
    } else {
        candidate()
    };
    let l = check_ringing(&v, worst.setting, worst.Qp, RINGING_REL).expect("measurable");
    println!("  engine at the rising and falling states: {m:?}");
    assert!(
        (m.zeta - l.zeta).abs() < 0.005,
        "damping ratio {} vs the static state's {}",
        m.zeta,
        l.zeta
    );
    assert!((m.freq / l.freq - 1.0).abs() < 0.01, "frequency");
}

/// Elsewhere, with friction as modelled and removed (the candidate's valve with
/// friction removed is damped too strongly to ring at most points: its two least
/// damped points of the target grid, and the first set's).
#[test]
fn eigenvalues_match_the_ringing_of_the_candidate() {
    let mut points: Vec<(ParamValues, f64, f64)> = [
        (50.0, 120.0),
        (100.0, 30.0),
        (200.0, 60.0),
        (315.0, 120.0),
        (315.0, 2.0),
    ]
    .iter()
    .map(|&(s, q)| (candidate(), s * BAR, q * LPM))
    .collect();
    let mut by_free: Vec<&StabilityPoint> = sheet().t3.iter().collect();
    by_free.sort_by(|a, b| {
        let z = |p: &StabilityPoint| p.free.map_or(f64::INFINITY, |m| m.zeta);
        z(a).total_cmp(&z(b))
    });
    points.extend(
        by_free
            .iter()
            .take(2)
            .map(|p| (free(candidate()), p.setting, p.Qp)),
    );
    points.extend(
        [(100.0, 2.0), (100.0, 20.0)]
            .iter()
            .map(|&(s, q)| (free(first_set()), s * BAR, q * LPM)),
    );
    let measured = points
        .iter()
        .filter(|(v, s, q)| check_ringing(v, *s, *q, RINGING_REL).is_some())
        .count();
    assert!(
        measured >= 7,
        "only {measured} of {} points measurable",
        points.len()
    );
}

#[test]
fn eigenvalues_match_the_growing_oscillation_of_the_first_set() {
    // The first set's pilot mode is unstable at 315 bar, 120 L/min: a tiny
    // disturbance grows at the eigenvalue's rate.
    let m = check_ringing(&first_set(), 315.0 * BAR, 120.0 * LPM, 1e-7).expect("measurable");
    assert!(m.zeta < 0.0, "unstable");
    let e = grid_point(&first_sheet().t3, 315.0 * BAR, 120.0 * LPM)
        .worst()
        .expect("mode");
    println!(
        "engine's least damping ratio there {:.4}, at the static state {:.4}",
        e.zeta, m.zeta
    );
    assert!((e.zeta - m.zeta).abs() < 0.005 && (e.freq / m.freq - 1.0).abs() < 0.01);
}

/// The limit cycle the engine's check ends in is the one a run from another
/// start (the pressures 5 % low instead of 1 % high, 0.5 s) ends in.
#[test]
fn limit_cycle_amplitude_matches_a_run_from_another_start() {
    let (setting, q) = (315.0 * BAR, 120.0 * LPM);
    let c = first_sheet()
        .nonlinear
        .iter()
        .find(|c| (c.setting - setting).abs() < 1.0 && (c.Qp - q).abs() < 1e-9)
        .expect("checked point");
    assert!(!c.decayed, "the first set's pilot mode is unstable there");
    let v = ParamValues {
        yo: yo_at(&first_set(), setting),
        ..first_set()
    };
    let p = Params::new(v).expect("valid");
    let mut x0 = steady(&v, q);
    for i in [idx::P, idx::P1, idx::P2] {
        x0[i] *= 0.95;
    }
    let mut sim = ValveSim::with_state(p, equilibrium::inputs(q), 0.0, x0, 1e-6).expect("sim");
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let dt = 2e-6;
    for k in 1..=(0.5 / dt) as usize {
        let t = k as f64 * dt;
        sim.advance_to(t).expect("run");
        if t > 0.45 {
            lo = lo.min(sim.state()[idx::Y]);
            hi = hi.max(sim.state()[idx::Y]);
        }
    }
    let a = 0.5 * (hi - lo);
    println!(
        "limit cycle: engine {:.3} um, other start {:.3} um",
        c.amplitude * 1e6,
        a * 1e6
    );
    assert!(
        (c.amplitude / a - 1.0).abs() < 0.02,
        "amplitude {} vs {a}",
        c.amplitude
    );
}

/// The engine's nonlinear check is what its definition says: the pressures
/// raised by 1 % from the steady state, 0.2 s, the largest |y - y_eq| in the first
/// 20 ms and the largest |y - y_end| in the last (`y_end` where the run ends: the
/// friction may hold the piston at a neighbouring equilibrium); measured here on a
/// 2 us grid.
#[test]
fn nonlinear_check_is_a_1_percent_perturbation_over_0_2_s() {
    for (v0, setting, q) in [
        (candidate(), 315.0 * BAR, 120.0 * LPM),
        (first_set(), 200.0 * BAR, 60.0 * LPM),
    ] {
        let v = ParamValues {
            yo: yo_at(&v0, setting),
            ..v0
        };
        let p = Params::new(v).expect("valid");
        let c = nonlinear::check_by(&p, by_of(&v0), setting, q).expect("check");
        let x = steady(&v, q);
        let mut x0 = x;
        for i in [idx::P, idx::P1, idx::P2] {
            x0[i] *= 1.01;
        }
        let mut sim = ValveSim::with_state(p, equilibrium::inputs(q), 0.0, x0, 1e-6).expect("sim");
        let mut a0 = 0.0_f64;
        let mut last: Vec<f64> = Vec::new();
        let dt: f64 = 2e-6;
        for k in 1..=(0.2 / dt).round() as usize {
            let t = k as f64 * dt;
            sim.advance_to(t).expect("run");
            let y = sim.state()[idx::Y];
            if t <= 0.02 {
                a0 = a0.max((y - x[idx::Y]).abs());
            }
            if t >= 0.18 {
                last.push(y);
            }
        }
        let y_end = sim.state()[idx::Y];
        let a1 = last.iter().map(|y| (y - y_end).abs()).fold(0.0, f64::max);
        println!(
            "{} bar, {} L/min: engine {:.4e} -> {:.4e} m, here {a0:.4e} -> {a1:.4e} m",
            setting / BAR,
            q / LPM,
            c.a_start,
            c.a_end
        );
        assert!((c.a_start / a0 - 1.0).abs() < 0.01, "start amplitude");
        assert!((c.a_end - a1).abs() < 0.02 * a1 + 1e-10, "end amplitude");
        assert_eq!(c.decayed, a1 <= 0.05 * a0 || a1 <= 1e-9);
    }
}

/// What the first set did through the FMU at 30 L/min: the pilot settles at
/// yo = 2 mm and runs in a limit cycle at 2.5 mm and 3 mm.
#[test]
fn first_set_settles_at_2_mm_and_cycles_from_2_5_mm_at_30_lpm() {
    let p = Params::new(first_set()).expect("valid");
    let setting = |yo: f64| p.ky * yo / p.aP0();
    let by = SetBy::PilotBalance;
    let zeta =
        |yo: f64| stability::row_by(&p, by, setting(yo), &[30.0 * LPM]).expect("row")[0].zeta();
    let (z2, z25, z3) = (zeta(2.0e-3), zeta(2.5e-3), zeta(3.0e-3));
    // Where the damping ratio crosses zero, by bisection on yo.
    let (mut lo, mut hi) = (2.0e-3, 2.5e-3);
    for _ in 0..30 {
        let mid = 0.5 * (lo + hi);
        if zeta(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    println!(
        "zeta at yo 2.0 / 2.5 / 3.0 mm: {z2:.4} / {z25:.4} / {z3:.4}; zero at yo = {:.3} mm",
        lo * 1e3
    );
    assert!(z2 > 0.0 && z25 < 0.0 && z3 < 0.0);
    for (yo, settles) in [(2.0e-3, true), (2.5e-3, false), (3.0e-3, false)] {
        let c = nonlinear::check_by(&p, by, setting(yo), 30.0 * LPM).expect("check");
        println!("yo {} mm: {c:?}", yo * 1e3);
        assert_eq!(c.decayed, settles, "yo = {yo}");
    }
}

#[test]
fn least_damping_ratio_definition() {
    let c = Complex::new;
    // Stable oscillation, stable real: the oscillation's ratio.
    let m = stability::least_damped(&[c(-1.0, 0.0), c(-10.0, 100.0), c(-10.0, -100.0)]);
    let z = 10.0 / (100.0_f64.powi(2) + 100.0).sqrt();
    assert!((m.zeta - z).abs() < 1e-12 && (m.freq - 100.0 / std::f64::consts::TAU).abs() < 1e-9);
    // An unstable real eigenvalue counts as -1.
    let m = stability::least_damped(&[c(0.5, 0.0), c(10.0, 100.0)]);
    assert_eq!(m.zeta, -1.0);
    assert_eq!(m.freq, 0.0);
    // The worse of two modes.
    let a = Mode {
        zeta: 0.1,
        freq: 1.0,
        lambda: c(0.0, 0.0),
    };
    let b = Mode {
        zeta: -0.1,
        freq: 2.0,
        lambda: c(0.0, 0.0),
    };
    assert_eq!(a.worse(b).freq, 2.0);
}
