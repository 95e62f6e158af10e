//! What the controller's parameters call for: the design at operating_angle, the schedule,
//! the internal model's laws and the predictor, each error naming the parameters at fault.

use crate::control::law::{Law, Reference};
use crate::control::lqr::{Design, DesignError, InputWeights, Limits, Strategy, design_with};
use crate::control::predictor::Predictor;
use crate::control::schedule::{Grid, Schedule};
use crate::fmi::parameters::{self, choice};
use crate::fmi::rows::{Control, Stored};
use crate::fmi::set::SetSpec;
use crate::fmi::store::Store;
use crate::params::Params;

pub(super) fn strategy(values: &Store) -> Strategy {
    choice(values, Stored::Strategy)
}

#[inline]
pub(super) fn limits(values: &Store) -> Limits {
    Limits {
        min: values.value(Stored::MinExcitation),
        max: values.value(Stored::MaxExcitation),
    }
}

#[inline]
pub(super) fn flag(values: &Store, c: Control) -> bool {
    values.flag(Stored::Control(c))
}

#[inline]
pub(super) fn setting(values: &Store, c: Control) -> f64 {
    values.value(Stored::Control(c))
}

/// The integral weight when `values` ask for integral action.
#[inline]
pub(super) fn integral_weight(values: &Store) -> Option<f64> {
    flag(values, Control::IntegralAction).then(|| setting(values, Control::IntegralWeight))
}

fn grid(values: &Store) -> Grid {
    Grid {
        min: setting(values, Control::ScheduleMin),
        max: setting(values, Control::ScheduleMax),
        points: setting(values, Control::SchedulePoints) as usize,
    }
}

/// A design at operating_angle and, with scheduling, the schedule.
pub(super) type Laws<const N: usize, const M: usize> = (Design<N, M>, Option<Schedule<N, M>>);

/// What `values` call for: the laws, those of the internal model's loop (with
/// model_following: the same without integral action) and the plant parameters.
pub(super) type Designs<const N: usize, const M: usize> =
    (Laws<N, M>, Option<Laws<N, M>>, Params<M>);

/// The law at the reference of `laws`: the design's, or the schedule's there (with the
/// design's holding excitations unless `feedforward`).
pub(super) fn law_of<const N: usize, const M: usize>(
    (design, schedule): (&Design<N, M>, Option<&Schedule<N, M>>),
    reference: Option<Reference>,
    feedforward: bool,
) -> Law<N, M> {
    match (schedule, reference) {
        (Some(schedule), Some(r)) => {
            let mut law = schedule.at(r.angle);
            if !feedforward {
                law.u_op = design.linearization.u;
            }
            law
        }
        _ => Law::of(design),
    }
}

/// The predictor `values` ask for: with `predictor` and a delay.
pub(super) fn predictor<const N: usize, const M: usize>(
    values: &Store,
    design: &Design<N, M>,
) -> Option<Predictor<N, M>> {
    (flag(values, Control::Predictor) && setting(values, Control::FeedbackDelay) > 0.0)
        .then(|| Predictor::new(&design.linearization))
}

/// The design and schedule `values` call for; the error names the parameters at fault.
pub(super) fn designs<S: SetSpec, const M: usize, const N: usize>(
    values: &Store,
) -> Result<Designs<N, M>, String> {
    let params = parameters::params(values, &parameters::template::<S, M>());
    params.validate().map_err(|e| e.to_string())?;
    let limits = limits(values);
    // A NaN bound fails too (f64::clamp panics on it).
    if limits
        .min
        .partial_cmp(&limits.max)
        .is_none_or(|o| o.is_gt())
    {
        return Err(format!(
            "u_min = {} is above u_max = {}",
            limits.min, limits.max
        ));
    }
    let weights = InputWeights {
        r: values.value(Stored::InputScale),
        muscle: std::array::from_fn(|i| values.value(Stored::InputWeight(i))),
    };
    let integral = integral_weight(values);
    let laws = laws_for(&params, values, weights, integral)?;
    let model = (integral.is_some() && flag(values, Control::ModelFollowing))
        .then(|| laws_for(&params, values, weights, None))
        .transpose()?;
    Ok((laws, model, params))
}

/// The design and schedule of `values` with the integral weight `integral`.
fn laws_for<const M: usize, const N: usize>(
    params: &Params<M>,
    values: &Store,
    weights: InputWeights<M>,
    integral: Option<f64>,
) -> Result<Laws<N, M>, String> {
    let angle = values.value(Stored::OperatingAngle);
    let design = design_with::<N, M>(params, angle, strategy(values), weights, integral).map_err(
        |e| match e {
            DesignError::OperatingPoint(_) => format!("operating_angle = {angle} rad: {e}"),
            _ => e.to_string(),
        },
    )?;
    let schedule = flag(values, Control::Scheduling)
        .then(|| {
            let grid = grid(values);
            Schedule::design(params, strategy(values), weights, integral, grid).map_err(|e| {
                format!(
                    "schedule.min_angle = {}, schedule.max_angle = {}, schedule.points = {}: {e}",
                    grid.min, grid.max, grid.points
                )
            })
        })
        .transpose()?;
    Ok((design, schedule))
}
