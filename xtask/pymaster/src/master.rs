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

/// The number of steps of `duration` s at `step` s, rounded as Python's round() (half to
/// even); an error for a duration or step the loop cannot take.
pub fn steps(duration: f64, step: f64) -> Result<usize, Error> {
    let steps = (duration / step).round_ties_even();
    if !(step > 0.0 && duration >= 0.0 && steps.is_finite() && steps < 1e9) {
        return Err(Error::Argument(format!(
            "duration = {duration} s, step = {step} s: a duration >= 0 and a step > 0, at most 1e9 steps"
        )));
    }
    Ok(steps as usize)
}

/// The closed loop of two instances in Instantiated, their parameters set: the controller is
/// initialised and its x_op read, the plant starts at x_op + perturbation, then every `step`
/// s for `duration` s: y from the plant to the controller, u read, the row recorded, u to the
/// plant, both stepped. Returns the rows [t, recorded…, u…] (steps + 1 of them) one after
/// the other; leaves both instances in Step Mode.
pub fn closed_loop(
    plant: &mut Instance,
    controller: &mut Instance,
    c: &Coupling,
    duration: f64,
    step: f64,
) -> Result<Vec<f64>, Error> {
    let steps = steps(duration, step)?;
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

    let mut y = vec![0.0; c.plant_outputs.len()];
    let mut u = vec![0.0; c.controller_outputs.len()];
    let mut outputs = vec![0.0; c.recorded.len()];
    let width = 1 + outputs.len() + u.len();
    let mut rows = Vec::with_capacity((steps + 1) * width);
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
    }
    Ok(rows)
}

/// One FMU alone, its parameters set: initialised at 0 (stop time `duration`, none for 0),
/// then stepped every `step` s for `duration` s. With `recorded` not empty, returns its
/// values after initialization and after every step, rows one after the other (none read
/// otherwise, nothing returned).
pub fn run(
    instance: &mut Instance,
    recorded: &[u32],
    duration: f64,
    step: f64,
) -> Result<Vec<f64>, Error> {
    let steps = steps(duration, step)?;
    let stop = (duration > 0.0).then_some(duration);
    instance.enter_initialization_mode(None, 0.0, stop)?;
    instance.exit_initialization_mode()?;
    let record = !recorded.is_empty();
    let mut row = vec![0.0; recorded.len()];
    let mut rows = Vec::with_capacity(if record { (steps + 1) * row.len() } else { 0 });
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
    }
    Ok(rows)
}
