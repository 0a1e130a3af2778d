//! An SSP 1.0 parameter values file (`.ssv`, System Structure and
//! Parameterization, Modelica Association): the valve's parameters by the FMU's
//! names, each with its unit, the units defined by their SI base exponents (as in
//! the FMU's UnitDefinitions).

use std::fmt::Write as _;

/// The SI base exponents `(kg, m, s, rad)` of the parameters' units; `None` for a unit
/// this table does not know (a new unit in the parameter table must be added).
#[must_use]
pub fn base_exponents(unit: &str) -> Option<[i32; 4]> {
    Some(match unit {
        "1" => [0, 0, 0, 0],
        "rad" => [0, 0, 0, 1],
        "kg" => [1, 0, 0, 0],
        "m" => [0, 1, 0, 0],
        "m2" => [0, 2, 0, 0],
        "m3" => [0, 3, 0, 0],
        "kg/m3" => [1, -3, 0, 0],
        "m2/s" => [0, 2, -1, 0],
        "m/s" => [0, 1, -1, 0],
        "m3/s" => [0, 3, -1, 0],
        "Pa" => [1, -1, -2, 0],
        "N" => [1, 1, -2, 0],
        "N/m" => [1, 0, -2, 0],
        "N.s/m" => [1, 0, -1, 0],
        "m3/(s.Pa)" => [-1, 4, 1, 0],
        _ => return None,
    })
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The parameter set `name` with `description` and the values `(name, value [SI], unit)`.
#[must_use]
pub fn parameter_set(name: &str, description: &str, values: &[(&str, f64, &str)]) -> String {
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet version="1.0" name="{}"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  description="{}">
  <ssv:Parameters>
"#,
        esc(name),
        esc(description)
    );
    let mut units: Vec<&str> = Vec::new();
    for &(n, v, u) in values {
        // {:e} prints the shortest representation that reads back to the same f64.
        let _ = writeln!(
            s,
            r#"    <ssv:Parameter name="{}"><ssv:Real value="{v:e}" unit="{}"/></ssv:Parameter>"#,
            esc(n),
            esc(u)
        );
        if !units.contains(&u) {
            units.push(u);
        }
    }
    s.push_str("  </ssv:Parameters>\n  <ssv:Units>\n");
    for u in units {
        let base = base_exponents(u).map_or(String::new(), |e| {
            ["kg", "m", "s", "rad"]
                .iter()
                .zip(e)
                .filter(|(_, x)| *x != 0)
                .map(|(k, x)| format!(r#" {k}="{x}""#))
                .collect()
        });
        let _ = writeln!(
            s,
            r#"    <ssc:Unit name="{}"><ssc:BaseUnit{base}/></ssc:Unit>"#,
            esc(u)
        );
    }
    s.push_str("  </ssv:Units>\n</ssv:ParameterSet>\n");
    s
}
