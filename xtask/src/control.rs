//! `cargo xtask closed-loop`, `cargo xtask linearization` and `cargo xtask delay-margins`: the
//! library's control design, for the Python tests and anyone who wants the numbers.

use forearm::Params;
use forearm::control::delay::largest_stable_delay;
use forearm::control::lqr::{
    ClosedLoop, InputWeights, Limits, Strategy, design, nominal, perturbed,
};
use forearm::integrator::{Integrator, OdeSystem, Settings};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;

pub fn strategy(name: &str) -> Result<Strategy, String> {
    Strategy::ALL
        .into_iter()
        .find(|s| s.name() == name)
        .ok_or_else(|| {
            let names: Vec<_> = Strategy::ALL.iter().map(|s| s.name()).collect();
            format!("unknown strategy {name:?}; one of {}", names.join(", "))
        })
}

/// The nonlinear plant under continuous LQR feedback from xn + `scale`·z0, sampled every
/// `interval` s to `duration` s, as CSV.
pub fn closed_loop(
    strategy: Strategy,
    scale: f64,
    duration: f64,
    interval: f64,
    out: &Path,
) -> Result<(), String> {
    let p = Params::default();
    let d =
        design::<8, 2>(&p, 0.0, strategy, InputWeights::default()).map_err(|e| e.to_string())?;
    let limits = Limits::default();
    let system = ClosedLoop {
        params: &p,
        design: &d,
        limits,
    };
    let x0 = perturbed(&d, scale);
    let settings = Settings {
        rtol: 1e-10,
        atol: nominal(&p).map(|n| 1e-12 * n),
        ..Settings::default()
    };
    let mut integrator = Integrator::new(0.0, x0, system.next_mode(0.0, &x0, 0), settings);
    let mut csv = String::from(
        "time,elbow.angle,elbow.velocity,biceps.tendon_force,triceps.tendon_force,\
         biceps.fiber_velocity,triceps.fiber_velocity,biceps.activation,triceps.activation,u1,u2\n",
    );
    let mut row = |t: f64, x: &[f64; 8]| {
        let u = d.control(x, limits);
        let _ = write!(csv, "{t}");
        for v in x.iter().chain(&u) {
            let _ = write!(csv, ",{v}");
        }
        csv.push('\n');
    };
    row(0.0, &x0);
    let samples = (duration / interval).round() as usize;
    let mut next = 1;
    integrator
        .advance_observed(&system, duration, |segment| {
            while next <= samples {
                let t = (next as f64 * interval).min(duration);
                if t > segment.t1 {
                    break;
                }
                row(t, &segment.eval(t));
                next += 1;
            }
        })
        .map_err(|e| e.to_string())?;
    std::fs::write(out, csv).map_err(|e| format!("{}: {e}", out.display()))
}

/// A, B, C, xn, un and K of every strategy at the thesis's weights, as JSON.
pub fn linearization(out: &Path) -> Result<(), String> {
    let p = Params::default();
    let matrix = |rows: usize, cols: usize, at: &dyn Fn(usize, usize) -> f64| {
        (0..rows)
            .map(|i| (0..cols).map(|k| at(i, k)).collect::<Vec<_>>())
            .collect::<Vec<_>>()
    };
    let mut strategies = serde_json::Map::new();
    let mut common = None;
    for s in Strategy::ALL {
        let d = design::<8, 2>(&p, 0.0, s, InputWeights::default()).map_err(|e| e.to_string())?;
        let lin = &d.linearization;
        common.get_or_insert_with(|| {
            serde_json::json!({
                "A": matrix(8, 8, &|i, k| lin.a[(i, k)]),
                "B": matrix(8, 2, &|i, k| lin.b[(i, k)]),
                "C": matrix(8, 8, &|i, k| lin.c[(i, k)]),
                "x_op": lin.x,
                "u_op": lin.u,
            })
        });
        strategies.insert(
            s.name().into(),
            serde_json::json!({
                "K": matrix(2, 8, &|i, k| d.gain[(i, k)]),
                "Q": matrix(8, 8, &|i, k| s.state_weight(&p, lin)[(i, k)]),
                "closed_loop_abscissa": d.closed_loop_abscissa,
            }),
        );
    }
    let mut document = common.expect("three strategies");
    document["R"] = serde_json::json!([[1.0, 0.0], [0.0, 1.5]]);
    document["strategies"] = serde_json::Value::Object(strategies);
    let mut file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    writeln!(
        file,
        "{}",
        serde_json::to_string_pretty(&document).expect("serialisable")
    )
    .map_err(|e| format!("{}: {e}", out.display()))
}

/// The largest stable feedback delay (up to `max_delay`, null if unstable without delay) of
/// each strategy's linear loop sampled every `step` s, at each input weight r, as JSON.
pub fn delay_margins(step: f64, r: &[f64], max_delay: f64, out: &Path) -> Result<(), String> {
    if !(step.is_finite() && step > 0.0) {
        return Err(format!("--step {step}: must be finite and > 0"));
    }
    if !(max_delay.is_finite() && max_delay >= 0.0) {
        return Err(format!("--max-delay {max_delay}: must be finite and ≥ 0"));
    }
    let p = Params::default();
    let mut rows = Vec::new();
    for s in Strategy::ALL {
        for &r in r {
            let weights = InputWeights {
                r,
                ..InputWeights::default()
            };
            let d = design::<8, 2>(&p, 0.0, s, weights).map_err(|e| e.to_string())?;
            rows.push(serde_json::json!({
                "strategy": s.name(),
                "r": r,
                "largest_stable_delay": largest_stable_delay(&d, step, max_delay),
            }));
        }
    }
    let document = serde_json::json!({ "step": step, "max_delay": max_delay, "margins": rows });
    let text = serde_json::to_string_pretty(&document).expect("serialisable");
    std::fs::write(out, text + "\n").map_err(|e| format!("{}: {e}", out.display()))
}
