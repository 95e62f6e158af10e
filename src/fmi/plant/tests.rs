//! The forearm plant model's tests: its table as published, its mapping onto the core.

use super::*;
use crate::fmi::description::{Causality, Kind};
use crate::fmi::{Continuous, Model, Quiet, StepFailure};
use crate::formulation::{FormulationKind, Inputs, PhysicalState, slack_bit};
use crate::params::Params;
use crate::plant::Tolerances;

#[test]
fn the_table_is_published_as_checked_in() {
    crate::fmi::description::assert_table_is_published(
        &DESCRIPTION,
        include_str!("../../../modelDescription/forearm_plant.xml"),
        include_str!("../../../modelDescription/forearm_plant_fmi2.xml"),
    );
}

#[test]
fn every_table_entry_maps_onto_the_model() {
    let mut model = PlantModel::new();
    for v in VARIABLES.iter() {
        match v.kind {
            Kind::Float64 { start, .. } => {
                let value = model.float64(v.value_reference);
                assert!(value.is_finite(), "{} reads {value}", v.name);
                if let Some(start) = start {
                    assert_eq!(value, start, "{} starts at its declared start", v.name);
                    if v.causality != Causality::Input {
                        model.set_float64(v.value_reference, start * 0.5 + 0.25);
                        assert_eq!(model.float64(v.value_reference), start * 0.5 + 0.25);
                    }
                }
            }
            Kind::Enumeration { start, .. } | Kind::Int64 { start, .. } => {
                assert_eq!(model.int64(v.value_reference), start, "{}", v.name);
            }
            Kind::Boolean { start } => {
                assert_eq!(model.boolean(v.value_reference), start, "{}", v.name);
            }
            Kind::String { start } => {
                assert_eq!(model.string(v.value_reference), start, "{}", v.name);
            }
        }
    }
}

#[test]
fn declared_defaults_equal_the_core_defaults() {
    let p = Params::default();
    let rest = PhysicalState::at_rest_slack(&p, 0.0);
    let model = PlantModel::new();
    let starts = [INITIAL + 4, INITIAL + 5].map(|vr| model.float64(vr));
    assert_eq!(starts, rest.fiber_length);
    assert_eq!(model.params(), p);
    assert_eq!(model.formulation(), FormulationKind::default());
    assert_eq!(model.tolerances(), Tolerances::default());
    assert_eq!(model.inputs(), Inputs::default());
}

#[test]
fn the_default_start_is_the_thesis_operating_point() {
    let model = PlantModel::new();
    assert!((model.float64(TENDON_FORCE) - 48.81338).abs() < 1e-4);
    assert!((model.float64(HOLDING_U1) - 0.0057864447).abs() < 1e-8);
}

#[test]
fn a_failed_step_names_the_inputs() {
    let mut model = PlantModel::new();
    model.set_float64(U1, 0.25);
    model.set_float64(EXTERNAL_MOMENT, -1e300);
    let StepFailure(message) = model.step(1e-3, &Quiet).unwrap_err();
    assert!(
        message.contains("u1 = 0.25, u2 = 0, external_moment = -1000"),
        "{message}"
    );
}

#[test]
fn an_impossible_equilibrium_names_the_angle() {
    let mut model = PlantModel::new();
    model.set_float64(HAND_MASS, 60.0);
    let message = model.initialize(0.0, &Quiet).unwrap_err();
    assert!(
        message.contains("initial.elbow.angle = 0 rad") && message.contains("cannot hold"),
        "{message}"
    );
}

/// The declared dependencies are the non-zero pattern of the analytic Jacobian: every
/// entry that is non-zero somewhere is declared, and every declared one is non-zero
/// somewhere (taut tendons, states away from every symmetric point).
#[test]
fn declared_dependencies_are_the_jacobians_pattern() {
    let mut model = PlantModel::new();
    let knowns: Vec<u32> = STATES
        .iter()
        .copied()
        .chain([U1, U2, EXTERNAL_MOMENT])
        .collect();
    let me = DESCRIPTION.model_exchange.unwrap();
    let unknowns: Vec<(u32, &[u32])> = me
        .derivatives
        .iter()
        .map(|(d, _, deps)| (*d, *deps))
        .chain(DESCRIPTION.outputs.iter().copied())
        .collect();
    let vrs: Vec<u32> = unknowns.iter().map(|(vr, _)| *vr).collect();
    let mut seen = vec![false; vrs.len() * knowns.len()];
    for (angle, forces, u) in [
        (0.3, [300.0, 40.0], 0.4),
        (-0.5, [1500.0, 5.0], 0.9),
        (0.1, [20.0, 200.0], 0.1),
    ] {
        model.set_int64(INITIALIZATION_VR, 3);
        for (k, value) in [
            angle, -0.7, forces[0], forces[1], 0.0, 0.0, 0.03, -0.02, 0.3, 0.2,
        ]
        .into_iter()
        .enumerate()
        {
            model.set_float64(INITIAL + k as u32, value);
        }
        model.set_float64(U1, u);
        model.set_float64(U2, u / 2.0);
        model.initialize(0.0, &Quiet).unwrap();
        assert_eq!(model.plant.mode(), 0, "both tendons taut");
        let j = model.jacobian(&vrs, &knowns).unwrap();
        for (r, (vr, deps)) in unknowns.iter().enumerate() {
            for (c, known) in knowns.iter().enumerate() {
                let nonzero = j[r * knowns.len() + c] != 0.0;
                let declared = deps.contains(known);
                assert!(
                    declared || !nonzero,
                    "{} depends on {} but does not declare it",
                    DESCRIPTION.variable(*vr).unwrap().name,
                    DESCRIPTION.variable(*known).unwrap().name
                );
                seen[r * knowns.len() + c] |= nonzero;
            }
        }
    }
    for (r, (vr, deps)) in unknowns.iter().enumerate() {
        for dep in *deps {
            let c = knowns.iter().position(|k| k == dep).unwrap();
            assert!(
                seen[r * knowns.len() + c],
                "{} declares {} but never depends on it",
                DESCRIPTION.variable(*vr).unwrap().name,
                DESCRIPTION.variable(*dep).unwrap().name
            );
        }
    }
    assert!(
        model
            .jacobian(&[HOLDING_U1], &knowns)
            .unwrap_err()
            .contains("holding.u1")
    );
    assert!(model.jacobian(&vrs, &[RTOL]).unwrap_err().contains("rtol"));
}

#[test]
fn a_slack_tendon_has_no_force_row_and_the_mode_follows_the_guard() {
    let mut model = PlantModel::new();
    // Chapter V passive start: the triceps starts slack (its length is about to fall).
    model.set_int64(INITIALIZATION_VR, 2);
    model.initialize(0.0, &Quiet).unwrap();
    model.start(0.0, &Quiet).unwrap();
    assert_eq!(model.plant.mode(), slack_bit(1));
    let j = model.jacobian(&[DERIVATIVE + 3], &STATES).unwrap();
    assert!(j.iter().all(|&v| v == 0.0), "{j:?}");
    let mut z = [0.0; 2];
    model.event_indicators(&mut z);
    // The triceps indicator is the tendon length rate, 0 at rest.
    assert_eq!(z[1], 0.0);
    // Make the triceps tendon lengthen: the guard turns positive, the update turns it taut.
    let mut x = [0.0; 8];
    model.states(&mut x);
    x[5] = -0.01;
    model.set_states(0.0, &x);
    model.event_indicators(&mut z);
    assert!(z[1] > 0.0);
    assert!(model.update_discrete_states(0.0, &Quiet), "a mode switch");
    assert_eq!(model.plant.mode(), 0);
    assert!(!model.update_discrete_states(0.0, &Quiet), "nothing new");
    // An input set to another value between events makes the right-hand side jump; one
    // set back to the value of the last event does not.
    model.set_float64(U1, 0.5);
    assert!(model.update_discrete_states(0.0, &Quiet), "u1 jumped");
    model.set_float64(U1, 0.25);
    model.set_float64(U1, 0.5);
    assert!(
        !model.update_discrete_states(0.0, &Quiet),
        "u1 as at the last event"
    );
}

#[test]
fn a_tendon_force_below_minus_a_fo_is_outside_the_domain() {
    let mut model = PlantModel::new();
    model.initialize(0.0, &Quiet).unwrap();
    model.start(0.0, &Quiet).unwrap();
    let mut x = [0.0; 8];
    model.states(&mut x);
    assert_eq!(model.domain_error(&x), None);
    // −a·Fo = −0.405671 × 2200 N for the triceps; just above it the law still inverts.
    x[3] = -0.405671 * 2200.0 * (1.0 - 1e-12);
    assert_eq!(model.domain_error(&x), None);
    x[3] = -900.0;
    let message = model.domain_error(&x).unwrap();
    assert!(
        message.starts_with("triceps.tendon_force (continuous state 3) = -900.000000 N is outside"),
        "{message}"
    );
    assert!(
        message.contains("README's Model Exchange section"),
        "{message}"
    );
}

#[test]
fn model_exchange_needs_the_force_velocity_formulation() {
    let mut model = PlantModel::new();
    model.set_int64(FORMULATION_VR, 1);
    model.initialize(0.0, &Quiet).unwrap();
    let message = model.start(0.0, &Quiet).unwrap_err();
    assert!(message.starts_with("formulation = full (1)"), "{message}");
}

#[test]
fn the_state_encoding_round_trips() {
    let mut model = PlantModel::new();
    model.set_float64(U1, 0.7);
    model.step(0.01, &Quiet).unwrap();
    let mut bytes = Vec::new();
    model.encode(&mut bytes);
    let mut copy = PlantModel::decode(&bytes, true).unwrap();
    model.step(0.02, &Quiet).unwrap();
    copy.step(0.02, &Quiet).unwrap();
    assert_eq!(model.outputs, copy.outputs);
    assert!(PlantModel::decode(&bytes[..bytes.len() - 1], true).is_err());
}

mod elbow6 {
    crate::muscle_set_spec!(crate::muscle_set::elbow6_set());
}

/// What the variable `name` must read at the model's current state, computed from the core
/// by the name alone (not through the row's source); None for a stored value.
fn expected<
    S: crate::fmi::set::SetSpec,
    const M: usize,
    const N: usize,
    const NF: usize,
    const R: usize,
>(
    model: &model::PlantModel<S, M, N, NF, R>,
    name: &str,
) -> Option<f64> {
    use crate::formulation::{ForceVelocity, ForearmSystem, Formulation};
    use crate::integrator::OdeSystem;
    let p = *model.plant.params();
    let s = model.plant.physical_state();
    let x = <ForceVelocity as Formulation<N, M>>::state(&s);
    let names = p.names();
    let muscle = |m: &str| names.iter().position(|n| *n == m).unwrap();
    let system = ForearmSystem {
        params: &p,
        inputs: model.inputs(),
        formulation: ForceVelocity,
    };
    let state_index = |state: &str| {
        (0..N)
            .position(|k| FormulationKind::ForceVelocity.state_name(&names, k) == state)
            .unwrap()
    };
    if let Some(k) = name.strip_prefix('y') {
        let c: crate::sensors::OutputMatrix<N> = crate::sensors::output_matrix(&p);
        return Some((c * nalgebra::SVector::from(x))[k.parse::<usize>().unwrap() - 1]);
    }
    if let Some(state) = name.strip_prefix("der(") {
        let derivative = system.derivative(0.0, &x, model.plant.mode());
        return Some(derivative[state_index(state.trim_end_matches(')'))]);
    }
    if name.starts_with("holding.") {
        let i = if M == 2 {
            name[name.len() - 1..].parse::<usize>().unwrap() - 1
        } else {
            muscle(name.split('.').nth(1).unwrap())
        };
        return Some(model.holding[i]);
    }
    let (owner, quantity) = name.split_once('.')?;
    Some(match (owner, quantity) {
        ("elbow", "angle") => s.angle,
        ("elbow", "velocity") => s.velocity,
        (m, "activation") => s.activation[muscle(m)],
        (m, "tendon_force") => s.tendon_force[muscle(m)],
        (m, "fiber_length") => s.fiber_length[muscle(m)],
        (m, "fiber_velocity") => s.fiber_velocity[muscle(m)],
        (m, "tendon_strain") => {
            let i = muscle(m);
            crate::tendon::strain(s.tendon_length(&p, i), p.muscles[i].tendon_slack_length)
        }
        (m, "tendon_guard") => system.event_indicators(&x, model.plant.mode())[muscle(m)],
        _ => return None,
    })
}

/// Every output, local and calculated row reads, through its source, the value its name
/// stands for, at the default equilibrium and at explicit states off it.
fn rows_read_what_their_names_say<
    S: crate::fmi::set::SetSpec,
    const M: usize,
    const N: usize,
    const NF: usize,
    const R: usize,
>() {
    let mut model = model::PlantModel::<S, M, N, NF, R>::new();
    let d = model::PlantModel::<S, M, N, NF, R>::description();
    let vr = |name: &str| d.variable_named(name).unwrap().value_reference;
    for run in 0..3 {
        if run > 0 {
            model.set_int64(vr("initialization"), 3);
            model.set_float64(vr("initial.elbow.angle"), 0.2 * run as f64);
            model.set_float64(vr("initial.elbow.velocity"), -0.5);
            for (k, v) in d.variables.iter().enumerate() {
                let value = 0.01 * (k % 7) as f64 + 0.001 * run as f64;
                if v.name.starts_with("initial.") && v.name.ends_with("fiber_velocity") {
                    model.set_float64(v.value_reference, value - 0.03);
                } else if v.name.starts_with("initial.") && v.name.ends_with("tendon_force") {
                    model.set_float64(v.value_reference, 100.0 * value);
                } else if v.name.starts_with("initial.") && v.name.ends_with("activation") {
                    model.set_float64(v.value_reference, 3.0 * value);
                } else if v.causality == Causality::Input && v.name != "external_moment" {
                    model.set_float64(v.value_reference, 0.5 - value);
                }
            }
            model.initialize(0.0, &Quiet).unwrap();
        }
        let mut checked = 0;
        for v in d.variables {
            if matches!(
                v.causality,
                Causality::Output | Causality::Local | Causality::CalculatedParameter
            ) {
                let want = expected(&model, v.name)
                    .unwrap_or_else(|| panic!("{} names no computed value", v.name));
                let got = model.float64(v.value_reference);
                assert!(
                    (got - want).abs() <= 1e-12 * want.abs().max(1.0),
                    "{} reads {got}, not {want} (run {run})",
                    v.name
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 5 * M + 2 + (2 + 3 * M) * 2 + M + M);
    }
}

#[test]
fn every_computed_row_reads_what_its_name_says() {
    rows_read_what_their_names_say::<crate::fmi::set::Forearm, 2, 8, 10, 12>();
    rows_read_what_their_names_say::<elbow6::Set, 6, 20, 26, 32>();
}

/// As `declared_dependencies_are_the_jacobians_pattern`, for elbow6's generated layout:
/// every non-zero entry of the analytic Jacobian is declared and every declared one is
/// non-zero at one of a few taut states.
#[test]
fn elbow6_declares_its_jacobians_pattern() {
    type Elbow6 = model::PlantModel<elbow6::Set, 6, 20, 26, 32>;
    let mut model = Elbow6::new();
    let d = Elbow6::description();
    let me = d.model_exchange.unwrap();
    let vr = |name: &str| d.variable_named(name).unwrap().value_reference;
    let knowns: Vec<u32> = me
        .derivatives
        .iter()
        .map(|(_, state, _)| *state)
        .chain(
            d.variables
                .iter()
                .filter(|v| v.causality == Causality::Input)
                .map(|v| v.value_reference),
        )
        .collect();
    assert_eq!(knowns.len(), 20 + 7);
    let unknowns: Vec<(u32, &[u32])> = me
        .derivatives
        .iter()
        .map(|(d, _, deps)| (*d, *deps))
        .chain(d.outputs.iter().copied())
        .collect();
    let vrs: Vec<u32> = unknowns.iter().map(|(vr, _)| *vr).collect();
    let mut seen = vec![false; vrs.len() * knowns.len()];
    let names = ["BIClong", "BICshort", "BRA", "TRIlong", "TRIlat", "TRImed"];
    for (run, angle) in [0.3, -0.5, 0.1].into_iter().enumerate() {
        model.set_int64(vr("initialization"), 3);
        model.set_float64(vr("initial.elbow.angle"), angle);
        model.set_float64(vr("initial.elbow.velocity"), -0.7 + 0.2 * run as f64);
        for (i, name) in names.iter().enumerate() {
            let f = (i + run + 1) as f64;
            let set = |model: &mut Elbow6, key: &str, value: f64| {
                model.set_float64(vr(&format!("initial.{name}.{key}")), value)
            };
            set(&mut model, "tendon_force", 40.0 * f);
            set(&mut model, "fiber_velocity", 0.01 * f - 0.03);
            set(&mut model, "activation", 0.05 * f);
            model.set_float64(vr(&format!("{name}.excitation")), 0.1 * f);
        }
        model.initialize(0.0, &Quiet).unwrap();
        assert_eq!(model.plant.mode(), 0, "every tendon taut");
        let j = model.jacobian(&vrs, &knowns).unwrap();
        for (r, (vr, deps)) in unknowns.iter().enumerate() {
            for (c, known) in knowns.iter().enumerate() {
                let nonzero = j[r * knowns.len() + c] != 0.0;
                assert!(
                    deps.contains(known) || !nonzero,
                    "{} depends on {} but does not declare it",
                    d.variable(*vr).unwrap().name,
                    d.variable(*known).unwrap().name
                );
                seen[r * knowns.len() + c] |= nonzero;
            }
        }
    }
    for (r, (vr, deps)) in unknowns.iter().enumerate() {
        for dep in *deps {
            let c = knowns.iter().position(|k| k == dep).unwrap();
            assert!(
                seen[r * knowns.len() + c],
                "{} declares {} but never depends on it",
                d.variable(*vr).unwrap().name,
                d.variable(*dep).unwrap().name
            );
        }
    }
}
