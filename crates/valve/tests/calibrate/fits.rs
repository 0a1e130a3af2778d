//! Curves made by the steady solver at valves that are not the defaults, fitted back.

use super::common::*;
use valve::calibrate::fit::{model_curve, rms};
use valve::calibrate::Curve;
use valve::datasheet::search::Rng;
use valve::datasheet::{Branch, BAR, LPM};

/// One rising curve at an unknown setting (160 bar): the default free set
/// (xoo, Ds) and p_set, from the defaults' xoo and Ds.
#[test]
fn one_curve_unknown_setting_comes_back() {
    let t = truth();
    let f = fit(&start(&["xoo", "Ds"]), one_curve(&t, P160), &[]);
    let names: Vec<&str> = f.identified.iter().map(|i| i.name).collect();
    assert_eq!(names, ["p_set", "xoo", "Ds"]);
    assert!(f.reproduced, "{}", f.summary());
    assert!(rms(&f.optimum.residuals) < 0.01, "{}", f.summary());
    let n = check_determined(&f, &t, P160, 0.02);
    assert!(
        n >= 2,
        "p_set and at least one more determined:\n{}",
        f.summary()
    );
    // The setting found is the one the curve was made at.
    assert!(
        (f.optimum.model.p_sets[0] - P160).abs() < 0.2 * BAR,
        "{}",
        f.summary()
    );
}

/// Three stated settings, rising and falling: four free parameters, the
/// friction among them (the hysteresis shows it).
#[test]
fn several_settings_both_branches_come_back() {
    let t = truth();
    let sets = [60.0 * BAR, 180.0 * BAR, 300.0 * BAR];
    let free = ["xoo", "Ds", "kx", "fc"];
    let f = fit(&start(&free), several(&t, &sets), &free);
    assert!(f.reproduced, "{}", f.summary());
    assert!(rms(&f.optimum.residuals) < 0.01, "{}", f.summary());
    assert_eq!(
        f.optimum.model.p_sets,
        sets.to_vec(),
        "the stated settings are kept"
    );
    let n = check_determined(&f, &t, f64::NAN, 0.02);
    assert!(n >= 2, "at least two of four determined:\n{}", f.summary());
    assert!(
        f.identified
            .iter()
            .any(|i| i.name == "fc" && i.determined()),
        "the falling branch determines the friction:\n{}",
        f.summary()
    );
    // Every setting's model passes Q_set at its p_set (the set-pressure solve).
    for sp in &f.optimum.model.set_points {
        assert!(sp.yo > 0.0);
    }
}

/// +-0.5 bar of noise on the one-curve points: the fitted valve's curve within
/// 0.8 bar rms of the noise-free one.
#[test]
fn noisy_points_fit_within_0_8_bar_rms_of_the_clean_curve() {
    let t = truth();
    for (seed, sets) in [(1u64, vec![P160]), (2, vec![80.0 * BAR, 250.0 * BAR])] {
        let clean = if sets.len() == 1 {
            one_curve(&t, sets[0])
        } else {
            several(&t, &sets)
        };
        let mut noisy = clean.clone();
        let mut rng = Rng::new(seed);
        for p in &mut noisy.points {
            p.p += (rng.uniform() - 0.5) * 1.0 * BAR;
        }
        let free: &[&str] = if sets.len() == 1 {
            &[]
        } else {
            &["xoo", "Ds", "kx"]
        };
        let f = fit(&start(&["xoo", "Ds", "kx"]), noisy, free);
        let pts: Vec<_> = clean
            .points
            .iter()
            .map(|p| (p.Q, p.branch, p.setting))
            .collect();
        let model = model_curve(&f.optimum.model.values, &f.optimum.model.p_sets, &pts, true)
            .expect("the fitted valve has a curve");
        let d: Vec<f64> = model
            .points
            .iter()
            .zip(&clean.points)
            .map(|(m, c)| (m.p - c.p) / BAR)
            .collect();
        assert!(
            rms(&d) <= 0.8,
            "rms {:.3} bar from the clean curve\n{}",
            rms(&d),
            f.summary()
        );
        // The noise shows in the residuals and so in the standard errors.
        assert!(f.sigma > 0.15, "sigma {:.3} bar", f.sigma);
    }
}

/// Pressure falling with the flow: no valve of this model gives it.
#[test]
fn a_falling_curve_is_flagged_with_its_best_fit() {
    let text = "Q_lpm,p_bar\n5,120\n20,117\n40,114\n60,111\n90,107\n120,103\n";
    let c = Curve::parse(text, "falling.csv").expect("a curve");
    let f = fit(&valve::model::ParamValues::default(), c, &[]);
    assert!(!f.reproduced);
    assert!(f.flagged());
    let msg = &f.flags[0];
    assert!(msg.contains("CANNOT PRODUCE THIS CURVE"), "{msg}");
    assert!(msg.contains("falls as the flow rises"), "{msg}");
    assert!(rms(&f.optimum.residuals) > 1.0);
    assert!(f.starts > 1, "restarts were tried");
    // The best fit is still written out with its residuals.
    let j = f.to_json();
    assert_eq!(j["points"].as_array().map(Vec::len), Some(6));
    assert_eq!(j["statistics"]["reproduced"], false);
}

/// A 2 bar setting is below what the valve can be set to: the nearest setting,
/// flagged, with the best fit there.
#[test]
fn a_2_bar_setting_is_flagged_with_the_nearest_fit() {
    let text = "Q_lpm,p_bar,setting_bar\n5,2.1,2\n30,2.3,2\n60,2.5,2\n120,2.8,2\n";
    let c = Curve::parse(text, "two_bar.csv").expect("a curve");
    let f = fit(&valve::model::ParamValues::default(), c, &[]);
    assert!(
        f.flags[0].contains("THE SETTING 2.00 bar CANNOT BE SET"),
        "{:?}",
        f.flags
    );
    assert!(
        f.flags.iter().any(|m| m.contains("CANNOT PRODUCE")),
        "{:?}",
        f.flags
    );
    assert!(f.optimum.model.p_sets[0] > 2.0 * BAR);
    assert_eq!(f.to_json()["settings"][0]["setting_bar"], 2.0);
}

/// One point: p_set alone is fitted, the rest held, and the point reproduced.
#[test]
fn a_one_point_curve_fits_p_set_alone() {
    let c = Curve::parse("Q_lpm,p_bar\n30,150\n", "one.csv").expect("a curve");
    let f = fit(&valve::model::ParamValues::default(), c, &[]);
    let names: Vec<&str> = f.identified.iter().map(|i| i.name).collect();
    assert_eq!(names, ["p_set"]);
    assert!(
        f.problem.notes.iter().any(|n| n.contains("xoo, Ds held")),
        "{:?}",
        f.problem.notes
    );
    assert!(f.optimum.residuals[0].abs() < 1e-3);
    // P at 30 L/min is above p_set (at 1 L/min): the curve rises.
    let ps = f.optimum.model.p_sets[0];
    assert!(
        ps < 150.0 * BAR && ps > 140.0 * BAR,
        "p_set {} bar",
        ps / BAR
    );
    // One point of the truth at a stated setting, one free parameter: it comes back.
    let t = truth();
    let c =
        model_curve(&t, &[148.0 * BAR], &[(30.0 * LPM, Branch::Rising, 0)], true).expect("a curve");
    let f = fit(&start(&["xoo"]), c, &["xoo"]);
    assert_eq!(f.identified.len(), 1);
    assert!(f.optimum.residuals[0].abs() < 1e-3, "{}", f.summary());
    check_determined(&f, &t, f64::NAN, 0.02);
    let _ = (Branch::Rising, LPM);
}

/// A starting valve with too much pilot damping: the fit is returned, and the
/// data sheet of the fitted valve says loudly that it is unstable.
#[test]
fn a_chattering_fitted_valve_is_flagged() {
    let v = valve::model::ParamValues {
        cy: 100.0,
        ..Default::default()
    };
    let c = Curve::parse("Q_lpm,p_bar\n30,150\n", "one.csv").expect("a curve");
    let f = fit(&v, c, &[]);
    assert!(f.reproduced, "{}", f.summary());
    assert!(
        f.flags
            .iter()
            .any(|m| m.starts_with("THE FITTED VALVE CHATTERS")),
        "{:?}",
        f.flags
    );
    assert!(f.summary().contains("!!! THE FITTED VALVE CHATTERS"));
    let j = f.to_json();
    assert_eq!(j["datasheet"]["settings"][0]["stable"], false);
}

/// Five free parameters and p_set on one nearly straight curve: more than it can
/// determine. The fit still reproduces the points, says which it leaves free,
/// and every one it calls determined is right.
#[test]
fn more_free_parameters_than_the_curve_determines_are_reported_free() {
    let t = truth();
    let free = ["xoo", "Ds", "d1", "kx", "dm"];
    let f = fit(&start(&free), one_curve(&t, P160), &free);
    assert!(f.reproduced, "{}", f.summary());
    let left: Vec<&str> = f
        .identified
        .iter()
        .filter(|i| !i.determined())
        .map(|i| i.name)
        .collect();
    assert!(left.len() >= 3, "left free: {left:?}\n{}", f.summary());
    check_determined(&f, &t, P160, 0.02);
    let j = f.to_json();
    for n in &left {
        assert!(
            j["left_free"][n]["why"]
                .as_str()
                .is_some_and(|w| w.starts_with("left free") || w.starts_with("held")),
            "{n}: {}",
            j["left_free"][n]
        );
    }
}
