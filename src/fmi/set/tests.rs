//! The generated tables of sets other than the forearm, and models of 1, 6 and 12 muscles.

use super::*;
use crate::fmi::description::{Causality, Variable};
use crate::fmi::rows::misfit;
use crate::fmi::{Model, Quiet};
use crate::muscle_set::{ELBOW6, FOREARM};
use std::collections::HashSet;

mod elbow6 {
    crate::muscle_set_spec!(crate::muscle_set::elbow6_set());
}

/// The forearm's biceps alone.
fn biceps_alone() -> String {
    let second = FOREARM.rfind("[[muscle]]").unwrap();
    FOREARM[..second].replace("name = \"forearm\"", "name = \"biceps_alone\"")
}

/// elbow6's six muscles twice, the second six with the suffix `_b`.
fn twelve() -> String {
    let first = ELBOW6.find("[[muscle]]").unwrap();
    let mut again = ELBOW6[first..].to_string();
    for name in ["BIClong", "BICshort", "BRA", "TRIlong", "TRIlat", "TRImed"] {
        again = again.replace(
            &format!("name = \"{name}\""),
            &format!("name = \"{name}_b\""),
        );
    }
    ELBOW6.replace("name = \"elbow6\"", "name = \"elbow12\"") + "\n" + &again
}

mod one {
    crate::muscle_set_spec!(super::biceps_alone());
}

mod twelve {
    crate::muscle_set_spec!(super::twelve());
}

fn parsed(text: &str) -> MuscleSet {
    MuscleSet::parse(text, "test").unwrap()
}

fn names(d: &Description) -> Vec<&'static str> {
    d.variables.iter().map(|v| v.name).collect()
}

fn assert_unique(d: &Description) {
    let vrs: HashSet<u32> = d.variables.iter().map(|v| v.value_reference).collect();
    let names: HashSet<&str> = d.variables.iter().map(|v| v.name).collect();
    assert_eq!(vrs.len(), d.variables.len(), "{} VRs", d.model_identifier);
    assert_eq!(
        names.len(),
        d.variables.len(),
        "{} names",
        d.model_identifier
    );
    for pair in d.variables.windows(2) {
        assert!(pair[0].value_reference < pair[1].value_reference);
    }
}

#[test]
fn elbow6_has_its_signals_excitations_and_named_parameters() {
    let set = parsed(ELBOW6);
    let plant = plant_description(&set);
    assert_unique(plant);
    let names = names(plant);
    for k in 1..=20 {
        assert!(names.contains(&format!("y{k}").as_str()), "y{k}");
    }
    assert!(!names.contains(&"y21"));
    for muscle in ["BIClong", "BICshort", "BRA", "TRIlong", "TRIlat", "TRImed"] {
        for key in [
            "excitation",
            "activation",
            "tendon_force",
            "fiber_length",
            "fiber_velocity",
            "tendon_strain",
            "max_isometric_force",
            "optimal_length",
            "tendon_slack_length",
        ] {
            let name = format!("{muscle}.{key}");
            assert!(names.contains(&name.as_str()), "{name}");
        }
        assert!(names.contains(&format!("holding.{muscle}.excitation").as_str()));
    }
    assert_eq!(plant.model_identifier, "elbow6_plant");
    // The packager describes the parsed file; the library carries the generated Rust set.
    let built = elbow6::Set::tables().unwrap();
    assert_eq!(plant.to_xml(), built.plant.description.to_xml());
    assert_eq!(
        lqr_description(&set).to_xml(),
        built.lqr.description.to_xml()
    );
    let inputs = plant
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .count();
    assert_eq!(inputs, 7, "six excitations and the external moment");
    assert_eq!(plant.model_exchange.unwrap().derivatives.len(), 20);
    let lqr = lqr_description(&set);
    assert_unique(lqr);
    assert!(lqr.variable_named("BIClong.input_weight").is_some());
    assert!(lqr.variable_named("K[6,20]").is_some());
    // Six excitations and the integral action's state.
    assert_eq!(lqr.outputs.len(), 7);
    assert!(lqr.variable_named("schedule[19].K[6,20]").is_some());
    // Both write as XML, and the tokens differ between the FMUs and from the forearm's.
    assert!(plant.to_xml().contains("BICshort.fiber_velocity"));
    assert!(lqr.to_fmi2_xml().contains("TRImed.excitation"));
    let forearm = plant_description(&parsed(FOREARM));
    let tokens: HashSet<&str> = [plant, lqr, forearm].map(|d| d.instantiation_token).into();
    assert_eq!(tokens.len(), 3);
}

#[test]
fn every_generated_row_has_a_source_that_produces_it() {
    for text in [FOREARM, ELBOW6, &biceps_alone(), &twelve()] {
        let tables = SetTables::new(parsed(text));
        for table in [&tables.plant, &tables.lqr] {
            for row in &table.rows {
                assert_eq!(misfit(row), None);
            }
        }
        assert_unique(tables.plant.description);
        assert_unique(tables.lqr.description);
    }
    // A deliberately broken row: an output that reads a stored value.
    let tables = SetTables::new(parsed(FOREARM));
    let mut row = tables.plant.rows[0];
    row.variable = Variable {
        causality: Causality::Output,
        ..tables
            .plant
            .description
            .variable_named("elbow.angle")
            .unwrap()
            .to_owned()
    };
    row.source = crate::fmi::rows::Source::Stored(crate::fmi::rows::Stored::Rtol);
    assert!(misfit(&row).unwrap().contains("elbow.angle"));
}

/// The angle after 0.1 s from the equilibrium at 0 rad with the muscles `excited` at full
/// excitation, and the largest state derivative at the start.
fn flexion<S: SetSpec, const M: usize, const N: usize, const NF: usize, const R: usize>(
    excited: &[&str],
) -> (f64, f64) {
    use crate::fmi::plant::model::PlantModel;
    S::tables().unwrap();
    PlantModel::<S, M, N, NF, R>::availability().unwrap();
    let mut model = PlantModel::<S, M, N, NF, R>::new();
    model.initialize(0.0, &Quiet).unwrap();
    let d = PlantModel::<S, M, N, NF, R>::description();
    let vr = |name: &str| d.variable_named(name).unwrap().value_reference;
    let velocity_rate = model.float64(vr("der(elbow.velocity)"));
    for name in excited {
        model.set_float64(vr(&format!("{name}.excitation")), 1.0);
    }
    for k in 1..=100 {
        model.step(k as f64 * 1e-3, &Quiet).unwrap();
    }
    (model.float64(vr("elbow.angle")), velocity_rate)
}

/// θ grows in extension: exciting the flexors from the equilibrium that holds the forearm
/// horizontal lifts it (θ < 0) within 0.1 s; held, it does not accelerate.
#[test]
fn sets_of_one_six_and_twelve_muscles_flex_when_their_flexors_fire() {
    let (angle, rate) = flexion::<elbow6::Set, 6, 20, 26, 32>(&["BIClong", "BICshort", "BRA"]);
    assert!(angle < -0.05, "elbow6: θ = {angle}");
    assert!(rate.abs() < 1e-6, "elbow6 at equilibrium: θ̈ = {rate}");
    let (angle, rate) = flexion::<one::Set, 1, 5, 6, 7>(&["biceps"]);
    assert!(angle < -0.05, "one muscle: θ = {angle}");
    assert!(rate.abs() < 1e-6, "one muscle at equilibrium: θ̈ = {rate}");
    let flexors = [
        "BIClong",
        "BICshort",
        "BRA",
        "BIClong_b",
        "BICshort_b",
        "BRA_b",
    ];
    let (angle, rate) = flexion::<twelve::Set, 12, 38, 50, 62>(&flexors);
    assert!(angle < -0.05, "twelve: θ = {angle}");
    assert!(rate.abs() < 1e-6, "twelve at equilibrium: θ̈ = {rate}");
}

/// The controller designs for the set and, at its operating point, puts out the holding
/// excitation.
fn designs<S: SetSpec, const M: usize, const N: usize>() {
    use crate::fmi::lqr::model::LqrModel;
    let mut model = LqrModel::<S, M, N>::new();
    model.initialize(0.0, &Quiet).unwrap();
    let d = LqrModel::<S, M, N>::description();
    let vr = |name: &str| d.variable_named(name).unwrap().value_reference;
    let x_op: Vec<f64> = (1..=N)
        .map(|k| model.float64(vr(&format!("x_op[{k}]"))))
        .collect();
    let p = crate::fmi::parameters::template::<S, M>();
    let c: crate::sensors::OutputMatrix<N> = crate::sensors::output_matrix(&p);
    let y = c * nalgebra::SVector::<f64, N>::from_iterator(x_op);
    for k in 0..N {
        model.set_float64(vr(&format!("y{}", k + 1)), y[k]);
    }
    for i in 1..=M {
        let u = model.float64(d.outputs[i - 1].0);
        let un = model.float64(vr(&format!("u_op[{i}]")));
        assert!(
            (u - un).abs() < 1e-9,
            "{}: u{i} = {u}, un = {un}",
            d.model_identifier
        );
    }
    assert!(model.float64(vr("K[1,1]")).is_finite());
}

#[test]
fn controllers_of_one_six_and_twelve_muscles_design() {
    designs::<elbow6::Set, 6, 20>();
    designs::<one::Set, 1, 5>();
    designs::<twelve::Set, 12, 38>();
}

#[test]
fn a_set_of_another_size_or_a_broken_file_is_refused_at_instantiation() {
    use crate::fmi::plant::model::PlantModel;
    let error = PlantModel::<elbow6::Set, 2, 8, 10, 12>::availability().unwrap_err();
    assert!(error.contains("has 6 muscles"), "{error}");
    mod broken {
        crate::muscle_set_spec!("format = 1\nname = \"x\"");
    }
    let error = PlantModel::<broken::Set, 1, 5, 6, 7>::availability().unwrap_err();
    assert!(error.contains("unusable"), "{error}");
    assert_eq!(
        PlantModel::<broken::Set, 1, 5, 6, 7>::description()
            .variables
            .len(),
        0
    );
}
