//! `cargo xtask figures`: the data of the thesis's figures, computed from the library, and
//! their PNG counterparts drawn by `xtask/python/figures.py`.
//!
//! The output folder receives `data/` (one CSV per simulated run, the gain sweep as JSON)
//! and `figures.json`, the index the renderer reads: which runs exist, under which file,
//! and what could not be run and why. The PNGs land beside it, one per thesis figure.

use crate::{root, suite, write_csv};
use forearm::control::linearize::{StateMatrix, linearize};
use forearm::control::lqr::{
    ClosedLoop, InputWeights, Limits, PERTURBATION, Strategy, design, gain_sweep, nominal,
};
use forearm::formulation::{ForceVelocity, ForearmSystem};
use forearm::geometry::geometry;
use forearm::integrator::{Integrator, OdeSystem, Settings};
use forearm::operating_point::operating_point;
use forearm::plant::{AnyPlant, Tolerances};
use forearm::scenario::{self, Trajectory};
use forearm::sensors::output_matrix;
use forearm::tendon::{self, RUPTURE_STRAIN};
use forearm::{FormulationKind, Inputs, Muscle, Params, PhysicalState};
use serde_json::{Value, json};
use std::fmt::Write as _;
use std::fs;
use std::path::Path;
use std::process::Command;

/// Sampling interval of every simulated run, in s.
const INTERVAL: f64 = 1e-3;
/// The fibre lengths (biceps, triceps) of the "inaccurate" initial values of Section 5.1
/// (5.8), in m.
const INACCURATE_FIBER_LENGTH: [f64; 2] = [0.12, 0.11];
/// Points of the r sweep of Figures 8.1–8.10, log-spaced over [R_MIN, 1].
const SWEEP_POINTS: usize = 40;
const R_MIN: f64 = 1e-3;

/// Writes the figures' data under `out_dir`, then renders the PNGs.
pub fn run(out_dir: &Path) -> Result<(), String> {
    let out_dir =
        std::path::absolute(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let data = out_dir.join("data");
    fs::create_dir_all(&data).map_err(|e| format!("{}: {e}", data.display()))?;
    let index = json!({
        "rupture_strain": RUPTURE_STRAIN,
        "scenarios": scenarios(&data)?,
        "inaccurate": inaccurate(&data)?,
        "gains": gains(&data)?,
        "loops": loops(&data)?,
    });
    let path = out_dir.join("figures.json");
    let text = serde_json::to_string_pretty(&index).expect("serialisable");
    fs::write(&path, text + "\n").map_err(|e| format!("{}: {e}", path.display()))?;
    render(&out_dir)
}

/// The tolerances of every figure's simulation (tight enough that the formulations'
/// differences are the physics', not the solver's).
fn tolerances() -> Tolerances {
    Tolerances {
        rtol: 1e-8,
        atol: 1e-10,
        ..Tolerances::default()
    }
}

/// Figures 5.1 and 5.3–5.10: each Chapter V scenario in each formulation, as
/// `data/<scenario>_<formulation>.csv`. Returns { scenario: { formulation: file } }.
fn scenarios(data: &Path) -> Result<Value, String> {
    let mut index = serde_json::Map::new();
    for s in scenario::all() {
        let mut runs = serde_json::Map::new();
        for kind in FormulationKind::ALL {
            let trajectory = s
                .simulate(kind, tolerances(), INTERVAL)
                .map_err(|e| format!("{} ({}): {e}", s.name, kind.name()))?;
            let file = format!("{}_{}.csv", s.name, kind.name());
            write_csv(&trajectory, &data.join(&file))?;
            runs.insert(kind.name().into(), file.into());
        }
        index.insert(s.name.into(), runs.into());
    }
    Ok(index.into())
}

/// Figure 5.2: the passive scenario in the Full model from the inaccurate initial values
/// (5.8), lm = (0.12, 0.11) with Ft = 0, as `data/passive_inaccurate_full.csv`. Returns the
/// initial tendon strains and either the file or why the plant refused the state.
fn inaccurate(data: &Path) -> Result<Value, String> {
    let s = scenario::passive();
    let p = s.params;
    let initial = PhysicalState {
        fiber_length: INACCURATE_FIBER_LENGTH,
        ..PhysicalState::at_rest_slack(&p, 0.0)
    };
    let strain = Muscle::ALL
        .map(|m| tendon::strain(initial.tendon_length(m), p.muscle(m).tendon_slack_length));
    let mut entry = json!({
        "fiber_length": INACCURATE_FIBER_LENGTH,
        "initial_tendon_strain": strain,
    });
    match simulate_from(&p, &initial, s.duration) {
        Ok(trajectory) => {
            let file = "passive_inaccurate_full.csv";
            write_csv(&trajectory, &data.join(file))?;
            entry["file"] = file.into();
        }
        Err(reason) => entry["skipped"] = reason.into(),
    }
    Ok(entry)
}

/// The Full model released from `initial` with no excitation, sampled to `duration` s.
fn simulate_from(p: &Params, initial: &PhysicalState, duration: f64) -> Result<Trajectory, String> {
    let mut plant = AnyPlant::new(FormulationKind::Full, *p, initial, 0.0, tolerances())
        .map_err(|e| e.to_string())?;
    let samples = (duration / INTERVAL).round() as usize;
    let mut times = (1..=samples)
        .map(|k| (k as f64 * INTERVAL).min(duration))
        .peekable();
    let mut trajectory = Trajectory {
        time: vec![0.0],
        rows: vec![plant.outputs().values(plant.mode())],
    };
    plant
        .advance_sampled(duration, &mut times, |t, outputs, mode| {
            trajectory.time.push(t);
            trajectory.rows.push(outputs.values(mode));
        })
        .map_err(|e| e.to_string())?;
    Ok(trajectory)
}

/// Figures 8.1–8.10: the LQR gains on the receptor signals, K_y = K·C⁻¹ (u = un − K_y (y −
/// yn)), against r for each strategy, as `data/gains.json`:
/// { "r": [...], "<strategy>": [[[K_y(i, k) for k in y1..y8] for i in u1, u2] per r] }.
/// The renderer groups the columns by receptor as the thesis does.
fn gains(data: &Path) -> Result<Value, String> {
    let p = Params::default();
    let rs: Vec<f64> = (0..SWEEP_POINTS)
        .map(|k| R_MIN.powf(1.0 - k as f64 / (SWEEP_POINTS - 1) as f64))
        .collect();
    let c_inverse = output_matrix(&p)
        .try_inverse()
        .ok_or("the output matrix C is singular")?;
    let mut document = serde_json::Map::new();
    document.insert("r".into(), json!(rs));
    for strategy in Strategy::ALL {
        let sweep = gain_sweep(&p, strategy, &rs).map_err(|e| e.to_string())?;
        let per_r: Vec<Vec<Vec<f64>>> = sweep
            .iter()
            .map(|(_, k)| {
                let ky = k * c_inverse;
                (0..2)
                    .map(|i| (0..8).map(|j| ky[(i, j)]).collect())
                    .collect()
            })
            .collect();
        document.insert(strategy.name().into(), json!(per_r));
    }
    let file = "gains.json";
    let path = data.join(file);
    let text = serde_json::to_string(&Value::Object(document)).expect("serialisable");
    fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(file.into())
}

/// Duration of the open and closed loops of Figures 7.1, 7.2 and 8.11–8.14, in s.
const LOOP_DURATION: f64 = 3.0;

/// Figures 7.1, 7.2 and 8.11–8.14: from the thesis's perturbed state xn + z0
/// (linsimulation.m's z0, [`PERTURBATION`]), the linear and the nonlinear model, in open
/// loop (u = un) and under each strategy's LQR at r = 0.01 (u = un − K (x − xn); clamped
/// to [0, 1] in the nonlinear loop only). Every run is `data/<name>.csv` with the
/// force–velocity states, u, and the biceps fibre length and tendon strain derived from
/// them. Returns { "open_loop": { "linear": file, "nonlinear": file }, "closed_loop":
/// { "linear" | "nonlinear": { strategy: file } }, "perturbation": z0 }.
///
/// The thesis starts Figures 7.1 and 7.2 "on the nominal trajectory", where an exact model
/// stays put; starting them from z0 as well shows what the eigenvalues say.
fn loops(data: &Path) -> Result<Value, String> {
    let p = Params::default();
    let lin = linearize(&p, &operating_point(&p, 0.0).map_err(|e| e.to_string())?);
    let x0: [f64; 8] = std::array::from_fn(|i| lin.x[i] + PERTURBATION[i]);
    let linear = Linear {
        matrix: lin.a,
        operating_point: lin.x,
    };
    let nonlinear = ForearmSystem {
        params: &p,
        inputs: Inputs {
            excitation: lin.u,
            external_moment: 0.0,
        },
        formulation: ForceVelocity,
    };
    let open = json!({
        "linear": write_loop(data, "open_loop_linear", &p, &linear, x0, |_| lin.u)?,
        "nonlinear": write_loop(data, "open_loop_nonlinear", &p, &nonlinear, x0, |_| lin.u)?,
    });
    let mut closed = [serde_json::Map::new(), serde_json::Map::new()];
    for strategy in Strategy::ALL {
        let d = design(&p, 0.0, strategy, InputWeights::default()).map_err(|e| e.to_string())?;
        let linear = Linear {
            matrix: lin.a - lin.b * d.gain,
            operating_point: lin.x,
        };
        let unclamped = Limits {
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
        };
        let name = format!("closed_loop_linear_{}", strategy.name());
        let file = write_loop(data, &name, &p, &linear, x0, |x| d.control(x, unclamped))?;
        closed[0].insert(strategy.name().into(), file.into());
        let limits = Limits::default();
        let nonlinear = ClosedLoop {
            params: &p,
            design: &d,
            limits,
        };
        let name = format!("closed_loop_nonlinear_{}", strategy.name());
        let file = write_loop(data, &name, &p, &nonlinear, x0, |x| d.control(x, limits))?;
        closed[1].insert(strategy.name().into(), file.into());
    }
    let [linear, nonlinear] = closed;
    Ok(json!({
        "perturbation": PERTURBATION,
        "open_loop": open,
        "closed_loop": { "linear": linear, "nonlinear": nonlinear },
    }))
}

/// dx/dt = M (x − xn): the linear model about the operating point xn, in absolute states.
struct Linear {
    matrix: StateMatrix,
    operating_point: [f64; 8],
}

impl OdeSystem<8> for Linear {
    fn derivative(&self, _t: f64, x: &[f64; 8], _mode: u8) -> [f64; 8] {
        std::array::from_fn(|i| {
            (0..8)
                .map(|k| self.matrix[(i, k)] * (x[k] - self.operating_point[k]))
                .sum()
        })
    }
}

/// Integrates `system` (force–velocity states) from `x0` to [`LOOP_DURATION`] and writes
/// `data/<name>.csv`: time, the states, u = `control(x)`, and the biceps fibre length
/// lm1 = ltm1(θ) − lt(Ft1) and tendon strain. Returns the file name.
fn write_loop(
    data: &Path,
    name: &str,
    p: &Params,
    system: &impl OdeSystem<8>,
    x0: [f64; 8],
    control: impl Fn(&[f64; 8]) -> [f64; 2],
) -> Result<String, String> {
    let settings = Settings {
        rtol: 1e-10,
        atol: nominal(p).map(|n| 1e-12 * n),
        ..Settings::default()
    };
    let mut integrator = Integrator::new(0.0, x0, system.next_mode(0.0, &x0, 0), settings);
    let mut csv = String::from(
        "time,elbow.angle,elbow.velocity,biceps.tendon_force,triceps.tendon_force,\
         biceps.fiber_velocity,triceps.fiber_velocity,biceps.activation,triceps.activation,\
         u1,u2,biceps.fiber_length,biceps.tendon_strain\n",
    );
    let biceps = p.muscle(Muscle::Biceps);
    let mut row = |t: f64, x: &[f64; 8]| {
        let fiber_length = geometry(Muscle::Biceps, x[0]).path_length
            - tendon::length(x[2], biceps.tendon_slack_length, biceps.max_isometric_force);
        let strain = tendon::strain_at_force(x[2], biceps.max_isometric_force);
        let _ = write!(csv, "{t}");
        for v in x.iter().chain(&control(x)).chain(&[fiber_length, strain]) {
            let _ = write!(csv, ",{v}");
        }
        csv.push('\n');
    };
    row(0.0, &x0);
    let samples = (LOOP_DURATION / INTERVAL).round() as usize;
    let mut next = 1;
    integrator
        .advance_observed(system, LOOP_DURATION, |segment| {
            while next <= samples {
                let t = (next as f64 * INTERVAL).min(LOOP_DURATION);
                if t > segment.t1 {
                    break;
                }
                row(t, &segment.eval(t));
                next += 1;
            }
        })
        .map_err(|e| format!("{name}: {e}"))?;
    let file = format!("{name}.csv");
    let path = data.join(&file);
    fs::write(&path, csv).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(file)
}

/// Runs the matplotlib renderer on `out_dir`.
fn render(out_dir: &Path) -> Result<(), String> {
    let python = suite::python_env()?;
    let script = root().join("xtask/python/figures.py");
    let status = Command::new(python)
        .arg(&script)
        .arg(out_dir)
        .status()
        .map_err(|e| format!("{}: {e}", script.display()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{} failed ({status})", script.display()))
    }
}
