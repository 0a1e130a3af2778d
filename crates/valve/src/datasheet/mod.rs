//! The valve's data sheet, computed from the model itself: what a valve maker
//! prints for a pressure relief valve, and what the default parameters are
//! judged by.
//!
//! - [`equilibrium`]: steady states with the DCV closed (`vx = vy = 0`) on the
//!   rising or falling friction branch, by Newton with the exact Jacobian and
//!   continuation in the pump flow.
//! - [`characteristic`]: the static p-Q curves per setting, override, hysteresis,
//!   main-stage opening, pilot flow and main-stage lift at rated flow.
//! - [`hysteresis`]: the hysteresis of a flow ramp up and down through the
//!   integrator, against the static figure (rising minus falling equilibrium).
//! - [`stability`]: the least damping ratio and its frequency from the eigenvalues
//!   of the exact Jacobian, friction as modelled and removed, over settings x flows.
//! - [`nonlinear`]: a 1 % perturbation of a steady state simulated for 0.2 s:
//!   does it decay, or what limit cycle does it reach.
//! - [`dynamics`]: the S1 and S3 transients (DCV closing onto the valve): rise
//!   time, peak, overshoot, settling, which stage lifts first.
//! - [`sheet`]: the whole sheet ([`compute`]) on scoped threads; its printed
//!   summary (`summary.rs`); the `scenarios` subcommands (`cli.rs`).
//! - [`targets`]: the design targets the default set must meet, as margins.
//! - [`csv`]: the sheet as CSV files (units in every header).
//! - [`search`]: the reproducible search for a parameter set that meets the targets.
//!
//! Definitions: the **setting** is the static pilot
//! cracking pressure `ky yo / aP0 + Pt`; **override** is `P(120 L/min) - P(1 L/min)`
//! over the setting on the rising branch; the **damping ratio** of a steady state
//! is `-Re(l)/|l|` of its least damped eigenvalue `l` (an unstable real one counts
//! as -1).

pub mod characteristic;
mod cli;
pub mod csv;
pub mod dynamics;
pub mod equilibrium;
pub mod hysteresis;
pub mod nonlinear;
mod parallel;
pub mod search;
pub mod set_pressure;
pub mod sheet;
pub mod stability;
mod summary;
pub mod targets;
mod units;

pub use characteristic::{Characteristic, OperatingPoint};
pub use cli::{candidate_table, print_search, print_sheet};
pub use dynamics::Transient;
pub use equilibrium::{Branch, SetBy};
pub use nonlinear::NonlinearCheck;
pub use sheet::{compute, Config, DataSheet};
pub use stability::{Mode, StabilityPoint};
pub use targets::Targets;
pub use units::{bar, lpm, BAR, LPM};
