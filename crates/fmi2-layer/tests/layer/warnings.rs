//! A warning the model leaves after a call that succeeded
//! (`FmiModel::take_warning`; `Decay` leaves one for `u` above its rated
//! range): fmi2Warning, and the message reaches the logger under
//! `logStatusWarning` whatever the debug logging; no warning: fmi2OK.

use crate::decay::*;
use fmi2_layer::types::*;

const WARNING: fmi2Status = fmi2Status::fmi2Warning;

#[test]
fn a_warning_the_model_leaves_is_logged_and_returned() {
    let host = Host::new();
    let c = running(&host, None);
    host.take();
    unsafe {
        assert_eq!(fmi2SetReal(c, &VR_U, 1, &150.0), WARNING);
        let log = host.take();
        assert_eq!(log.len(), 1, "{log:?}");
        assert_eq!(log[0].status, 1);
        assert_eq!(log[0].category, "logStatusWarning");
        assert_eq!(
            log[0].message,
            "fmi2SetReal: `u` = 150 is above its rated 100"
        );
        assert_eq!(get_real(c, VR_U), 150.0, "the value is taken");
        assert_eq!(fmi2SetReal(c, &VR_U, 1, &1.0), OK);
        assert!(host.take().is_empty(), "no warning, no message");
        // A multi-value set (made on a copy of the model) warns the same.
        let vr = [VR_U, VR_U];
        assert_eq!(
            fmi2SetReal(c, vr.as_ptr(), 2, [1.0, 200.0].as_ptr()),
            WARNING
        );
        assert!(host.take()[0].message.contains("`u` = 200"));
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 0), OK, "taken once, not again");
        fmi2FreeInstance(c);
    }
}
