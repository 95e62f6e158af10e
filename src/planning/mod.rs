//! Planning movements by dynamic optimisation (the thesis's future work, 9.1): a
//! point-to-point movement between rest postures that minimises a cost, by direct
//! collocation of the force–velocity formulation solved with IPOPT (docs/planning.md).

pub mod mesh;
pub mod problem;
pub mod replay;
pub mod transcription;

#[cfg(feature = "ipopt")]
pub mod ipopt;
#[cfg(feature = "ipopt")]
pub mod solve;

pub use problem::{Cost, Duration, Problem, Scheme};
