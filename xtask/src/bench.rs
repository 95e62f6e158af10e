//! `cargo xtask bench`: where the time goes, from one right-hand side to the closed loop
//! mastered by fmpy, beside the simulators a user would pick instead (`--peers`).
//!
//! Every figure is a median over [`BATCHES`] batches of CPU time (this thread's, or the
//! Python process's for fmpy and the peers), each batch long enough ([`MIN_BATCH`]) for the
//! clock's resolution not to matter; the fastest and slowest batch give its spread.

use crate::bench_design;
use crate::master::{self, Imports};
use crate::{bench_study, peers, suite};
use cpu_time::ThreadTime;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{Common, Fmi3Model, GetSet};
use forearm::control::linearize::linearize;
use forearm::control::lqr::{InputWeights, Limits, Strategy, design, optimal_gain, perturbed};
use forearm::fmi::lqr::STRATEGY_VR;
use forearm::fmi::plant::{
    FORMULATION, FORMULATION_VR, HAND_MASS, INITIAL, INITIALIZATION_VR, U1, U2, Y1,
};
use forearm::formulation::{
    ForceVelocity, ForearmSystem, Formulation, Full, Inputs, LengthVelocity, PhysicalState,
};
use forearm::integrator::{Mode, OdeSystem, Stats};
use forearm::operating_point::operating_point;
use forearm::plant::{AnyPlant, Tolerances};
use forearm::scenario::{self, Scenario};
use forearm::{FormulationKind, Params};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

/// Batches timed per figure.
const BATCHES: usize = 7;
/// Smallest CPU time of one batch.
const MIN_BATCH: Duration = Duration::from_millis(40);
/// The communication step of every FMU figure, in s.
const STEP: f64 = 1e-3;
/// The targets of issue 8 on this machine.
const TARGET_REAL_TIME: f64 = 1500.0;
const TARGET_OPENSIM: f64 = 100.0;
const TARGET_MUJOCO: f64 = 10.0;
/// Markers of the generated part of docs/performance.md.
const BEGIN: &str = "<!-- cargo xtask bench: begin -->";
const END: &str = "<!-- cargo xtask bench: end -->";

/// CPU seconds of one call: the median batch and the spread of the batches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub median: f64,
    pub min: f64,
    pub max: f64,
}

impl Sample {
    pub(crate) fn scaled(self, factor: f64) -> Self {
        Self {
            median: self.median * factor,
            min: self.min * factor,
            max: self.max * factor,
        }
    }

    /// `median (min–max)` in `unit` seconds (1e-3: ms), with `digits` decimals.
    pub(crate) fn show(self, unit: f64, digits: usize) -> String {
        let s = self.scaled(1.0 / unit);
        format!(
            "{:.digits$} ({:.digits$}–{:.digits$})",
            s.median, s.min, s.max
        )
    }
}

/// The CPU time of one call of `work`.
pub fn sample(mut work: impl FnMut()) -> Sample {
    let mut reps = 1u32;
    loop {
        let start = ThreadTime::now();
        for _ in 0..reps {
            work();
        }
        if start.elapsed() >= MIN_BATCH {
            break;
        }
        reps *= 2;
    }
    let mut batches: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let start = ThreadTime::now();
            for _ in 0..reps {
                work();
            }
            start.elapsed().as_secs_f64() / f64::from(reps)
        })
        .collect();
    batches.sort_by(f64::total_cmp);
    Sample {
        median: batches[BATCHES / 2],
        min: batches[0],
        max: batches[BATCHES - 1],
    }
}

/// Median CPU time of one call of `work`, in seconds.
pub fn cpu_seconds(work: impl FnMut()) -> f64 {
    sample(work).median
}

/// The Markdown report, echoed to standard output line by line.
#[derive(Default)]
pub(crate) struct Report(String);

impl Report {
    pub(crate) fn line(&mut self, text: impl AsRef<str>) {
        println!("{}", text.as_ref());
        self.0.push_str(text.as_ref());
        self.0.push('\n');
    }

    pub(crate) fn heading(&mut self, text: &str) {
        self.line(format!("\n### {text}\n"));
    }

    pub(crate) fn table(&mut self, header: &[&str]) {
        self.line(format!("| {} |", header.join(" | ")));
        self.line(format!("|{}", "---|".repeat(header.len())));
    }

    pub(crate) fn row(&mut self, cells: &[String]) {
        self.line(format!("| {} |", cells.join(" | ")));
    }
}

/// How the inputs of the 1 ms runs are driven.
#[derive(Clone, Copy)]
enum Drive {
    /// The scenario's pulse: the inputs change once, at 0.1 s.
    Pulse,
    /// The same pulse with u1 nudged by 1e-9 at every other step: the same trajectory to
    /// 1e-9, but inputs new at every step, as a closed loop's are, so that every doStep lands.
    EveryStep,
}

impl Drive {
    fn inputs(self, scenario: &Scenario, t: f64) -> [f64; 2] {
        let [u1, u2] = scenario.inputs(t).excitation;
        match self {
            Self::Pulse => [u1, u2],
            Self::EveryStep => {
                let odd = (t / STEP).round() as u64 % 2 == 1;
                let nudge = if odd { 1e-9 } else { 0.0 };
                [if u1 > 0.5 { u1 - nudge } else { u1 + nudge }, u2]
            }
        }
    }
}

fn steps(scenario: &Scenario) -> usize {
    (scenario.duration / STEP).round() as usize
}

/// The scenario stepped by the core as the FMU steps it, every [`STEP`]: the inputs set, and
/// each point answered from the step in progress while they stay the same.
fn run_communicating(scenario: &Scenario, kind: FormulationKind, drive: Drive) -> AnyPlant {
    let mut plant = scenario
        .plant(kind, Tolerances::default())
        .expect("scenario is valid");
    for k in 0..steps(scenario) {
        let t = k as f64 * STEP;
        let inputs = Inputs {
            excitation: drive.inputs(scenario, t),
            external_moment: 0.0,
        };
        plant
            .step_watching(inputs, t + STEP, |_, _| {})
            .expect("scenario integrates");
    }
    plant
}

/// The points a scenario's right-hand side is evaluated at: its trajectory every 10 ms.
fn trajectory_points(
    scenario: &Scenario,
    kind: FormulationKind,
) -> Vec<(Inputs, PhysicalState, Mode)> {
    let trajectory = scenario
        .simulate(kind, Tolerances::default(), 0.01)
        .expect("scenario integrates");
    trajectory
        .time
        .iter()
        .zip(&trajectory.rows)
        .map(|(&t, v)| {
            let state = PhysicalState {
                angle: v[0],
                velocity: v[1],
                activation: [v[2], v[3]],
                tendon_force: [v[4], v[5]],
                fiber_length: [v[6], v[7]],
                fiber_velocity: [v[8], v[9]],
            };
            let inputs = scenario.inputs(t);
            (inputs, state, (v[20] as Mode) | ((v[21] as Mode) << 1))
        })
        .collect()
}

/// CPU time of one right-hand side over `points`.
fn rhs_sample<const N: usize, F: Formulation<N>>(
    p: &Params,
    points: &[(Inputs, PhysicalState, Mode)],
) -> Sample {
    let states: Vec<(Inputs, [f64; N], Mode)> = points
        .iter()
        .map(|(inputs, s, mode)| (*inputs, F::state(s), *mode))
        .collect();
    sample(|| {
        for (inputs, x, mode) in &states {
            let system = ForearmSystem {
                params: p,
                inputs: *inputs,
                formulation: F::default(),
            };
            black_box(system.derivative(0.0, black_box(x), *mode));
        }
    })
    .scaled(1.0 / states.len() as f64)
}

fn rhs_cost(scenario: &Scenario, kind: FormulationKind) -> Sample {
    let points = trajectory_points(scenario, kind);
    let p = &scenario.params;
    match kind {
        FormulationKind::Full => rhs_sample::<10, Full>(p, &points),
        FormulationKind::LengthVelocity => rhs_sample::<8, LengthVelocity>(p, &points),
        FormulationKind::ForceVelocity => rhs_sample::<8, ForceVelocity>(p, &points),
    }
}

/// What the later sections take from the core section.
struct Core {
    /// Right-hand side cost of the active scenario per formulation.
    rhs: Vec<(FormulationKind, Sample)>,
    /// Active scenario, breakpoints only: (formulation, rtol, CPU, evaluations).
    active: Vec<(FormulationKind, f64, Sample, Stats)>,
}

fn core_section(report: &mut Report) -> Result<Core, String> {
    report.heading(
        "1. Core: the Chapter V scenarios, 3 s simulated, output at breakpoints only \
         (Dormand–Prince 5(4), atol = rtol/100 of each state's nominal size)",
    );
    report.table(&[
        "scenario",
        "formulation",
        "rtol",
        "CPU ms (spread)",
        "× real time",
        "steps (rejected)",
        "RHS evals",
        "ns per RHS (spread)",
        "RHS share",
    ]);
    let mut core = Core {
        rhs: vec![],
        active: vec![],
    };
    for scenario in scenario::all() {
        for kind in FormulationKind::ALL {
            let rhs = rhs_cost(&scenario, kind);
            if scenario.name == "active" {
                core.rhs.push((kind, rhs));
            }
            for rtol in [1e-6, 1e-8] {
                let stats = scenario
                    .run(kind, crate::tolerances(rtol, None))
                    .map_err(|e| format!("{} ({}): {e}", scenario.name, kind.name()))?
                    .stats();
                let run = sample(|| {
                    black_box(
                        scenario
                            .run(kind, crate::tolerances(rtol, None))
                            .expect("integrates"),
                    );
                });
                if scenario.name == "active" {
                    core.active.push((kind, rtol, run, stats));
                }
                report.row(&[
                    scenario.name.into(),
                    kind.name().into(),
                    format!("{rtol:.0e}"),
                    run.show(1e-3, 3),
                    format!("{:.0}", scenario.duration / run.median),
                    format!("{} ({})", stats.accepted, stats.rejected),
                    stats.evaluations.to_string(),
                    rhs.show(1e-9, 1),
                    format!(
                        "{:.0} %",
                        100.0 * stats.evaluations as f64 * rhs.median / run.median
                    ),
                ]);
            }
        }
    }
    report.line(
        "\nns per RHS: one right-hand side evaluated alone at the scenario's own states (every \
         10 ms of its trajectory); RHS share: evaluations × that cost over the run's CPU time, \
         the rest is the integrator (stages, error norm, step control, event location).",
    );
    Ok(core)
}

/// The plant FMU instantiated once, re-initialised for each run as a parameter study would.
struct PlantFmu(InstanceCS);

impl PlantFmu {
    fn new(import: &Fmi3Import) -> Result<Self, String> {
        import
            .instantiate_cs("bench", false, false, false, false, &[])
            .map(Self)
            .map_err(master::fmi_error("plant"))
    }

    /// fmi3Reset, then the scenario's start in `kind`, initialised.
    fn initialise(&mut self, scenario: &Scenario, kind: FormulationKind) -> Result<(), String> {
        let fmu = &mut self.0;
        let formulation = FORMULATION.value_of(kind.name()).expect("an item");
        fmu.reset().map_err(master::fmi_error("plant reset"))?;
        fmu.set_int64(&[INITIALIZATION_VR, FORMULATION_VR], &[2, formulation]) // rest_slack
            .map_err(master::fmi_error("plant parameters"))?;
        fmu.set_float64(
            &[INITIAL, HAND_MASS],
            &[scenario.initial.angle, scenario.params.hand_mass],
        )
        .map_err(master::fmi_error("plant start"))?;
        fmu.enter_initialization_mode(None, 0.0, Some(scenario.duration))
            .map_err(master::fmi_error("plant"))?;
        fmu.exit_initialization_mode()
            .map_err(master::fmi_error("plant"))?;
        Ok(())
    }

    /// The scenario in two doSteps, at the edges of its pulse, as a master that changes the
    /// inputs only there would drive it.
    fn run_free(&mut self, scenario: &Scenario) {
        self.initialise(scenario, FormulationKind::default())
            .expect("initialises");
        for (t, h) in [
            (0.0, scenario.pulse),
            (scenario.pulse, scenario.duration - scenario.pulse),
        ] {
            self.0
                .set_float64(&[U1, U2], &scenario.inputs(t).excitation)
                .expect("inputs");
            master::do_step(&mut self.0, "plant", t, h).expect("steps");
        }
    }

    /// The scenario at [`STEP`] driven by `drive`: u1, u2 set and one fmi3DoStep per step;
    /// with `read`, also y1 … y8 read after each.
    fn run(&mut self, scenario: &Scenario, kind: FormulationKind, drive: Drive, read: bool) {
        self.initialise(scenario, kind).expect("initialises");
        let signals: [u32; 8] = std::array::from_fn(|i| Y1 + i as u32);
        let mut y = [0.0; 8];
        for k in 0..steps(scenario) {
            let t = k as f64 * STEP;
            self.0
                .set_float64(&[U1, U2], &drive.inputs(scenario, t))
                .expect("inputs");
            master::do_step(&mut self.0, "plant", t, STEP).expect("steps");
            if read {
                self.0.get_float64(&signals, &mut y).expect("outputs");
                black_box(&y);
            }
        }
    }
}

/// Per doStep of the plant FMU through its C ABI, per formulation: (formulation, seconds).
type FmuSteps = Vec<(FormulationKind, Sample)>;

fn fmu_section(report: &mut Report, imports: &Imports) -> Result<FmuSteps, String> {
    report.heading(
        "2. The plant FMU through its C ABI (Rust master, `fmi` crate), active scenario, \
         1 ms communication steps, the FMU's default rtol 1e-6",
    );
    report.table(&[
        "formulation",
        "core µs per step",
        "FMU µs per doStep (spread)",
        "× real time",
        "FMI layer µs per step",
        "with y1…y8 read, µs per step",
        "inputs new at every step: µs per doStep (× real time)",
    ]);
    let active = scenario::active();
    let n = steps(&active) as f64;
    let mut fmu = PlantFmu::new(imports.plant())?;
    let mut per_step = vec![];
    let mut inits = vec![];
    for kind in FormulationKind::ALL {
        // Each run includes fmi3Reset and the initialisation; their median is taken off.
        let init = sample(|| fmu.initialise(&active, kind).expect("init")).median;
        inits.push(format!("{} {:.1}", kind.name(), init * 1e6));
        let per_do_step = |run: Sample| Sample {
            median: (run.median - init) / n,
            min: (run.min - init) / n,
            max: (run.max - init) / n,
        };
        let core = sample(|| {
            black_box(run_communicating(&active, kind, Drive::Pulse));
        })
        .scaled(1.0 / n);
        let step = per_do_step(sample(|| fmu.run(&active, kind, Drive::Pulse, false)));
        let read = per_do_step(sample(|| fmu.run(&active, kind, Drive::Pulse, true)));
        let varying = per_do_step(sample(|| fmu.run(&active, kind, Drive::EveryStep, false)));
        report.row(&[
            kind.name().into(),
            format!("{:.3}", core.median * 1e6),
            step.show(1e-6, 3),
            format!("{:.0}", STEP / step.median),
            format!(
                "{:.3} ({:.0} %)",
                (step.median - core.median) * 1e6,
                100.0 * (step.median - core.median) / step.median
            ),
            format!("{:.3}", read.median * 1e6),
            format!("{:.3} ({:.0})", varying.median * 1e6, STEP / varying.median),
        ]);
        per_step.push((kind, step));
    }
    report.line(format!(
        "\nEach run: fmi3Reset, parameters, initialisation (rest_slack; µs: {}; taken off), \
         then 3000 × (fmi3SetFloat64 u1, u2; fmi3DoStep). The scenario's inputs change once, \
         at 0.1 s; the last column nudges u1 by 1e-9 at every other step, so that the inputs \
         are new at every step as in a closed loop and every doStep lands. Core: the library stepped the same way \
         without the FMI layer (its plant's construction included). FMI layer: the instance \
         lookup, argument and state checks, the physiological-limit watch at each step end and \
         communication point, the outputs. Logging is off, as for any master that does not ask \
         for it (with loggingOn every call is traced).",
        inits.join(", ")
    ));
    Ok(per_step)
}

/// The fmpy closed loop, timed by xtask/python/bench_loop.py.
fn fmpy_loop(repeats: usize) -> Result<serde_json::Value, String> {
    python_json("xtask/python/bench_loop.py", &[repeats.to_string()])
}

/// Runs the project's Python `script` (a path from the repository root) in its virtual
/// environment on the packaged FMUs, then `args`; the JSON object it prints.
pub(crate) fn python_json(script: &str, args: &[String]) -> Result<serde_json::Value, String> {
    let python = suite::python_env()?;
    let script = crate::root().join(script);
    let fmus = crate::fmu::package_all()?;
    let output = Command::new(python)
        .env("PYTHONPATH", crate::root().join("xtask/python"))
        .arg(&script)
        .args(&fmus)
        .args(args)
        .output()
        .map_err(|e| format!("{}: {e}", script.display()))?;
    if !output.status.success() {
        return Err(format!(
            "{} failed: {}",
            script.display(),
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    serde_json::from_slice(&output.stdout).map_err(|e| format!("{}: {e}", script.display()))
}

fn json_sample(value: &serde_json::Value) -> Result<Sample, String> {
    let field = |name: &str| {
        value[name]
            .as_f64()
            .ok_or_else(|| format!("no {name} in {value}"))
    };
    Ok(Sample {
        median: field("median")?,
        min: field("min")?,
        max: field("max")?,
    })
}

/// The in-process loop: the core plant under the design's law every [`STEP`], no FMI.
fn core_loop(p: &Params, strategy: Strategy, duration: f64) {
    let d = design(p, 0.0, strategy, InputWeights::default()).expect("design");
    let x0 = perturbed(&d, 1.0);
    let initial = ForceVelocity::physical(p, &x0);
    let mut plant: AnyPlant = AnyPlant::new(
        FormulationKind::ForceVelocity,
        *p,
        &initial,
        0.0,
        Tolerances::default(),
    )
    .expect("plant");
    for k in 0..(duration / STEP).round() as usize {
        let x: [f64; 8] = ForceVelocity::state(&plant.physical_state());
        let inputs = Inputs {
            excitation: d.control(&x, Limits::default()),
            external_moment: 0.0,
        };
        plant
            .step_watching(inputs, (k + 1) as f64 * STEP, |_, _| {})
            .expect("integrates");
    }
    black_box(plant);
}

/// Seconds per run of the closed loop from the Rust master, for the targets.
struct Loops {
    rust_steps: f64,
    fmpy_steps: f64,
}

fn loop_section(report: &mut Report, imports: &Imports) -> Result<Loops, String> {
    const DURATION: f64 = 3.0;
    report.heading(
        "3. The closed loop of both FMUs (full-state LQR, r = 0.01) from the thesis's \
         perturbation, 3 s at 1 ms",
    );
    let strategy = master::strategy_value("full_state")?;
    let n = (DURATION / STEP).round();
    let p = Params::default();
    let core_run = sample(|| core_loop(&p, Strategy::FullState, DURATION));
    let core_design = sample(|| {
        black_box(
            design::<8, 2>(&p, 0.0, Strategy::FullState, InputWeights::default()).expect("design"),
        );
    });
    let rust_run = sample(|| {
        master::closed_loop(imports, strategy, DURATION, STEP, |_, row, u| {
            black_box((row, u));
        })
        .expect("loop");
    });
    // Instantiation and initialisation of both: a loop of one step.
    let rust_setup = sample(|| {
        master::closed_loop(imports, strategy, STEP, STEP, |_, row, u| {
            black_box((row, u));
        })
        .expect("loop");
    });
    let fmpy = fmpy_loop(BATCHES)?;
    let fmpy_run = json_sample(&fmpy["run"])?;
    let fmpy_setup = json_sample(&fmpy["setup"])?;
    report.table(&[
        "master",
        "ms per run (spread)",
        "of which set-up ms",
        "µs per step",
        "× real time",
    ]);
    // The masters' set-up is a loop of one step; the in-process set-up (the design) has none.
    let rows = [
        ("library in-process (no FMI)", core_run, core_design, n),
        (
            "Rust master via the C ABI (`cargo xtask loop`)",
            rust_run,
            rust_setup,
            n - 1.0,
        ),
        (
            "fmpy master (`cargo xtask demo`'s loop, FMI 3)",
            fmpy_run,
            fmpy_setup,
            n - 1.0,
        ),
    ];
    for (name, run, setup, steps) in rows {
        report.row(&[
            name.into(),
            run.show(1e-3, 2),
            format!("{:.2}", setup.median * 1e3),
            format!("{:.2}", (run.median - setup.median) / steps * 1e6),
            format!("{:.0}", DURATION / run.median),
        ]);
    }
    let rust_steps = rust_run.median - rust_setup.median;
    let fmpy_steps = fmpy_run.median - fmpy_setup.median;
    let unpack = json_sample(&fmpy["unpack"])?;
    report.line(format!(
        "\nSet-up: the in-process row designs the controller; the masters instantiate and \
         initialise both FMUs. The main job's loop unpacks each FMU once per process \
         (`xtask/python/unpacked.py`); fmpy's own `extract`, which it called at every \
         instantiate before, costs {:.1} ms for the two. Where fmpy's {:.1} µs per step go \
         (one instrumented run, {} {}; the wrapper that times each call adds its own cost, so \
         the rows add up to more):\n",
        unpack.median * 1e3,
        fmpy_steps / (n - 1.0) * 1e6,
        fmpy["python"].as_str().unwrap_or("python"),
        fmpy["fmpy"].as_str().unwrap_or("fmpy"),
    ));
    report.table(&["call per step", "µs per step", "share"]);
    let calls = fmpy["calls"]
        .as_object()
        .ok_or("bench_loop.py gave no calls")?;
    let total: f64 = calls.values().filter_map(|v| v.as_f64()).sum();
    for (name, seconds) in calls {
        let seconds = seconds.as_f64().unwrap_or(0.0);
        report.row(&[
            format!("`{name}`"),
            format!("{:.2}", seconds / n * 1e6),
            format!("{:.0} %", 100.0 * seconds / total),
        ]);
    }
    report.line(format!(
        "\nThe same calls cost {:.2} µs per step from the Rust master: the FMUs' own work is \
         {:.1} % of fmpy's loop, the rest is Python and ctypes.",
        rust_steps / (n - 1.0) * 1e6,
        100.0 * rust_steps / fmpy_steps
    ));
    Ok(Loops {
        rust_steps,
        fmpy_steps,
    })
}

/// The controller FMU instantiated and initialised under `strategy`, then freed (with the
/// library, when it was its last instance: a fresh load designs the start values again).
fn lqr_initialisation(import: &Fmi3Import, strategy: i64) {
    let mut lqr = import
        .instantiate_cs("bench", false, false, false, false, &[])
        .expect("instantiates");
    initialise_lqr(&mut lqr, strategy);
}

/// The controller FMU, instantiated or reset, initialised under `strategy`.
fn initialise_lqr(lqr: &mut InstanceCS, strategy: i64) {
    lqr.set_int64(&[STRATEGY_VR], &[strategy])
        .expect("strategy");
    lqr.enter_initialization_mode(None, 0.0, None)
        .expect("init");
    lqr.exit_initialization_mode().expect("init");
}

/// The section's rows; returns its issue 18 target lines.
fn design_section(report: &mut Report, imports: &Imports) -> Result<Vec<String>, String> {
    report.heading("4. The control design at initialisation (the thesis's nominal plant, θ = 0)");
    report.table(&["step", "µs (spread)"]);
    let p = Params::default();
    let op = operating_point(&p, 0.0).map_err(|e| e.to_string())?;
    let lin = linearize::<8, 2>(&p, &op);
    let q = Strategy::FullState.state_weight(&p, &lin);
    let mut plant = PlantFmu::new(imports.plant())?;
    let equilibrium = |plant: &mut PlantFmu| -> Result<(), String> {
        let fmu = &mut plant.0;
        fmu.reset().map_err(master::fmi_error("plant reset"))?;
        fmu.set_int64(&[INITIALIZATION_VR], &[1]) // equilibrium
            .map_err(master::fmi_error("plant"))?;
        fmu.enter_initialization_mode(None, 0.0, None)
            .map_err(master::fmi_error("plant"))?;
        fmu.exit_initialization_mode()
            .map_err(master::fmi_error("plant"))?;
        Ok(())
    };
    equilibrium(&mut plant)?;
    let mut rows = vec![
        (
            "operating point (6.29): the biceps alone holds θ = 0".to_string(),
            sample(|| {
                black_box(operating_point(&p, 0.0).expect("solves"));
            }),
        ),
        (
            "linearisation: analytic A, B there".into(),
            sample(|| {
                black_box(linearize::<8, 2>(&p, &op));
            }),
        ),
        (
            "Riccati equation and K (full state)".into(),
            sample(|| {
                black_box(
                    optimal_gain(&lin.a, &lin.b, &q, InputWeights::default()).expect("solves"),
                );
            }),
        ),
    ];
    for strategy in Strategy::ALL {
        rows.push((
            format!("whole design, {}", strategy.name()),
            sample(|| {
                black_box(
                    design::<8, 2>(&p, 0.0, strategy, InputWeights::default()).expect("design"),
                );
            }),
        ));
    }
    let full_state = master::strategy_value("full_state")?;
    rows.push((
        "forearm_lqr.fmu: instantiate, initialise (full state), free".into(),
        sample(|| lqr_initialisation(imports.lqr(), full_state)),
    ));
    let mut lqr = imports
        .lqr()
        .instantiate_cs("bench", false, false, false, false, &[])
        .map_err(master::fmi_error("lqr"))?;
    rows.push((
        "forearm_lqr.fmu: fmi3Reset, initialise (full state), as a study between runs".into(),
        sample(|| {
            lqr.reset().expect("resets");
            initialise_lqr(&mut lqr, full_state);
        }),
    ));
    rows.push((
        "forearm_plant.fmu: fmi3Reset, initialise at the equilibrium".into(),
        sample(|| equilibrium(&mut plant).expect("initialises")),
    ));
    let (scaling, targets) = bench_design::rows(imports.lqr())?;
    rows.extend(scaling);
    for (name, time) in rows {
        report.row(&[name, time.show(1e-6, 1)]);
    }
    Ok(targets)
}

fn limit_section(report: &mut Report, core: &Core, fmu: &FmuSteps) {
    report.heading(
        "5. The limit: right-hand sides the accuracy asks for × the cost of one (active \
         scenario)",
    );
    report.table(&[
        "case",
        "RHS evals",
        "× ns per RHS",
        "= limit ms",
        "measured ms",
        "limit × real time",
        "measured / limit",
    ]);
    let active = scenario::active();
    let rhs = |kind| {
        core.rhs
            .iter()
            .find(|(k, _)| *k == kind)
            .map(|(_, s)| s.median)
            .expect("measured")
    };
    let mut row = |case: String, evals: u64, ns: f64, measured: f64| {
        let limit = evals as f64 * ns;
        report.row(&[
            case,
            evals.to_string(),
            format!("{:.1}", ns * 1e9),
            format!("{:.3}", limit * 1e3),
            format!("{:.3}", measured * 1e3),
            format!("{:.0}", active.duration / limit),
            format!("{:.2}", measured / limit),
        ]);
    };
    for (kind, rtol, run, stats) in &core.active {
        row(
            format!("{}, rtol {rtol:.0e}, breakpoints only", kind.name()),
            stats.evaluations,
            rhs(*kind),
            run.median,
        );
    }
    for (kind, step) in fmu {
        let evals = run_communicating(&active, *kind, Drive::Pulse)
            .stats()
            .evaluations;
        row(
            format!("{}, plant FMU at 1 ms", kind.name()),
            evals,
            rhs(*kind),
            step.median * steps(&active) as f64,
        );
    }
    let landing = run_communicating(&active, FormulationKind::default(), Drive::EveryStep)
        .stats()
        .evaluations;
    let (_, _, _, breakpoints) = core
        .active
        .iter()
        .find(|(k, rtol, ..)| *k == FormulationKind::default() && *rtol == 1e-6)
        .expect("measured");
    report.line(format!(
        "\nAt 1 ms communication steps the integrator keeps its own step ({:.1} ms on average \
         in the breakpoint run at rtol 1e-6) while the inputs stay the same, and answers the \
         points inside it from its dense output. A doStep whose inputs changed lands on its \
         end, a fresh first stage and one Dormand–Prince step: with inputs new at every step \
         (the pulse nudged by 1e-9, as in section 2) the force–velocity plant takes {landing} \
         evaluations for the 3000 doSteps.",
        1e3 * active.duration / breakpoints.accepted as f64,
    ));
}

/// The peers beside forearm_plant.fmu driven the way they are (`free`: two doSteps, at the
/// pulse's edges) and at 1 ms (`stepped`), both per 3 s of the active scenario.
/// The movement planner against OpenSim Moco (issue 17), when the peers are installed.
#[cfg(feature = "planning")]
fn planning_section(report: &mut Report, install: bool) -> Result<(), String> {
    let Some(table) = peers::planning(install)? else {
        return Ok(());
    };
    report.heading("7. Planning a movement: the project's planner and OpenSim Moco, this run");
    report.line(
        "Direct collocation of the reach θ = 0 → −π/4 in 0.5 s at minimum ∫Σu² dt, \
         Hermite–Simpson, the same mesh and IPOPT tolerance; Moco on the peer elbow with the \
         thesis's paths and DeGrooteFregly2016 muscles (docs/planning.md).\n",
    );
    report.line(table);
    Ok(())
}

fn peers_section(
    report: &mut Report,
    install: bool,
    free: f64,
    stepped: f64,
) -> Result<Vec<(String, f64)>, String> {
    let Some(found) = peers::measure(install)? else {
        report.line(
            "\n(Peers not installed: `cargo xtask bench --peers` installs OpenSim and MyoSuite \
             into target/bench-venv and measures them in this run.)",
        );
        return Ok(vec![]);
    };
    report.heading(
        "6. Peers: the same 0.1 s biceps pulse from the same rest, 3 s, measured in this run",
    );
    report.table(&[
        "simulator",
        "integration",
        "states",
        "steps",
        "CPU ms per 3 s (spread)",
        "× real time",
        "forearm_plant.fmu faster: driven alike",
        "at 1 ms doSteps",
    ]);
    report.row(&[
        "forearm_plant.fmu (C ABI), force-velocity".into(),
        "Dormand–Prince 5(4), rtol 1e-6".into(),
        "8".into(),
        String::new(),
        format!(
            "{:.3} driven alike, {:.3} at 1 ms",
            free * 1e3,
            stepped * 1e3
        ),
        format!("{:.0}, {:.0}", 3.0 / free, 3.0 / stepped),
        String::new(),
        String::new(),
    ]);
    let mut ratios = vec![];
    for row in &found.rows {
        match row {
            peers::PeerRow::Absent { name, reason } => report.row(&[
                name.clone(),
                format!("absent: {reason}"),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
            ]),
            peers::PeerRow::Present(peer) => {
                let control = match (peer.accuracy, peer.timestep) {
                    (Some(accuracy), _) => format!("accuracy {accuracy:e}"),
                    (None, Some(dt)) => format!("fixed {dt} s"),
                    (None, None) => String::new(),
                };
                let cpu = peer.cpu_seconds;
                ratios.push((peer.name.clone(), cpu.median / free));
                report.row(&[
                    format!("{} {}", peer.name, peer.version),
                    format!("{} {control}", peer.integrator),
                    peer.states.to_string(),
                    peer.steps.to_string(),
                    cpu.show(1e-3, 2),
                    format!("{:.0}", 3.0 / cpu.median),
                    format!("{:.0}", cpu.median / free),
                    format!("{:.0}", cpu.median / stepped),
                ]);
            }
        }
    }
    report.line(
        "\nDriven alike: the inputs change at 0.1 s only, so the FMU takes two doSteps (0–0.1 s, \
         0.1–3 s), as OpenSim integrates in two calls and MuJoCo steps on its own clock; its \
         time includes fmi3Reset and the initialisation, as OpenSim's includes the Manager's. \
         The models: docs/performance.md.",
    );
    for row in &found.rows {
        if let peers::PeerRow::Present(peer) = row {
            report.line(format!(
                "- {}: {}; timed: {}; θ(3 s) = {:.4} rad",
                peer.name, peer.simulated, peer.timed, peer.final_angle
            ));
        }
    }
    Ok(ratios)
}

/// A line of the machine the figures were measured on.
fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| {
            info.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let rustc = Command::new("rustc")
        .arg("--version")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_default();
    format!("{cpu}, {cores} CPUs available; {rustc}; release profile")
}

pub struct Options {
    /// Write the report here; into an existing file between its bench markers.
    pub out: Option<PathBuf>,
    /// Install the peers into target/bench-venv first.
    pub peers: bool,
}

pub fn run(options: &Options) -> Result<(), String> {
    let imports = Imports::packaged()?;
    let mut report = Report::default();
    report.line(format!("Measured on {}.", machine()));
    let core = core_section(&mut report)?;
    let fmu = fmu_section(&mut report, &imports)?;
    report.line(crate::bench_landing::section(imports.plant())?);
    let loops = loop_section(&mut report, &imports)?;
    let design_targets = design_section(&mut report, &imports)?;
    limit_section(&mut report, &core, &fmu);
    let default_step = fmu
        .iter()
        .find(|(k, _)| *k == FormulationKind::default())
        .map(|(_, s)| s.median)
        .expect("measured");
    let fmu_run = default_step * steps(&scenario::active()) as f64;
    let mut fmu_instance = PlantFmu::new(imports.plant())?;
    let active = scenario::active();
    // Reset and initialisation included, as the peers' times include their set-up.
    let free = sample(|| fmu_instance.run_free(&active)).median;
    let ratios = peers_section(&mut report, options.peers, free, fmu_run)?;
    #[cfg(feature = "planning")]
    planning_section(&mut report, options.peers)?;
    let study = bench_study::study_section(&mut report)?;

    report.heading("Targets (issue 18)");
    design_targets
        .into_iter()
        .for_each(|line| report.line(line));
    bench_study::targets(&mut report, &study);

    report.heading("Targets (issue 8)");
    let check = |met: bool| if met { "met" } else { "NOT met" };
    let factor = STEP / default_step;
    report.line(format!(
        "- forearm_plant.fmu at 1 ms through its C ABI, the active scenario (inputs constant \
         but at the pulse's edges): {factor:.0} × real time (target ≥ {TARGET_REAL_TIME:.0}: \
         {}); with inputs new at every step see section 2's last column",
        check(factor >= TARGET_REAL_TIME)
    ));
    for (name, target) in [("opensim", TARGET_OPENSIM), ("mujoco", TARGET_MUJOCO)] {
        match ratios.iter().find(|(peer, _)| peer == name) {
            Some((peer, ratio)) => report.line(format!(
                "- against {peer}, driven alike: {ratio:.0} × faster (target ≥ {target:.0}: {})",
                check(*ratio >= target)
            )),
            None => report.line(format!("- against {name}: not measured (no `--peers`)")),
        }
    }
    report.line(format!(
        "- the fmpy closed loop: the FMUs' own work is {:.1} % of its time",
        100.0 * loops.rust_steps / loops.fmpy_steps
    ));
    if let Some(path) = &options.out {
        write_report(path, &report.0)?;
    }
    Ok(())
}

/// Writes `table` to `path`: between the bench markers of an existing file, else whole.
fn write_report(path: &Path, table: &str) -> Result<(), String> {
    let io = |e: std::io::Error| format!("{}: {e}", path.display());
    let text = match std::fs::read_to_string(path) {
        Ok(existing) => {
            let (Some(begin), Some(end)) = (existing.find(BEGIN), existing.find(END)) else {
                return Err(format!(
                    "{}: exists without the markers {BEGIN} … {END}",
                    path.display()
                ));
            };
            format!("{}{BEGIN}\n{table}{}", &existing[..begin], &existing[end..])
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            format!("# cargo xtask bench\n\n{BEGIN}\n{table}{END}\n")
        }
        Err(e) => return Err(io(e)),
    };
    std::fs::write(path, text).map_err(io)?;
    println!("wrote {}", path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_report_replaces_only_what_lies_between_the_markers() {
        let dir = std::env::temp_dir().join(format!("bench-report-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("performance.md");
        std::fs::write(&path, format!("intro\n{BEGIN}\nold\n{END}\nafter\n")).unwrap();
        write_report(&path, "new\n").unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text, format!("intro\n{BEGIN}\nnew\n{END}\nafter\n"));
        std::fs::write(&path, "no markers\n").unwrap();
        assert!(
            write_report(&path, "new\n")
                .unwrap_err()
                .contains("markers")
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_sample_is_ordered_and_scales() {
        let mut calls = 0u64;
        let s = sample(|| {
            calls += 1;
            black_box((0..1000).sum::<u64>());
        });
        assert!(s.min <= s.median && s.median <= s.max && s.min > 0.0);
        assert!(calls > BATCHES as u64);
        let ms = s.scaled(1e3);
        assert_eq!(ms.median, s.median * 1e3);
    }
}
