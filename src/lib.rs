//! The forearm model of a thesis on the optimal control of the human forearm: one rigid link
//! about the elbow driven by two lumped Hill-type musculotendon actuators (biceps and triceps
//! groups) with compliant nonlinear tendons, muscle mass, activation dynamics and a passive
//! joint moment. Equation numbers refer to the thesis; `shared/spec/model.md` decodes them.
//!
//! No FMI code lives here: the FMUs map their variables onto [`plant::Plant`].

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
pub mod muscle;
pub mod operating_point;
pub mod params;
pub mod physiology;
pub mod plant;
pub mod scenario;
pub mod seconds;
pub mod sensors;
pub mod tendon;
pub mod thesis;

#[cfg(test)]
mod test_support;

pub use formulation::{FormulationKind, Inputs, PhysicalState};
pub use params::{InvalidValue, Params};

/// The two lumped muscle groups.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Muscle {
    /// Group 1: the lumped elbow flexors. Its force raises the forearm (θ decreases).
    Biceps,
    /// Group 2: the elbow extensor.
    Triceps,
}

impl Muscle {
    pub const ALL: [Self; 2] = [Self::Biceps, Self::Triceps];

    /// `[f(Biceps), f(Triceps)]`: what `ALL.map(f)` gives, written out so that the
    /// right-hand side's per-muscle closures inline (`array::map` kept them out of line and
    /// cost a third of an evaluation, measured with perf).
    #[inline(always)]
    pub fn each<T>(mut f: impl FnMut(Self) -> T) -> [T; 2] {
        [f(Self::Biceps), f(Self::Triceps)]
    }

    /// 0 for the biceps, 1 for the triceps: the thesis's subscripts minus one.
    pub fn index(self) -> usize {
        match self {
            Self::Biceps => 0,
            Self::Triceps => 1,
        }
    }

    /// The prefix of the muscle's variables, `biceps` or `triceps`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Biceps => "biceps",
            Self::Triceps => "triceps",
        }
    }
}
