//! `SolverOptions::validate` at the edges of each documented rule: `h_min` finite and
//! >= 0, `h_max > 0` (may be infinite) and >= `h_min`. `cargo test -p rodas --test options`.
use nalgebra::SVector;
use rodas::solver::{SolverError, SolverOptions};

fn with(h_min: f64, h_max: f64) -> Result<(), SolverError> {
    let mut o = SolverOptions::new(SVector::<f64, 2>::repeat(1e-9));
    o.h_min = h_min;
    o.h_max = h_max;
    o.validate()
}

#[test]
fn step_bounds_follow_their_rules() {
    for (h_min, h_max) in [
        (0.0, f64::INFINITY),
        (1e-14, 1e-3),
        (1e-3, 1e-3),
        (0.0, 1e-300),
    ] {
        assert!(with(h_min, h_max).is_ok(), "h_min {h_min}, h_max {h_max}");
    }
    for (h_min, h_max, what) in [
        (-1e-14, 1.0, "h_min"),
        (f64::INFINITY, f64::INFINITY, "h_min"),
        (f64::NAN, 1.0, "h_min"),
        (0.0, 0.0, "h_max"),
        (0.0, -1.0, "h_max"),
        (1e-3, 5e-4, "h_max"),
        (0.0, f64::NAN, "h_max"),
    ] {
        match with(h_min, h_max) {
            Err(SolverError::InvalidInput(m)) => assert!(m.starts_with(what), "{m}"),
            r => panic!("h_min {h_min}, h_max {h_max}: {r:?}"),
        }
    }
}
