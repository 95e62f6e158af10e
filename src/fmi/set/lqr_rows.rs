//! The controller's rows for a muscle set.

use super::build::{INPUT, OUTPUT, Rows, UNBOUNDED, UNIT_INTERVAL};
use super::layout::{Layout, capitalized, state_symbols};
use super::plant_rows::{Enumerations, plant_parameters};
use crate::control::lqr::Strategy;
use crate::fmi::description::{Causality, Quantity, Variability};
use crate::fmi::rows::{Row, Source, Stored};
use crate::fmi::units as q;
use crate::muscle_set::MuscleSet;
use std::f64::consts::PI;

/// The quantity of force–velocity state k and of K's column k (K maps a state deviation
/// onto a dimensionless excitation: the inverse unit of the state).
pub(super) fn state_quantities(k: usize, m: usize) -> (&'static Quantity, &'static Quantity) {
    match k {
        0 => (&q::ANGLE, &q::GAIN_PER_ANGLE),
        1 => (&q::ANGULAR_VELOCITY, &q::GAIN_PER_ANGULAR_VELOCITY),
        k if k < 2 + m => (&q::FORCE, &q::GAIN_PER_FORCE),
        k if k < 2 + 2 * m => (&q::VELOCITY, &q::GAIN_PER_VELOCITY),
        _ => (&q::DIMENSIONLESS, &q::DIMENSIONLESS),
    }
}

/// Every row of the controller FMU of `set`.
pub fn lqr_rows(set: &MuscleSet, enumerations: &Enumerations) -> Vec<Row> {
    let m = set.muscles.len();
    let n = 2 + 3 * m;
    let layout = Layout::of(set);
    let mut rows = Rows::new(layout, m);
    let names: Vec<&str> = set.muscles.iter().map(|e| e.params.name).collect();
    rows.float(
        Source::Time,
        "time",
        "Simulation time",
        (Causality::Independent, Variability::Continuous, None),
        &q::TIME,
        None,
        UNBOUNDED,
    );
    for (i, name) in names.iter().enumerate() {
        let k = i + 1;
        rows.float(
            Source::Excitation(i),
            layout.excitation_name(set, i),
            format!(
                "{} excitation u{k} = un{k} − K{k} (x̂ − xn), limited to [u_min, u_max]",
                capitalized(name)
            ),
            OUTPUT,
            &q::DIMENSIONLESS,
            None,
            UNIT_INTERVAL,
        );
    }
    for k in 0..n {
        rows.float(
            Source::Stored(Stored::Signal(k)),
            format!("y{}", k + 1),
            crate::sensors::signal_description(&names, k),
            INPUT,
            &q::DIMENSIONLESS,
            Some(0.0),
            UNBOUNDED,
        );
    }
    plant_parameters(&mut rows, set);
    rows.choice::<Strategy>(
        Stored::Strategy,
        "strategy",
        "LQR strategy (Chapter VIII)",
        enumerations.strategy,
    );
    let weights: Vec<String> = (0..m).map(|i| layout.input_weight_name(set, i)).collect();
    rows.parameter(
        Stored::InputScale,
        "r",
        format!(
            "Scale r of the input weight R = r·diag({})",
            weights.join(", ")
        ),
        &q::DIMENSIONLESS,
        0.01,
        (0.0, 1e6),
    );
    for (i, weight) in weights.into_iter().enumerate() {
        rows.parameter(
            Stored::InputWeight(i),
            weight,
            format!("Input weight of the {} excitation", names[i]),
            &q::DIMENSIONLESS,
            input_weight(layout, i),
            (0.0, 1e9),
        );
    }
    rows.parameter(
        Stored::MinExcitation,
        "u_min",
        "Lower limit of the excitations (excitation cannot be negative)",
        &q::DIMENSIONLESS,
        0.0,
        (0.0, 1.0),
    );
    rows.parameter(
        Stored::MaxExcitation,
        "u_max",
        "Upper limit of the excitations",
        &q::DIMENSIONLESS,
        1.0,
        (0.0, 1.0),
    );
    rows.parameter(
        Stored::OperatingAngle,
        "operating_angle",
        "Forearm angle θn of the operating point held (0: horizontal, the thesis's)",
        &q::ANGLE,
        0.0,
        (-PI, PI),
    );
    let gain = format!(
        "LQR gain K = R⁻¹BᵀP on the state [{}] (SI units)",
        state_symbols(m)
    );
    for i in 0..m {
        for k in 0..n {
            rows.calculated(
                Source::Gain(i, k),
                format!("K[{},{}]", i + 1, k + 1),
                gain.clone(),
                state_quantities(k, m).1,
                UNBOUNDED,
            );
        }
    }
    let symbols = |prefix: &str| -> String {
        (1..=m)
            .map(|k| format!("{prefix}{k}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let operating = format!(
        "Operating point xn: θ (rad), θ̇ (rad/s), {} (N), {} (m/s), {}",
        symbols("Ft"),
        symbols("l̇m"),
        symbols("a")
    );
    for k in 0..n {
        rows.calculated(
            Source::OperatingState(k),
            format!("x_op[{}]", k + 1),
            operating.clone(),
            state_quantities(k, m).0,
            UNBOUNDED,
        );
    }
    for (i, name) in names.iter().enumerate() {
        rows.calculated(
            Source::OperatingExcitation(i),
            format!("u_op[{}]", i + 1),
            format!("Operating point excitation un{} of the {name}", i + 1),
            &q::DIMENSIONLESS,
            UNBOUNDED,
        );
    }
    let symbols: Vec<String> = state_symbols(m).split(", ").map(String::from).collect();
    super::control_rows::control_rows(&mut rows, &names, |k| symbols[k].clone());
    rows.finish()
}

/// The input weight's start: the thesis's R1 = 100, R2 = 150 for its forearm; 100 for every
/// muscle of another set (the thesis states no rule for its choice).
pub fn input_weight(layout: Layout, i: usize) -> f64 {
    match (layout, i) {
        (Layout::Forearm, 1) => 150.0,
        _ => 100.0,
    }
}
