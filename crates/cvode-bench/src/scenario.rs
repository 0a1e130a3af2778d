//! The scenarios the bench runs: the project's S1 and S3 schedules (`valve::scenario`) with
//! the inputs held over each 1 ms communication step, at the default setting and at the
//! data sheet's p-Q settings (`valve::datasheet::Config::default().pq_settings`), each set
//! through the FMU's tunable `p_set`, as the data sheet sets it.

use valve::datasheet::{Config, BAR};
use valve::model::{Inputs, ParamValues};
use valve::scenario::{s1_inputs, s3_inputs, S1_END};

/// The communication step [s].
pub const DT: f64 = 1e-3;

/// One scenario: a schedule, its end, and the set pressure `p_set` [Pa] (None: the FMU's).
#[derive(Clone, Debug)]
pub struct Scenario {
    pub name: String,
    pub schedule: fn(f64) -> Inputs,
    pub t_end: f64,
    pub p_set: Option<f64>,
}

impl Scenario {
    /// The inputs `[av, Qp, Pt]` the master sets at `t` (and holds over the step).
    #[must_use]
    pub fn inputs(&self, t: f64) -> [f64; 3] {
        let u = (self.schedule)(t);
        [u.av, u.Qp, u.Pt]
    }

    /// Communication steps from 0 to `t_end`; the points are `k * DT` (never accumulated).
    #[must_use]
    pub fn n_steps(&self) -> usize {
        (self.t_end / DT).round() as usize
    }
}

/// S1 at the default setting (100 bar), S1 at each other data-sheet setting, S3, all to
/// `t_end` (S1's own 1.5 s in the full mode).
#[must_use]
pub fn all(t_end: f64) -> Vec<Scenario> {
    let mut out = vec![Scenario {
        name: "S1".into(),
        schedule: s1_inputs,
        t_end,
        p_set: None,
    }];
    let defaults = ParamValues::default();
    for setting in Config::default().pq_settings {
        let bar = setting / BAR;
        if (defaults.p_set - setting).abs() < 0.5 * BAR {
            continue; // the default setting (100 bar): S1 itself
        }
        out.push(Scenario {
            name: format!("S1 {bar:.0} bar"),
            schedule: s1_inputs,
            t_end,
            p_set: Some(setting),
        });
    }
    out.push(Scenario {
        name: "S3".into(),
        schedule: s3_inputs,
        t_end,
        p_set: None,
    });
    out
}

/// The full mode's end time [s].
pub const FULL_END: f64 = S1_END;
