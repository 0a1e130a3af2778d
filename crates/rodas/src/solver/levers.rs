//! Switches that turn a speed-up off at run time, for measuring each one side by
//! side with the code without it in one process (`--features levers`, bench
//! builds only). Without the feature every switch is a constant `false`: the
//! optimised code, nothing read at run time.

/// The valve simulator steps past communication points and interpolates.
pub const STEP_PAST: u32 = 1;
/// The dense output is computed only for the last step of a call.
pub const LAZY_DENSE: u32 = 2;
/// Spare switches for experiments.
pub const EXP_A: u32 = 4;
pub const EXP_B: u32 = 8;

#[cfg(feature = "levers")]
static OFF: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);

/// Whether the speed-up `bit` is switched off.
#[inline(always)]
#[must_use]
pub fn off(bit: u32) -> bool {
    #[cfg(feature = "levers")]
    {
        OFF.load(std::sync::atomic::Ordering::Relaxed) & bit != 0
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
