//! Control design of Chapters VI–VIII: linearisation, stability, controllability and
//! observability, the algebraic Riccati equation and the LQR strategies.

pub mod analysis;
pub mod delay;
pub mod internal_model;
pub mod law;
pub mod linearize;
pub mod lqi;
pub mod lqr;
pub mod predictor;
pub mod riccati;
pub mod schedule;
pub mod tvlqr;
