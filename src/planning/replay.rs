//! A plan's excitations played open loop through the project's own integrator, slack modes
//! and all: the check that the optimum satisfies the dynamics.

use crate::control::linearize::state_vector;
use crate::formulation::{ForceVelocity, ForearmSystem, Inputs, PhysicalState};
use crate::integrator::{IntegrationError, Integrator, Mode, OdeSystem, Settings};
use crate::movement::Movement;
use crate::params::Params;

/// The limb driven by a movement's excitations, linear between its rows.
struct Driven<'a, const M: usize> {
    params: &'a Params<M>,
    movement: &'a Movement<M>,
}

impl<const M: usize> Driven<'_, M> {
    fn system(&self, t: f64) -> ForearmSystem<'_, ForceVelocity, M> {
        ForearmSystem {
            params: self.params,
            inputs: Inputs {
                excitation: self.movement.at(t).0,
                external_moment: 0.0,
            },
            formulation: ForceVelocity,
        }
    }
}

impl<const N: usize, const M: usize> OdeSystem<N> for Driven<'_, M> {
    fn derivative(&self, t: f64, x: &[f64; N], mode: Mode) -> [f64; N] {
        self.system(t).derivative(t, x, mode)
    }

    fn next_mode(&self, t: f64, x: &[f64; N], mode: Mode) -> Mode {
        self.system(t).next_mode(t, x, mode)
    }
}

/// How a movement's open-loop replay compares with it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Check {
    /// Replayed minus planned angle at the end, in degrees.
    pub final_error_deg: f64,
    /// RMS of the angle difference over the movement's rows, in degrees.
    pub rms_deg: f64,
    /// The replay's final angular velocity in rad/s.
    pub final_velocity: f64,
}

/// The movement's excitations replayed from its first state ([`replay`] at rtol 1e-10)
/// against its angles.
pub fn check<const N: usize, const M: usize>(
    p: &Params<M>,
    movement: &Movement<M>,
) -> Result<Check, IntegrationError> {
    let states = replay::<N, M>(p, movement, 1e-10)?;
    let differences: Vec<f64> = states
        .iter()
        .zip(&movement.state)
        .map(|(r, s)| (r.angle - s.angle).to_degrees())
        .collect();
    let squares: f64 = differences.iter().map(|d| d * d).sum();
    Ok(Check {
        final_error_deg: differences[differences.len() - 1],
        rms_deg: (squares / differences.len() as f64).sqrt(),
        final_velocity: states[states.len() - 1].velocity,
    })
}

/// The states reached at the movement's times from its first state under its excitations,
/// integrated row to row (the excitations kink there) with the relative tolerance `rtol` and
/// an absolute one of `rtol` times each state's nominal size.
pub fn replay<const N: usize, const M: usize>(
    p: &Params<M>,
    movement: &Movement<M>,
    rtol: f64,
) -> Result<Vec<PhysicalState<M>>, IntegrationError> {
    let driven = Driven {
        params: p,
        movement,
    };
    let nominal = <ForceVelocity as crate::formulation::Formulation<N, M>>::nominal(p);
    let settings = Settings {
        rtol,
        atol: nominal.map(|n| n * rtol),
        ..Settings::default()
    };
    let x0: [f64; N] = state_vector(&movement.state[0]);
    let mode = driven.system(movement.time[0]).settled_mode(&x0, 0);
    let mut integrator = Integrator::new(movement.time[0], x0, mode, settings);
    let mut states = vec![movement.state[0]];
    for &t in &movement.time[1..] {
        integrator.advance_to(&driven, t)?;
        integrator.restart();
        states.push(physical(p, integrator.state()));
    }
    Ok(states)
}

/// The physical state of a force–velocity state vector.
pub fn physical<const N: usize, const M: usize>(p: &Params<M>, x: &[f64; N]) -> PhysicalState<M> {
    PhysicalState::from_tendon_forces(
        p,
        x[0],
        x[1],
        std::array::from_fn(|i| x[2 + i]),
        std::array::from_fn(|i| x[2 + M + i]),
        std::array::from_fn(|i| x[2 + 2 * M + i]),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::muscle_set::forearm;
    use crate::operating_point::operating_point;

    #[test]
    fn an_equilibrium_replays_as_itself_and_a_drop_falls() {
        let p = forearm();
        let op = operating_point(p, -0.3).unwrap();
        let held = Movement {
            time: vec![0.0, 0.2, 0.5],
            excitation: vec![op.excitation; 3],
            state: vec![op.state; 3],
        };
        let states = replay::<8, 2>(p, &held, 1e-10).unwrap();
        for s in &states {
            assert!((s.angle - op.state.angle).abs() < 1e-9, "{}", s.angle);
        }
        // Excitations off: gravity extends the arm (θ grows towards hanging, π/2).
        let dropped = Movement {
            excitation: vec![[0.0; 2]; 3],
            ..held
        };
        let states = replay::<8, 2>(p, &dropped, 1e-10).unwrap();
        assert!(
            states[2].angle > op.state.angle + 0.1,
            "{}",
            states[2].angle
        );
    }
}
