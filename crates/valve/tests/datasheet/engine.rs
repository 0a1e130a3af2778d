//! Properties of the engine itself: results independent of the number of
//! threads; any parameter set accepted, its own `yo` being the default setting.

use super::candidate::candidate;
use super::common::{params, BAR};
use valve::datasheet::{compute, Config};
use valve::model::{ParamValues, Params};

#[test]
fn results_do_not_depend_on_the_number_of_threads() {
    let cfg = Config::screening();
    let one = compute(
        &params(),
        &Config {
            threads: 1,
            ..cfg.clone()
        },
    );
    let two = compute(&params(), &Config { threads: 2, ..cfg });
    assert_eq!(one.characteristics, two.characteristics);
    assert_eq!(one.t3, two.t3);
    assert_eq!(one.s1, two.s1);
}

#[test]
fn any_parameter_set_its_own_yo_the_default_setting() {
    let v = ParamValues {
        yo: 3e-3,
        ..candidate()
    };
    let s = compute(&Params::new(v).expect("valid"), &Config::screening());
    // Its set pressure is the one that solves back to its yo.
    let back =
        valve::datasheet::set_pressure::solve_for(&v, s.setting, v.Q_set).expect("reachable");
    assert!(
        (back.yo / 3e-3 - 1.0).abs() < 1e-9,
        "yo {} from p_set {}",
        back.yo,
        s.setting
    );
    // The p-Q settings are those of the config, whatever yo is.
    let settings: Vec<f64> = s
        .characteristics
        .iter()
        .map(|c| (c.setting / BAR).round())
        .collect();
    assert_eq!(settings, [50.0, 100.0, 200.0, 315.0]);
    // S1 relieves near the set's own setting, not the default's.
    let t = s.s1.as_ref().expect("S1");
    assert!(t.p_steady > s.setting && t.p_steady < 1.1 * s.setting);
}
