//! A failed call: its status and the cause, logged by [`crate::run`] with the
//! function's name in front.

use crate::standard::{Standard, Status};
use fmi_core::{ModelError, Severity};
use std::fmt;

/// A failed call (Discard, Error or Fatal) and its message.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure<St> {
    pub status: St,
    pub message: String,
}

/// The result of one call: `Ok(OK | WARNING)` or a failure.
pub type CallResult<St, T = St> = Result<T, Failure<St>>;

impl<St: Status> Failure<St> {
    #[must_use]
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: St::ERROR,
            message: message.into(),
        }
    }

    #[must_use]
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            status: St::DISCARD,
            message: message.into(),
        }
    }

    /// A model error; `Discard` is kept only where the standard allows it for
    /// the function (`discard_ok`), else it becomes an error.
    #[must_use]
    pub fn model(e: ModelError, discard_ok: bool, context: fmt::Arguments<'_>) -> Self {
        let status = match e.severity {
            Severity::Discard if discard_ok => St::DISCARD,
            _ => St::ERROR,
        };
        Self {
            status,
            message: format!("{context}{}", e.message),
        }
    }
}

/// An array of `got` elements where the call needs `want`.
pub fn need_len<S: Standard>(what: &str, got: usize, want: usize) -> CallResult<S::Status, ()> {
    if got == want {
        Ok(())
    } else {
        Err(Failure::error(format!(
            "`{what}` has {got} elements, expected {want}{}",
            S::LEN_NOTE
        )))
    }
}
