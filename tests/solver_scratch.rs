mod solver_support;
use nalgebra::{SVector, Vector2, Vector3};
use pilot_valve::solver::{Rodas4, SolverOptions};
use solver_support::*;
#[test]
fn scratch() {
    for rtol in [1e-10, 1e-12, 1e-13] {
        let mut o = SolverOptions::new(Vector3::new(1e-14, 1e-18, 1e-14));
        o.rtol = rtol;
        let mut s = Rodas4::new(0.0, Vector3::new(1.0, 0.0, 0.0), o).unwrap();
        for t in [40.0, 4e2, 4e3, 4e4, 1e5] {
            s.advance_to(&Robertson, t).unwrap();
            println!("rtol {rtol:e} t {t}: {:?}", s.y().as_slice());
        }
        let mut o = SolverOptions::new(SVector::repeat(rtol));
        o.rtol = rtol;
        let mut s = Rodas4::new(0.0, Vector2::new(2.0, 0.0), o).unwrap();
        s.advance_to(&VanDerPol { mu: 1e3 }, 3000.0).unwrap();
        println!("vdp {rtol:e} {:?} {:?}", s.y().as_slice(), s.stats());
    }
}
