//! The controller FMU: the LQR law u = un − K (x̂ − xn) on the proprioceptor signals,
//! x̂ = C⁻¹ y, designed at fmi3ExitInitializationMode for its plant parameters ([`model`],
//! generic over the muscle set), and the thesis's forearm, `forearm_lqr`, whose value
//! references are published: never renumber one, only add new ones.

mod design;
mod history;
pub mod model;
mod playback;
#[cfg(test)]
mod tests;

use super::choice::Choice;
use super::description::{Description, Enumeration};
use super::set::{Forearm, SetSpec};
use std::sync::LazyLock;

/// The forearm's controller model: `forearm_lqr.fmu`.
pub type LqrModel = model::LqrModel<Forearm, 2, 8>;

/// The forearm controller's model description.
pub static DESCRIPTION: LazyLock<Description> = LazyLock::new(|| {
    *Forearm::tables()
        .expect("src/muscle_sets/forearm.toml is a valid set (tested)")
        .lqr
        .description
});

pub const STRATEGY: Enumeration = crate::control::lqr::Strategy::ENUMERATION;

// Value references.
pub const TIME: u32 = 0;
pub const U1: u32 = 1;
pub const U2: u32 = 2;
/// y1 … y8 are 11 … 18, as on the plant.
pub const Y1: u32 = 11;
pub const STRATEGY_VR: u32 = 500;
pub const R: u32 = 501;
pub const R1: u32 = 502;
pub const R2: u32 = 503;
pub const U_MIN: u32 = 504;
pub const U_MAX: u32 = 505;
pub const OPERATING_ANGLE: u32 = 506;
/// K[i,j] at 600 + 8 (i − 1) + (j − 1).
pub const GAIN: u32 = 600;
/// x_op[i] at 620 + i − 1.
pub const X_OP: u32 = 620;
/// u_op[i] at 630 + i − 1.
pub const U_OP: u32 = 630;
