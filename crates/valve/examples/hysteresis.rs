//! The hysteresis a user measures (docs/model.md section 10) against the static
//! figure, at the data sheet's settings and ramp durations: `cargo run --release -p
//! valve --example hysteresis [T ...]` (default 2 20 200 s); each line the setting,
//! `T`, the measured and static figures, their relative difference, the steps taken
//! and the wall time of the ramp. The settings are set pressures `p_set`, or with
//! `SETTING=screw` the data sheet's `ky yo / aP0`; `PV_<name>=value` overrides a
//! parameter (e.g. `PV_fc=0`: no friction).

use std::time::Instant;
use valve::datasheet::{hysteresis, set_pressure};
use valve::model::{ParamValues, Params};

fn main() {
    let ts: Vec<f64> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let ts = if ts.is_empty() {
        vec![2.0, 20.0, 200.0]
    } else {
        ts
    };
    for setting in [50.0, 100.0, 200.0, 315.0] {
        let mut v = ParamValues::default();
        for (name, val) in std::env::vars() {
            if let Some(n) = name.strip_prefix("PV_") {
                v.set(n, val.parse().expect("a number"))
                    .expect("a parameter");
            }
        }
        // the data sheet's settings `ky yo / aP0` with SETTING=screw, else p_set
        let v = if std::env::var("SETTING").is_ok_and(|s| s == "screw") {
            ParamValues {
                yo: valve::datasheet::SetBy::PilotBalance
                    .yo(&v, setting * 1e5)
                    .expect("a pilot balance"),
                ..v
            }
        } else {
            set_pressure::at(&v, setting * 1e5).expect("yo solved")
        };
        let p = Params::new(v).expect("valid parameters");
        for &t in &ts {
            let start = Instant::now();
            match hysteresis::ramp(&p, t) {
                Ok(h) => println!(
                    "{setting:5.0} bar  T {t:6.1} s  ramp {:.4} bar  static {:.4} bar  ({:+.1} %)  steps {} ({} rejected)  {:.3} s",
                    h.measured() / 1e5,
                    h.static_figure() / 1e5,
                    100.0 * h.relative_error(),
                    h.steps,
                    h.rejected,
                    start.elapsed().as_secs_f64()
                ),
                Err(e) => println!("{setting:5.0} bar  T {t:6.1} s  failed: {e}"),
            }
        }
    }
}
