//! The two runs of the parameter studies, call for call those of the fmpy masters: the closed
//! loop of `demo.couple` (xtask/python/demo.py) and the single-FMU run of
//! `forearm_sweep.worker._simulate`, so that both give the same numbers bit for bit.

use crate::fmu::{Error, Instance};

/// What the closed loop couples, as value references (the caller reads them from the model
/// descriptions).
pub struct Coupling {
    /// The controller's operating point x_op, read after its initialization.
    pub operating_point: Vec<u32>,
    /// The plant's Int64 (or Enumeration) set first, and its value (`initialization` = explicit).
    pub initialization: (u32, i64),
    /// The plant's initial-state parameters, set to x_op + perturbation.
    pub initial: Vec<u32>,
    pub perturbation: Vec<f64>,
    /// Plant outputs -> controller inputs (the measurements y).
    pub plant_outputs: Vec<u32>,
    pub controller_inputs: Vec<u32>,
    /// Controller outputs -> plant inputs (the excitations u).
    pub controller_outputs: Vec<u32>,
    pub plant_inputs: Vec<u32>,
    /// The plant outputs recorded at every communication point.
    pub recorded: Vec<u32>,
}

impl Coupling {
    /// An error naming the first argument whose length is not its partner's.
    fn check(&self) -> Result<(), Error> {
        let n = self.operating_point.len();
        let pairs = [
            ("initial", self.initial.len(), "operating_point", n),
            (
                "perturbation",
                self.perturbation.len(),
                "operating_point",
                n,
            ),
            (
                "controller_inputs",
                self.controller_inputs.len(),
                "plant_outputs",
                self.plant_outputs.len(),
            ),
            (
                "plant_inputs",
                self.plant_inputs.len(),
                "controller_outputs",
                self.controller_outputs.len(),
            ),
        ];
        match pairs.iter().find(|(_, a, _, b)| a != b) {
            Some((name, a, other, b)) => Err(Error::Argument(format!(
                "{name}: {a} entries for the {b} of {other}; one each"
            ))),
            None => Ok(()),
        }
    }
}

/// The most steps a run takes.
const MAX_STEPS: f64 = 1e9;

/// Steps between two calls of a run's `signals`: rare against a step's microseconds, often
/// enough that Ctrl-C stops a run within a fraction of a second.
const SIGNAL_INTERVAL: usize = 10_000;

/// The number of steps of `duration` s at `step` s: an error unless both are finite, the
/// step > 0, the duration >= 0 and a whole number of steps (within the study loader's
/// tolerance, xtask/python/forearm_sweep/study.py), at most [`MAX_STEPS`].
pub fn steps(duration: f64, step: f64) -> Result<usize, Error> {
    let refuse = |why: &str| {
        Err(Error::Argument(format!(
            "duration = {duration:?} s, step = {step:?} s: {why}"
        )))
    };
    if !(step.is_finite() && step > 0.0) {
        return refuse("the step must be finite and > 0");
    }
    if !(duration.is_finite() && duration >= 0.0) {
        return refuse("the duration must be finite and >= 0");
    }
    let steps = (duration / step).round_ties_even();
    if steps > MAX_STEPS {
        return refuse("more than 1e9 steps");
    }
    if (steps * step - duration).abs() > 1e-9 * duration.max(1.0) {
        return refuse("the duration is not a whole number of steps");
    }
    Ok(steps as usize)
}

/// Room for `steps` + 1 rows of `width` values, or a MemoryError's reason.
fn rows_for(steps: usize, width: usize) -> Result<Vec<f64>, Error> {
    let mut rows = Vec::new();
    let values = (steps + 1).checked_mul(width);
    match values.map(|n| rows.try_reserve_exact(n)) {
        Some(Ok(())) => Ok(rows),
        _ => Err(Error::Memory(format!(
            "{} rows of {width} values ({:.3e} bytes): more memory than this process can have",
            steps + 1,
            (steps + 1) as f64 * width as f64 * 8.0
        ))),
    }
}

/// The closed loop of two instances in Instantiated, their parameters set: the controller is
/// initialised and its x_op read, the plant starts at x_op + perturbation, then every `step`
/// s for `duration` s: y from the plant to the controller, u read, the row recorded, u to the
/// plant, both stepped. Returns the rows [t, recorded…, u…] (steps + 1 of them) one after
/// the other; leaves both instances in Step Mode. Every [`SIGNAL_INTERVAL`] steps it calls
/// `signals`, and stops with its error (the instances in Step Mode then too). The arguments
/// are checked, and the rows' memory taken, before any FMI call.
pub fn closed_loop(
    plant: &mut Instance,
    controller: &mut Instance,
    c: &Coupling,
    duration: f64,
    step: f64,
    signals: &mut dyn FnMut() -> Result<(), Error>,
) -> Result<Vec<f64>, Error> {
    let steps = steps(duration, step)?;
    c.check()?;
    let mut y = vec![0.0; c.plant_outputs.len()];
    let mut u = vec![0.0; c.controller_outputs.len()];
    let mut outputs = vec![0.0; c.recorded.len()];
    let mut rows = rows_for(steps, 1 + outputs.len() + u.len())?;

    controller.enter_initialization_mode(None, 0.0, Some(duration))?;
    controller.exit_initialization_mode()?;
    let mut nominal = vec![0.0; c.operating_point.len()];
    controller.get_float64(&c.operating_point, &mut nominal)?;
    plant.set_int64(&[c.initialization.0], &[c.initialization.1])?;
    let start: Vec<f64> = nominal
        .iter()
        .zip(&c.perturbation)
        .map(|(x, z)| x + z)
        .collect();
    plant.set_float64(&c.initial, &start)?;
    plant.enter_initialization_mode(None, 0.0, Some(duration))?;
    plant.exit_initialization_mode()?;

    for k in 0..=steps {
        let t = k as f64 * step;
        plant.get_float64(&c.plant_outputs, &mut y)?;
        controller.set_float64(&c.controller_inputs, &y)?;
        controller.get_float64(&c.controller_outputs, &mut u)?;
        plant.get_float64(&c.recorded, &mut outputs)?;
        rows.push(t);
        rows.extend_from_slice(&outputs);
        rows.extend_from_slice(&u);
        if k == steps {
            break;
        }
        plant.set_float64(&c.plant_inputs, &u)?;
        plant.do_step(t, step)?;
        controller.do_step(t, step)?;
        if (k + 1) % SIGNAL_INTERVAL == 0 {
            signals()?;
        }
    }
    Ok(rows)
}

/// One FMU alone, its parameters set: initialised at 0 (stop time `duration`, none for 0),
/// then stepped every `step` s for `duration` s. With `recorded` not empty, returns its
/// values after initialization and after every step, rows one after the other (none read
/// otherwise, nothing returned). `signals` as for [`closed_loop`].
pub fn run(
    instance: &mut Instance,
    recorded: &[u32],
    duration: f64,
    step: f64,
    signals: &mut dyn FnMut() -> Result<(), Error>,
) -> Result<Vec<f64>, Error> {
    let steps = steps(duration, step)?;
    let record = !recorded.is_empty();
    let mut row = vec![0.0; recorded.len()];
    let mut rows = rows_for(steps, row.len())?;
    let stop = (duration > 0.0).then_some(duration);
    instance.enter_initialization_mode(None, 0.0, stop)?;
    instance.exit_initialization_mode()?;
    if record {
        instance.get_float64(recorded, &mut row)?;
        rows.extend_from_slice(&row);
    }
    for k in 0..steps {
        instance.do_step(k as f64 * step, step)?;
        if record {
            instance.get_float64(recorded, &mut row)?;
            rows.extend_from_slice(&row);
        }
        if (k + 1) % SIGNAL_INTERVAL == 0 {
            signals()?;
        }
    }
    Ok(rows)
}
