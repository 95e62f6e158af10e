//! The bench's landing-step rows: a doStep whose inputs changed lands exactly on its end, and a
//! closed loop changes them at every step. Measured for the thesis's forearm and for elbow6,
//! at low and at high activation (and the forearm under its LQR's excitations), with each
//! landing method the integrator offers ([`Landing`]) in the library, and through each plant
//! FMU's C ABI with its own.

use crate::bench::{Sample, sample};
use crate::master;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{Common, Fmi3Model, GetSet};
use forearm::Params;
use forearm::control::lqr::{InputWeights, Limits, Strategy, design, perturbed};
use forearm::formulation::{ForceVelocity, Formulation, Inputs, PhysicalState};
use forearm::integrator::{Landing, Stats};
use forearm::muscle_set::{elbow6_set, forearm};
use forearm::operating_point::operating_point;
use forearm::plant::{Plant, Tolerances};
use std::fmt::Write;
use std::hint::black_box;

/// Communication step, s, and steps per run (3 s).
const STEP: f64 = 1e-3;
const STEPS: usize = 3000;
/// The regimes: every excitation at this level, u1 nudged by 1e-9 at every other step so that
/// the inputs are new at every step, from the FMU's default start (the equilibrium at θ = 0).
const REGIMES: [(&str, f64); 2] = [
    ("low activation (u = 0.02)", 0.02),
    ("high activation (u = 0.7)", 0.7),
];
const LANDINGS: [(&str, Landing); 2] = [
    (
        "Bogacki–Shampine 3(2) first (default)",
        Landing::ThirdOrderFirst,
    ),
    ("Dormand–Prince 5(4) alone (before)", Landing::DormandPrince),
];

fn excitation<const M: usize>(level: f64, k: usize) -> [f64; M] {
    let mut u = [level; M];
    if k % 2 == 1 {
        u[0] += 1e-9;
    }
    u
}

/// A run's start and the excitations of each doStep.
struct Drive<const M: usize> {
    start: PhysicalState<M>,
    excitations: Vec<[f64; M]>,
}

impl<const M: usize> Drive<M> {
    /// Every excitation at `level` from the operating point at θ = 0.
    fn level(p: &Params<M>, level: f64) -> Self {
        Self {
            start: operating_point(p, 0.0)
                .expect("an equilibrium at θ = 0")
                .state,
            excitations: (0..STEPS).map(|k| excitation(level, k)).collect(),
        }
    }
}

/// The [`REGIMES`] of `p`.
fn levels<const M: usize>(p: &Params<M>) -> [(&'static str, Drive<M>); 2] {
    REGIMES.map(|(regime, level)| (regime, Drive::level(p, level)))
}

/// The forearm's closed loop (full-state LQR from the thesis's perturbation, as in section
/// 3) run at rtol 1e-12: its start and its controller's excitations, replayed open loop so
/// that every landing method gets the same inputs.
fn lqr_drive(p: &Params) -> Drive<2> {
    let d = design(p, 0.0, Strategy::FullState, InputWeights::default()).expect("design");
    let start = ForceVelocity::physical(p, &perturbed(&d, 1.0));
    let tight = Tolerances {
        rtol: 1e-12,
        atol: 1e-14,
        ..Tolerances::default()
    };
    let mut plant: Plant<8, ForceVelocity> = Plant::new(*p, &start, 0.0, tight).expect("valid");
    let mut excitations = Vec::with_capacity(STEPS);
    for k in 0..STEPS {
        let excitation = d.control(plant.integrator().state(), Limits::default());
        excitations.push(excitation);
        let inputs = Inputs {
            excitation,
            external_moment: 0.0,
        };
        plant
            .step_watching(inputs, (k + 1) as f64 * STEP, |_, _| {})
            .expect("integrates");
    }
    Drive { start, excitations }
}

/// The state after each doStep and the plant's counters.
fn run<const N: usize, const M: usize>(
    p: &Params<M>,
    drive: &Drive<M>,
    tolerances: Tolerances,
) -> (Vec<[f64; N]>, Stats)
where
    ForceVelocity: Formulation<N, M>,
{
    let mut plant: Plant<N, ForceVelocity, M, N> =
        Plant::new(*p, &drive.start, 0.0, tolerances).expect("valid");
    let mut states = Vec::with_capacity(STEPS);
    for (k, &excitation) in drive.excitations.iter().enumerate() {
        let inputs = Inputs {
            excitation,
            external_moment: 0.0,
        };
        plant
            .step_watching(inputs, (k + 1) as f64 * STEP, |_, _| {})
            .expect("integrates");
        states.push(*plant.integrator().state());
    }
    (states, plant.integrator().stats())
}

/// The largest error of `states` against `reference`, in units of the FMU's tolerance
/// atol·nominal + rtol·|x| of each state.
fn error_in_tolerances<const N: usize, const M: usize>(
    p: &Params<M>,
    states: &[[f64; N]],
    reference: &[[f64; N]],
) -> f64
where
    ForceVelocity: Formulation<N, M>,
{
    let t = Tolerances::default();
    let nominal = ForceVelocity::nominal(p);
    let mut worst: f64 = 0.0;
    for (x, r) in states.iter().zip(reference) {
        for i in 0..N {
            worst = worst.max((x[i] - r[i]).abs() / (t.atol * nominal[i] + t.rtol * r[i].abs()));
        }
    }
    worst
}

fn spread(s: Sample, unit: f64) -> String {
    format!(
        "{:.3} ({:.3}–{:.3})",
        s.median / unit,
        s.min / unit,
        s.max / unit
    )
}

/// The library rows of one muscle set: each drive with each landing method.
fn core_rows<const N: usize, const M: usize>(
    out: &mut String,
    set: &str,
    p: &Params<M>,
    drives: &[(&str, Drive<M>)],
) where
    ForceVelocity: Formulation<N, M>,
{
    for (regime, drive) in drives {
        let tight = Tolerances {
            rtol: 1e-12,
            atol: 1e-14,
            ..Tolerances::default()
        };
        let (reference, _) = run::<N, M>(p, drive, tight);
        for (method, landing) in LANDINGS {
            let tolerances = Tolerances {
                landing,
                ..Tolerances::default()
            };
            let (states, stats) = run::<N, M>(p, drive, tolerances);
            let time = sample(|| {
                black_box(run::<N, M>(p, drive, tolerances));
            });
            let time = per_step(time, 0.0);
            writeln!(
                out,
                "| {set} | {regime} | {method} | {:.2} | {} | {} | {:.0} | {:.1} |",
                stats.evaluations as f64 / STEPS as f64,
                stats.rejected,
                spread(time, 1e-6),
                STEP / time.median,
                error_in_tolerances(p, &states, &reference),
            )
            .expect("a String");
        }
    }
}

/// A run's CPU seconds per doStep, `set_up` seconds taken off first.
fn per_step(run: Sample, set_up: f64) -> Sample {
    let n = STEPS as f64;
    Sample {
        median: (run.median - set_up) / n,
        min: (run.min - set_up) / n,
        max: (run.max - set_up) / n,
    }
}

/// fmi3Reset and the default initialisation: the equilibrium at θ = 0.
fn initialise(fmu: &mut InstanceCS) {
    fmu.reset().expect("reset");
    fmu.enter_initialization_mode(None, 0.0, Some(STEPS as f64 * STEP))
        .expect("initialisation");
    fmu.exit_initialization_mode().expect("initialised");
}

/// One plant FMU at 1 ms with inputs new at every step, `M` excitations at value references
/// 1 … M: CPU seconds per doStep (the reset and initialisation taken off).
fn fmu_per_step<const M: usize>(import: &Fmi3Import, level: f64) -> Result<Sample, String> {
    let mut fmu: InstanceCS = import
        .instantiate_cs("bench", false, false, false, false, &[])
        .map_err(master::fmi_error("plant"))?;
    let inputs: [u32; M] = std::array::from_fn(|i| i as u32 + 1);
    let init = sample(|| initialise(&mut fmu)).median;
    let run = sample(|| {
        initialise(&mut fmu);
        for k in 0..STEPS {
            fmu.set_float64(&inputs, &excitation::<M>(level, k))
                .expect("inputs");
            master::do_step(&mut fmu, "plant", k as f64 * STEP, STEP).expect("steps");
        }
    });
    Ok(per_step(run, init))
}

/// The landing section of `cargo xtask bench`, as markdown.
pub fn section(forearm_plant: &Fmi3Import) -> Result<String, String> {
    let mut out = String::from(
        "\n### 2b. Landing steps: the plant at 1 ms with inputs new at every step, \
         force–velocity, the FMU's default tolerances (rtol 1e-6, atol 1e-8 of each state's \
         nominal size)\n\n\
         | set | regime | landing | RHS evals per doStep | rejected steps | library µs per \
         doStep (spread) | × real time | largest error / tolerance |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    let [low, high] = levels(forearm());
    let lqr = ("LQR loop's excitations (section 3)", lqr_drive(forearm()));
    core_rows::<8, 2>(&mut out, "forearm", forearm(), &[lqr, low, high]);
    let elbow6: Params<6> = elbow6_set().params().ok_or("elbow6 is a six-muscle set")?;
    core_rows::<20, 6>(&mut out, "elbow6", &elbow6, &levels(&elbow6));
    out.push_str(
        "\nEach run: 3000 doSteps of 1 ms from the equilibrium at θ = 0, every excitation at \
         the regime's level and u1 nudged by 1e-9 at every other step, so that every doStep \
         lands; or the forearm's closed loop from the thesis's perturbation, its controller's \
         excitations recorded at rtol 1e-12 and replayed. Largest error: over every state at every step end, against the same run at \
         rtol 1e-12, in units of atol·nominal + rtol·|x| (the global error of 3000 steps, \
         each within the tolerance).\n\n\
         | plant FMU (C ABI) | regime | µs per doStep (spread) | × real time |\n|---|---|---|---|\n",
    );
    crate::fmu::package_project()?;
    let elbow6_path = crate::root().join("target/fmu/elbow6_plant.fmu");
    let elbow6_plant: Fmi3Import = fmi::import::from_path(&elbow6_path)
        .map_err(|e| format!("{}: {e}", elbow6_path.display()))?;
    for (regime, level) in REGIMES {
        for (name, time) in [
            (
                "forearm_plant.fmu",
                fmu_per_step::<2>(forearm_plant, level)?,
            ),
            ("elbow6_plant.fmu", fmu_per_step::<6>(&elbow6_plant, level)?),
        ] {
            writeln!(
                out,
                "| {name} | {regime} | {} | {:.0} |",
                spread(time, 1e-6),
                STEP / time.median
            )
            .expect("a String");
        }
    }
    Ok(out)
}
