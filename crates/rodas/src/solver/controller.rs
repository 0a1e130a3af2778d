//! Step-size control: Gustafsson's predictive controller as in Hairer's `rodas.f`
//! (Hairer & Wanner II, section IV.8, (8.21)), safety 0.9, `h_new / h` in [0.2, 6].

use serde::{Deserialize, Serialize};

/// Safety factor.
const SAFE: f64 = 0.9;
/// Smallest `h / h_new` (largest growth 6).
const FAC_GROW: f64 = 1.0 / 6.0;
/// Largest `h / h_new` (largest shrink to 0.2).
const FAC_SHRINK: f64 = 5.0;
/// Smallest error remembered for the predictive formula.
const ERR_FLOOR: f64 = 1e-2;
/// Step reduction after a rejected first step (no history to trust).
const FIRST_REJECT: f64 = 0.1;
/// Step reduction after a non-finite or singular step.
pub(crate) const NONFINITE_REJECT: f64 = 0.25;

/// `err^(1/4)` (the 3rd-order embedded estimate of Rodas4) or `err^(1/5)` (the
/// 4th-order one of Rodas5P).
#[inline]
fn root(x: f64, fifth: bool) -> f64 {
    if fifth {
        x.powf(0.2)
    } else {
        x.sqrt().sqrt()
    }
}

/// Controller memory.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Controller {
    /// Last accepted (full) step [s]; 0 when there is no history.
    h_acc: f64,
    /// Its error norm (at least [`ERR_FLOOR`]).
    err_acc: f64,
    /// The last accepted step, full or landing [s], and its error norm as it was
    /// (no floor): for [`Controller::step_for_error`].
    h_raw: f64,
    err_raw: f64,
    /// The previous attempt was rejected.
    rejected: bool,
    /// No step accepted since construction or `restart`.
    first: bool,
    /// The error scales as `h^5` (Rodas5P), not `h^4`.
    fifth: bool,
}

impl Default for Controller {
    fn default() -> Self {
        Self {
            h_acc: 0.0,
            err_acc: ERR_FLOOR,
            h_raw: 0.0,
            err_raw: f64::INFINITY,
            rejected: false,
            first: true,
            fifth: false,
        }
    }
}

impl Controller {
    /// A controller for an error estimate of order `h^exponent` (4 or 5).
    pub(crate) fn for_exponent(exponent: u32) -> Self {
        Self {
            fifth: exponent == 5,
            ..Self::default()
        }
    }

    /// Forget the history (input jump).
    #[inline]
    pub(crate) fn reset(&mut self) {
        *self = Self {
            fifth: self.fifth,
            ..Self::default()
        };
    }

    #[inline]
    fn root(&self, x: f64) -> f64 {
        root(x, self.fifth)
    }

    /// Step `h` was accepted with error norm `err <= 1`: the next step size.
    #[inline]
    #[must_use]
    pub(crate) fn accept(&mut self, h: f64, err: f64) -> f64 {
        let mut fac = (self.root(err) / SAFE).clamp(FAC_GROW, FAC_SHRINK);
        if self.h_acc > 0.0 {
            let gus = (self.h_acc / h) * self.root(err * err / self.err_acc) / SAFE;
            fac = fac.max(gus.clamp(FAC_GROW, FAC_SHRINK));
        }
        let mut h_new = h / fac;
        if self.rejected {
            h_new = h_new.min(h);
        }
        self.h_acc = h;
        self.err_acc = err.max(ERR_FLOOR);
        (self.h_raw, self.err_raw) = (h, err);
        self.rejected = false;
        self.first = false;
        h_new
    }

    /// Step `h` was shortened from the natural step `h_natural` to land on `t_end`
    /// and accepted with error `err <= 1`. Landing must not shrink the natural
    /// step; only when the short step already used a sizeable part of the error
    /// budget (`err >= 0.01`, well above round-off) is its evidence used: the next
    /// step is then `min(h_natural, 0.9 h err^(-1/4))`, at least `0.2 h`. The
    /// predictive history is left as it was.
    #[inline]
    #[must_use]
    pub(crate) fn accept_landing(&mut self, h: f64, err: f64, h_natural: f64) -> f64 {
        let mut h_new = if err < ERR_FLOOR {
            h_natural
        } else {
            let predicted = h / (self.root(err) / SAFE);
            predicted.max(h / FAC_SHRINK).min(h_natural)
        };
        if self.rejected {
            h_new = h_new.min(h_natural);
        }
        (self.h_raw, self.err_raw) = (h, err);
        self.rejected = false;
        self.first = false;
        h_new
    }

    /// The largest step predicted to have an error norm of at most `err`, from the
    /// last accepted step, full or landing (`err ~ h^4` for the 3rd-order estimate,
    /// `h^5` for the 4th-order one):
    /// 0 without history (after a restart) or after a rejection.
    #[inline]
    #[must_use]
    pub(crate) fn step_for_error(&self, err: f64) -> f64 {
        if self.h_raw > 0.0 && !self.rejected {
            let r = self.root(err / self.err_raw);
            if r.is_nan() {
                0.0
            } else {
                self.h_raw * r
            }
        } else {
            0.0
        }
    }

    /// Step `h` failed the error test (`err > 1`): the step size to retry with.
    #[inline]
    #[must_use]
    pub(crate) fn reject(&mut self, h: f64, err: f64) -> f64 {
        self.rejected = true;
        if self.first {
            h * FIRST_REJECT
        } else {
            h / (self.root(err) / SAFE).clamp(FAC_GROW, FAC_SHRINK)
        }
    }

    /// Step `h` produced a non-finite value or a singular matrix.
    #[inline]
    #[must_use]
    pub(crate) fn reject_hard(&mut self, h: f64) -> f64 {
        self.rejected = true;
        h * NONFINITE_REJECT
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn growth_and_shrink_are_bounded() {
        let mut c = Controller::default();
        assert_eq!(c.accept(1.0, 0.0), 6.0);
        let h = c.reject(1.0, 1e30);
        assert!((h - 0.2).abs() < 1e-15, "{h}");
        // after a rejection the next accepted step may not grow
        assert!(c.accept(0.2, 1e-6) <= 0.2);
    }

    #[test]
    fn landing_keeps_the_natural_step_unless_the_error_says_otherwise() {
        let mut c = Controller::default();
        // a tiny landing step with a tiny error: the natural step survives
        assert_eq!(c.accept_landing(1e-5, 1e-3, 1e-2), 1e-2);
        assert_eq!(c.accept_landing(1e-5, 0.0, 1e-2), 1e-2);
        // a landing step whose error is already large: shrink to what it predicts
        let h = c.accept_landing(1e-5, 0.5, 1e-2);
        assert!(h > 1e-5 && h < 1.1e-5, "{h}");
        // the predictive history is untouched; the prediction sees the last step
        let d = Controller::default();
        assert_eq!((c.h_acc, c.err_acc), (d.h_acc, d.err_acc));
        assert!(!c.rejected && !c.first);
        assert_eq!((c.h_raw, c.err_raw), (1e-5, 0.5));
    }

    #[test]
    fn the_step_for_an_error_scales_with_its_fourth_root() {
        let mut c = Controller::default();
        assert_eq!(c.step_for_error(0.01), 0.0, "no history");
        let _ = c.accept(1e-3, 1e-4);
        let h = c.step_for_error(16e-4);
        assert!((h - 2e-3).abs() < 1e-15, "{h}");
        let _ = c.reject(1e-3, 2.0);
        assert_eq!(c.step_for_error(0.01), 0.0, "after a rejection");
        c.reset();
        assert_eq!(c.step_for_error(0.01), 0.0, "after a restart");
    }

    #[test]
    fn first_rejection_cuts_by_ten() {
        let mut c = Controller::default();
        assert_eq!(c.reject(1.0, 2.0), 0.1);
    }
}
