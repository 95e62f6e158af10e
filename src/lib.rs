//! The forearm model of a thesis on the optimal control of the human forearm: one rigid link
//! about the elbow driven by two lumped Hill-type musculotendon actuators (biceps and triceps
//! groups) with compliant nonlinear tendons, muscle mass, activation dynamics and a passive
//! joint moment. Equation numbers refer to the thesis; `shared/spec/model.md` decodes them.
//!
//! No FMI code lives here: the FMUs map their variables onto [`plant::Plant`].

// The generated muscle sets (src/muscle_sets/*.rs) name the crate the way other crates do.
extern crate self as forearm;

pub mod activation;
pub mod codec;
pub mod control;
#[cfg(feature = "fmi")]
pub mod fmi;
pub mod formulation;
pub mod geometry;
pub mod integrator;
pub mod joint;
pub mod limb;
pub mod movement;
pub mod muscle;
pub mod muscle_set;
pub mod operating_point;
pub mod params;
pub mod physiology;
pub mod planning;
pub mod plant;
pub mod scenario;
pub mod seconds;
pub mod sensors;
pub mod tendon;
pub mod thesis;
pub mod trajectory;

#[cfg(test)]
mod test_support;

pub use formulation::{FormulationKind, Inputs, PhysicalState};
pub use params::{InvalidValue, Params};
