mod solver_support;
use nalgebra::SVector;
use pilot_valve::solver::{Rodas4, SolverOptions};
use solver_support::Chain7;
#[test]
fn scratch_run() {
    let sys = Chain7::default();
    let mut o = SolverOptions::new(SVector::<f64, 7>::repeat(1e-9));
    o.rtol = 1e-6;
    let mut s = Rodas4::new(0.0, SVector::<f64, 7>::repeat(0.2), o).unwrap();
    s.advance_to(&sys, 20.0).unwrap();
    println!("{:?}", s.stats());
}
