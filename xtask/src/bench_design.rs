//! Section 4's rows for designs that scale (issue 18): the six-muscle set's design (n = 20)
//! and the scheduled designs of a 30-point grid made at initialisation.

use crate::bench::{Sample, sample};
use crate::master;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{Common, Fmi3Model, GetSet};
use forearm::control::linearize::linearize;
use forearm::control::lqr::{InputWeights, Strategy, design, optimal_gain};
use forearm::control::schedule::{DEFAULT_GRID, Grid, Schedule};
use forearm::fmi::lqr::{DESCRIPTION, STRATEGY_VR};
use forearm::operating_point::operating_point;
use forearm::{Params, muscle_set};
use std::hint::black_box;

/// The grid of the target: 30 angles over the default grid's range.
const GRID: Grid = Grid {
    points: 30,
    ..DEFAULT_GRID
};
/// Targets (issue 18), seconds of CPU time.
const TARGET_N20: f64 = 2e-3;
const TARGET_GRID: f64 = 50e-3;

/// Section 4's rows: name and CPU time of one call.
pub type Rows = Vec<(String, Sample)>;

/// The rows and the targets' lines.
pub fn rows(lqr: &Fmi3Import) -> Result<(Rows, Vec<String>), String> {
    let elbow6 = muscle_set::elbow6_set()
        .params::<6>()
        .ok_or("elbow6: not a set of six muscles")?;
    let weights = InputWeights::<6>::uniform(100.0);
    let op = operating_point(&elbow6, 0.0).map_err(|e| format!("elbow6: {e}"))?;
    let lin = linearize::<20, 6>(&elbow6, &op);
    let q = Strategy::FullState.state_weight(&elbow6, &lin);
    let forearm = Params::default();
    let full_state = master::strategy_value("full_state")?;
    let mut instance = lqr
        .instantiate_cs("bench", false, false, false, false, &[])
        .map_err(master::fmi_error("lqr"))?;
    let with_integral = Scheduled {
        integral_and_model_following: true,
    };
    let plain = Scheduled {
        integral_and_model_following: false,
    };
    plain.initialise(&mut instance, full_state)?;
    let rows = vec![
        (
            "elbow6 (n = 20, m = 6), library: Riccati equation and K (full state)".to_string(),
            sample(|| {
                black_box(optimal_gain(&lin.a, &lin.b, &q, weights).expect("solves"));
            }),
        ),
        (
            "elbow6, library: whole design, full_state".into(),
            sample(|| {
                black_box(
                    design::<20, 6>(&elbow6, 0.0, Strategy::FullState, weights).expect("design"),
                );
            }),
        ),
        (
            format!(
                "schedule of {} angles over [{}, {}] rad, library (Schedule::design), full_state",
                GRID.points, GRID.min, GRID.max
            ),
            sample(|| {
                black_box(
                    Schedule::<8, 2>::design(
                        &forearm,
                        Strategy::FullState,
                        InputWeights::default(),
                        None,
                        GRID,
                    )
                    .expect("schedule"),
                );
            }),
        ),
        (
            format!(
                "forearm_lqr.fmu: fmi3Reset, initialise with scheduling, schedule.points = {} \
                 (full state)",
                GRID.points
            ),
            sample(|| {
                instance.reset().expect("resets");
                plain.initialise(&mut instance, full_state).expect("init");
            }),
        ),
        (
            "the same with integral_action and model_following (two schedules)".into(),
            sample(|| {
                instance.reset().expect("resets");
                with_integral
                    .initialise(&mut instance, full_state)
                    .expect("init");
            }),
        ),
    ];
    let check = |time: f64, target: f64| {
        let met = if time < target { "met" } else { "NOT met" };
        format!(
            "{:.2} ms (target < {:.0} ms: {met})",
            time * 1e3,
            target * 1e3
        )
    };
    let targets = vec![
        format!(
            "- control design for n = 20 (elbow6's whole design): {}",
            check(rows[1].1.median, TARGET_N20)
        ),
        format!(
            "- the scheduled design of a {}-point grid at initialisation (forearm_lqr.fmu's \
             fmi3Reset and initialisation): {}; with integral action and model following {:.2} ms",
            GRID.points,
            check(rows[3].1.median, TARGET_GRID),
            rows[4].1.median * 1e3
        ),
    ];
    Ok((rows, targets))
}

/// The controller FMU's parameters for a scheduled design on [`GRID`].
struct Scheduled {
    integral_and_model_following: bool,
}

impl Scheduled {
    /// Sets the parameters, initialises, and checks that the schedule has [`GRID`]'s points.
    fn initialise(&self, lqr: &mut InstanceCS, strategy: i64) -> Result<(), String> {
        let vr = |name: &str| {
            DESCRIPTION
                .variable_named(name)
                .map(|v| v.value_reference)
                .ok_or_else(|| format!("forearm_lqr has no variable {name}"))
        };
        let flags = [
            (vr("scheduling")?, true),
            (vr("integral_action")?, self.integral_and_model_following),
            (vr("model_following")?, self.integral_and_model_following),
        ];
        let error = master::fmi_error("lqr");
        for (reference, value) in flags {
            lqr.set_boolean(&[reference], &[value]).map_err(&error)?;
        }
        lqr.set_int64(
            &[STRATEGY_VR, vr("schedule.points")?],
            &[strategy, GRID.points as i64],
        )
        .map_err(&error)?;
        lqr.enter_initialization_mode(None, 0.0, None)
            .map_err(&error)?;
        lqr.exit_initialization_mode().map_err(&error)?;
        let mut angle = |j: usize| -> Result<f64, String> {
            let mut value = [0.0];
            lqr.get_float64(&[vr(&format!("schedule[{j}].angle"))?], &mut value)
                .map_err(&error)?;
            Ok(value[0])
        };
        let (last, before) = (angle(GRID.points)?, angle(GRID.points - 1)?);
        if last != GRID.max || before >= GRID.max {
            return Err(format!(
                "forearm_lqr: schedule[{}].angle = {last}, schedule[{}].angle = {before}: not \
                 a grid of {} points up to {}",
                GRID.points,
                GRID.points - 1,
                GRID.points,
                GRID.max
            ));
        }
        Ok(())
    }
}
