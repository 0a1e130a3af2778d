//! The FMI 3.0 layer's FMU-state format: [`fmi_core::snapshot`] (registry of
//! handles, byte format, checksum) behind this layer's own magic bytes (a
//! serialized FMI 2.0 state never restores into an FMI 3.0 instance, nor the
//! reverse), with the calling-sequence states a saved state may be in.

use crate::standard::Fmi3;
use crate::state::ModelState;
pub use fmi_core::snapshot::{fnv1a64, FORMAT_VERSION};
use fmi_layer_core::Standard;

/// The magic bytes of a serialized FMI 3.0 FMU state of this layer.
pub const MAGIC: [u8; 8] = *b"PV3FMUS1";

/// A snapshot claiming a state an FMU state is never saved in is corrupt
/// (`Standard::NEVER_SAVED` of [`Fmi3`]).
pub fn check_saved_state(s: &ModelState) -> Result<(), String> {
    Fmi3::check_saved_state(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magic_differs_from_the_fmi2_layer_and_settable_states_pass() {
        assert_ne!(&MAGIC, b"PVFMUST1");
        for s in ModelState::ALL {
            let settable = crate::state::allowed(crate::state::Call::GetFMUState, s);
            assert_eq!(check_saved_state(&s).is_ok(), settable, "{s}");
        }
    }
}
