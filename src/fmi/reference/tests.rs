//! The reference FMU's tests: its table, its outputs, its errors and its saved state (the
//! FMI layer's checks in front of them: tests/python/test_reference_fmu.py).

use super::*;
use crate::fmi::{Model, Quiet};
use crate::trajectory::MinimumJerk;

#[test]
fn the_table_is_published_as_checked_in() {
    crate::fmi::description::assert_table_is_published(
        &DESCRIPTION,
        include_str!("../../../modelDescription/forearm_reference.xml"),
        include_str!("../../../modelDescription/forearm_reference_fmi2.xml"),
    );
    // The outputs carry the controller's input names, so that connections read naturally.
    let controller = &crate::fmi::lqr::DESCRIPTION;
    for name in ["reference.angle", "reference.velocity"] {
        assert!(
            controller.variables.iter().any(|v| v.name == name),
            "{name}"
        );
    }
}

#[test]
fn the_outputs_follow_the_movement_of_the_parameters() {
    let mut model = ReferenceModel::new();
    let (from, to, start, duration) = (0.3, 1.0, 0.1, 0.8);
    for (k, value) in [from, to, start, duration].into_iter().enumerate() {
        model.set_float64(PARAMETERS + k as u32, value);
    }
    model.initialize(0.0, &Quiet).unwrap();
    let movement = MinimumJerk {
        from,
        to,
        start,
        duration,
    };
    for t in [0.05, 0.1, 0.3, 0.5, 0.9, 1.5] {
        model.step(t, &Quiet).unwrap();
        let p = movement.at(t);
        assert_eq!(model.float64(ANGLE), p.angle, "t = {t}");
        assert_eq!(model.float64(VELOCITY), p.velocity, "t = {t}");
        assert_eq!(model.float64(ACCELERATION), p.acceleration, "t = {t}");
    }
    assert_eq!(model.float64(PARAMETERS + 3), duration);
}

#[test]
fn a_duration_that_is_not_positive_is_refused_naming_it() {
    let mut model = ReferenceModel::new();
    model.set_float64(PARAMETERS + 3, 0.0);
    let error = model.initialize(0.0, &Quiet).unwrap_err();
    assert!(error.contains("duration = 0 s"), "{error}");
}

#[test]
fn the_state_encoding_round_trips_and_refuses_a_broken_movement() {
    let mut model = ReferenceModel::new();
    model.set_float64(PARAMETERS + 1, 0.5);
    model.initialize(0.0, &Quiet).unwrap();
    model.step(0.2, &Quiet).unwrap();
    let mut bytes = Vec::new();
    model.encode(&mut bytes);
    let copy = ReferenceModel::decode(&bytes, true).unwrap();
    assert_eq!(copy.float64(ANGLE), model.float64(ANGLE));
    assert_eq!(copy.float64(PARAMETERS + 1), 0.5);
    assert!(ReferenceModel::decode(&bytes[..bytes.len() - 1], true).is_err());
    // The movement's duration is the eighth field.
    let mut zero = bytes.clone();
    zero[56..64].copy_from_slice(&0.0_f64.to_le_bytes());
    let error = ReferenceModel::decode(&zero, true).unwrap_err();
    assert!(error.contains("duration = 0 s"), "{error}");
}
