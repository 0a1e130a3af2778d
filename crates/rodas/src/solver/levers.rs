//! Switches that turn a speed-up off at run time, for measuring each one side by
//! side with the code without it in one process (`--features levers`, bench
//! builds only). Without the feature every switch is a constant `false`: the
//! optimised code, nothing read at run time.

/// The valve simulator steps past communication points and interpolates.
pub const STEP_PAST: u32 = 1;
/// The dense output is computed only for the last step of a call.
pub const LAZY_DENSE: u32 = 2;
/// A step past a dense grid of targets may be shortened to the size whose
/// predicted error is small (else only the natural step goes past).
pub const SHORTENED_PAST: u32 = 4;
/// The valve simulator integrates with Rodas4 (off: with Rodas5P, for measuring the
/// two side by side; Rodas5P was no faster at matched accuracy, so Rodas4 stays).
pub const RODAS4: u32 = 8;

/// Not yet read from the environment.
#[cfg(feature = "levers")]
const UNSET: u32 = u32::MAX;

#[cfg(feature = "levers")]
static OFF: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(UNSET);

/// Whether the speed-up `bit` is switched off: by [`set_off`], or else by the
/// environment variable `RODAS_LEVERS_OFF` (a decimal mask, read once; so that a
/// benchmark can switch them in a loaded FMU binary).
#[inline(always)]
#[must_use]
pub fn off(bit: u32) -> bool {
    #[cfg(feature = "levers")]
    {
        use std::sync::atomic::Ordering::Relaxed;
        let mut m = OFF.load(Relaxed);
        if m == UNSET {
            m = std::env::var("RODAS_LEVERS_OFF")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(0);
            OFF.store(m, Relaxed);
        }
        m & bit != 0
    }
    #[cfg(not(feature = "levers"))]
    {
        let _ = bit;
        false
    }
}

/// Switch off the speed-ups in `mask` (all others on). No effect without the feature.
pub fn set_off(mask: u32) {
    #[cfg(feature = "levers")]
    OFF.store(mask, std::sync::atomic::Ordering::Relaxed);
    #[cfg(not(feature = "levers"))]
    let _ = mask;
}
