//! `cargo xtask`: the project's tasks.

mod bench;
mod bench_design;
mod bench_landing;
mod bench_study;
mod control;
mod cross;
mod cross_check;
mod dist;
mod erratum;
mod figures;
mod fmu;
mod master;
#[cfg(feature = "planning")]
mod optimize;
mod peers;
mod reproduction;
mod ssp;
mod suite;
mod sweep;

use clap::{Parser, Subcommand};
use forearm::FormulationKind;
use forearm::plant::Tolerances;
use forearm::scenario::{self, Trajectory};
use std::ffi::OsStr;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Parser)]
#[command(about = "Tasks of the forearm FMU project")]
struct Cli {
    #[command(subcommand)]
    task: Task,
}

#[derive(Subcommand)]
enum Task {
    /// Simulate a Chapter V scenario and write its trajectory as CSV.
    Simulate {
        /// passive, passive_5kg, active or active_5kg.
        #[arg(long)]
        scenario: String,
        /// full, length_velocity or force_velocity.
        #[arg(long, default_value = "force_velocity")]
        formulation: String,
        /// Output file; standard output if absent.
        #[arg(long)]
        out: Option<PathBuf>,
        /// Relative tolerance of the integrator.
        #[arg(long, default_value_t = 1e-6)]
        rtol: f64,
        /// Absolute tolerance, relative to each state's nominal size.
        #[arg(long)]
        atol: Option<f64>,
        /// Sampling interval of the CSV in s.
        #[arg(long, default_value_t = 1e-3)]
        interval: f64,
    },
    /// The main job: build both FMUs, run their closed loop through fmpy, write a CSV and
    /// a plot.
    Demo {
        #[arg(long, default_value = "out")]
        out_dir: PathBuf,
        /// A muscle set instead of the forearm: a project set's name (`elbow6`) or a set
        /// file; runs its plant and LQR FMUs' closed loop (xtask/python/demo_set.py).
        #[arg(long)]
        muscles: Option<String>,
        /// A reaching movement instead: θ = 0 → −π/4 in 0.5 s under the scheduled controller
        /// with feedforward, written as reach.csv and reach.png (xtask/python/demo_reach.py).
        #[arg(long, conflicts_with = "muscles")]
        reach: bool,
        /// A planned movement instead, played through the FMUs: time-varying against
        /// scheduled gains and the feedforward alone, nominal, with a 2 kg hand load and
        /// starting 5° off (xtask/python/movement.py): movement.csv, movement_metrics.csv,
        /// movement.png.
        #[arg(long, conflicts_with_all = ["muscles", "reach"])]
        movement: bool,
        /// The plan to play with --movement (the CSV of docs/planning.md); without it, the
        /// reach θ = 0 → −π/4 in 0.5 s is planned into OUT_DIR/plan.csv (`cargo xtask
        /// optimize`).
        #[arg(long, requires = "movement")]
        plan: Option<PathBuf>,
    },
    /// Regenerate the thesis's figures from the library and the FMUs (data in DATA_DIR,
    /// PNGs in FIGURE_DIR) and the tables of docs/reproduction.md.
    Figures {
        #[arg(long, default_value = "out/figures")]
        data_dir: PathBuf,
        #[arg(long, default_value = "docs/figures")]
        figure_dir: PathBuf,
    },
    /// The nonlinear plant under continuous LQR feedback from the thesis's perturbation.
    ClosedLoop {
        /// joint_position, muscle_length or full_state.
        #[arg(long, default_value = "full_state")]
        strategy: String,
        /// Multiple of the thesis's perturbation z0.
        #[arg(long, default_value_t = 1.0)]
        scale: f64,
        #[arg(long, default_value_t = 3.0)]
        duration: f64,
        #[arg(long, default_value_t = 1e-3)]
        interval: f64,
        #[arg(long)]
        out: PathBuf,
    },
    /// The closed loop of the two packaged FMUs mastered from Rust (the `fmi` importer crate),
    /// from the thesis's perturbation, written as CSV (the columns of `cargo xtask demo`).
    Loop {
        /// joint_position, muscle_length or full_state.
        #[arg(long, default_value = "full_state")]
        strategy: String,
        #[arg(long, default_value_t = 3.0)]
        duration: f64,
        /// Communication step in s.
        #[arg(long, default_value_t = 1e-3)]
        step: f64,
        /// A folder with forearm_plant.fmu and forearm_lqr.fmu to run as they are (e.g.
        /// target/fmu-dist); without it the native FMUs are packaged first.
        #[arg(long)]
        fmus: Option<PathBuf>,
        #[arg(long, default_value = "out/loop_rust.csv")]
        out: PathBuf,
    },
    /// Package the closed loop as SSP: target/fmu/forearm_loop.ssp (FMI 2.0 FMUs) and
    /// forearm_loop_fmi3.ssp (FMI 3), with the connections and the perturbed start, and
    /// forearm_reach.ssp, forearm_reach_fmi3.ssp: the reach driven by forearm_reference.
    Ssp,
    /// Plan a movement between rest postures by direct collocation (IPOPT): the plan file
    /// (CSV in the plant's names), a JSON summary with the open-loop replay check, and a plot.
    #[cfg(feature = "planning")]
    Optimize(optimize::OptimizeArgs),
    /// A, B, C, the operating point and K of each strategy, as JSON.
    Linearization {
        #[arg(long)]
        out: PathBuf,
    },
    /// The largest stable feedback delay of each strategy's sampled linear loop, as JSON.
    DelayMargins {
        /// Communication step h, s.
        #[arg(long, default_value_t = 1e-3)]
        step: f64,
        /// Input weights r (R = r·diag(R1, R2)).
        #[arg(long, num_args = 1.., default_values_t = [0.001, 0.01, 0.1, 1.0])]
        r: Vec<f64>,
        /// Largest delay looked at, s.
        #[arg(long, default_value_t = 0.5)]
        max_delay: f64,
        #[arg(long)]
        out: PathBuf,
    },
    /// Build the FMUs in release mode and package them under target/fmu/, for FMI 3 and
    /// FMI 2: the forearm's and elbow6's, or with --muscles those of a muscle-set file.
    Fmu {
        /// A muscle-set file (docs/muscle_sets.md): package <name>_plant.fmu and
        /// <name>_lqr.fmu of that set instead.
        #[arg(long)]
        muscles: Option<PathBuf>,
    },
    /// Build the FMU libraries for five platforms (x86_64 and aarch64 Linux for glibc 2.17,
    /// x86_64 Windows, x86_64 and aarch64 macOS) with zig, installing the tools when missing,
    /// and package the distributable FMUs and SSP files into target/fmu-dist/.
    Dist,
    /// Run the closed loop of target/fmu-dist's FMUs on x86_64 Windows (wine) and aarch64 Linux
    /// (qemu-user), each mastered by this tool built for the platform, against the native loop.
    Cross,
    /// Write modelDescription/*.xml (FMI 3 and FMI 2) from the FMUs' variable tables.
    ModelDescriptions,
    /// Lay the FMUs out as FMI Cross-Check results (fmus/<version>/<cs|me>/<platform>/…)
    /// with their inputs, independent references and options.
    CrossCheck {
        /// Directory of the packages (forearm_plant.fmu, forearm_plant_fmi2.fmu, …); the
        /// native target/fmu/, freshly packaged, if absent.
        #[arg(long)]
        fmus: Option<PathBuf>,
        /// Only these platforms of the packages' binaries/ (repeatable); all if absent.
        #[arg(long)]
        platform: Vec<String>,
        #[arg(long, default_value = "target/cross-check")]
        out: PathBuf,
    },
    /// Run every test suite: formatting, lints, Rust tests, Python tests, fuzzing, then the
    /// distributable FMUs (`dist`, their file check, `cross`).
    Test,
    /// A parameter study of the FMUs on Dask, described by a study file (docs/sweeps.md).
    Sweep(sweep::Sweep),
    /// Where the time goes: the core per scenario, formulation and tolerance, the plant FMU
    /// through its C ABI, the closed loop from Rust and from fmpy, the control design, the
    /// limit, and (with --peers) OpenSim and MuJoCo in the same run.
    Bench {
        /// Also write the report as Markdown here (into an existing file between its
        /// `cargo xtask bench` markers, e.g. docs/performance.md).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Install the peer simulators into target/bench-venv and measure them too.
        #[arg(long)]
        peers: bool,
    },
}

fn main() -> ExitCode {
    let result = match Cli::parse().task {
        Task::Simulate {
            scenario,
            formulation,
            out,
            rtol,
            atol,
            interval,
        } => simulate(
            &scenario,
            &formulation,
            out.as_deref(),
            rtol,
            atol,
            interval,
        ),
        Task::Demo {
            out_dir,
            muscles: None,
            reach: false,
            movement: false,
            ..
        } => demo(&out_dir),
        Task::Demo {
            out_dir,
            reach: true,
            ..
        } => demo_reach(&out_dir),
        Task::Demo {
            out_dir,
            movement: true,
            plan,
            ..
        } => demo_movement(plan.as_deref(), &out_dir),
        Task::Demo {
            out_dir,
            muscles: Some(set),
            ..
        } => demo_set(&set, &out_dir),
        Task::Figures {
            data_dir,
            figure_dir,
        } => figures::run(&data_dir, &figure_dir),
        Task::ClosedLoop {
            strategy,
            scale,
            duration,
            interval,
            out,
        } => control::strategy(&strategy)
            .and_then(|s| control::closed_loop(s, scale, duration, interval, &out)),
        Task::Loop {
            strategy,
            duration,
            step,
            fmus,
            out,
        } => master::run(&strategy, duration, step, fmus.as_deref(), &out),
        Task::Ssp => ssp::write_all().map(|_| ()),
        #[cfg(feature = "planning")]
        Task::Optimize(args) => optimize::run(&args),
        Task::Linearization { out } => control::linearization(&out),
        Task::DelayMargins {
            step,
            r,
            max_delay,
            out,
        } => control::delay_margins(step, &r, max_delay, &out),
        Task::Fmu { muscles: None } => fmu::package_project(),
        Task::Fmu {
            muscles: Some(file),
        } => fmu::package_user_set(&file).map(|_| ()),
        Task::Dist => dist::run(),
        Task::Cross => cross::run(),
        Task::ModelDescriptions => fmu::write_model_descriptions(),
        Task::CrossCheck {
            fmus,
            platform,
            out,
        } => cross_check::run(fmus.as_deref(), &platform, &out).map(|_| ()),
        Task::Test => suite::run(),
        Task::Sweep(args) => sweep::run(&args),
        Task::Bench { out, peers } => bench::run(&bench::Options { out, peers }),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

/// The repository root (the parent of xtask/).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
}

fn tolerances(rtol: f64, atol: Option<f64>) -> Tolerances {
    Tolerances {
        rtol,
        atol: atol.unwrap_or(rtol * 1e-2),
        ..Tolerances::default()
    }
}

fn run_scenario(
    name: &str,
    formulation: &str,
    tolerances: Tolerances,
    interval: f64,
) -> Result<Trajectory, String> {
    let scenario = scenario::by_name(name).ok_or_else(|| {
        let names: Vec<_> = scenario::all().iter().map(|s| s.name).collect();
        format!("unknown scenario {name:?}; one of {}", names.join(", "))
    })?;
    let kind = FormulationKind::from_name(formulation).ok_or_else(|| {
        let names: Vec<_> = FormulationKind::ALL.iter().map(|k| k.name()).collect();
        format!(
            "unknown formulation {formulation:?}; one of {}",
            names.join(", ")
        )
    })?;
    if !(interval.is_finite() && interval > 0.0) {
        return Err(format!("--interval {interval}: must be positive"));
    }
    scenario
        .simulate(kind, tolerances, interval)
        .map_err(|e| format!("{name} ({formulation}): {e}"))
}

fn write_csv(trajectory: &Trajectory, path: &Path) -> Result<(), String> {
    let file = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    trajectory
        .write_csv(&mut BufWriter::new(file))
        .map_err(|e| format!("{}: {e}", path.display()))
}

fn simulate(
    name: &str,
    formulation: &str,
    out: Option<&Path>,
    rtol: f64,
    atol: Option<f64>,
    interval: f64,
) -> Result<(), String> {
    let trajectory = run_scenario(name, formulation, tolerances(rtol, atol), interval)?;
    match out {
        Some(path) => write_csv(&trajectory, path),
        None => trajectory
            .write_csv(&mut std::io::stdout().lock())
            .map_err(|e| e.to_string()),
    }
}

/// The main job: package both FMUs and run their closed loop through fmpy.
fn demo(out_dir: &Path) -> Result<(), String> {
    let fmus = fmu::package_all()?;
    run_demo("demo.py", &fmus, out_dir)
}

/// A reaching movement of the forearm through its two packaged FMUs.
fn demo_reach(out_dir: &Path) -> Result<(), String> {
    let fmus = fmu::package_all()?;
    run_demo("demo_reach.py", &fmus, out_dir)
}

/// A planned movement through the forearm's two packaged FMUs: `plan`, or the test plan.
fn demo_movement(plan: Option<&Path>, out_dir: &Path) -> Result<(), String> {
    let fmus = fmu::package_all()?;
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let plan = match plan {
        // The controller opens it: a path that does not depend on its working directory.
        Some(plan) => std::path::absolute(plan).map_err(|e| format!("{}: {e}", plan.display()))?,
        #[cfg(feature = "planning")]
        None => {
            let planned = std::path::absolute(out_dir.join("plan.csv"))
                .map_err(|e| format!("{}: {e}", out_dir.display()))?;
            optimize::plan_reach(&planned)?;
            planned
        }
        #[cfg(not(feature = "planning"))]
        None => return Err("this xtask is built without the planner: give --plan FILE".into()),
    };
    let out_dir =
        std::path::absolute(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    run_python(
        "movement.py",
        &[OsStr::new("run")],
        &fmus,
        &[plan.as_os_str(), out_dir.as_os_str()],
    )
}

/// Runs `script` of xtask/python with the arguments `before`, the FMUs `fmus` and `after`.
fn run_python(
    script: &str,
    before: &[&OsStr],
    fmus: &[PathBuf],
    after: &[&OsStr],
) -> Result<(), String> {
    let python = suite::python_env()?;
    let script = root().join("xtask/python").join(script);
    let status = std::process::Command::new(python)
        .arg(&script)
        .args(before)
        .args(fmus)
        .args(after)
        .status()
        .map_err(|e| format!("{}: {e}", script.display()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{} failed ({status})", script.display()))
    }
}

/// The closed loop of a muscle set's FMUs: `set` is a project set's name (its FMUs are
/// packaged with the project's) or a set file (packaged from it).
fn demo_set(set: &str, out_dir: &Path) -> Result<(), String> {
    let fmus = if fmu::set_fmus()
        .iter()
        .any(|f| f.description.model_identifier == format!("{set}_plant"))
    {
        fmu::package_project()?;
        let dir = root().join("target/fmu");
        vec![
            dir.join(format!("{set}_plant.fmu")),
            dir.join(format!("{set}_lqr.fmu")),
        ]
    } else {
        fmu::package_user_set(Path::new(set))?
    };
    run_demo("demo_set.py", &fmus, out_dir)
}

/// Runs `script` of xtask/python with the FMUs `fmus` and `out_dir`.
fn run_demo(script: &str, fmus: &[PathBuf], out_dir: &Path) -> Result<(), String> {
    let out_dir =
        std::path::absolute(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    run_python(script, &[], fmus, &[out_dir.as_os_str()])
}
