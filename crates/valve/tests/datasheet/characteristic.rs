//! The static characteristic against the independent steady-state solver, a
//! long simulation and a slow flow ramp.

use super::candidate::candidate;
use super::common::{params, sheet, BAR, LPM};
use super::statics;
use valve::datasheet::characteristic::LIFT_OPEN;
use valve::datasheet::equilibrium::{self, Branch};
use valve::datasheet::OperatingPoint;
use valve::model::{idx, Inputs, ParamValues, Params};
use valve::scenario::ramp;
use valve::simulator::ValveSim;

fn with_yo(yo: f64) -> ParamValues {
    ParamValues { yo, ..candidate() }
}

fn point(pts: &[OperatingPoint], q: f64) -> &OperatingPoint {
    pts.iter()
        .find(|o| (o.Qp - q).abs() < 1e-9)
        .expect("flow on the grid")
}

#[test]
fn steady_states_match_the_independent_solver() {
    let s = sheet();
    assert_eq!(s.characteristics.len(), 4, "four settings");
    let mut worst = [0.0_f64; 3];
    for c in &s.characteristics {
        assert!(
            c.complete(),
            "characteristic at {} bar incomplete: {:?}",
            c.setting / BAR,
            c.failures
        );
        assert_eq!(c.rising.len(), 120);
        assert_eq!(c.falling.len(), 120);
        let v = with_yo(c.yo);
        for q in [1.0, 2.0, 5.0, 10.0, 30.0, 60.0, 90.0, 120.0] {
            for (pts, sign) in [(&c.rising, 1.0), (&c.falling, -1.0)] {
                let e = point(pts, q * LPM);
                let r = statics::solve(&v, q * LPM, sign);
                let dp = [
                    (e.x[idx::P], r.P),
                    (e.x[idx::P1], r.P1),
                    (e.x[idx::P2], r.P2),
                ]
                .iter()
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
                let dx = (e.x[idx::X] - r.x).abs();
                let dy = (e.x[idx::Y] - r.y).abs();
                let dq = (e.out.Qtp - r.Qtp).abs();
                worst = [worst[0].max(dp), worst[1].max(dx.max(dy)), worst[2].max(dq)];
                assert!(
                    dp < 1.0 && dx < 1e-11 && dy < 1e-11 && dq < 1e-11,
                    "{} bar, {q} L/min, sign {sign}: engine {:?} vs independent {r:?}",
                    c.setting / BAR,
                    e.x
                );
            }
        }
    }
    println!(
        "largest differences: pressure {:.2e} Pa, lift {:.2e} m, pilot flow {:.2e} m3/s",
        worst[0], worst[1], worst[2]
    );
}

#[test]
fn figures_of_the_characteristic_match_the_independent_solver() {
    for c in &sheet().characteristics {
        let v = with_yo(c.yo);
        let (lo, hi) = (
            statics::solve(&v, LPM, 1.0),
            statics::solve(&v, 120.0 * LPM, 1.0),
        );
        let ovr = (hi.P - lo.P) / c.setting;
        println!(
            "{} bar: override engine {:.4} %, independent {:.4} %",
            c.setting / BAR,
            100.0 * c.override_(),
            100.0 * ovr
        );
        assert!((c.override_() - ovr).abs() < 1e-6, "override");
        // Hysteresis: the engine's largest rising - falling difference is at one
        // of its flows; the independent solver gives the same difference there.
        let (h, hq) = c.hysteresis();
        let hi_r = statics::solve(&v, hq, 1.0).P - statics::solve(&v, hq, -1.0).P;
        assert!(
            (h - hi_r).abs() < 2.0,
            "hysteresis {h} Pa vs {hi_r} Pa at {hq}"
        );
        // ... and no flow of a coarse independent sweep has a larger one.
        for q in [1.0, 3.0, 10.0, 30.0, 70.0, 120.0] {
            let d = statics::solve(&v, q * LPM, 1.0).P - statics::solve(&v, q * LPM, -1.0).P;
            assert!(
                d <= h + 2.0,
                "hysteresis {d} Pa at {q} L/min exceeds the engine's {h} Pa"
            );
        }
        // Rated flow: lift and pilot flow.
        let rated = c.rated().expect("rated point");
        assert!((rated.x[idx::X] - hi.x).abs() < 1e-11, "x at rated flow");
        assert!(
            (rated.out.Qtp - hi.Qtp).abs() < 1e-11,
            "pilot flow at rated flow"
        );
        // Where the main stage opens (x = 1 um), both by bisection on the flow;
        // none if it is open at the lowest flow already.
        let q_ind = (lo.x <= LIFT_OPEN)
            .then(|| statics::flow_at_main_lift(&v, LIFT_OPEN, c.rising[0].Qp, 120.0 * LPM));
        match (c.opening, q_ind) {
            (Some((q, p)), Some(qi)) => {
                println!(
                    "  main stage opens at {:.5} L/min, {:.3} bar (independent {:.5} L/min)",
                    q / LPM,
                    p / BAR,
                    qi / LPM
                );
                assert!((q - qi).abs() < 1e-4 * LPM, "opening flow {q} vs {qi}");
                let pi = statics::solve(&v, qi, 1.0).P;
                assert!((p - pi).abs() < 1.0, "opening pressure {p} vs {pi}");
            }
            (None, None) => println!("  main stage open at the lowest flow"),
            (e, i) => panic!("opening: engine {e:?}, independent {i:?}"),
        }
    }
}

/// A long simulation with constant inputs from rest at 30 L/min comes to rest
/// inside the friction band, held: between the engine's falling and rising steady
/// states, and at the independent solver's steady state for the friction force the
/// run ends with, `Fc z / delta` (`statics::solve` with the sign `z / delta`).
#[test]
fn a_long_simulation_rests_at_the_steady_state_its_friction_holds() {
    let p = params();
    let q = 30.0 * LPM;
    let u = equilibrium::inputs(q);
    let mut sim = ValveSim::new(p, u, 0.0, 1e-9).expect("sim");
    sim.advance_to(3.0).expect("long run");
    let end = sim.state();
    let held = end[idx::Z] / p.values().delta;
    let s = statics::solve(p.values(), q, held);
    let x = [s.P, s.P1, s.P2, s.x, 0.0, s.y];
    println!("z / delta {held}: held steady {s:?}\nlong run {end:?}");
    assert!(held.abs() < 1.0, "held inside the band: z / delta = {held}");
    let rising = equilibrium::first(&p, q, Branch::Rising).expect("rising");
    let falling = equilibrium::first(&p, q, Branch::Falling).expect("falling");
    assert!(
        falling[idx::P] < end[idx::P] && end[idx::P] < rising[idx::P],
        "{} < {} < {}",
        falling[idx::P],
        end[idx::P],
        rising[idx::P]
    );
    for i in [idx::P, idx::P1, idx::P2] {
        assert!(
            (x[i] - end[i]).abs() < 5.0,
            "pressure {i}: {} vs {}",
            x[i],
            end[i]
        );
    }
    for i in [idx::X, idx::Y] {
        assert!(
            (x[i] - end[i]).abs() < 1e-9,
            "lift {i}: {} vs {}",
            x[i],
            end[i]
        );
    }
}

/// A slow rising flow ramp drives the piston open, sliding: the presliding
/// friction is then fully engaged against the opening (`z = +delta`), and P
/// along the ramp is the rising branch.
#[test]
fn rising_branch_and_override_match_a_slow_ramp() {
    for setting in [100.0 * BAR, 315.0 * BAR] {
        let c = sheet().at_setting(setting).expect("setting");
        let p = Params::new(with_yo(c.yo)).expect("valid");
        // 1 L/min per 0.1 s: the piston opens at ~40 um/s, where its viscous
        // damping (8)-(9) is worth ~1e-3 bar and the friction is saturated.
        let (dt, n) = (0.1, 119);
        let u = |t: f64| Inputs {
            av: 0.0,
            Qp: ramp(t, 0.0, n as f64 * dt, LPM, 120.0 * LPM),
            Pt: 0.0,
        };
        let x0 = equilibrium::first(&p, LPM, Branch::Rising).expect("start");
        let mut sim = ValveSim::with_state(p, u(0.0), 0.0, x0, 1e-8).expect("sim");
        let mut worst: f64 = 0.0;
        let mut p_end = 0.0;
        for k in 0..n {
            let (ta, tb) = (k as f64 * dt, (k + 1) as f64 * dt);
            sim.set_inputs(u(ta));
            let du = (u(tb).Qp - u(ta).Qp) / dt;
            sim.set_input_slopes(Inputs {
                av: 0.0,
                Qp: du,
                Pt: 0.0,
            });
            sim.advance_to(tb).expect("ramp");
            // Skip the first 5 L/min: the piston starts at rest, with the friction
            // not yet engaged.
            if k >= 5 {
                let e = point(&c.rising, (k + 2) as f64 * LPM);
                worst = worst.max((sim.state()[idx::P] - e.P()).abs());
            }
            p_end = sim.state()[idx::P];
        }
        let p_ends = (x0[idx::P], p_end);
        let ovr = (p_ends.1 - p_ends.0) / setting;
        println!(
            "{} bar: ramp vs rising branch max |dP| {:.4} bar; override ramp {:.3} %, engine {:.3} %",
            setting / BAR,
            worst / BAR,
            100.0 * ovr,
            100.0 * c.override_()
        );
        // The ramp lags by the compression flow of the cavities (far below 0.01 bar).
        assert!(
            worst < 0.01 * BAR,
            "ramp departs from the rising branch by {worst} Pa"
        );
        assert!(
            (ovr - c.override_()).abs() < 1e-4,
            "override from the ramp {ovr}"
        );
    }
}
