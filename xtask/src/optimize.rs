//! `cargo xtask optimize`: a movement planned by direct collocation (src/planning), written
//! as a plan file (CSV in the plant's names), a JSON summary beside it and a plot, and
//! checked by replaying its excitations open loop through the project's integrator.

use crate::root;
use crate::suite;
use clap::Args;
use forearm::movement::Movement;
use forearm::muscle_set::{elbow6_set, forearm};
use forearm::params::Params;
use forearm::planning::solve::{Plan, plan};
use forearm::planning::{Cost, Duration, Problem, Scheme, mesh};
use serde_json::json;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

#[derive(Args)]
#[command(allow_negative_numbers = true)]
pub struct OptimizeArgs {
    /// Start angle θ0 in rad, at rest in its equilibrium.
    #[arg(long, allow_hyphen_values = true)]
    from: f64,
    /// End angle θ1 in rad, held at rest.
    #[arg(long, allow_hyphen_values = true)]
    to: f64,
    /// Duration in s (the first guess with --free-duration).
    #[arg(long, default_value_t = 0.5)]
    duration: f64,
    /// Let the duration vary in [MIN, MAX] s, priced by --time-weight.
    #[arg(long, num_args = 2, value_names = ["MIN", "MAX"])]
    free_duration: Option<Vec<f64>>,
    #[arg(long, default_value_t = 50)]
    intervals: usize,
    /// hermite_simpson or trapezoidal.
    #[arg(long, default_value = "hermite_simpson")]
    scheme: String,
    /// IPOPT's tolerance.
    #[arg(long, default_value_t = 1e-8)]
    tol: f64,
    /// Weight of ∫Σu² dt.
    #[arg(long, default_value_t = 1.0)]
    excitation_weight: f64,
    /// Weight of ∫Σa² dt.
    #[arg(long, default_value_t = 0.0)]
    activation_weight: f64,
    /// Weight of ∫Σ(Ft/Fo)² dt.
    #[arg(long, default_value_t = 0.0)]
    tendon_force_weight: f64,
    /// Weight of ∫θ⃛² dt.
    #[arg(long, default_value_t = 0.0)]
    jerk_weight: f64,
    /// Weight of the duration (free duration only).
    #[arg(long, default_value_t = 0.0)]
    time_weight: f64,
    /// forearm or elbow6.
    #[arg(long, default_value = "forearm")]
    muscles: String,
    /// Refine the mesh this many times, each time bisecting the intervals whose local error
    /// estimate reaches a tenth of the largest, and solve again from the last solution.
    #[arg(long, default_value_t = 0)]
    adapt: usize,
    /// Also solve on the (final) mesh doubled, from this solution, and report the cost's
    /// change.
    #[arg(long)]
    refine: bool,
    /// Print IPOPT's iteration log.
    #[arg(long)]
    verbose: bool,
    /// The plan file; its .json summary and .png plot go beside it.
    #[arg(long, default_value = "out/plan.csv")]
    out: PathBuf,
}

/// The reach, θ = 0 → −π/4 in 0.5 s at minimum summed squared excitation on 100
/// intervals, planned into `out` (the movement demo's plan).
pub fn plan_reach(out: &Path) -> Result<(), String> {
    run(&OptimizeArgs {
        from: 0.0,
        to: -std::f64::consts::FRAC_PI_4,
        duration: 0.5,
        free_duration: None,
        intervals: 100,
        scheme: Scheme::HermiteSimpson.name().into(),
        tol: 1e-8,
        excitation_weight: 1.0,
        activation_weight: 0.0,
        tendon_force_weight: 0.0,
        jerk_weight: 0.0,
        time_weight: 0.0,
        muscles: "forearm".into(),
        adapt: 0,
        refine: false,
        verbose: false,
        out: out.to_path_buf(),
    })
}

/// The share of the largest interval error from which `--adapt` bisects an interval.
const ADAPT_FRACTION: f64 = 0.1;

pub fn run(args: &OptimizeArgs) -> Result<(), String> {
    let scheme = Scheme::from_name(&args.scheme)
        .ok_or_else(|| format!("--scheme {}: hermite_simpson or trapezoidal", args.scheme))?;
    let duration = match args.free_duration.as_deref() {
        Some(&[min, max]) => Duration::Free {
            guess: args.duration,
            min,
            max,
        },
        _ => Duration::Fixed(args.duration),
    };
    let problem = Problem {
        from: args.from,
        to: args.to,
        duration,
        cost: Cost {
            excitation: args.excitation_weight,
            activation: args.activation_weight,
            tendon_force: args.tendon_force_weight,
            jerk: args.jerk_weight,
            final_time: args.time_weight,
        },
        scheme,
        intervals: args.intervals,
        tolerance: args.tol,
    };
    match args.muscles.as_str() {
        "forearm" => solve_and_write::<8, 2>(forearm(), &problem, args, |i| format!("u{}", i + 1)),
        "elbow6" => {
            let set = elbow6_set();
            let p = set.params::<6>().expect("elbow6 has six muscles");
            solve_and_write::<20, 6>(&p, &problem, args, |i| {
                format!("{}.excitation", p.muscles[i].name)
            })
        }
        other => Err(format!("--muscles {other}: forearm or elbow6")),
    }
}

fn solve_and_write<const N: usize, const M: usize>(
    p: &Params<M>,
    problem: &Problem,
    args: &OptimizeArgs,
    excitation_name: impl Fn(usize) -> String,
) -> Result<(), String> {
    let print_level = if args.verbose { 5 } else { 0 };
    let solve = |mesh: Option<&[f64]>, guess: Option<&Movement<M>>| {
        plan::<N, M>(p, problem, mesh, guess, print_level).map_err(|e| e.to_string())
    };
    let mut solved = solve(None, None)?;
    let mut adapt_seconds = solved.solve_seconds;
    for _ in 0..args.adapt {
        let finer = mesh::refined(&solved.mesh, &solved.interval_errors, ADAPT_FRACTION);
        solved = solve(Some(&finer), Some(&solved.movement))?;
        adapt_seconds += solved.solve_seconds;
    }
    let refined = if args.refine {
        Some(solve(
            Some(&mesh::doubled(&solved.mesh)),
            Some(&solved.movement),
        )?)
    } else {
        None
    };
    let names: [String; M] = std::array::from_fn(excitation_name);
    let mut csv = Vec::new();
    solved
        .movement
        .write_csv(p.names(), &names, &mut csv)
        .map_err(|e| e.to_string())?;
    if let Some(dir) = args.out.parent() {
        fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    fs::write(&args.out, csv).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let summary = summary(&solved, refined.as_ref(), args, adapt_seconds);
    let json_path = args.out.with_extension("json");
    fs::write(
        &json_path,
        serde_json::to_string_pretty(&summary).expect("json") + "\n",
    )
    .map_err(|e| format!("{}: {e}", json_path.display()))?;
    println!("{}", serde_json::to_string_pretty(&summary).expect("json"));
    plot(&args.out)
}

fn summary<const M: usize>(
    solved: &Plan<M>,
    refined: Option<&Plan<M>>,
    args: &OptimizeArgs,
    adapt_seconds: f64,
) -> serde_json::Value {
    let problem = &solved.problem;
    let (duration, free) = match problem.duration {
        Duration::Fixed(t) => (t, None),
        Duration::Free { min, max, .. } => (solved.movement.span().1, Some([min, max])),
    };
    json!({
        "problem": {
            "muscles": args.muscles,
            "from": problem.from,
            "to": problem.to,
            "duration": duration,
            "free_duration": free,
            "intervals": solved.mesh.len() - 1,
            "scheme": problem.scheme.name(),
            "tolerance": problem.tolerance,
            "cost": {
                "excitation": problem.cost.excitation,
                "activation": problem.cost.activation,
                "tendon_force": problem.cost.tendon_force,
                "jerk": problem.cost.jerk,
                "final_time": problem.cost.final_time,
            },
        },
        "status": "solved",
        "solver": "ipopt 3.11 with MUMPS",
        "hessian": solved.hessian,
        "ipopt_status": solved.status,
        "objective": solved.objective,
        "iterations": solved.iterations,
        "solve_seconds": solved.solve_seconds,
        "adapt": {
            "passes": args.adapt,
            "solve_seconds": adapt_seconds,
            "smallest_interval": solved.mesh.windows(2).map(|w| (w[1] - w[0]) * duration).fold(f64::INFINITY, f64::min),
            "largest_interval_error": solved.interval_errors.iter().fold(0.0f64, |m, &e| m.max(e)),
        },
        "complementarity": solved.complementarity,
        "replay": {
            "final_angle_error_deg": solved.replay.final_error_deg,
            "rms_angle_difference_deg": solved.replay.rms_deg,
            "final_velocity": solved.replay.final_velocity,
        },
        "refined": refined.map(|r| json!({
            "intervals": r.problem.intervals,
            "objective": r.objective,
            "iterations": r.iterations,
            "solve_seconds": r.solve_seconds,
            "relative_change": (r.objective - solved.objective) / solved.objective,
        })),
    })
}

/// The plan's plot beside it (xtask/python/plot_plan.py, in the project's venv).
fn plot(csv: &Path) -> Result<(), String> {
    let python = suite::python_env()?;
    let script = root().join("xtask/python/plot_plan.py");
    let status = Command::new(python)
        .arg(script)
        .arg(csv)
        .status()
        .map_err(|e| format!("plot_plan.py: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("plot_plan.py failed: {status}"))
    }
}
