//! Messages to the host's `fmi2CallbackLogger`.
//!
//! - The logger is always called with the format `"%s"` and the message as the
//!   one variadic argument, so a `%` in a message (or in user text quoted in it)
//!   is never interpreted. Messages are NUL-free (an interior NUL is written
//!   `\0`) and at most [`MAX_MESSAGE_BYTES`] long.
//! - Policy (FMI 2.0.4 section 2.1.3, "Status Returned by Functions"): messages
//!   of status fmi2Warning, fmi2Error and fmi2Fatal are always passed to the
//!   logger, whatever fmi2SetDebugLogging said (the standard says the logger
//!   "was called" for these statuses); fmi2Discard messages and debug messages
//!   (status fmi2OK) only when debug logging is on for their category ("if the
//!   FMU was called in debug mode ... Otherwise, logger should not show a
//!   message"). A NULL logger means no logging at all.
//! - Categories ([`LOG_CATEGORIES`], the list for modelDescription.xml's
//!   `<LogCategories>`): `logEvents` (state-machine transitions), the four
//!   `logStatus*` (messages of that status), `logAll` (a trace of every call;
//!   enabling `logAll` enables every category).
//!
//! The logger itself is `fmi_layer_core::Logger`; this module is the policy.

use crate::standard::Fmi2;
use crate::types::{fmi2CallbackFunctions, fmi2Status};
use std::ffi::CString;

pub use fmi_core::log::{LogCategory, LOG_CATEGORIES};
pub use fmi_core::text::{sanitize, MAX_MESSAGE_BYTES};
use fmi_core::log::ALL_BITS;

/// The logger of an FMI 2.0 instance.
pub type Logger = fmi_layer_core::Logger<Fmi2>;

/// A logger for an instance from fmi2Instantiate's callbacks; `logging_on`
/// (its loggingOn) switches every debug category on.
#[must_use]
pub fn logger(callbacks: &fmi2CallbackFunctions, instance_name: CString, logging_on: bool) -> Logger {
    Logger::new(
        callbacks.logger,
        callbacks.componentEnvironment,
        instance_name,
        logging_on,
    )
}

/// Warning, Error and Fatal always reach the logger.
#[must_use]
pub fn always_logged(status: fmi2Status) -> bool {
    matches!(
        status,
        fmi2Status::fmi2Warning | fmi2Status::fmi2Error | fmi2Status::fmi2Fatal
    )
}

/// fmi2SetDebugLogging: off switches everything off; on with no category
/// switches everything on; on with categories switches on exactly those
/// (`logAll`: all).
#[must_use]
pub fn debug_logging(_enabled: u8, on: bool, named: Option<u8>) -> u8 {
    match (on, named) {
        (false, _) => 0,
        (true, None) => ALL_BITS,
        (true, Some(bits)) => bits,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_debug_logging_selects_exactly_the_named_categories() {
        let mut l = Logger::new(None, std::ptr::null_mut(), c"x".to_owned(), false);
        // Without a host logger nothing is ever enabled...
        l.set_debug_logging(true, &[]).unwrap();
        assert!(!l.enabled(LogCategory::Events));
        // ...but the bits are kept as asked.
        assert_eq!(l.enabled_bits(), ALL_BITS);
        l.set_debug_logging(true, &[c"logEvents"]).unwrap();
        assert_eq!(l.enabled_bits(), LogCategory::Events.bit());
        l.set_debug_logging(true, &[c"logEvents", c"logAll"])
            .unwrap();
        assert_eq!(l.enabled_bits(), ALL_BITS);
        l.set_debug_logging(false, &[c"logEvents"]).unwrap();
        assert_eq!(l.enabled_bits(), 0);
        l.set_debug_logging(true, &[c"logEvents"]).unwrap();
        let e = l
            .set_debug_logging(true, &[c"logStatusError", c"bogus%s"])
            .unwrap_err();
        assert!(e.contains("bogus%s"), "{e}");
        assert_eq!(
            l.enabled_bits(),
            LogCategory::Events.bit(),
            "unchanged after an error"
        );
    }
}
