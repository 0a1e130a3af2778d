//! The host's logging callback plus one instance's logging settings. Which
//! statuses are always sent, how fmiXSetDebugLogging combines with the
//! categories already on, and how a message is passed to the host are the
//! standard's ([`Standard::always_logged`], [`Standard::debug_logging`],
//! [`Standard::emit`]); the categories are `fmi_core::log`'s. Without a host
//! callback nothing is ever sent.

use crate::standard::{Standard, Status};
use fmi_core::log::{category_bits, LogCategory, ALL_BITS};
use std::ffi::{c_void, CStr, CString};
use std::fmt;

/// How fmiXSetDebugLogging(`on`, names) changes the categories switched on
/// (`logAll` names them all).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DebugLogging {
    /// FMI 2.0: off switches everything off; on with no name switches
    /// everything on; on with names switches on exactly those.
    Replace,
    /// FMI 3.0: `on` applies to the named categories (no name: to all), the
    /// others stay as they were.
    Switch,
}

impl DebugLogging {
    /// The categories on after the call: `named` is the set of the names,
    /// `None` when no name was given.
    #[must_use]
    pub fn apply(self, enabled: u8, on: bool, named: Option<u8>) -> u8 {
        let bits = named.unwrap_or(ALL_BITS);
        match (self, on) {
            (Self::Replace, true) => bits,
            (Self::Replace, false) => 0,
            (Self::Switch, true) => enabled | bits,
            (Self::Switch, false) => enabled & !bits,
        }
    }
}

/// The category of a message of `status` (an OK message: `logAll`).
#[must_use]
pub fn category_of<St: Status>(status: St) -> LogCategory {
    if status == St::WARNING {
        LogCategory::StatusWarning
    } else if status == St::DISCARD {
        LogCategory::StatusDiscard
    } else if status == St::ERROR {
        LogCategory::StatusError
    } else if status == St::FATAL {
        LogCategory::StatusFatal
    } else {
        LogCategory::All
    }
}

/// The host's callback and this instance's categories.
pub struct Logger<S: Standard> {
    callback: Option<S::LogCallback>,
    environment: *mut c_void,
    instance_name: CString,
    /// Categories switched on (bit set of [`LogCategory`]).
    enabled: u8,
}

// SAFETY: `environment` is an opaque pointer owned by the host that we only
// pass back to the host's callback; calls on one instance are never
// concurrent (both standards' rule), which is all the callback can rely on.
unsafe impl<S: Standard> Send for Logger<S> {}

impl<S: Standard> Logger<S> {
    /// A logger for an instance; `logging_on` (the instantiation's
    /// loggingOn) switches every category on.
    #[must_use]
    pub fn new(
        callback: Option<S::LogCallback>,
        environment: *mut c_void,
        instance_name: CString,
        logging_on: bool,
    ) -> Self {
        Self {
            callback,
            environment,
            instance_name,
            enabled: if logging_on { ALL_BITS } else { 0 },
        }
    }

    /// The instance name given at instantiation.
    #[must_use]
    pub fn instance_name(&self) -> &CStr {
        &self.instance_name
    }

    /// The host's environment pointer (passed back to every callback).
    #[must_use]
    pub fn environment(&self) -> *mut c_void {
        self.environment
    }

    /// The categories switched on, as asked (whether or not there is a callback).
    #[must_use]
    pub fn enabled_bits(&self) -> u8 {
        self.enabled
    }

    /// Would a debug message of `category` reach the host?
    #[must_use]
    #[inline]
    pub fn enabled(&self, category: LogCategory) -> bool {
        self.callback.is_some() && self.enabled & category.bit() != 0
    }

    /// A message of `status`: always if the standard says so, else if its
    /// category is on.
    pub fn report(&self, status: S::Status, message: &str) {
        let category = category_of(status);
        if S::ALWAYS_LOGGED.contains(&status) || self.enabled(category) {
            self.emit(status, category, message);
        }
    }

    /// An error sent whatever the categories (a failed instantiation).
    pub fn report_always(&self, message: &str) {
        self.emit(S::Status::ERROR, LogCategory::StatusError, message);
    }

    /// A debug message (status OK), formatted only if `category` is on.
    pub fn debug(&self, category: LogCategory, args: fmt::Arguments<'_>) {
        if self.enabled(category) {
            self.emit(S::Status::OK, category, &args.to_string());
        }
    }

    /// fmiXSetDebugLogging with the categories already read from C. An
    /// unknown name is an error naming it, and nothing changes.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[&CStr],
    ) -> Result<(), String> {
        let bits = category_bits(categories)?;
        let named = (!categories.is_empty()).then_some(bits);
        self.enabled = S::DEBUG_LOGGING.apply(self.enabled, logging_on, named);
        Ok(())
    }

    fn emit(&self, status: S::Status, category: LogCategory, message: &str) {
        let Some(callback) = self.callback else {
            return;
        };
        let text = CString::new(S::text(message)).unwrap_or_default();
        // SAFETY: the host gave us this callback for this environment; the
        // strings are NUL-terminated and outlive the call.
        unsafe {
            S::emit(
                callback,
                self.environment,
                &self.instance_name,
                status,
                category.c_name(),
                &text,
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bits(names: &[&CStr]) -> Option<u8> {
        (!names.is_empty()).then(|| category_bits(names).unwrap())
    }

    #[test]
    fn set_debug_logging_selects_exactly_the_named_categories() {
        let r = DebugLogging::Replace;
        let events = LogCategory::Events.bit();
        assert_eq!(r.apply(0, true, bits(&[])), ALL_BITS);
        assert_eq!(r.apply(ALL_BITS, true, bits(&[c"logEvents"])), events);
        assert_eq!(
            r.apply(events, true, bits(&[c"logEvents", c"logAll"])),
            ALL_BITS
        );
        assert_eq!(r.apply(ALL_BITS, false, bits(&[c"logEvents"])), 0);
    }

    #[test]
    fn set_debug_logging_switches_exactly_the_named_categories() {
        let s = DebugLogging::Switch;
        let (events, fatal) = (LogCategory::Events.bit(), LogCategory::StatusFatal.bit());
        assert_eq!(s.apply(0, true, bits(&[])), ALL_BITS);
        assert_eq!(s.apply(ALL_BITS, false, bits(&[])), 0);
        assert_eq!(s.apply(0, true, bits(&[c"logStatusFatal"])), fatal);
        assert_eq!(s.apply(fatal, true, bits(&[c"logEvents"])), fatal | events);
        assert_eq!(
            s.apply(fatal | events, false, bits(&[c"logStatusFatal"])),
            events
        );
        assert_eq!(s.apply(events, true, bits(&[c"logAll"])), ALL_BITS);
    }

    #[test]
    fn an_unknown_category_is_an_error_naming_it() {
        let e = category_bits(&[c"logStatusError", c"bogus%s#1#"]).unwrap_err();
        assert!(e.contains("bogus%s#1#"), "{e}");
    }
}
