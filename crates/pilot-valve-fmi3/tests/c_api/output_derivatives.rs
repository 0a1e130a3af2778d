//! fmi3GetOutputDerivatives through the FMI 3.0 binary: the first time
//! derivative of every output at a communication point against central
//! differences of the outputs over two tiny steps of the FMU itself; orders
//! other than 1 and non-outputs refused.

use crate::support::*;

#[test]
fn first_derivatives_of_the_outputs_match_the_trajectory() {
    let host = Host::new();
    let c = instantiate_cs(&host, "dy", None);
    enter_init(c, 1e-10, None);
    assert_eq!(set(c, md::VR_av, 1e-5), OK);
    exit_init(c);
    for k in 0..60 {
        assert_eq!(step(c, k as f64 * 1e-3, 1e-3).0, OK);
    }
    // A transient: the DCV half as open (a jump), 1 ms on.
    assert_eq!(set(c, md::VR_av, 5e-6), OK);
    assert_eq!(step(c, 0.06, 1e-3).0, OK);
    // the states that are outputs (z is a local), then the flows
    let outs: Vec<u32> = STATES[..valve::model::N_OUTPUT_STATES]
        .iter()
        .chain(&FLOWS)
        .copied()
        .collect();
    let dt = 1e-6;
    let t0 = get(c, VR_TIME);
    let ym = get_all(c, &outs);
    assert_eq!(step(c, t0, dt).0, OK);
    let orders = vec![1; outs.len()];
    let mut dy = vec![f64::NAN; outs.len()];
    let s = unsafe {
        (api().fmi3GetOutputDerivatives)(
            c,
            outs.as_ptr(),
            outs.len(),
            orders.as_ptr(),
            dy.as_mut_ptr(),
            dy.len(),
        )
    };
    assert_eq!(s, OK);
    let y = get_all(c, &outs);
    assert_eq!(step(c, t0 + dt, dt).0, OK);
    let yp = get_all(c, &outs);
    for (i, &vr) in outs.iter().enumerate() {
        let fd = (yp[i] - ym[i]) / (2.0 * dt);
        // The change over the two steps sets the scale of what differences resolve.
        let scale = (yp[i] - ym[i]).abs() / dt + 1e-9 * y[i].abs() / dt;
        assert!(
            (dy[i] - fd).abs() <= 1e-3 * scale + 1e-12,
            "{}: {} vs {fd}",
            md::variable(vr).unwrap().name,
            dy[i]
        );
    }
    assert!(
        dy[0].abs() > 1e5,
        "P moves ({} Pa/s): not a steady state",
        dy[0]
    );
    let mut v = [0.0];
    for (vr, order) in [(md::VR_P, 2), (md::VR_P, 0), (md::VR_av, 1), (md::VR_yo, 1)] {
        let s = unsafe { (api().fmi3GetOutputDerivatives)(c, &vr, 1, &order, v.as_mut_ptr(), 1) };
        assert_eq!(s, ERROR, "vr {vr} order {order}");
    }
    assert!(host
        .take()
        .iter()
        .any(|r| r.message.contains("maxOutputDerivativeOrder = 1")));
    unsafe { (api().fmi3FreeInstance)(c) };
}
