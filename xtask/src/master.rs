//! `cargo xtask loop`: the closed loop of the packaged `forearm_plant.fmu` and
//! `forearm_lqr.fmu`, mastered from Rust through the `fmi` importer crate — a second master,
//! independent of fmpy's, running the same sequence as `xtask/python/demo.py`.
//!
//! From the thesis's perturbation x0 = xn + z0 (Figures 8.13–8.14), every `step` s: read the
//! plant's y at t, set it on the controller, read u at the same t, record, set u on the plant,
//! step both.

use crate::fmu;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use forearm::control::lqr::PERTURBATION;
use forearm::fmi::lqr::{STRATEGY, STRATEGY_VR, X_OP};
use forearm::fmi::plant::{
    ACTIVATION, ANGLE, FIBER_LENGTH, INITIAL, INITIALIZATION_VR, TENDON_FORCE, TENDON_STRAIN, U1,
    Y1,
};
use std::fmt::Write as _;
use std::path::Path;

/// The recorded plant outputs, in the column order of demo.py's CSV.
const RECORDED: [(&str, u32); 7] = [
    ("elbow.angle", ANGLE),
    ("biceps.tendon_force", TENDON_FORCE),
    ("triceps.tendon_force", TENDON_FORCE + 1),
    ("biceps.activation", ACTIVATION),
    ("triceps.activation", ACTIVATION + 1),
    ("biceps.fiber_length", FIBER_LENGTH),
    ("biceps.tendon_strain", TENDON_STRAIN),
];
/// The plant's `initialization` item for an explicit initial state.
const EXPLICIT: i64 = 3;
/// initial.* value references of the force–velocity states, in state order (θ, θ̇, Ft1, Ft2,
/// then l̇m1, l̇m2, a1, a2 after the two fibre lengths).
const INITIAL_STATES: [u32; 8] = [
    INITIAL,
    INITIAL + 1,
    INITIAL + 2,
    INITIAL + 3,
    INITIAL + 6,
    INITIAL + 7,
    INITIAL + 8,
    INITIAL + 9,
];

pub fn fmi_error<E: std::fmt::Display>(what: &str) -> impl Fn(E) -> String + '_ {
    move |e| format!("{what}: {e}")
}

/// Steps `instance` from `t` by `step`, failing unless it reaches t + step.
pub fn do_step(instance: &mut InstanceCS, name: &str, t: f64, step: f64) -> Result<(), String> {
    let (mut event, mut terminate, mut early, mut reached) = (false, false, false, 0.0);
    instance
        .do_step(
            t,
            step,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut reached,
        )
        .map_err(fmi_error(name))?;
    if early || terminate {
        return Err(format!(
            "{name}: the step from {t} s ended early at {reached} s"
        ));
    }
    Ok(())
}

/// The `strategy` item of the controller, by name.
pub fn strategy_value(strategy: &str) -> Result<i64, String> {
    STRATEGY.value_of(strategy).ok_or_else(|| {
        format!("strategy {strategy:?}: joint_position, muscle_length or full_state")
    })
}

/// Both FMUs, imported once for any number of loops.
pub struct Imports {
    plant: Fmi3Import,
    lqr: Fmi3Import,
}

impl Imports {
    /// Packages both FMUs (`cargo xtask fmu`) and imports them.
    pub fn packaged() -> Result<Self, String> {
        let paths = fmu::package_all()?;
        let [plant_path, lqr_path] = &paths[..] else {
            return Err(format!("expected two FMUs, packaged {paths:?}"));
        };
        Self::from_paths(plant_path, lqr_path)
    }

    /// Imports forearm_plant.fmu and forearm_lqr.fmu from `dir` as they are (the
    /// distributable ones of target/fmu-dist/, for example, each loading the library of the
    /// platform this master was built for).
    pub fn from_dir(dir: &Path) -> Result<Self, String> {
        Self::from_paths(&dir.join("forearm_plant.fmu"), &dir.join("forearm_lqr.fmu"))
    }

    fn from_paths(plant: &Path, lqr: &Path) -> Result<Self, String> {
        let import = |path: &Path| {
            fmi::import::from_path(path).map_err(|e| format!("{}: {e}", path.display()))
        };
        Ok(Self {
            plant: import(plant)?,
            lqr: import(lqr)?,
        })
    }

    pub fn plant(&self) -> &Fmi3Import {
        &self.plant
    }

    pub fn lqr(&self) -> &Fmi3Import {
        &self.lqr
    }
}

/// One closed loop: both FMUs instantiated (logging off: the `fmi` crate would hand the
/// messages to a `log` backend this tool does not install) and initialised, then stepped every
/// `step` s for `duration` s; `record(t, outputs, u)` sees the plant's [`RECORDED`] outputs and the
/// controller's u at every communication point. The instances are freed on return.
pub fn closed_loop(
    imports: &Imports,
    strategy: i64,
    duration: f64,
    step: f64,
    mut record: impl FnMut(f64, &[f64; RECORDED.len()], &[f64; 2]),
) -> Result<(), String> {
    if !(step > 0.0 && duration > 0.0 && duration.is_finite()) {
        return Err(format!(
            "duration = {duration} s, step = {step} s: both must be finite and positive"
        ));
    }
    let mut lqr = imports
        .lqr
        .instantiate_cs("lqr", false, false, false, false, &[])
        .map_err(fmi_error("lqr"))?;
    lqr.set_int64(&[STRATEGY_VR], &[strategy])
        .map_err(fmi_error("lqr strategy"))?;
    lqr.enter_initialization_mode(None, 0.0, Some(duration))
        .map_err(fmi_error("lqr"))?;
    lqr.exit_initialization_mode().map_err(fmi_error("lqr"))?;
    let mut nominal = [0.0; 8];
    let x_op: Vec<u32> = (0..8).map(|i| X_OP + i).collect();
    lqr.get_float64(&x_op, &mut nominal)
        .map_err(fmi_error("lqr x_op"))?;

    let mut plant = imports
        .plant
        .instantiate_cs("plant", false, false, false, false, &[])
        .map_err(fmi_error("plant"))?;
    plant
        .set_int64(&[INITIALIZATION_VR], &[EXPLICIT])
        .map_err(fmi_error("plant initialization"))?;
    let x0: Vec<f64> = nominal
        .iter()
        .zip(PERTURBATION)
        .map(|(x, z)| x + z)
        .collect();
    plant
        .set_float64(&INITIAL_STATES, &x0)
        .map_err(fmi_error("plant initial state"))?;
    plant
        .enter_initialization_mode(None, 0.0, Some(duration))
        .map_err(fmi_error("plant"))?;
    plant
        .exit_initialization_mode()
        .map_err(fmi_error("plant"))?;

    let signals: Vec<u32> = (0..8).map(|i| Y1 + i).collect();
    let recorded: Vec<u32> = RECORDED.iter().map(|(_, vr)| *vr).collect();
    let excitations = [U1, U1 + 1];
    let steps = (duration / step).round() as usize;
    let (mut y, mut u, mut row) = ([0.0; 8], [0.0; 2], [0.0; RECORDED.len()]);
    for k in 0..=steps {
        let t = k as f64 * step;
        plant
            .get_float64(&signals, &mut y)
            .map_err(fmi_error("plant y"))?;
        lqr.set_float64(&signals, &y).map_err(fmi_error("lqr y"))?;
        lqr.get_float64(&excitations, &mut u)
            .map_err(fmi_error("lqr u"))?;
        plant
            .get_float64(&recorded, &mut row)
            .map_err(fmi_error("plant outputs"))?;
        record(t, &row, &u);
        if k == steps {
            break;
        }
        plant
            .set_float64(&excitations, &u)
            .map_err(fmi_error("plant u"))?;
        do_step(&mut plant, "plant", t, step)?;
        do_step(&mut lqr, "lqr", t, step)?;
    }
    Ok(())
}

/// Runs the loop for `duration` s at `step` s under `strategy` and writes the CSV to `out`:
/// of the FMUs in `fmus`, or of the freshly packaged native ones when None.
pub fn run(
    strategy: &str,
    duration: f64,
    step: f64,
    fmus: Option<&Path>,
    out: &Path,
) -> Result<(), String> {
    let strategy = strategy_value(strategy)?;
    let imports = match fmus {
        Some(dir) => Imports::from_dir(dir)?,
        None => Imports::packaged()?,
    };
    let mut csv = String::from("time");
    for (name, _) in RECORDED {
        csv.push(',');
        csv.push_str(name);
    }
    csv.push_str(",u1,u2\n");
    closed_loop(&imports, strategy, duration, step, |t, row, u| {
        // Rust's shortest round-trip formatting, as Python's repr: the CSVs compare exactly.
        let _ = write!(csv, "{t:?}");
        for v in row.iter().chain(u) {
            let _ = write!(csv, ",{v:?}");
        }
        csv.push('\n');
    })?;
    if let Some(folder) = out.parent() {
        std::fs::create_dir_all(folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    }
    std::fs::write(out, csv).map_err(|e| format!("{}: {e}", out.display()))?;
    println!("wrote {}", out.display());
    Ok(())
}
