//! Messages to the host's `fmi3LogMessageCallback`.
//!
//! - The callback takes the message as a plain string (no format). Messages
//!   are NUL-free and bounded ([`fmi_core::text::sanitize`]) and every `#` is
//!   written `##`: FMI 3.0 reserves `#<valueReference>#` for references to
//!   variables, with `#` as the escape character (section 2.3.1, logMessage).
//! - Policy (FMI 3.0.3 section 2.2.4, "Status Returned by Functions and
//!   Logging Mechanism"): messages of status fmi3Error and fmi3Fatal (and a
//!   failed fmi3Instantiate*) are always sent, whatever the logging settings,
//!   as the standard recommends, unless the host gave no callback; the others
//!   only for categories that are switched on: `loggingOn = fmi3False` at
//!   instantiation switches every category off, `true` every one on, and
//!   fmi3SetDebugLogging changes that per category.
//! - Categories ([`LOG_CATEGORIES`], the names of `<LogCategories>`):
//!   `logEvents` (state-machine transitions), the four `logStatus*` (messages
//!   of that status), `logAll` (a trace of every call; switching `logAll` on
//!   switches every category on).
//!
//! The logger itself is `fmi_layer_core::Logger`; this module is the policy.

use crate::standard::Fmi3;
use crate::types::fmi3Status;

pub use fmi_core::log::{LogCategory, LOG_CATEGORIES};
pub use fmi_core::text::{sanitize, MAX_MESSAGE_BYTES};
use fmi_core::log::ALL_BITS;

/// The logger of an FMI 3.0 instance.
pub type Logger = fmi_layer_core::Logger<Fmi3>;

/// `message` as the host receives it: sanitized, `#` escaped as `##`.
#[must_use]
pub fn escape(message: &str) -> String {
    sanitize(message).replace('#', "##")
}

/// Error and Fatal always reach the callback.
#[must_use]
pub fn always_logged(status: fmi3Status) -> bool {
    matches!(status, fmi3Status::fmi3Error | fmi3Status::fmi3Fatal)
}

/// fmi3SetDebugLogging: with no category, `on` applies to all; with
/// categories, to exactly those (`logAll`: all), the others as they were.
#[must_use]
pub fn debug_logging(enabled: u8, on: bool, named: Option<u8>) -> u8 {
    let bits = named.unwrap_or(ALL_BITS);
    if on {
        enabled | bits
    } else {
        enabled & !bits
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_debug_logging_switches_exactly_the_named_categories() {
        let mut l = Logger::new(None, std::ptr::null_mut(), c"x".to_owned(), false);
        l.set_debug_logging(true, &[]).unwrap();
        assert_eq!(l.enabled_bits(), ALL_BITS);
        assert!(
            !l.enabled(LogCategory::Events),
            "no callback, nothing enabled"
        );
        l.set_debug_logging(false, &[]).unwrap();
        assert_eq!(l.enabled_bits(), 0);
        l.set_debug_logging(true, &[c"logStatusFatal"]).unwrap();
        assert_eq!(l.enabled_bits(), LogCategory::StatusFatal.bit());
        l.set_debug_logging(true, &[c"logEvents"]).unwrap();
        assert_eq!(
            l.enabled_bits(),
            LogCategory::StatusFatal.bit() | LogCategory::Events.bit()
        );
        l.set_debug_logging(false, &[c"logStatusFatal"]).unwrap();
        assert_eq!(l.enabled_bits(), LogCategory::Events.bit());
        let e = l
            .set_debug_logging(true, &[c"logStatusError", c"bogus#1#"])
            .unwrap_err();
        assert!(e.contains("bogus#1#"), "{e}");
        assert_eq!(
            l.enabled_bits(),
            LogCategory::Events.bit(),
            "unchanged after an error"
        );
        l.set_debug_logging(true, &[c"logAll"]).unwrap();
        assert_eq!(l.enabled_bits(), ALL_BITS);
    }

    #[test]
    fn hashes_are_escaped() {
        assert_eq!(escape("vr #3# and ## x"), "vr ##3## and #### x");
        assert_eq!(escape("a\0b"), "a\\0b");
    }
}
