//! The table of docs/DATASHEET.md (the default valve's data sheet) is the computed data
//! sheet, to the digits printed: every number of each row's value cell, in order, against the figure it names. These are regression pins of the
//! document (the figures are the project's own model); the design targets they show are held
//! with their margins by `targets.rs`, and the engine by the independent routes of the
//! other files here.

use super::common::{sheet, BAR, LPM};

const DOC: &str = include_str!("../../../../docs/DATASHEET.md");

/// The numbers of the value cell of the document's row starting with `| <label>`.
fn row(label: &str) -> Vec<String> {
    let line = DOC
        .lines()
        .find(|l| l.starts_with(&format!("| {label}")))
        .unwrap_or_else(|| panic!("docs/DATASHEET.md has no row {label:?}"));
    let cell = line.split('|').nth(2).expect("a value cell");
    let mut out = Vec::new();
    let mut cur = String::new();
    for ch in cell.chars().chain(std::iter::once(' ')) {
        if ch.is_ascii_digit() || (ch == '.' && !cur.is_empty()) {
            cur.push(ch);
        } else if !cur.is_empty() {
            out.push(cur.trim_end_matches('.').to_string());
            cur.clear();
        }
    }
    out
}

/// `x` printed with as many decimals as `shown` has.
fn as_shown(x: f64, shown: &str) -> String {
    let decimals = shown.split('.').nth(1).map_or(0, str::len);
    format!("{x:.decimals$}")
}

fn check(label: &str, figures: &[f64]) {
    let shown = row(label);
    assert_eq!(
        shown.len(),
        figures.len(),
        "{label}: document numbers {shown:?}"
    );
    for (s, &x) in shown.iter().zip(figures) {
        assert_eq!(
            &as_shown(x, s),
            s,
            "{label}: docs/DATASHEET.md says {s}, the data sheet {x}"
        );
    }
}

#[test]
fn the_readme_data_sheet_table_is_the_computed_data_sheet() {
    let s = sheet();
    let settings = [50.0, 100.0, 200.0, 315.0];
    let at = |b: f64| s.at_setting(b * BAR).expect("setting");
    let mut ovr: Vec<f64> = settings
        .iter()
        .map(|&b| 100.0 * at(b).override_())
        .collect();
    ovr.extend(settings);
    check("override: P(120 L/min) - p_set", &ovr);

    let p = s.t3_worst().expect("stability grid");
    let w = p.worst().expect("a mode");
    let decayed = s.nonlinear.iter().filter(|c| c.decayed).count() as f64;
    let n = s.nonlinear.len() as f64;
    check(
        "least damping ratio",
        &[w.zeta, w.freq, p.setting / BAR, p.Qp / LPM, decayed, n],
    );

    let t1 = s.s1.as_ref().expect("S1");
    assert!(
        t1.pilot_first(),
        "docs/DATASHEET.md: the pilot lifts first in S1"
    );
    check(
        "S1 (30 L/min",
        &[
            t1.pilot_lead().abs() * 1e3,
            t1.p_open / BAR,
            t1.p_steady / BAR,
            t1.p_peak / BAR,
            100.0 * t1.overshoot,
            2.0,
            t1.settle_after_shut.abs() * 1e3,
        ],
    );
    // Settled before the closing ramp ends reads "before", after it "after".
    let word = if t1.settle_after_shut < 0.0 {
        "before the DCV"
    } else {
        "after the DCV"
    };
    assert!(
        DOC.lines()
            .any(|l| l.starts_with("| S1 (30 L/min") && l.contains(word)),
        "docs/DATASHEET.md's S1 row should say {word:?}"
    );
    let t3 = s.s3.as_ref().expect("S3 computed").as_ref().expect("S3");
    assert!(
        !t3.pilot_first(),
        "docs/DATASHEET.md: the main stage lifts first in S3"
    );
    check(
        "S3 (the DCV shut",
        &[
            t3.p_peak / BAR,
            100.0 * t3.overshoot,
            t3.settle_after_shut * 1e3,
        ],
    );

    let mut hyst: Vec<f64> = settings
        .iter()
        .map(|&b| at(b).hysteresis().0 / BAR)
        .collect();
    hyst.extend(settings);
    check("hysteresis (rising - falling", &hyst);
}
