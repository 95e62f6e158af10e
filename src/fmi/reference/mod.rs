//! The reference FMU `forearm_reference`: a minimum-jerk movement ([`crate::trajectory`]) as
//! the angle, velocity and acceleration a controller follows, so that an SSP system, which
//! connects FMUs only, can drive `forearm_lqr`'s `reference.*` inputs. Its value references
//! are published: never renumber one, only add new ones.
//!
//! Value references: 0 time; outputs 1–3 (`reference.angle`, `reference.velocity`,
//! `reference.acceleration`); parameters 100–103 (`start_angle`, `target_angle`,
//! `start_time`, `duration`).

mod model;
#[cfg(test)]
mod tests;

use super::description::{Causality, Description, Initial, Kind, Quantity, Variability, Variable};
use super::units as q;
use std::f64::consts::PI;

pub use model::ReferenceModel;

pub const TIME: u32 = 0;
pub const ANGLE: u32 = 1;
pub const VELOCITY: u32 = 2;
pub const ACCELERATION: u32 = 3;
/// The parameters `start_angle`, `target_angle`, `start_time`, `duration`: 100 … 103.
pub const PARAMETERS: u32 = 100;

const fn float(
    name: &'static str,
    value_reference: u32,
    description: &'static str,
    (causality, variability, initial): (Causality, Variability, Option<Initial>),
    quantity: &'static Quantity,
    start: Option<f64>,
    (min, max): (Option<f64>, Option<f64>),
) -> Variable {
    Variable {
        name,
        value_reference,
        description,
        causality,
        variability,
        initial,
        kind: Kind::Float64 {
            quantity,
            start,
            min,
            max,
        },
    }
}

const OUTPUT: (Causality, Variability, Option<Initial>) = (
    Causality::Output,
    Variability::Continuous,
    Some(Initial::Calculated),
);
const PARAMETER: (Causality, Variability, Option<Initial>) = (
    Causality::Parameter,
    Variability::Fixed,
    Some(Initial::Exact),
);
const ANGLE_RANGE: (Option<f64>, Option<f64>) = (Some(-PI), Some(PI));
const UNBOUNDED: (Option<f64>, Option<f64>) = (None, None);

static VARIABLES: [Variable; 8] = [
    float(
        "time",
        TIME,
        "Simulation time",
        (Causality::Independent, Variability::Continuous, None),
        &q::TIME,
        None,
        UNBOUNDED,
    ),
    float(
        "reference.angle",
        ANGLE,
        "Reference angle θr(t) = start_angle + (target_angle − start_angle)(10s³ − 15s⁴ + 6s⁵), \
         s = (t − start_time)/duration clamped to [0, 1] (minimum jerk, Flash & Hogan 1985)",
        OUTPUT,
        &q::ANGLE,
        None,
        ANGLE_RANGE,
    ),
    float(
        "reference.velocity",
        VELOCITY,
        "Reference angular velocity dθr/dt = (target_angle − start_angle)/duration · \
         (30s² − 60s³ + 30s⁴); 0 before and after the movement",
        OUTPUT,
        &q::ANGULAR_VELOCITY,
        None,
        UNBOUNDED,
    ),
    float(
        "reference.acceleration",
        ACCELERATION,
        "Reference angular acceleration d²θr/dt² = (target_angle − start_angle)/duration² · \
         (60s − 180s² + 120s³); 0 before and after the movement",
        OUTPUT,
        &q::ANGULAR_ACCELERATION,
        None,
        UNBOUNDED,
    ),
    float(
        "start_angle",
        PARAMETERS,
        "Angle the movement starts from at rest (θ = 0: the forearm horizontal)",
        PARAMETER,
        &q::ANGLE,
        Some(0.0),
        ANGLE_RANGE,
    ),
    float(
        "target_angle",
        PARAMETERS + 1,
        "Angle the movement ends at, at rest (default −π/4: elbow flexion from 90° to 135°)",
        PARAMETER,
        &q::ANGLE,
        Some(-PI / 4.0),
        ANGLE_RANGE,
    ),
    float(
        "start_time",
        PARAMETERS + 2,
        "Time the movement starts; before it the reference rests at start_angle",
        PARAMETER,
        &q::TIME,
        Some(0.0),
        UNBOUNDED,
    ),
    float(
        "duration",
        PARAMETERS + 3,
        "Duration of the movement, at least 1 ms; after start_time + duration the reference \
         rests at target_angle",
        PARAMETER,
        &q::TIME,
        Some(0.5),
        (Some(0.0), None),
    ),
];

/// The outputs depend on the time and the parameters, on no input (there is none).
const TIME_AND_PARAMETERS: [u32; 5] = [
    TIME,
    PARAMETERS,
    PARAMETERS + 1,
    PARAMETERS + 2,
    PARAMETERS + 3,
];

/// The reference FMU's model description.
pub static DESCRIPTION: Description = Description {
    model_name: "Forearm reference",
    model_identifier: "forearm_reference",
    instantiation_token: "{8e1b7d3c-46a2-4f90-b5e8-2c7a9d0f61b4}",
    description: "Minimum-jerk reference movement (angle, angular velocity and acceleration) \
                  from start_angle to target_angle, for the reference inputs of forearm_lqr",
    version: env!("CARGO_PKG_VERSION"),
    variables: &VARIABLES,
    enumerations: &[],
    outputs: &[
        (ANGLE, &[TIME]),
        (VELOCITY, &[TIME]),
        (ACCELERATION, &[TIME]),
    ],
    initial_unknowns: &[
        (ANGLE, &TIME_AND_PARAMETERS),
        (VELOCITY, &TIME_AND_PARAMETERS),
        (ACCELERATION, &TIME_AND_PARAMETERS),
    ],
    default_experiment: (0.0, 2.0, 0.001),
    model_exchange: None,
};
