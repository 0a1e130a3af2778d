//! Build script: reads the hand-kept `modelDescription/modelDescription.xml`
//! (quick-xml + serde), checks it against the FMI 2.0 rules and against the
//! model code, and generates `$OUT_DIR/model_description.rs` (the GUID, the
//! `VR_<name>` value references and the variable table `src/fmu/` uses).
//!
//! The build FAILS, listing every problem, if the XML and the model disagree:
//! a parameter in one but not the other, a start value or unit unlike the
//! code's (`PARAM_SPECS` in `src/model/params.rs`, `Inputs::default()` in
//! `src/model/state.rs`, both read from the source), a duplicate name or value
//! reference, a name not in MODEL.md, an illegal causality/variability/initial,
//! a missing unit or start, an incomplete ModelStructure, ...
//! What needs the compiled code (the true output dependencies, the parameter
//! ranges of `Params::new`) is checked by the unit tests in `src/fmu/`.

#[path = "build/check.rs"]
mod check;
#[path = "build/gen.rs"]
mod gen;
#[path = "build/md.rs"]
mod md;
#[path = "build/scan.rs"]
mod scan;

use std::path::Path;

const XML: &str = "modelDescription/modelDescription.xml";
const PARAMS_RS: &str = "src/model/params.rs";
const STATE_RS: &str = "src/model/state.rs";

fn read(path: &str) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("build.rs: cannot read {path}: {e}"))
}

fn fail(header: &str, problems: &[String]) -> ! {
    let mut msg = format!("\n{header} ({} problem(s)):\n", problems.len());
    for p in problems {
        msg.push_str("  - ");
        msg.push_str(p);
        msg.push('\n');
    }
    panic!("{msg}");
}

fn main() {
    for f in [XML, PARAMS_RS, STATE_RS] {
        println!("cargo:rerun-if-changed={f}");
    }
    let md: md::ModelDescription = quick_xml::de::from_str(&read(XML)).unwrap_or_else(|e| {
        panic!("build.rs: {XML} is not a readable FMI 2.0 model description: {e}")
    });
    let specs = scan::param_specs(&read(PARAMS_RS), PARAMS_RS).unwrap_or_else(|e| {
        fail(
            "build.rs cannot read the model's defaults from its source",
            &[e],
        )
    });
    let inputs = scan::input_defaults(&read(STATE_RS), STATE_RS).unwrap_or_else(|e| {
        fail(
            "build.rs cannot read the model's defaults from its source",
            &[e],
        )
    });
    let crate_name = std::env::var("CARGO_PKG_NAME").expect("cargo sets CARGO_PKG_NAME");
    let checked = check::check(&md, &specs, &inputs, &crate_name).unwrap_or_else(|p| {
        fail(
            &format!("{XML} breaks an FMI 2.0 rule or disagrees with the model code"),
            &p,
        )
    });
    let out = Path::new(&std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"))
        .join("model_description.rs");
    let code = gen::generate(&checked, XML);
    if std::fs::read_to_string(&out).ok().as_deref() != Some(code.as_str()) {
        std::fs::write(&out, code)
            .unwrap_or_else(|e| panic!("build.rs: cannot write {}: {e}", out.display()));
    }
}
