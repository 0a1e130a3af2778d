//! `cargo run --release -p fmu-packaging`: builds the `pilot_valve` cdylib in release and writes
//! `target/fmu/pilot_valve.fmu` (modelDescription.xml, binaries/linux64/pilot_valve.so,
//! documentation/index.html, model.png, reference results), with binaries/win64/pilot_valve.dll
//! and binaries/darwin64/pilot_valve.dylib (universal x86_64 + arm64) beside it; the FMI 3.0
//! edition `target/fmu/fmi3/pilot_valve.fmu` (`fmi3`, binaries for x86_64-linux,
//! x86_64-windows, aarch64-linux, x86_64-darwin, aarch64-darwin, terminalsAndIcons/icon.png,
//! reference results from its x86_64-linux binary: `reference3`); the pump FMU (`pump`,
//! linux64, win64, darwin64). Binary-only FMUs: no
//! sources/. Then the S1 cross-check folder and circuit.ssp (deliver.rs). Which platforms:
//! `platforms.rs` (`FMU_PLATFORMS=linux64` or `-- --platforms linux64`). Which cargo profile:
//! release, or `FMU_PROFILE` (`profile_args`).

mod archive;
mod csv;
mod darwin;
mod datasheet;
mod deliver;
mod dl;
mod doc;
mod fmi3;
mod guide;
mod heatmap;
mod host;
mod host3;
mod icon;
mod macho;
mod model;
mod model3;
mod platforms;
mod plot;
mod pump;
mod reference;
mod reference3;
mod ssp;
mod variables;

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::Instant;

/// The scenario runner's source (the plots of the documentation come from it).
const SCENARIOS_RS: &str = "crates/valve/src/bin/scenarios.rs";

/// An error message for the user; every step maps its failure to one.
type Res<T> = Result<T, String>;

fn step(msg: &str) {
    println!("[fmu-packaging] {msg}");
}

/// The workspace root: the parent of this crate's manifest directory.
fn workspace_root() -> Res<PathBuf> {
    let manifest = env!("CARGO_MANIFEST_DIR");
    let root = Path::new(manifest)
        .parent()
        .ok_or_else(|| format!("{manifest} has no parent directory"))?;
    let root = root
        .canonicalize()
        .map_err(|e| format!("cannot resolve workspace root {}: {e}", root.display()))?;
    let manifest = root.join("Cargo.toml");
    let text = fs::read_to_string(&manifest)
        .map_err(|e| format!("cannot read {}: {e}", manifest.display()))?;
    if !text.contains("name = \"pilot_valve\"") {
        return Err(format!(
            "{} is not the pilot_valve workspace manifest",
            manifest.display()
        ));
    }
    Ok(root)
}

/// `$CARGO_TARGET_DIR` (relative to the root) or `<root>/target`.
fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => root.join(d),
        _ => root.join("target"),
    }
}

/// The cargo profile the binaries and the scenario runner are built with: `release` (what a
/// release ships), or the one `FMU_PROFILE` names, e.g. `quick` (scripts/quick-test.sh: no LTO,
/// incremental) for a fast rebuild while iterating. `--release` when unset, so the commands
/// are the ones they always were.
fn profile_args() -> Vec<String> {
    match std::env::var("FMU_PROFILE") {
        Ok(p) if !p.is_empty() && p != "release" => vec!["--profile".into(), p],
        _ => vec!["--release".into()],
    }
}

/// The folder of [`profile_args`]'s profile under a target directory (`dev` writes `debug/`).
fn profile_dir() -> String {
    match std::env::var("FMU_PROFILE") {
        Ok(p) if p == "dev" => "debug".into(),
        Ok(p) if !p.is_empty() => p,
        _ => "release".into(),
    }
}

fn cargo(root: &Path, args: &[&str]) -> Res<()> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    step(&format!("{cargo} {}", args.join(" ")));
    let status = Command::new(&cargo)
        .args(args)
        .current_dir(root)
        .status()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!("`{cargo} {}` failed ({status})", args.join(" ")));
    }
    Ok(())
}

fn read(path: &Path) -> Res<Vec<u8>> {
    fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// Runs `scenarios s1 --csv` and reads its CSV, or says why there are no plots.
fn s1_scenario(root: &Path, target: &Path, fmu_dir: &Path) -> Res<doc::Scenario> {
    let exe = target.join(profile_dir()).join("scenarios");
    if !root.join(SCENARIOS_RS).exists() || !exe.exists() {
        let why = format!(
            "the scenario runner {} was not available when this FMU was packaged",
            exe.display()
        );
        step(&format!(
            "warning: {why}; the documentation says so instead of showing plots"
        ));
        return Ok(doc::Scenario::Missing(why));
    }
    let csv = fmu_dir.join("s1-doc.csv");
    step(&format!("{} s1 --csv {}", exe.display(), csv.display()));
    let out = Command::new(&exe)
        .args(["s1", "--csv"])
        .arg(&csv)
        .current_dir(root)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    if !out.status.success() {
        return Err(format!(
            "`{} s1 --csv` failed ({}):\n{}",
            exe.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let text =
        fs::read_to_string(&csv).map_err(|e| format!("cannot read {}: {e}", csv.display()))?;
    let table = plot::Table::parse(&text).map_err(|e| format!("{}: {e}", csv.display()))?;
    let _ = fs::remove_file(&csv);
    // The runner's figures without its "wrote FILE" line (a path of this build machine).
    let figures = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter(|l| !l.starts_with("wrote "))
        .collect::<Vec<_>>()
        .join("\n");
    Ok(doc::Scenario::S1 { table, figures })
}

/// The settings [bar] the S2 plot shows; `yo = setting aP0 / ky` from the model description's
/// start values of `dp` and `ky` (the static pilot balance).
const S2_SETTINGS: [f64; 4] = [50.0, 100.0, 200.0, 315.0];

/// S2 (`scenarios s2 --set p_set=...`) at each of [`S2_SETTINGS`]; empty when the runner is not there.
fn s2_scenarios(
    target: &Path,
    fmu_dir: &Path,
    vars: &[variables::Variable],
) -> Res<Vec<(f64, plot::Table)>> {
    let exe = target.join(profile_dir()).join("scenarios");
    if !exe.exists() {
        return Ok(Vec::new());
    }
    let start = |name: &str| -> Res<f64> {
        vars.iter()
            .find(|v| v.name == name)
            .and_then(|v| v.start.parse().ok())
            .ok_or_else(|| format!("modelDescription.xml: no numeric start of {name}"))
    };
    start("p_set")?;
    let mut runs = Vec::new();
    for setting in S2_SETTINGS {
        let csv = fmu_dir.join("s2-doc.csv");
        let set = format!("p_set={:e}", setting * 1e5);
        step(&format!(
            "{} s2 --set {set} --csv {} (setting {setting} bar)",
            exe.display(),
            csv.display()
        ));
        let out = Command::new(&exe)
            .args(["s2", "--set", &set, "--csv"])
            .arg(&csv)
            .output()
            .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
        if !out.status.success() {
            return Err(format!(
                "`{} s2 --set {set}` failed ({}):\n{}",
                exe.display(),
                out.status,
                String::from_utf8_lossy(&out.stderr)
            ));
        }
        let text =
            fs::read_to_string(&csv).map_err(|e| format!("cannot read {}: {e}", csv.display()))?;
        runs.push((
            setting,
            plot::Table::parse(&text).map_err(|e| format!("{}: {e}", csv.display()))?,
        ));
        let _ = fs::remove_file(&csv);
    }
    Ok(runs)
}

/// The data sheet (`scenarios datasheet --csv-dir fmu_dir/datasheet`) as the page's section.
fn datasheet_section(target: &Path, fmu_dir: &Path) -> Res<String> {
    let exe = target.join(profile_dir()).join("scenarios");
    let dir = fmu_dir.join("datasheet");
    step(&format!(
        "{} datasheet --csv-dir {}",
        exe.display(),
        dir.display()
    ));
    let t0 = Instant::now();
    let out = Command::new(&exe)
        .args(["datasheet", "--csv-dir"])
        .arg(&dir)
        .output()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    if !out.status.success() {
        return Err(format!(
            "`{} datasheet` failed ({}):\n{}",
            exe.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    step(&format!(
        "data sheet computed in {:.2} s",
        t0.elapsed().as_secs_f64()
    ));
    let sheet = datasheet::Sheet::load(&dir)?;
    datasheet::section(&sheet, 4)
}

fn write_zip(path: &Path, entries: &[(&str, &[u8], u32)]) -> Res<()> {
    use zip::write::SimpleFileOptions;
    let file =
        fs::File::create(path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let zerr = |e: zip::result::ZipError| format!("writing {}: {e}", path.display());
    for (name, bytes, mode) in entries {
        let options = SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .unix_permissions(*mode);
        zip.start_file(*name, options).map_err(zerr)?;
        zip.write_all(bytes)
            .map_err(|e| format!("writing {name} into {}: {e}", path.display()))?;
    }
    zip.finish().map_err(zerr)?;
    Ok(())
}

fn run() -> Res<PathBuf> {
    let root = workspace_root()?;
    let target = target_dir(&root);
    step(&format!("workspace {}", root.display()));

    let platforms = platforms::selected()?;
    let t0 = Instant::now();
    let bins = platforms::build(
        &root,
        &target,
        "pilot_valve",
        "pilot_valve",
        "pilot_valve",
        &platforms,
    )?;
    if root.join(SCENARIOS_RS).exists() {
        let profile = profile_args();
        let mut args: Vec<&str> = vec!["build"];
        args.extend(profile.iter().map(String::as_str));
        args.extend(["--bin", "scenarios", "-p", "valve"]);
        cargo(&root, &args)?;
    }
    step(&format!("built in {:.1} s", t0.elapsed().as_secs_f64()));

    let xml_path = root.join("modelDescription/modelDescription.xml");
    let xml = read(&xml_path)?;
    let xml_text = String::from_utf8(xml.clone())
        .map_err(|_| format!("{} is not UTF-8", xml_path.display()))?;
    let checked = variables::read(&xml_text, &xml_path.display().to_string(), "pilot_valve")?;
    let mut info = variables::model_attributes(&checked);
    let vars = variables::variables(&checked);
    step(&format!("{}: {} variables", xml_path.display(), vars.len()));
    info.push(("binaries".into(), platforms::fmi2_summary(&bins)));

    let fmu_dir = target.join("fmu");
    fs::create_dir_all(&fmu_dir)
        .map_err(|e| format!("cannot create {}: {e}", fmu_dir.display()))?;
    let scenario = s1_scenario(&root, &target, &fmu_dir)?;
    let s2 = s2_scenarios(&target, &fmu_dir, &vars)?;
    let sheet = match &scenario {
        doc::Scenario::S1 { .. } => Some(datasheet_section(&target, &fmu_dir)?),
        doc::Scenario::Missing(_) => None,
    };
    // The coupling step circuit.ssp derives from the packaged valve and pump, for the page.
    let pump_xml = read(&root.join("pump_circuit/modelDescription.xml"))?;
    let pump_xml =
        String::from_utf8(pump_xml).map_err(|_| "the pump's XML is not UTF-8".to_string())?;
    let coupling = ssp::coupling(
        &model::Model::parse(&xml_text)?,
        &model::Model::parse(&pump_xml)?,
    )?;
    let figures = guide::Figures::new(coupling.step);
    figures.check_against(&vars)?;
    let html = doc::page(&info, &vars, &scenario, &s2, sheet.as_deref(), &figures)?;
    step(&format!("documentation/index.html: {} bytes", html.len()));

    let fmu = fmu_dir.join("pilot_valve.fmu");
    let tmp = fmu_dir.join("pilot_valve.fmu.partial");
    let binaries = platforms::fmi2_entries(&bins, "pilot_valve")?;
    let mut entries: Vec<(&str, &[u8], u32)> = vec![("modelDescription.xml", &xml, 0o644)];
    entries.extend(binaries.iter().map(|(path, b)| (path.as_str(), *b, 0o755)));
    entries.push(("documentation/index.html", html.as_bytes(), 0o644));
    let icon = icon::valve_png();
    entries.push(("model.png", &icon, 0o644));
    write_zip(&tmp, &entries)?;
    fs::rename(&tmp, &fmu)
        .map_err(|e| format!("cannot move {} to {}: {e}", tmp.display(), fmu.display()))?;
    let fmi3 = fmi3::package(&root, &target, &checked, &html, &icon, &platforms)?;
    step(&format!("wrote {}", fmi3.display()));
    let pump = pump::package(&root, &target, &platforms::fmi2_only(&platforms))?;
    step(&format!("wrote {}", pump.display()));
    let s1 = match &scenario {
        doc::Scenario::S1 { table, .. } => Some(table),
        doc::Scenario::Missing(_) => None,
    };
    deliver::finish(&fmu, &pump, &fmi3, s1, &fmu_dir)?;
    Ok(fmu)
}

fn main() -> ExitCode {
    match run() {
        Ok(fmu) => {
            let size = fs::metadata(&fmu).map(|m| m.len()).unwrap_or(0);
            println!(
                "[fmu-packaging] wrote {} ({} bytes, {:.1} KiB)",
                fmu.display(),
                size,
                size as f64 / 1024.0
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("[fmu-packaging] error: {e}");
            ExitCode::FAILURE
        }
    }
}
