//! Control design of Chapters VI–VIII: linearisation, stability, controllability and
//! observability, the algebraic Riccati equation and the LQR strategies.

pub mod analysis;
pub mod delay;
pub mod linearize;
pub mod lqr;
pub mod riccati;
