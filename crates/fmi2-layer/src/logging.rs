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
//! The logger itself is `fmi_layer_core::Logger`; the policy above is the
//! constants `ALWAYS_LOGGED` and `DEBUG_LOGGING` of `crate::standard`.

use crate::standard::Fmi2;
use crate::types::fmi2CallbackFunctions;
use std::ffi::CString;

pub use fmi_core::log::{LogCategory, LOG_CATEGORIES};
pub use fmi_core::text::{sanitize, MAX_MESSAGE_BYTES};

/// The logger of an FMI 2.0 instance.
pub type Logger = fmi_layer_core::Logger<Fmi2>;

/// A logger for an instance from fmi2Instantiate's callbacks; `logging_on`
/// (its loggingOn) switches every debug category on.
#[must_use]
pub fn logger(
    callbacks: &fmi2CallbackFunctions,
    instance_name: CString,
    logging_on: bool,
) -> Logger {
    Logger::new(
        callbacks.logger,
        callbacks.componentEnvironment,
        instance_name,
        logging_on,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_core::log::ALL_BITS;

    #[test]
    fn without_a_host_logger_nothing_is_enabled_but_the_bits_are_kept() {
        let mut l = Logger::new(None, std::ptr::null_mut(), c"x".to_owned(), false);
        l.set_debug_logging(true, &[]).unwrap();
        assert!(!l.enabled(LogCategory::Events));
        assert_eq!(l.enabled_bits(), ALL_BITS);
        assert!(l.set_debug_logging(true, &[c"bogus%s"]).is_err());
        assert_eq!(l.enabled_bits(), ALL_BITS, "unchanged after an error");
    }
}
