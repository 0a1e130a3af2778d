//! [`Core`]: what one instance is in either standard (the model, its
//! calling-sequence state, its logger, its FMU states, the stop time, the
//! strings handed out), and [`Layer`], the layer's own instance type that
//! starts with a `Core`. Every shared call is a safe method of `Core`, one
//! file per concern; [`run`] runs any call of a layer's instance.

mod access;
mod derivatives;
mod fmu_state;
mod layer_macro;
mod lifecycle;
mod model_exchange;
mod run;
mod step;
mod values;

pub use run::run;
pub use step::communication_tolerance;

use crate::logger::Logger;
use crate::standard::{FmuKind, Standard};
use fmi_core::snapshot::Registry;
use fmi_core::text::sanitize;
use fmi_core::{FmiModel, ModelError};
use std::ffi::{CStr, CString};
use std::fmt;

/// The model being stepped while the host's callback runs inside a step
/// (FMI 3.0's intermediate update): values are read and set on it instead
/// of on [`Core::model`], as far as the flags allow. The pointer is derived
/// from the `&mut M` the model handed to its hook, which is not used until
/// the callback returns; the layer clears this before that.
#[derive(Debug)]
pub struct Stepped<M> {
    pub model: *mut M,
    pub get_allowed: bool,
    pub set_requested: bool,
}

// SAFETY: `Stepped` exists only inside one call on the instance, on the
// thread of that call (see the type's documentation).
unsafe impl<M: Send> Send for Stepped<M> {}

/// The state of one instance that both standards share.
#[repr(C)]
pub struct Core<S: Standard, M: FmiModel> {
    /// First field: checked on every call to reject pointers that are not
    /// live instances of this layer (cleared on drop).
    magic: u64,
    pub state: S::State,
    pub kind: FmuKind,
    pub log: Logger<S>,
    /// The model; while `stepped` is set, a placeholder (`M::new()`).
    pub model: M,
    pub stop_time: Option<f64>,
    pub fmu_states: Registry<S::State, M>,
    /// Strings returned by fmiXGetString: valid until the next one.
    pub strings: Vec<CString>,
    /// The resource location (FMI 2.0) or path (FMI 3.0) of the instantiation.
    pub resources: Option<CString>,
    pub stepped: Option<Stepped<M>>,
}

/// A layer's instance type: `#[repr(C)]` with its [`Core`] as the first
/// field, so that the first `u64` of an instance is the magic.
///
/// # Safety
/// The implementing type is `#[repr(C)]` and its first field is the `Core`
/// that `core` returns.
pub unsafe trait Layer: Sized + 'static {
    type Std: Standard;
    type Model: FmiModel;
    fn core(&self) -> &Core<Self::Std, Self::Model>;
    fn core_mut(&mut self) -> &mut Core<Self::Std, Self::Model>;
}

impl<S: Standard, M: FmiModel> Drop for Core<S, M> {
    fn drop(&mut self) {
        // Volatile: a plain store to memory about to be freed may be elided.
        // SAFETY: `self.magic` is a valid, aligned u64.
        unsafe { std::ptr::write_volatile(&mut self.magic, 0) };
    }
}

impl<S: Standard, M: FmiModel> fmt::Debug for Core<S, M> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.log.instance_name())
            .field("state", &self.state)
            .field("kind", &self.kind)
            .finish_non_exhaustive()
    }
}

/// The instance name: non-NULL and not blank.
pub fn check_name(instance_name: Option<&CStr>) -> Result<(), String> {
    match instance_name {
        None => Err("instanceName is NULL".into()),
        Some(n) if n.to_bytes().iter().all(u8::is_ascii_whitespace) => {
            Err("instanceName is empty (the standard asks for a non-blank name)".into())
        }
        Some(_) => Ok(()),
    }
}

/// The instance name for messages (`(NULL)` for none).
#[must_use]
pub fn name_or_null(instance_name: Option<&CStr>) -> CString {
    instance_name.map_or_else(|| c"(NULL)".to_owned(), CStr::to_owned)
}

impl<S: Standard, M: FmiModel> Core<S, M> {
    /// The GUID / instantiation token: the model's.
    pub fn check_token(token: Option<&CStr>) -> Result<(), String> {
        match token {
            None => Err(format!("{} is NULL", S::TOKEN)),
            Some(g) if g.to_bytes() != M::GUID.as_bytes() => Err(format!(
                "{} \"{}\" does not match {} \"{}\" (modelDescription.xml and binary differ)",
                S::TOKEN,
                sanitize(&g.to_string_lossy()),
                S::TOKEN_OF,
                M::GUID
            )),
            Some(_) => Ok(()),
        }
    }

    /// A new instance of `kind` with `model` (from [`Self::fresh_model`]),
    /// in Instantiated.
    #[must_use]
    pub fn new(kind: FmuKind, log: Logger<S>, model: M, resources: Option<&CStr>) -> Self {
        Self {
            magic: S::INSTANCE_MAGIC,
            state: S::INSTANTIATED,
            kind,
            log,
            model,
            stop_time: None,
            fmu_states: Registry::default(),
            strings: Vec::new(),
            resources: resources.map(CStr::to_owned),
            stepped: None,
        }
    }

    /// A model at its start values for an instance of type `kind`.
    pub fn fresh_model(kind: FmuKind) -> Result<M, ModelError> {
        let mut m = M::new();
        if kind == FmuKind::ModelExchange {
            m.enter_model_exchange()?;
        }
        Ok(m)
    }

    /// Is this a live instance of this layer? (`magic` of a pointer from C.)
    #[must_use]
    pub fn is_live(&self) -> bool {
        self.magic == S::INSTANCE_MAGIC
    }

    /// The interface of this instance.
    #[must_use]
    pub fn kind(&self) -> FmuKind {
        self.kind
    }

    #[must_use]
    pub fn state(&self) -> S::State {
        self.state
    }

    /// The model (outside a step's callback).
    #[must_use]
    pub fn model(&self) -> &M {
        &self.model
    }

    #[must_use]
    pub fn logger(&self) -> &Logger<S> {
        &self.log
    }

    /// Number of FMU states not yet freed.
    #[must_use]
    pub fn live_fmu_states(&self) -> usize {
        self.fmu_states.len()
    }

    /// The resource location / path given at instantiation.
    #[must_use]
    pub fn resources(&self) -> Option<&CStr> {
        self.resources.as_deref()
    }
}
