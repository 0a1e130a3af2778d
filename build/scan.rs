//! Reads the model's defaults from its Rust source, without a Rust parser:
//! the `params_table! { name = default, "unit", tunable, "description"; ... }`
//! invocation of `src/model/params.rs` (which generates `PARAM_SPECS`) and the
//! `Self { av: .., Qp: .., Pt: .. }` of `impl Default for Inputs` in
//! `src/model/state.rs`. A format this scanner does not understand is a build
//! error that says where it looked, never a silent pass.

/// One entry of `PARAM_SPECS`, as written in the source.
#[derive(Debug, Clone)]
pub struct SpecEntry {
    pub name: String,
    pub default: f64,
    pub unit: String,
    pub tunable: bool,
}

/// Removes `//` comments (outside string literals).
fn strip_comments(src: &str) -> String {
    let mut out = String::with_capacity(src.len());
    for line in src.lines() {
        let mut in_str = false;
        let mut escaped = false;
        let mut cut = line.len();
        let b = line.as_bytes();
        for i in 0..b.len() {
            let c = b[i];
            if in_str {
                if escaped {
                    escaped = false;
                } else if c == b'\\' {
                    escaped = true;
                } else if c == b'"' {
                    in_str = false;
                }
            } else if c == b'"' {
                in_str = true;
            } else if c == b'/' && i + 1 < b.len() && b[i + 1] == b'/' {
                cut = i;
                break;
            }
        }
        out.push_str(&line[..cut]);
        out.push('\n');
    }
    out
}

/// The text between the `{` after `start` and its matching `}` (string-literal aware).
fn braced_block<'a>(src: &'a str, start: usize, what: &str) -> Result<&'a str, String> {
    let open = src[start..]
        .find('{')
        .ok_or_else(|| format!("{what}: no '{{' found"))?
        + start;
    let b = src.as_bytes();
    let (mut depth, mut in_str, mut escaped) = (0usize, false, false);
    for i in open..b.len() {
        let c = b[i];
        if in_str {
            if escaped {
                escaped = false;
            } else if c == b'\\' {
                escaped = true;
            } else if c == b'"' {
                in_str = false;
            }
            continue;
        }
        match c {
            b'"' => in_str = true,
            b'{' => depth += 1,
            b'}' => {
                depth -= 1;
                if depth == 0 {
                    return Ok(&src[open + 1..i]);
                }
            }
            _ => {}
        }
    }
    Err(format!("{what}: unbalanced braces"))
}

/// Splits `s` at top-level `sep` (outside string literals and brackets).
fn split_top(s: &str, sep: u8) -> Vec<&str> {
    let b = s.as_bytes();
    let (mut parts, mut from) = (Vec::new(), 0);
    let (mut depth, mut in_str, mut escaped) = (0i32, false, false);
    for i in 0..b.len() {
        let c = b[i];
        if in_str {
            if escaped {
                escaped = false;
            } else if c == b'\\' {
                escaped = true;
            } else if c == b'"' {
                in_str = false;
            }
            continue;
        }
        match c {
            b'"' => in_str = true,
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' => depth -= 1,
            _ if c == sep && depth == 0 => {
                parts.push(&s[from..i]);
                from = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&s[from..]);
    parts
}

/// A plain string literal `"..."` without escapes.
fn string_literal(s: &str) -> Option<String> {
    let s = s.trim();
    let inner = s.strip_prefix('"')?.strip_suffix('"')?;
    (!inner.contains('\\') && !inner.contains('"')).then(|| inner.to_string())
}

/// A constant of `std::f64::consts` by name (`FRAC_PI_4`, `std::f64::consts::PI`, ...).
fn std_const(s: &str) -> Option<f64> {
    use std::f64::consts as c;
    let name = [
        "std::f64::consts::",
        "core::f64::consts::",
        "f64::consts::",
        "consts::",
    ]
    .iter()
    .find_map(|p| s.strip_prefix(p))
    .unwrap_or(s);
    Some(match name {
        "PI" => c::PI,
        "TAU" => c::TAU,
        "E" => c::E,
        "FRAC_PI_2" => c::FRAC_PI_2,
        "FRAC_PI_3" => c::FRAC_PI_3,
        "FRAC_PI_4" => c::FRAC_PI_4,
        "FRAC_PI_6" => c::FRAC_PI_6,
        "FRAC_PI_8" => c::FRAC_PI_8,
        "FRAC_1_PI" => c::FRAC_1_PI,
        "FRAC_2_PI" => c::FRAC_2_PI,
        "SQRT_2" => c::SQRT_2,
        "FRAC_1_SQRT_2" => c::FRAC_1_SQRT_2,
        "LN_2" => c::LN_2,
        "LN_10" => c::LN_10,
        _ => return None,
    })
}

/// A default as `params.rs` may write it: a float literal (`870.0`, `32e-6`,
/// `1_000.0`, `5000.0_f64`) or a `std::f64::consts` constant (`FRAC_PI_4`).
pub fn float_literal(s: &str) -> Option<f64> {
    if let Some(v) = std_const(s.trim()) {
        return Some(v);
    }
    let t: String = s.trim().chars().filter(|&c| c != '_').collect();
    let t = t.strip_suffix("f64").unwrap_or(&t);
    if t.is_empty()
        || !t
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '-' | '+'))
    {
        return None;
    }
    t.parse::<f64>().ok().filter(|v| v.is_finite())
}

fn is_ident(s: &str) -> bool {
    let mut c = s.chars();
    matches!(c.next(), Some(ch) if ch.is_ascii_alphabetic() || ch == '_')
        && c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
}

/// The entries of the `params_table!` invocation in `params.rs` source.
pub fn param_specs(src: &str, file: &str) -> Result<Vec<SpecEntry>, String> {
    let src = strip_comments(src);
    let what = format!("{file}: the `params_table! {{ ... }}` invocation");
    let start = src
        .match_indices("params_table!")
        .map(|(i, _)| i)
        .find(|&i| !src[..i].trim_end().ends_with("macro_rules!"))
        .ok_or_else(|| format!("{what} was not found"))?;
    let block = braced_block(&src, start, &what)?;
    let mut out = Vec::new();
    for entry in split_top(block, b';') {
        let entry = entry.trim();
        if entry.is_empty() {
            continue;
        }
        let bad = |why: &str| {
            format!(
                "{what}: cannot read the entry `{entry}` ({why}); expected \
                 `name = <float literal | FRAC_PI_4 ...>, \"unit\", true|false, \"description\";`"
            )
        };
        let fields = split_top(entry, b',');
        if fields.len() != 4 {
            return Err(bad("not 4 comma-separated fields"));
        }
        let (name, default) = fields[0].split_once('=').ok_or_else(|| bad("no `=`"))?;
        let name = name.trim();
        if !is_ident(name) {
            return Err(bad("the name is not an identifier"));
        }
        let default =
            float_literal(default).ok_or_else(|| bad("the default is not a float literal"))?;
        let unit = string_literal(fields[1])
            .ok_or_else(|| bad("the unit is not a plain string literal"))?;
        let tunable = match fields[2].trim() {
            "true" => true,
            "false" => false,
            _ => return Err(bad("tunable is not `true` or `false`")),
        };
        string_literal(fields[3])
            .ok_or_else(|| bad("the description is not a plain string literal"))?;
        out.push(SpecEntry {
            name: name.to_string(),
            default,
            unit,
            tunable,
        });
    }
    if out.is_empty() {
        return Err(format!("{what} has no entries"));
    }
    Ok(out)
}

/// `(name, value)` of the `Self { .. }` in `impl Default for Inputs` of `state.rs` source.
pub fn input_defaults(src: &str, file: &str) -> Result<Vec<(String, f64)>, String> {
    let src = strip_comments(src);
    let what = format!("{file}: `impl Default for Inputs {{ fn default() -> Self {{ Self {{ av: .., Qp: .., Pt: .. }} }} }}`");
    let start = src
        .find("impl Default for Inputs")
        .ok_or_else(|| format!("{what} was not found"))?;
    let imp = braced_block(&src, start, &what)?;
    let f = imp
        .find("fn default")
        .ok_or_else(|| format!("{what}: no `fn default`"))?;
    let body = braced_block(imp, f, &what)?;
    let at = body
        .find("Self {")
        .or_else(|| body.find("Inputs {"))
        .ok_or_else(|| format!("{what}: no `Self {{`"))?;
    let fields = braced_block(body, at, &what)?;
    let mut out = Vec::new();
    for f in split_top(fields, b',') {
        let f = f.trim();
        if f.is_empty() {
            continue;
        }
        let (name, value) = f
            .split_once(':')
            .ok_or_else(|| format!("{what}: cannot read `{f}`"))?;
        let value = float_literal(value)
            .ok_or_else(|| format!("{what}: `{f}` is not `name: <float literal>`"))?;
        out.push((name.trim().to_string(), value));
    }
    Ok(out)
}
