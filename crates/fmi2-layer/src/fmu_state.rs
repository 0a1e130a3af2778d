//! The FMI 2.0 layer's FMU-state format: [`fmi_core::snapshot`] (registry of
//! handles, byte format, checksum) behind this layer's magic bytes, with the
//! calling-sequence states a saved state may be in (the calls themselves are
//! `fmi_layer_core`'s).

use crate::standard::Fmi2;
use crate::state::ModelState;
pub use fmi_core::snapshot::{fnv1a64, FORMAT_VERSION};
use fmi_layer_core::Standard;

/// The magic bytes of a serialized FMI 2.0 FMU state of this layer.
pub const MAGIC: [u8; 8] = *b"PVFMUST1";

/// A snapshot claiming a state an FMU state is never saved in is corrupt
/// (`Standard::NEVER_SAVED` of [`Fmi2`]).
pub fn check_saved_state(s: &ModelState) -> Result<(), String> {
    Fmi2::check_saved_state(s)
}
