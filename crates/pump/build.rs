//! Reads `pump_circuit/modelDescription.xml` (the pump FMU's, at the
//! workspace root), checks it against the FMI 2.0 rules and against the pump's
//! variable table `src/table.rs` (included here with
//! `fmi_md::declare_values!`), and writes the value-reference table
//! `src/fmu/md.rs` includes. The build fails, listing every problem, where the
//! XML and the table disagree.

use std::path::Path;

#[allow(dead_code, non_snake_case)]
mod table {
    use fmi_md::declare_values as named_values;
    include!("src/table.rs");
}

fn main() {
    println!("cargo:rerun-if-changed=src/table.rs");
    let declared = fmi_md::xml::Declared {
        params: table::PUMP_PARAM_SPECS(),
        inputs: table::PUMP_INPUT_SPECS(),
        outputs: table::OUTPUT_NAMES.to_vec(),
        states: Vec::new(),
        flags: Vec::new(),
        event_indicators: Vec::new(),
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let xml = root
        .canonicalize()
        .unwrap_or(root)
        .join("pump_circuit/modelDescription.xml");
    fmi_md::xml::generate_for_build(&xml, &declared, "pump_circuit");
}
