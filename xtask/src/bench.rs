//! `cargo xtask bench`: CPU time of the Chapter V scenarios and of one right-hand side.

use cpu_time::ThreadTime;
use forearm::formulation::{
    ForceVelocity, ForearmSystem, Formulation, Full, Inputs, LengthVelocity, PhysicalState,
};
use forearm::integrator::OdeSystem;
use forearm::plant::{AnyPlant, Tolerances};
use forearm::scenario::{self, Scenario};
use forearm::{FormulationKind, Params};
use std::fmt::Write as _;
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

/// Batches timed per figure; the median is reported.
const BATCHES: usize = 7;
/// Smallest CPU time of one batch, so that the clock's resolution does not matter.
const MIN_BATCH: Duration = Duration::from_millis(40);

/// Median CPU time of one call of `work`, in seconds.
pub fn cpu_seconds(mut work: impl FnMut()) -> f64 {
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
    batches[BATCHES / 2]
}

fn tolerances(rtol: f64) -> Tolerances {
    Tolerances {
        rtol,
        atol: rtol * 1e-2,
        ..Tolerances::default()
    }
}

/// The scenario stepped as an FMU master would: a doStep every 1 ms, landing on each.
fn run_communicating(scenario: &Scenario, kind: FormulationKind, rtol: f64) -> AnyPlant {
    let mut plant = AnyPlant::new(
        kind,
        scenario.params,
        &scenario.initial,
        0.0,
        tolerances(rtol),
    )
    .expect("scenario is valid");
    let steps = (scenario.duration / 1e-3).round() as usize;
    for k in 1..=steps {
        let t = (k - 1) as f64 * 1e-3;
        let u1 = if t < scenario.pulse { 1.0 } else { 0.0 };
        plant
            .set_inputs(Inputs {
                excitation: [u1, 0.0],
                external_moment: 0.0,
            })
            .expect("valid inputs");
        plant
            .advance_to(k as f64 * 1e-3)
            .expect("scenario integrates");
    }
    plant
}

fn rhs_nanoseconds<const N: usize, F: Formulation<N>>(p: &Params, s: &PhysicalState) -> f64 {
    let system = ForearmSystem {
        params: p,
        inputs: Inputs {
            excitation: [0.3, 0.1],
            external_moment: 0.0,
        },
        formulation: F::default(),
    };
    let x = F::state(s);
    const CALLS: u32 = 10_000;
    let per_batch = cpu_seconds(|| {
        for _ in 0..CALLS {
            black_box(system.derivative(0.0, black_box(&x), 0));
        }
    });
    per_batch / f64::from(CALLS) * 1e9
}

pub fn run(out: Option<&Path>) -> Result<(), String> {
    let mut report = String::new();
    let line = |report: &mut String, text: String| {
        println!("{text}");
        report.push_str(&text);
        report.push('\n');
    };
    line(
        &mut report,
        "## Chapter V scenarios, 3 s simulated, breakpoints only (CPU time per run)\n".into(),
    );
    line(
        &mut report,
        "| scenario | formulation | rtol | CPU ms | × real time | accepted | rejected | rhs evals |"
            .into(),
    );
    line(&mut report, "|---|---|---|---|---|---|---|---|".into());
    for scenario in scenario::all() {
        for kind in FormulationKind::ALL {
            for rtol in [1e-6, 1e-8] {
                let plant = scenario
                    .run(kind, tolerances(rtol))
                    .map_err(|e| e.to_string())?;
                let stats = plant.stats();
                let seconds = cpu_seconds(|| {
                    black_box(scenario.run(kind, tolerances(rtol)).expect("integrates"));
                });
                line(
                    &mut report,
                    format!(
                        "| {} | {} | {rtol:.0e} | {:.3} | {:.0} | {} | {} | {} |",
                        scenario.name,
                        kind.name(),
                        seconds * 1e3,
                        scenario.duration / seconds,
                        stats.accepted,
                        stats.rejected,
                        stats.evaluations,
                    ),
                );
            }
        }
    }
    line(
        &mut report,
        "\n## Active scenario with a doStep every 1 ms (input set and landing at each)\n".into(),
    );
    line(
        &mut report,
        "| formulation | rtol | CPU ms | µs per doStep | rhs evals |".into(),
    );
    line(&mut report, "|---|---|---|---|---|".into());
    let active = scenario::active();
    for kind in FormulationKind::ALL {
        for rtol in [1e-6, 1e-8] {
            let evaluations = run_communicating(&active, kind, rtol).stats().evaluations;
            let seconds = cpu_seconds(|| {
                black_box(run_communicating(&active, kind, rtol));
            });
            line(
                &mut report,
                format!(
                    "| {} | {rtol:.0e} | {:.3} | {:.2} | {evaluations} |",
                    kind.name(),
                    seconds * 1e3,
                    seconds / 3000.0 * 1e6,
                ),
            );
        }
    }
    let p = Params::default();
    let s =
        PhysicalState::from_tendon_forces(&p, 0.2, 0.5, [300.0, 40.0], [0.02, -0.01], [0.3, 0.1]);
    line(&mut report, "\n## One right-hand side evaluation\n".into());
    line(&mut report, "| formulation | ns per call |".into());
    line(&mut report, "|---|---|".into());
    for (kind, ns) in [
        (FormulationKind::Full, rhs_nanoseconds::<10, Full>(&p, &s)),
        (
            FormulationKind::LengthVelocity,
            rhs_nanoseconds::<8, LengthVelocity>(&p, &s),
        ),
        (
            FormulationKind::ForceVelocity,
            rhs_nanoseconds::<8, ForceVelocity>(&p, &s),
        ),
    ] {
        line(&mut report, format!("| {} | {ns:.1} |", kind.name()));
    }
    if let Some(path) = out {
        let mut text = String::new();
        let _ = writeln!(text, "# Benchmark (cargo xtask bench)\n");
        text.push_str(&report);
        std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
}
