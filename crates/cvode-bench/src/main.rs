//! The valve FMU's Co-Simulation against SUNDIALS CVODE integrating the same FMU through
//! its Model Exchange interface, compared at matched accuracy (the fastest CVODE run whose
//! error is at most the CS run's, both scored against one reference), in one run, on S1
//! and the data-sheet scenarios; see `--help`. Exit status 0: every sanity check passed;
//! 1: one failed; 2: bad arguments or a library that cannot be opened.

mod checks;
mod clock;
mod compare;
mod cs;
mod cvode_run;
mod fmu;
mod native;
mod report;
mod scenario;
mod sundials;

use clock::Clock;
use cvode_run::{Nominals, Options};
use native::NativeNominals;
use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str = "\
usage: cvode_bench [--quick] [--runs N] [--fmu LIB] [--cvode LIB] [--nominals xml|integrator]
                   [--no-restart] [--clock cpu|wall] [--scenario NAME] [--tables]
                   [--native peer|integrator|off] [--native-stop-each] [--no-me] [--cs-tolerance T] [--rtols R,R,..]

Times the valve FMU (LIB: its binaries/linux64/pilot_valve.so, default the
libpilot_valve.so beside this executable: cargo build --release -p pilot_valve)
through Co-Simulation at its default tolerance and through Model Exchange
integrated by SUNDIALS CVODE (BDF, dense; its difference-quotient Jacobian and
the FMU's directional derivatives) over a sweep of rtol, on S1 and the
data-sheet scenarios (S1 at 50, 200, 315 bar; S3), inputs held over 1 ms steps;
and CVODE integrating the valve's equations natively (valve::model through a
Rust callback, no FMI: the peer of FMUs that call their own CVODE); scores the
ME runs against CVODE at rtol 1e-12 (ME), the native ones against native CVODE
at rtol 1e-11 (DQ Jacobian), and prints the ratios at matched accuracy.

  --quick      0.2 s of S1 and of S1 at 315 bar, rtol 1e-4, 1e-6, 1e-8, one run
               each: checks that it works and that the numbers are sane
  --runs N     best of N runs per configuration (default 5; --quick: 1)
  --cvode LIB  libsundials_cvode.so (default: found by the dynamic loader)
  --nominals   the absolute tolerances rtol * nominal: xml (default) the
               modelDescription's, as an importer reads them; integrator the
               FMU's own integrator's (valve::simulator::NOMINAL)
  --no-restart no CVodeReInit where the held inputs jump (default: one at each
               jump, after fmi2EnterEventMode; CVODE's history is of the old RHS)
  --clock      which best-of-N time ranks the runs and gives the ratio: cpu
               (default) the thread's CPU time, which other processes on the
               cores do not inflate, or wall; the tables print both
  --scenario NAME  only this one: S1, \"S1 50 bar\", \"S1 200 bar\", \"S1 315 bar\", S3
  --tables     print every scenario's table (default: S1's and the summary)
  --native     the native route's nominals: peer (default) an exported FMU's own CVODE's
               [1e5 1e5 1e5 1e-4 0.9 1e-4 0.4] by state name, integrator the FMU's
               own (valve::simulator::NOMINAL), off: no native route
  --native-stop-each  the native route's steps end on every communication
               point (stop time), like the ME route (default: no stop time, its
               steps go past the points, which it interpolates, and it restarts at
               an input jump from the interpolated state, as the FMU's CS does)
  --cs-tolerance T  the CS run at tolerance T (fmi2SetupExperiment; default:
               the FMU's default)
  --no-me      no ME route (CS against native CVODE only)
  --rtols LIST the sweep's rtols, comma-separated (default 1e-4 to 1e-10 in
               half decades; --quick: 1e-4,1e-6,1e-8)";

struct Args {
    quick: bool,
    runs: Option<usize>,
    fmu: Option<PathBuf>,
    cvode: Option<String>,
    nominals: Nominals,
    tables: bool,
    only: Option<String>,
    restart: bool,
    clock: Clock,
    native: Option<NativeNominals>,
    me: bool,
    rtols: Option<Vec<f64>>,
    native_past: bool,
    cs_tolerance: Option<f64>,
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        quick: false,
        runs: None,
        fmu: None,
        cvode: None,
        nominals: Nominals::ModelDescription,
        tables: false,
        only: None,
        restart: true,
        clock: Clock::Cpu,
        native: Some(NativeNominals::Peer),
        me: true,
        rtols: None,
        native_past: true,
        cs_tolerance: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut value = |what: &str| it.next().ok_or(format!("{arg} needs {what}"));
        match arg.as_str() {
            "--quick" => a.quick = true,
            "--tables" => a.tables = true,
            "--no-restart" => a.restart = false,
            "--no-me" => a.me = false,
            "--cs-tolerance" => {
                let v = value("a tolerance")?;
                a.cs_tolerance = Some(
                    v.parse()
                        .ok()
                        .filter(|r: &f64| *r > 0.0 && *r < 1.0)
                        .ok_or(format!("--cs-tolerance {v}"))?,
                );
            }
            "--native-stop-each" => a.native_past = false,
            "--native" => {
                a.native = match value("peer, integrator or off")?.as_str() {
                    "peer" => Some(NativeNominals::Peer),
                    "integrator" => Some(NativeNominals::Integrator),
                    "off" => None,
                    v => return Err(format!("--native {v}: peer, integrator or off")),
                }
            }
            "--rtols" => {
                let v = value("a list")?;
                let r: Option<Vec<f64>> = v
                    .split(',')
                    .map(|x| x.trim().parse().ok().filter(|r: &f64| *r > 0.0 && *r < 1.0))
                    .collect();
                a.rtols = Some(r.filter(|r| !r.is_empty()).ok_or(format!("--rtols {v}"))?);
            }
            "--clock" => {
                a.clock = match value("cpu or wall")?.as_str() {
                    "cpu" => Clock::Cpu,
                    "wall" => Clock::Wall,
                    v => return Err(format!("--clock {v}: cpu or wall")),
                }
            }
            "--runs" => {
                let v = value("a number")?;
                a.runs = Some(
                    v.parse()
                        .ok()
                        .filter(|&n| n > 0)
                        .ok_or(format!("--runs {v}"))?,
                );
            }
            "--fmu" => a.fmu = Some(value("a path")?.into()),
            "--cvode" => a.cvode = Some(value("a path")?),
            "--scenario" => a.only = Some(value("a name")?),
            "--nominals" => {
                a.nominals = match value("xml or integrator")?.as_str() {
                    "xml" => Nominals::ModelDescription,
                    "integrator" => Nominals::Integrator,
                    v => return Err(format!("--nominals {v}: xml or integrator")),
                }
            }
            "-h" | "--help" => return Err(String::new()),
            _ => return Err(format!("unknown argument {arg}")),
        }
    }
    Ok(a)
}

fn default_fmu() -> PathBuf {
    let exe = std::env::current_exe().unwrap_or_default();
    exe.with_file_name("libpilot_valve.so")
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

fn main() -> ExitCode {
    let args = match parse() {
        Ok(a) => a,
        Err(e) if e.is_empty() => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("{e}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    // The arguments are checked before any library is loaded.
    if !args.me && args.native.is_none() {
        eprintln!("--no-me with --native off: nothing to compare\n{USAGE}");
        return ExitCode::from(2);
    }
    let fmu_path = args.fmu.clone().unwrap_or_else(default_fmu);
    let libs = sundials::Cvode::load(args.cvode.as_deref())
        .and_then(|cv| fmu::Fmi2::load(&fmu_path).map(|api| (cv, api)));
    let (cv, api) = match libs {
        Ok(l) => l,
        Err(e) => {
            eprintln!("cvode_bench: {e}");
            return ExitCode::from(2);
        }
    };
    let (t_end, rtols, runs): (f64, Vec<f64>, usize) = if args.quick {
        (0.2, vec![1e-4, 1e-6, 1e-8], args.runs.unwrap_or(1))
    } else {
        let sweep = (0..=12)
            .map(|k| 10f64.powf(-4.0 - 0.5 * f64::from(k)))
            .collect();
        (scenario::FULL_END, sweep, args.runs.unwrap_or(5))
    };
    let rtols = args.rtols.clone().unwrap_or(rtols);
    let mut scenarios = scenario::all(t_end);
    if args.quick {
        scenarios.retain(|s| s.name == "S1" || s.name == "S1 315 bar");
    }
    if let Some(only) = &args.only {
        scenarios.retain(|s| &s.name == only);
        if scenarios.is_empty() {
            eprintln!("no scenario named {only:?}\n{USAGE}");
            return ExitCode::from(2);
        }
    }
    println!(
        "cvode_bench: FMU {}, {}, atol = rtol * {} nominals, {}; load average {}",
        fmu_path.display(),
        args.cvode.as_deref().unwrap_or(sundials::LIBRARY),
        match args.nominals {
            Nominals::ModelDescription => "modelDescription",
            Nominals::Integrator => "the FMU integrator's",
        },
        if args.restart {
            "CVodeReInit at each input jump"
        } else {
            "no CVodeReInit"
        },
        load_average()
    );
    if let Some(n) = args.native {
        println!(
            "native route: CVODE BDF max order 5, dense, on valve::model, atol = rtol * {}",
            n.label()
        );
    }
    let setup = compare::Setup {
        cv: &cv,
        api: &api,
        runs,
        rtols: &rtols,
        opts: Options {
            nominals: args.nominals,
            restart: args.restart,
        },
        me: args.me,
        native: args.native,
        native_past: args.native_past,
        cs_tolerance: args.cs_tolerance,
    };
    let mut done = Vec::new();
    let mut failed = Vec::new();
    for sc in &scenarios {
        match compare::compare(&setup, sc) {
            Ok(c) => {
                if args.tables || args.quick || done.is_empty() {
                    report::table(&c, runs, args.clock);
                }
                failed.extend(checks::failures(&c));
                done.push(c);
            }
            Err(e) => failed.push(e),
        }
    }
    report::summary(&done, args.clock);
    println!("load average at the end {}", load_average());
    if failed.is_empty() {
        println!("checks passed (errors finite, tight rtol better than loose, references agree)");
        ExitCode::SUCCESS
    } else {
        for f in &failed {
            eprintln!("FAILED: {f}");
        }
        ExitCode::from(1)
    }
}
