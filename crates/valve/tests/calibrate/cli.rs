//! `scenarios calibrate` as a user runs it: the files, their formats, the exit status.

use super::common::*;
use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;
use valve::datasheet::BAR;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("valve_calibrate_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("a temp dir");
    d
}

/// Runs the command; (exit code, stdout, stderr).
fn run(args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_scenarios"))
        .arg("calibrate")
        .args(args)
        .output()
        .expect("scenarios runs");
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// `--set` arguments that make the starting valve `truth()` but for `free`.
fn sets(free: &[&str]) -> Vec<String> {
    let s = start(free);
    ["d1", "d2", "kx", "ky", "Ds", "dm", "xoo", "fc"]
        .iter()
        .flat_map(|n| {
            [
                "--set".to_string(),
                format!("{n}={:e}", s.get(n).expect("a parameter")),
            ]
        })
        .collect()
}

/// The SSV's parameters: name -> value.
fn ssv_values(text: &str) -> Vec<(String, f64)> {
    text.split("<ssv:Parameter name=\"")
        .skip(1)
        .map(|t| {
            let name = t.split('"').next().expect("a name").to_string();
            let v = t
                .split("value=\"")
                .nth(1)
                .and_then(|x| x.split('"').next())
                .expect("a value");
            (name, v.parse().expect("a number"))
        })
        .collect()
}

#[test]
fn one_setting_writes_fit_json_and_fit_ssv() {
    let d = dir("one");
    let csv = d.join("curve.csv");
    std::fs::write(&csv, one_curve(&truth(), P160).to_csv()).expect("written");
    let out = d.join("out");
    let mut args = vec![
        "--curve".to_string(),
        csv.display().to_string(),
        "--out".into(),
        out.display().to_string(),
    ];
    args.extend(sets(&["xoo", "Ds"]));
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, stdout, stderr) = run(&a);
    assert!(code == 0 || code == 2, "exit {code}\n{stdout}\n{stderr}");
    assert!(stderr.contains("iteration"), "progress is shown:\n{stderr}");
    assert!(stdout.contains("wrote"), "{stdout}");
    let j: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("fit.json")).expect("fit.json"))
            .expect("JSON");
    let params = j["parameters"].as_object().expect("parameters");
    assert!(!params.contains_key("yo"), "never yo");
    for s in valve::model::PARAM_SPECS.iter().filter(|s| s.name != "yo") {
        assert!(params[s.name].is_number(), "{} in parameters", s.name);
    }
    let p_set = params["p_set"].as_f64().expect("p_set");
    assert!((p_set - P160).abs() < 0.2 * BAR, "p_set {p_set} Pa, SI");
    assert!(
        (params["Ds"].as_f64().expect("Ds") - 24e-3).abs() < 24e-3 * 0.05,
        "Ds in m"
    );
    assert_eq!(j["settings"][0]["setting_bar"], Value::Null);
    assert_eq!(j["settings"][0]["p_set"].as_f64(), Some(p_set));
    let pts = j["points"].as_array().expect("points");
    assert_eq!(pts.len(), FLOWS.len());
    for p in pts {
        let (m, d, r) = (
            p["model_bar"].as_f64().expect("m"),
            p["p_bar"].as_f64().expect("d"),
            p["residual_bar"].as_f64().expect("r"),
        );
        assert!(
            (r - (m - d)).abs() < 1e-9,
            "residual_bar = model - data: {p}"
        );
        assert_eq!(p["branch"], "rising");
        assert!(p["Q_lpm"].as_f64().expect("Q") >= 2.0);
    }
    assert!(j["determined"]
        .as_object()
        .expect("determined")
        .contains_key("p_set"));
    assert!(j["datasheet"]["settings"][0]["least_damping_ratio"].is_number());
    assert!(j["datasheet"]["s1"]["pilot_first"].is_boolean());
    // The same parameters in the SSV, to the last digit.
    let ssv = std::fs::read_to_string(out.join("fit.ssv")).expect("fit.ssv");
    assert!(ssv.contains("<ssv:ParameterSet version=\"1.0\""));
    let vals = ssv_values(&ssv);
    assert_eq!(vals.len(), params.len());
    for (n, v) in vals {
        assert_eq!(params[&n].as_f64(), Some(v), "{n}");
    }
}

#[test]
fn several_settings_write_one_ssv_each() {
    let d = dir("several");
    let csv = d.join("curve.csv");
    std::fs::write(
        &csv,
        several(&truth(), &[100.0 * BAR, 250.0 * BAR]).to_csv(),
    )
    .expect("written");
    let out = d.join("out");
    let mut args = vec![
        "--curve".to_string(),
        csv.display().to_string(),
        "--out".into(),
        out.display().to_string(),
        "--free".into(),
        "xoo,Ds".into(),
    ];
    args.extend(sets(&["xoo", "Ds"]));
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    let (code, stdout, stderr) = run(&a);
    assert!(code == 0 || code == 2, "exit {code}\n{stdout}\n{stderr}");
    let j: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("fit.json")).expect("fit.json"))
            .expect("JSON");
    assert_eq!(
        j["parameters"]["p_set"].as_f64(),
        Some(100e5),
        "p_set of the first setting"
    );
    for (k, (s, f)) in [(100.0, "fit_100bar.ssv"), (250.0, "fit_250bar.ssv")]
        .iter()
        .enumerate()
    {
        assert_eq!(j["settings"][k]["setting_bar"].as_f64(), Some(*s));
        let ssv = std::fs::read_to_string(out.join(f)).expect(f);
        let v = ssv_values(&ssv);
        let p = v.iter().find(|(n, _)| n == "p_set").expect("p_set").1;
        assert_eq!(p, s * 1e5);
    }
    assert!(!out.join("fit.ssv").exists());
}

#[test]
fn errors_are_messages_not_panics() {
    let d = dir("errors");
    let (code, _, e) = run(&[
        "--curve",
        d.join("missing.csv").to_str().expect("utf-8"),
        "--out",
        d.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 1);
    assert!(e.contains("missing.csv") && !e.contains("panicked"), "{e}");
    let csv = d.join("c.csv");
    std::fs::write(&csv, "Q_lpm,p_bar\n10,100\n").expect("written");
    let (code, _, e) = run(&[
        "--curve",
        csv.to_str().expect("utf-8"),
        "--out",
        d.to_str().expect("utf-8"),
        "--free",
        "yo",
    ]);
    assert_eq!(code, 1);
    assert!(e.contains("yo is calculated"), "{e}");
    let (code, _, e) = run(&["--curve", csv.to_str().expect("utf-8")]);
    assert_eq!(code, 1);
    assert!(e.contains("--out"), "{e}");
    // An impossible curve: written, flagged, exit status 2.
    std::fs::write(&csv, "Q_lpm,p_bar\n5,120\n40,114\n120,103\n").expect("written");
    let (code, out, e) = run(&[
        "--curve",
        csv.to_str().expect("utf-8"),
        "--out",
        d.join("o").to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 2, "{out}\n{e}");
    assert!(
        out.contains("!!! THE MODEL CANNOT PRODUCE THIS CURVE"),
        "{out}"
    );
    assert!(d.join("o/fit.json").exists());
}
