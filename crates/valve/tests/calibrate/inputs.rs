//! The CSV reader, the free set, the SSP units.

use valve::calibrate::fit::Problem;
use valve::calibrate::{ssv, Curve};
use valve::datasheet::{Branch, BAR, LPM};
use valve::model::{ParamValues, PARAM_SPECS};

#[test]
fn the_csv_reader_takes_the_four_columns_in_any_order() {
    let c = Curve::parse(
        "# a comment\nbranch, setting_bar ,Q_lpm,p_bar\nrising,100,10,101.5\nFalling,100,10,100.9\n\nrising,200,10,201\n",
        "t.csv",
    )
    .expect("a curve");
    assert_eq!(c.settings, vec![Some(100.0 * BAR), Some(200.0 * BAR)]);
    assert_eq!(c.points.len(), 3);
    assert_eq!(c.points[1].branch, Branch::Falling);
    assert_eq!(c.points[2].setting, 1);
    assert!((c.points[0].Q - 10.0 * LPM).abs() < 1e-15);
    assert_eq!(c.points[0].line, 3);
    // Windows line ends and a byte-order mark, as a spreadsheet writes them.
    let w = Curve::parse("\u{feff}Q_lpm,p_bar\r\n10,101.5\r\n", "w.csv").expect("a curve");
    assert_eq!(w.points.len(), 1);
    assert!((w.points[0].p - 101.5 * BAR).abs() < 1e-6);
    // Round trip.
    assert_eq!(
        Curve::parse(&c.to_csv(), "again").expect("a curve"),
        Curve {
            points: c
                .points
                .iter()
                .enumerate()
                .map(|(i, p)| valve::calibrate::Point { line: i + 2, ..*p })
                .collect(),
            ..c.clone()
        }
    );
}

#[test]
fn bad_files_are_messages_with_their_line() {
    for (text, want) in [
        ("", "empty file"),
        ("Q,p\n1,2\n", "must name the columns Q_lpm"),
        ("Q_lpm,p_bar\n", "no points"),
        (
            "Q_lpm,p_bar\n10,abc\n",
            "t.csv:2: p_bar = 'abc' is not a number",
        ),
        ("Q_lpm,p_bar\n-1,100\n", "t.csv:2: Q_lpm = -1"),
        (
            "Q_lpm,p_bar\n10,100\n20\n",
            "t.csv:3: no value in column p_bar",
        ),
        (
            "Q_lpm,p_bar,branch\n10,100,up\n",
            "expected rising or falling",
        ),
        ("Q_lpm,p_bar,setting_bar\n10,100,0\n", "setting_bar = 0"),
        ("Q_lpm,p_bar\n10,inf\n", "not finite"),
        ("Q_lpm;p_bar\n10;100\n", "separated by ';'"),
    ] {
        let e = Curve::parse(text, "t.csv").expect_err(text).to_string();
        assert!(e.contains(want), "{text:?}: {e}");
    }
}

#[test]
fn the_free_set_is_checked() {
    let c = Curve::parse("Q_lpm,p_bar\n5,100\n50,102\n120,105\n", "t").expect("a curve");
    let base = ParamValues::default();
    let named = |names: &[&str]| {
        let v: Vec<String> = names.iter().map(|s| s.to_string()).collect();
        Problem::new(&base, c.clone(), &v)
    };
    for (names, want) in [
        (&["yo"][..], "yo is calculated from p_set"),
        (&["Q_set"][..], "reference flow"),
        (&["kc"][..], "numerical device"),
        (&["nonsense"][..], "not a parameter of the valve"),
        (&["Ds", "Ds"][..], "named twice"),
    ] {
        let e = named(names).expect_err(want);
        assert!(e.contains(want), "{names:?}: {e}");
    }
    let p = named(&["kx"]).expect("a problem");
    let n: Vec<&str> = p.axes.iter().map(|a| a.name()).collect();
    assert_eq!(
        n,
        ["p_set", "kx"],
        "p_set is free where the curve states no setting"
    );
    // With a stated setting p_set may not be freed.
    let c2 = Curve::parse("Q_lpm,p_bar,setting_bar\n5,100,99\n", "t").expect("a curve");
    let v = vec!["p_set".to_string()];
    assert!(Problem::new(&base, c2, &v)
        .expect_err("p_set")
        .contains("keeps"));
    // The bounds are T7's where T7 has a range.
    let ds = p.axes.iter().find(|a| a.name() == "kx").expect("kx");
    assert_eq!((ds.bound.lo, ds.bound.hi), (1e3, 5e4));
}

#[test]
fn every_parameter_unit_has_its_si_base_exponents() {
    for s in PARAM_SPECS.iter() {
        assert!(
            ssv::base_exponents(s.unit).is_some(),
            "{}: unit {}",
            s.name,
            s.unit
        );
    }
}
