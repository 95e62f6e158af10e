//! The planned movement the controller plays (`movement.*`): the plan read from its file and
//! checked against the muscle set, and the gains along it, time-varying or scheduled.

use super::design::{flag, integral_weight, setting, strategy};
use crate::control::law::Law;
use crate::control::linearize::state_vector;
use crate::control::lqr::InputWeights;
use crate::control::schedule::{Grid, Schedule};
use crate::control::tvlqr::{self, Gains};
use crate::fmi::choice::MovementGains;
use crate::fmi::parameters::choice;
use crate::fmi::rows::{Control, Stored};
use crate::fmi::set::SetSpec;
use crate::fmi::set::layout::Layout;
use crate::fmi::store::Store;
use crate::formulation::{ForceVelocity, Formulation};
use crate::movement::Movement;
use crate::params::Params;

/// How far a plan's fibre length may lie from the one this controller's geometry and tendon
/// give at the plan's angle and tendon force (m): a plan made for other parameters or another
/// geometry is refused. 10 µm is 1e-4 of the forearm's optimal fibre lengths, and far above
/// the rounding of a plan written in shortest round-trip form.
const FIBER_LENGTH_TOLERANCE: f64 = 1e-5;

/// The feedback gains along the plan.
#[derive(Debug, Clone)]
enum Feedback<const N: usize, const M: usize> {
    TimeVarying(Gains<N, M>),
    /// The schedule's gains at the plan's angle.
    Scheduled(Schedule<N, M>),
}

/// A plan, its gains and the simulation time its first row plays at.
#[derive(Debug, Clone)]
pub(super) struct Playback<const N: usize, const M: usize> {
    pub plan: Movement<M>,
    feedback: Feedback<N, M>,
    /// Simulation time minus plan time.
    offset: f64,
}

impl<const N: usize, const M: usize> Playback<N, M> {
    /// The law at simulation time `t` for signals `delay` old: about the plan's state of
    /// then (the error as it was measured), with the plan's excitation of now fed forward and
    /// the gain of now.
    pub fn law(&self, t: f64, delay: f64) -> Law<N, M> {
        let now = t - self.offset;
        let (u_d, _) = self.plan.at(now);
        let (_, measured) = self.plan.at(now - delay);
        let x_d = state_vector::<N, M>(&measured);
        let (gain, integral_gain) = match &self.feedback {
            Feedback::TimeVarying(gains) => gains.at(now),
            Feedback::Scheduled(schedule) => {
                let law = schedule.at(x_d[0]);
                (law.gain, law.integral_gain)
            }
        };
        Law {
            x_op: x_d,
            u_op: u_d,
            gain,
            integral_gain,
        }
    }

    /// What the log says of it.
    pub fn summary(&self) -> String {
        let (first, last) = self.plan.span();
        let gains = match self.feedback {
            Feedback::TimeVarying(_) => "time-varying LQR",
            Feedback::Scheduled(_) => "scheduled gains",
        };
        format!(
            "{} rows over [{first}, {last}] s from t = {} s, {gains}",
            self.plan.time.len(),
            first + self.offset
        )
    }
}

/// The plan file's column names for the set `S`: the muscles, the excitations.
fn names<S: SetSpec, const M: usize>() -> ([&'static str; M], [String; M]) {
    let set = &S::tables().expect("instantiation checked the set").set;
    let layout = Layout::of(set);
    (
        std::array::from_fn(|i| set.muscles[i].params.name),
        std::array::from_fn(|i| layout.excitation_name(set, i)),
    )
}

/// The plan as text (the file's format), for the saved state.
pub(super) fn plan_text<S: SetSpec, const M: usize>(plan: &Movement<M>) -> Vec<u8> {
    let (muscles, excitations) = names::<S, M>();
    let mut out = Vec::new();
    plan.write_csv(muscles, &excitations, &mut out)
        .expect("writing to memory does not fail");
    out
}

/// Reads a plan in the file's format for the set `S`; the error names the line, the column
/// and the value.
pub(super) fn read_plan<S: SetSpec, const M: usize>(text: &str) -> Result<Movement<M>, String> {
    let (muscles, excitations) = names::<S, M>();
    Movement::read_csv(muscles, &excitations, text).map_err(|e| e.to_string())
}

/// The plan `values` name, read and checked, with its gains; None without a file. The error
/// names the file and what is wrong.
pub(super) fn playback<S: SetSpec, const M: usize, const N: usize>(
    values: &Store,
    params: &Params<M>,
) -> Result<Option<Playback<N, M>>, String> {
    let path = values.text(Stored::Control(Control::MovementFile));
    if path.is_empty() {
        return Ok(None);
    }
    let named = |e: String| format!("movement.file = {path:?}: {e}");
    unsupported(values).map_err(named)?;
    let text = std::fs::read_to_string(path).map_err(|e| named(e.to_string()))?;
    let plan = read_plan::<S, M>(&text).map_err(named)?;
    from_plan(values, params, plan).map(Some).map_err(named)
}

/// The settings a plan cannot be played with: the reference and schedule inputs (the plan is
/// the reference), model following (its internal model runs the law about one reference) and
/// the predictor (it predicts about one operating point).
fn unsupported(values: &Store) -> Result<(), String> {
    let refused = [
        (Control::Tracking, "tracking: the plan is the reference"),
        (
            Control::Scheduling,
            "scheduling: the plan is the reference (movement.gains = scheduled takes the \
             schedule's gains along it)",
        ),
        (
            Control::ModelFollowing,
            "model_following: its internal model follows a reference, not a plan",
        ),
        (
            Control::Predictor,
            "predictor: it predicts about one operating point, not along the plan",
        ),
    ];
    match refused.iter().find(|(c, _)| flag(values, *c)) {
        Some((_, why)) => Err(format!("not supported with {why}; set it to false")),
        None => Ok(()),
    }
}

/// The playback of `plan` with the gains `values` ask for, after checking that the plan's
/// fibre lengths are this controller's at its angles and tendon forces.
pub(super) fn from_plan<const M: usize, const N: usize>(
    values: &Store,
    params: &Params<M>,
    plan: Movement<M>,
) -> Result<Playback<N, M>, String> {
    for (k, s) in plan.state.iter().enumerate() {
        let x = <ForceVelocity as Formulation<N, M>>::state(s);
        let own = <ForceVelocity as Formulation<N, M>>::physical(params, &x);
        // Not within: a NaN (a tendon force beyond the tendon's law) is refused too.
        let off = |i: usize| {
            let gap = (own.fiber_length[i] - s.fiber_length[i]).abs();
            gap.partial_cmp(&FIBER_LENGTH_TOLERANCE)
                .is_none_or(|o| o.is_gt())
        };
        if let Some(i) = (0..M).find(|&i| off(i)) {
            return Err(format!(
                "plan line {}: {}.fiber_length = {} m, but this controller's parameters give \
                 {} m at its elbow.angle and tendon_force: the plan was made for another arm",
                k + 2,
                params.muscles[i].name,
                s.fiber_length[i],
                own.fiber_length[i]
            ));
        }
    }
    let weights = InputWeights {
        r: values.value(Stored::InputScale),
        muscle: std::array::from_fn(|i| values.value(Stored::InputWeight(i))),
    };
    let feedback = match choice::<MovementGains>(values, Stored::Control(Control::MovementGains)) {
        MovementGains::TimeVarying => Feedback::TimeVarying(
            tvlqr::design(
                params,
                &plan,
                (strategy(values), weights, integral_weight(values)),
                tvlqr::STEP,
            )
            .map_err(|e| e.to_string())?,
        ),
        MovementGains::Scheduled => {
            let grid = Grid {
                min: setting(values, Control::ScheduleMin),
                max: setting(values, Control::ScheduleMax),
                points: setting(values, Control::SchedulePoints) as usize,
            };
            Feedback::Scheduled(
                Schedule::design(
                    params,
                    strategy(values),
                    weights,
                    integral_weight(values),
                    grid,
                )
                .map_err(|e| {
                    format!(
                        "movement.gains = scheduled: schedule.min_angle = {}, \
                         schedule.max_angle = {}, schedule.points = {}: {e}",
                        grid.min, grid.max, grid.points
                    )
                })?,
            )
        }
    };
    let offset = setting(values, Control::MovementStart) - plan.time[0];
    Ok(Playback {
        plan,
        feedback,
        offset,
    })
}
