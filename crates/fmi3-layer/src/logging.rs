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
//! The logger itself is `fmi_layer_core::Logger`; the policy above is the
//! constants `ALWAYS_LOGGED` and `DEBUG_LOGGING` of `crate::standard`.

use crate::standard::Fmi3;

pub use fmi_core::log::{LogCategory, LOG_CATEGORIES};
pub use fmi_core::text::{sanitize, MAX_MESSAGE_BYTES};

/// The logger of an FMI 3.0 instance.
pub type Logger = fmi_layer_core::Logger<Fmi3>;

/// `message` as the host receives it: sanitized, `#` escaped as `##`.
#[must_use]
pub fn escape(message: &str) -> String {
    sanitize(message).replace('#', "##")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hashes_are_escaped() {
        assert_eq!(escape("vr #3# and ## x"), "vr ##3## and #### x");
        assert_eq!(escape("a\0b"), "a\\0b");
    }
}
