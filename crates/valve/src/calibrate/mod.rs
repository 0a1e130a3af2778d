//! Calibration of the valve to a catalogue curve: the free parameters fitted,
//! within the physical ranges of a size-10 valve, to the pressure-flow points of
//! one or several settings, rising and falling branches where given
//! (`scenarios calibrate --curve FILE.csv --out DIR [--free NAME,...]`).
//!
//! - [`curve`]: the CSV file of points (`Q_lpm`, `p_bar`, optional `setting_bar`, `branch`).
//! - [`space`]: which parameters may be fitted, their search bounds (the data sheet's
//!   T7 ranges) and the coordinates of the fit; the default free set.
//! - [`fit`]: the model of each point (steady states, each setting's `yo` solved from
//!   its `p_set`), Levenberg-Marquardt, and what the curve determines.
//! - [`report`]: the command's result: `fit.json`, the SSP parameter sets, the printed
//!   summary, the fitted valve's data sheet and its flags.
//! - [`ssv`]: the SSP 1.0 parameter values writer.

pub mod curve;
pub mod fit;
pub mod report;
pub mod space;
pub mod ssv;

pub use curve::{Curve, CurveError, Point};
pub use report::{calibrate, Fit};
