//! The controller's rows beyond the thesis's design (issue 16): the reference inputs, the
//! integral action, the gain schedule and its grid, the feedback delay, and the planned
//! movement (issue 17).

use super::build::{INPUT, OUTPUT, Rows, UNBOUNDED};
use crate::control::schedule::{DEFAULT_GRID, MAX_POINTS};
use crate::fmi::choice::{Choice, MovementGains};
use crate::fmi::rows::{Control, ScheduleEntry, Source, Stored};
use crate::fmi::units as q;
use std::f64::consts::PI;

/// The relative integral weight's start (1/s²): the smallest that brings the Monte Carlo's
/// arms with an unknown 5 kg load within 0.1° by 3 s (95th percentile; docs/sweeps.md).
pub const INTEGRAL_WEIGHT: f64 = 1000.0;
/// The largest feedback delay offered (s): the long-latency responses' 50–100 ms and more.
pub const MAX_DELAY: f64 = 0.2;

/// How many grid points the calculated parameters have room for with `m` muscles: 48, or
/// fewer for a large set, so that the grid adds about 3000 variables (but never fewer than
/// 8 points: 15 000 variables for 24 muscles).
pub fn schedule_room(m: usize) -> usize {
    let n = 2 + 3 * m;
    let per_point = 1 + n + 2 * m + m * n;
    (3000 / per_point).clamp(8, MAX_POINTS)
}

/// The reference, integral-action, scheduling and delay rows of a controller of `names`.
pub fn control_rows(rows: &mut Rows, names: &[&str], state: impl Fn(usize) -> String) {
    let m = names.len();
    let n = 2 + 3 * m;
    let c = |c: Control| Stored::Control(c);
    rows.float(
        Source::Stored(c(Control::ReferenceAngle)),
        "reference.angle",
        "Reference angle θr that the controller follows when tracking or scheduling is true \
         (ignored otherwise); with scheduling, clamped with a warning to [schedule.min_angle, \
         schedule.max_angle]",
        INPUT,
        &q::ANGLE,
        Some(0.0),
        (Some(-PI), Some(PI)),
    );
    rows.float(
        Source::Stored(c(Control::ReferenceVelocity)),
        "reference.velocity",
        "Reference angular velocity θ̇r, the target of θ̇ when tracking or scheduling (leave \
         at 0 for a reference whose derivative is unknown)",
        INPUT,
        &q::ANGULAR_VELOCITY,
        Some(0.0),
        (Some(-50.0), Some(50.0)),
    );
    rows.boolean(
        c(Control::Tracking),
        "tracking",
        "Follow reference.angle and reference.velocity rather than hold operating_angle, \
         with the design of operating_angle (scheduling follows the reference whatever this \
         is)",
        false,
    );
    rows.boolean(
        c(Control::IntegralAction),
        "integral_action",
        "Integral action (LQI): the angle error's integral ξ = ∫(θ − θr) dt is a controller \
         state, fed back with the gains K_integral of the augmented design; it stops \
         integrating while every excitation it moves is held at u_min or u_max (anti-windup)",
        false,
    );
    rows.boolean(
        c(Control::ModelFollowing),
        "model_following",
        "With integral action, a two-degree-of-freedom design: the controller runs an internal \
         model of the nominal loop (the plant's equations with the controller's parameters, \
         started at the first signals, under the law without integral action: state xm, \
         excitation um), acts about it, u = um − K (x̂ − xm) − Kξ ξ, and integrates θ − θm: \
         an arm the model predicts responds as without integral action, and ξ gathers only \
         what the model does not predict",
        false,
    );
    rows.parameter(
        c(Control::IntegralWeight),
        "integral_weight",
        "Weight of ξ in the LQI cost relative to the strategy's weight of θ: Q_ξ = \
         integral_weight·Q(1,1), > 0",
        &q::INTEGRAL_WEIGHT,
        INTEGRAL_WEIGHT,
        (0.0, 1e6),
    );
    rows.boolean(
        c(Control::Scheduling),
        "scheduling",
        "Gain scheduling: the operating point, the holding excitations and the gains follow \
         reference.angle, interpolated (cubic spline) between the designs of schedule.points \
         angles from schedule.min_angle to schedule.max_angle, made at initialization (for the \
         plant's parameters and geometry: set them on the controller too)",
        false,
    );
    rows.parameter(
        c(Control::ScheduleMin),
        "schedule.min_angle",
        "First angle of the schedule's grid (the nominal forearm has operating points over \
         [-1.004, 1.707] rad, [-0.945, 1.691] rad with geometry = consistent)",
        &q::ANGLE,
        DEFAULT_GRID.min,
        (-PI, PI),
    );
    rows.parameter(
        c(Control::ScheduleMax),
        "schedule.max_angle",
        "Last angle of the schedule's grid",
        &q::ANGLE,
        DEFAULT_GRID.max,
        (-PI, PI),
    );
    let room = schedule_room(m);
    rows.integer(
        c(Control::SchedulePoints),
        "schedule.points",
        &format!(
            "Number of angles of the schedule's grid, evenly spaced; the calculated parameters \
             schedule[j].* have room for {room}, those beyond schedule.points repeat the last \
             point, and without scheduling every point is the design of operating_angle"
        ),
        DEFAULT_GRID.points.min(room) as i64,
        (2, room as i64),
    );
    rows.boolean(
        c(Control::Feedforward),
        "feedforward",
        "With scheduling, feed forward the holding excitations un(θr) of the scheduled \
         operating point; false: un of operating_angle, the feedback supplying the rest",
        true,
    );
    rows.parameter(
        c(Control::FeedbackDelay),
        "feedback_delay",
        "Feedback delay: the law acts on the signals y as they were this long ago (exact at \
         multiples of the communication step, linearly interpolated between communication \
         points otherwise; before the start, the signals at the start)",
        &q::TIME,
        0.0,
        (0.0, MAX_DELAY),
    );
    rows.boolean(
        c(Control::Predictor),
        "predictor",
        "With a feedback delay, predict the present state from the delayed signals with the \
         linear model of operating_angle and the excitations sent since (a model-based \
         predictor)",
        false,
    );
    rows.text(
        c(Control::MovementFile),
        "movement.file",
        "Path of a planned movement to play (the CSV of `cargo xtask optimize`: time, the \
         excitations, the plant's states): read at the end of initialization, checked against \
         this muscle set, and tracked about its states with its excitations fed forward (with \
         integral_action, of θ − θ_plan; tracking, scheduling, model_following and predictor \
         are refused with it); empty: no movement",
        "",
    );
    rows.parameter(
        c(Control::MovementStart),
        "movement.start_time",
        "Simulation time at which the plan's first row plays; before it the plan's first row \
         is held, after its last row the last row, with its final gain",
        &q::TIME,
        0.0,
        (-1e9, 1e9),
    );
    rows.choice::<MovementGains>(
        c(Control::MovementGains),
        "movement.gains",
        "The feedback gains along the plan",
        &MovementGains::ENUMERATION,
    );
    rows.float(
        Source::Integral,
        "angle_error_integral",
        "The controller's state ξ = ∫(θ − θr) dt of the integral action (0 without it)",
        OUTPUT,
        &q::ANGLE_INTEGRAL,
        None,
        UNBOUNDED,
    );
    for (i, name) in names.iter().enumerate() {
        rows.calculated(
            Source::IntegralGain(i),
            format!("K_integral[{}]", i + 1),
            format!("LQI gain Kξ of the {name} excitation on ξ (0 without integral action)"),
            &q::GAIN_PER_ANGLE_INTEGRAL,
            UNBOUNDED,
        );
    }
    for j in 0..room {
        let point = format!("schedule[{}]", j + 1);
        let of = format!("of the schedule's point {}", j + 1);
        let entry = |e| Source::Schedule(j, e);
        rows.calculated(
            entry(ScheduleEntry::Angle),
            format!("{point}.angle"),
            format!("Angle {of}"),
            &q::ANGLE,
            UNBOUNDED,
        );
        for k in 0..n {
            rows.calculated(
                entry(ScheduleEntry::State(k)),
                format!("{point}.x_op[{}]", k + 1),
                format!("Operating state {} {of}", state(k)),
                super::lqr_rows::state_quantities(k, m).0,
                UNBOUNDED,
            );
        }
        for (i, name) in names.iter().enumerate() {
            rows.calculated(
                entry(ScheduleEntry::Excitation(i)),
                format!("{point}.u_op[{}]", i + 1),
                format!("Holding excitation of the {name} {of}"),
                &q::DIMENSIONLESS,
                UNBOUNDED,
            );
            rows.calculated(
                entry(ScheduleEntry::IntegralGain(i)),
                format!("{point}.K_integral[{}]", i + 1),
                format!("LQI gain Kξ of the {name} {of}"),
                &q::GAIN_PER_ANGLE_INTEGRAL,
                UNBOUNDED,
            );
            for k in 0..n {
                rows.calculated(
                    entry(ScheduleEntry::Gain(i, k)),
                    format!("{point}.K[{},{}]", i + 1, k + 1),
                    format!("Gain of the {name} on {} {of}", state(k)),
                    super::lqr_rows::state_quantities(k, m).1,
                    UNBOUNDED,
                );
            }
        }
    }
}
