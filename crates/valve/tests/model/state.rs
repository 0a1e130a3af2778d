//! States, inputs and outputs (docs/model.md sections 2 and 8): the rest state, the flows in
//! the order of their names, and the input errors' messages.
use valve::model::{rest_state, Inputs, Outputs, State, FLOW_NAMES};

#[test]
fn rest_state_is_at_tank_pressure_and_at_rest() {
    // docs/model.md section 8: P = P1 = P2 = Pt, x = y = vx = vy = 0, z = 0
    let u = Inputs {
        av: 1e-5,
        Qp: 5e-4,
        Pt: 3.2e5,
    };
    assert_eq!(
        rest_state(&u),
        State::from([3.2e5, 3.2e5, 3.2e5, 0.0, 0.0, 0.0, 0.0, 0.0])
    );
}

#[test]
fn flows_come_out_in_the_order_of_their_names() {
    let o = Outputs {
        Q1: 1.0,
        Q2: 2.0,
        Qv: 3.0,
        Qts: 4.0,
        Qtp: 5.0,
        Ql: 6.0,
        Qrv: 7.0,
        x_lift: 8.0,
        y_lift: 9.0,
    };
    assert_eq!(
        FLOW_NAMES,
        ["Q1", "Q2", "Qv", "Qts", "Qtp", "Ql", "Qrv", "x_lift", "y_lift"]
    );
    assert_eq!(o.to_array(), [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
}

/// The lifts a user reads are the openings of section 4: `min(max(q, 0), qmax)`,
/// 0 where the seat is pressed in (negative state), the stroke at and past the stop.
#[test]
fn the_lifts_are_the_clamped_positions() {
    let p = valve::model::Params::default();
    let u = Inputs::default();
    for (x, y, want_x, want_y) in [
        (-2.4e-6, -1.2e-6, 0.0, 0.0),
        (1e-4, 2e-5, 1e-4, 2e-5),
        (p.xmax + 1e-6, p.ymax + 1e-6, p.xmax, p.ymax),
    ] {
        let s = State::from([1e7, 1e7, 1e7, x, 0.0, y, 0.0, 0.0]);
        let o = valve::model::outputs(&p, &s, &u);
        assert_eq!((o.x_lift, o.y_lift), (want_x, want_y), "x = {x}, y = {y}");
    }
}

#[test]
fn an_input_error_names_the_input_its_rule_and_its_unit() {
    let ok = Inputs {
        av: 0.0,
        Qp: 5e-4,
        Pt: 0.0,
    };
    assert!(ok.validate().is_ok());
    let e = Inputs { av: -1e-6, ..ok }.validate().unwrap_err();
    assert_eq!((e.name, e.value), ("av", -1e-6));
    assert_eq!(e.reason, "must be >= 0 [m2]");
    // a non-finite value: no unit (it has none to be compared with)
    let e = Inputs { Qp: f64::NAN, ..ok }.validate().unwrap_err();
    assert_eq!(e.name, "Qp");
    assert_eq!(e.reason, "must be finite");
    assert_eq!(
        e.to_string().split(':').next(),
        Some("invalid input Qp = NaN")
    );
}

/// The scenario CSV (`scenarios s1 --csv`) has a column per state, flow and input, in
/// the order its rows are written: a state added to the model is a column too.
#[test]
fn scenario_csv_header_names_every_state_flow_and_input() {
    let want: Vec<&str> = std::iter::once("t")
        .chain(valve::model::STATE_NAMES)
        .chain(FLOW_NAMES)
        .chain(["av", "Qp", "Pt"])
        .collect();
    assert_eq!(
        valve::scenario::CSV_HEADER.split(',').collect::<Vec<_>>(),
        want
    );
}
