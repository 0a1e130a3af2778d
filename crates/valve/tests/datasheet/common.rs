//! The data sheets under test, computed once per test run and shared.
#![allow(dead_code)]

use super::candidate::{candidate, first_set};
use std::sync::OnceLock;
use valve::datasheet::{compute, Config, DataSheet, SetBy};
use valve::model::Params;

/// The full data sheet of [`candidate`].
pub fn sheet() -> &'static DataSheet {
    static S: OnceLock<DataSheet> = OnceLock::new();
    S.get_or_init(|| compute(&params(), &Config::default()))
}

/// The data sheet of [`first_set`] without the finer map (its nonlinear checks
/// find limit cycles, which take long to simulate).
pub fn first_sheet() -> &'static DataSheet {
    static S: OnceLock<DataSheet> = OnceLock::new();
    S.get_or_init(|| {
        // The first set is a screw-set reference case: its settings are pilot balances.
        let cfg = Config {
            map_settings: Vec::new(),
            map_flows: Vec::new(),
            set_by: SetBy::PilotBalance,
            ..Config::default()
        };
        compute(&Params::new(first_set()).expect("valid"), &cfg)
    })
}

/// [`candidate`], validated.
pub fn params() -> Params {
    Params::new(candidate()).expect("the candidate set is valid")
}

/// One bar [Pa], one L/min [m3/s]: the library's.
pub use valve::datasheet::{BAR, LPM};
