//! A warning the model leaves after a call that succeeded
//! (`FmiModel::take_warning`; `Decay` leaves one for `u` above its rated
//! range): fmi3Warning, and the message reaches the logger under
//! `logStatusWarning`; no warning: fmi3OK. In Intermediate Update Mode the
//! warning waits until fmi3DoStep returns.

use crate::decay::*;
use fmi3_layer::types::*;

const WARNING: fmi3Status = fmi3Status::fmi3Warning;

/// The warnings the host received since the last call of this.
fn warnings(host: &Host) -> Vec<fmi3_test_host::Record> {
    host.take()
        .into_iter()
        .filter(|r| r.status == WARNING)
        .collect()
}

#[test]
fn a_warning_the_model_leaves_is_logged_and_returned() {
    let host = Host::new();
    let c = running(&host, None);
    host.take();
    assert_eq!(set(c, VR_U, 150.0), WARNING);
    let log = warnings(&host);
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(log[0].status, WARNING);
    assert_eq!(log[0].category, "logStatusWarning");
    assert_eq!(
        log[0].message,
        "fmi3SetFloat64: `u` = 150 is above its rated 100"
    );
    assert_eq!(get(c, VR_U), 150.0, "the value is taken");
    assert_eq!(set(c, VR_U, 1.0), OK);
    assert!(warnings(&host).is_empty(), "no warning, no message");
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn a_warning_inside_an_intermediate_update_waits_for_the_step() {
    let host = Host::new();
    let c = instantiate_cs_with(&host, true, true, &[VR_U]);
    initialise(c, None);
    let p = Ptr(c);
    let inside = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
    let seen = inside.clone();
    host.on_update(move |_| {
        let p = p;
        seen.lock().unwrap().push(set(p.0, VR_U, 150.0));
        Answer::Continue
    });
    host.take();
    assert_eq!(step(c, 0.0, 0.4).0, WARNING);
    assert!(inside.lock().unwrap().iter().all(|&s| s == OK));
    let log = warnings(&host);
    assert_eq!(log.len(), 1, "{log:?}");
    assert_eq!(
        log[0].message,
        "fmi3DoStep: `u` = 150 is above its rated 100"
    );
    unsafe { fmi3FreeInstance(c) };
}
