//! Planning a movement: the collocation NLP solved by IPOPT from a guess, its solution read
//! back as a [`Movement`].

use super::ipopt::{self, Nlp, Options, status_name};
use super::mesh;
use super::problem::{Duration, Problem};
use super::replay::{Check, check, physical};
use super::transcription::{COMPLEMENTARITY_WEIGHT, Transcription};
use crate::control::linearize::state_vector;
use crate::movement::Movement;
use crate::operating_point::{OperatingPointError, operating_point};
use crate::params::{InvalidValue, Params};
use crate::trajectory::MinimumJerk;
use thiserror::Error;

/// IPOPT's iteration limit: the reaches converge in a few hundred.
const MAX_ITERATIONS: i32 = 3000;
/// The largest (Ft/Fo)(σ/σ_nominal) a plan may keep: a slack rate of 1 % of σ_nominal at a
/// force of 1e-7 Fo.
const COMPLEMENTARITY_TOLERANCE: f64 = 1e-9;
/// The largest final angle error (°) of a plan's open-loop replay: the check.
pub const REPLAY_TOLERANCE_DEG: f64 = 0.5;
/// The taut phase's iteration limit: it converges in a few dozen or not at all.
const MAX_TAUT_ITERATIONS: i32 = 500;
/// The smallest Ft/Fo at which a tendon of the taut optimum counts as off its bound.
const TAUT_MARGIN: f64 = 1e-6;
/// Where raising ρ stops: beyond it the scaled problem's conditioning goes.
const MAX_COMPLEMENTARITY_WEIGHT: f64 = 1e7;

/// A solved plan.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan<const M: usize> {
    pub problem: Problem,
    pub movement: Movement<M>,
    /// The cost J at the optimum.
    pub objective: f64,
    pub iterations: u32,
    /// IPOPT's ApplicationReturnStatus name.
    pub status: &'static str,
    /// Wall time of the NLP solve in s.
    pub solve_seconds: f64,
    /// The largest (Ft/Fo)(σ/σ_nominal) at the optimum.
    pub complementarity: f64,
    /// IPOPT's `hessian_approximation`: exact, or limited-memory with a jerk cost.
    pub hessian: &'static str,
    /// The mesh's node fractions of the duration.
    pub mesh: Vec<f64>,
    /// Each interval's local error estimate (`Transcription::interval_errors`).
    pub interval_errors: Vec<f64>,
    /// The open-loop replay of its excitations through the project's integrator.
    pub replay: Check,
}

#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlanError {
    #[error(transparent)]
    Invalid(#[from] InvalidValue),
    #[error("the start posture: {0}")]
    Start(OperatingPointError),
    #[error("no movement found: the end posture cannot be held: {0}")]
    End(OperatingPointError),
    #[error(
        "the optimum does not satisfy the dynamics: its excitations, replayed open loop, end \
         {error_deg:.3}° off its end angle (more than {REPLAY_TOLERANCE_DEG}°); try more \
         intervals"
    )]
    Inconsistent { error_deg: f64 },
    #[error("the plan's replay failed: {0}")]
    Replay(String),
    #[error("no movement found: IPOPT ended with {status} after {iterations} iterations{reason}")]
    NoSolution {
        status: &'static str,
        iterations: u32,
        /// Why, where the model can tell: ", and ..." or empty.
        reason: String,
    },
}

impl<const N: usize, const M: usize> Nlp for Transcription<'_, N, M> {
    fn variables(&self) -> usize {
        Transcription::variables(self)
    }
    fn constraints(&self) -> usize {
        Transcription::constraints(self)
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        Transcription::bounds(self)
    }
    fn objective(&self, w: &[f64]) -> f64 {
        Transcription::objective(self, w)
    }
    fn gradient(&self, w: &[f64], grad: &mut [f64]) {
        Transcription::gradient(self, w, grad)
    }
    fn constraint_values(&self, w: &[f64], g: &mut [f64]) {
        Transcription::constraint_values(self, w, g)
    }
    fn jacobian_structure(&self) -> (&[i32], &[i32]) {
        Transcription::jacobian_structure(self)
    }
    fn jacobian_values(&self, w: &[f64], values: &mut [f64]) {
        Transcription::jacobian_values(self, w, values)
    }
    fn hessian_structure(&self) -> Option<(&[i32], &[i32])> {
        self.hessian_entries()
    }
    fn hessian_values(&self, w: &[f64], objective_factor: f64, lambda: &[f64], values: &mut [f64]) {
        Transcription::hessian_values(self, w, objective_factor, lambda, values)
    }
}

/// Plans `problem` for the parameters `p` on `mesh` (node fractions of the duration; the
/// uniform mesh of `problem.intervals` if None), from `guess` (a plan on another mesh, for
/// mesh refinement) or else from rest states along a minimum-jerk path.
pub fn plan<const N: usize, const M: usize>(
    p: &Params<M>,
    problem: &Problem,
    mesh: Option<&[f64]>,
    guess: Option<&Movement<M>>,
    print_level: i32,
) -> Result<Plan<M>, PlanError> {
    problem.validate()?;
    p.validate()?;
    let start = operating_point(p, problem.from).map_err(PlanError::Start)?;
    // No equilibrium at the end within the excitation limits: no movement can end there.
    operating_point(p, problem.to).map_err(PlanError::End)?;
    let mesh = mesh.map_or_else(|| mesh::uniform(problem.intervals), <[f64]>::to_vec);
    if mesh.len() < 3
        || mesh[0] != 0.0
        || mesh[mesh.len() - 1] != 1.0
        || mesh.windows(2).any(|w| w[1] <= w[0])
    {
        return Err(InvalidValue::new(
            "mesh",
            mesh.len() as f64,
            "must run from 0 to 1 in at least 2 increasing intervals",
        )
        .into());
    }
    let problem = &Problem {
        intervals: mesh.len() - 1,
        ..*problem
    };
    let mut nlp = Transcription::<N, M>::with_mesh(p, *problem, state_vector(&start.state), &mesh);
    let w0 = initial_guess(&nlp, p, problem, guess);
    let guessed_cost = nlp.cost(&w0);
    if guessed_cost > 0.0 && guessed_cost.is_finite() {
        nlp.set_cost_scale(1.0 / guessed_cost);
    }
    let options = Options {
        tolerance: problem.tolerance,
        max_iterations: MAX_ITERATIONS,
        print_level,
        warm: false,
    };
    let warm = Options {
        warm: true,
        ..options
    };
    // First with every tendon taut: a smooth NLP, which IPOPT solves in a few dozen Newton
    // steps, and a movement the slack guard agrees with (Ft ≥ 0 throughout). Where no tendon
    // force reaches its bound Ft = 0 there, complementarity holds σ at 0 nearby, so the taut
    // optimum is the movement's. Otherwise the slack phase goes on from it: started there,
    // the penalised problem finds the slack phases next to it (started cold it falls into
    // costlier local minima), and it is kept only where it costs less.
    // A tendon slack at the start cannot follow its path taut: no taut phase then.
    let slack_at_start = (0..M)
        .any(|i| start.state.tendon_force[i] <= TAUT_MARGIN * p.muscles[i].max_isometric_force);
    let (mut solve_seconds, mut iterations) = (0.0, 0);
    let mut solution = None;
    if !slack_at_start {
        nlp.allow_slack(false);
        let taut_options = Options {
            max_iterations: MAX_TAUT_ITERATIONS,
            ..options
        };
        let taut = ipopt::solve(&nlp, &w0, taut_options);
        solve_seconds += taut.seconds;
        iterations += taut.iterations;
        nlp.allow_slack(true);
        solution = Some(taut).filter(ipopt::Solution::converged);
    }
    let needs_slack = solution
        .as_ref()
        .is_none_or(|s| nlp.smallest_relative_force(&s.w) <= TAUT_MARGIN);
    if needs_slack {
        let (from, first) = match &solution {
            Some(s) => (s.w.clone(), warm),
            None => (w0, options),
        };
        let slack = solve_with_slack(&mut nlp, &from, first, warm);
        solve_seconds += slack.seconds;
        iterations += slack.iterations;
        match slack.solution {
            Some(s)
                if solution
                    .as_ref()
                    .is_none_or(|t| nlp.cost(&s.w) < nlp.cost(&t.w)) =>
            {
                solution = Some(s)
            }
            Some(_) => {}
            None if solution.is_some() => {}
            None => {
                let reason = match slack.status {
                    0 | 1 => format!(
                        ", but only with a taut tendon shortening at no change of force \
                         (complementarity unmet up to ρ = {MAX_COMPLEMENTARITY_WEIGHT:e})"
                    ),
                    _ => String::new(),
                };
                return Err(PlanError::NoSolution {
                    status: status_name(slack.status),
                    iterations,
                    reason,
                });
            }
        }
    }
    let solution = solution.expect("a converged solve or an error above");
    let residual = nlp.complementarity_residual(&solution.w);
    let w = &solution.w;
    let mut movement = Movement {
        time: nlp.times(w),
        excitation: vec![],
        state: vec![],
    };
    for point in 0..nlp.points() {
        let (x, u, _) = nlp.unpack(w, point);
        movement.excitation.push(u.map(|u| u.clamp(0.0, 1.0)));
        movement.state.push(physical(p, &x));
    }
    let replay = check::<N, M>(p, &movement).map_err(|e| PlanError::Replay(e.to_string()))?;
    if replay.final_error_deg.abs() > REPLAY_TOLERANCE_DEG || !replay.final_error_deg.is_finite() {
        return Err(PlanError::Inconsistent {
            error_deg: replay.final_error_deg,
        });
    }
    Ok(Plan {
        problem: *problem,
        movement,
        objective: nlp.cost(w),
        iterations,
        status: status_name(solution.status),
        solve_seconds,
        complementarity: residual,
        interval_errors: nlp.interval_errors(w),
        mesh,
        hessian: if nlp.has_hessian() {
            "exact"
        } else {
            "limited-memory"
        },
        replay,
    })
}

/// The NLP's starting point: `guess` resampled, or the equilibria along a minimum-jerk path
/// with the fibres moving with their paths.
fn initial_guess<const N: usize, const M: usize>(
    nlp: &Transcription<N, M>,
    p: &Params<M>,
    problem: &Problem,
    guess: Option<&Movement<M>>,
) -> Vec<f64> {
    let mut w = vec![0.0; nlp.variables()];
    // A plan on another mesh brings its duration, within the bounds of a free one.
    let duration = match (guess, problem.duration) {
        (Some(m), Duration::Free { min, max, .. }) => m.span().1.clamp(min, max),
        _ => problem.duration.guess(),
    };
    nlp.pack_duration(&mut w, duration);
    let path = MinimumJerk {
        from: problem.from,
        to: problem.to,
        start: 0.0,
        duration,
    };
    let mut last = operating_point(p, problem.from).ok();
    for (point, &t) in nlp.times(&w).iter().enumerate() {
        let (x, u) = match guess {
            Some(m) => {
                let (u, s) = m.at(t * m.span().1 / duration);
                (state_vector::<N, M>(&s), u)
            }
            None => {
                let q = path.at(t);
                if let Ok(op) = operating_point(p, q.angle) {
                    last = Some(op);
                }
                let op = last.expect("the start posture has an equilibrium");
                let mut s = op.state;
                s.angle = q.angle;
                s.velocity = q.velocity;
                for i in 0..M {
                    s.fiber_velocity[i] = p.geometry(i, q.angle).path_slope * q.velocity;
                }
                (state_vector::<N, M>(&s), op.excitation)
            }
        };
        nlp.pack(&mut w, point, &x, &u, &[0.0; M]);
    }
    w
}

/// The solves of the slack phase: the solution, if one is complementary, and their cost.
struct SlackPhase {
    solution: Option<ipopt::Solution>,
    /// IPOPT's status of the last solve.
    status: i32,
    seconds: f64,
    iterations: u32,
}

/// From `start` (the taut optimum, or the first guess with `first` options), the slack rates
/// free under the complementarity penalty, raising ρ tenfold until the penalty is exact (a
/// taut tendon with σ > 0 would shorten without its force changing), each later solve warm.
fn solve_with_slack<const N: usize, const M: usize>(
    nlp: &mut Transcription<N, M>,
    start: &[f64],
    first: Options,
    warm: Options,
) -> SlackPhase {
    let mut weight = COMPLEMENTARITY_WEIGHT;
    let mut phase = SlackPhase {
        solution: None,
        status: 0,
        seconds: 0.0,
        iterations: 0,
    };
    let mut from = start.to_vec();
    let mut options = first;
    while weight <= MAX_COMPLEMENTARITY_WEIGHT {
        nlp.set_complementarity_weight(weight);
        let s = ipopt::solve(nlp, &from, options);
        options = warm;
        phase.seconds += s.seconds;
        phase.iterations += s.iterations;
        phase.status = s.status;
        if !s.converged() {
            break;
        }
        if nlp.complementarity_residual(&s.w) <= COMPLEMENTARITY_TOLERANCE {
            phase.solution = Some(s);
            break;
        }
        from = s.w;
        weight *= 10.0;
    }
    nlp.set_complementarity_weight(COMPLEMENTARITY_WEIGHT);
    phase
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::muscle_set::forearm;
    use crate::planning::replay::replay;

    #[test]
    fn the_reach_is_planned_and_replays_open_loop() {
        let p = forearm();
        let problem = Problem {
            intervals: 25,
            ..Problem::reach(0.0, -std::f64::consts::FRAC_PI_4, 0.5)
        };
        let plan = plan::<8, 2>(p, &problem, None, None, 0).unwrap();
        let replayed = replay::<8, 2>(p, &plan.movement, 1e-10).unwrap();
        let end = replayed.last().unwrap();
        // Open loop, the plan's own discretisation error is all that separates the two.
        assert!((end.angle + std::f64::consts::FRAC_PI_4).abs().to_degrees() < 0.01);
        assert!(end.velocity.abs() < 1e-3, "{}", end.velocity);
        assert!(plan.complementarity <= COMPLEMENTARITY_TOLERANCE);
        // The end held: the activations at rest under the final excitations (3.3).
        let last = plan.movement.state.last().unwrap();
        let u = plan.movement.excitation.last().unwrap();
        for (i, mp) in p.muscles.iter().enumerate() {
            let rate = crate::activation::activation_rate(mp, last.activation[i], u[i]);
            assert!(rate.abs() < 1e-6, "da{i}/dt = {rate}");
        }
    }

    #[test]
    fn an_end_posture_no_muscle_holds_is_no_solution() {
        let problem = Problem {
            intervals: 20,
            ..Problem::reach(0.0, -std::f64::consts::FRAC_PI_3, 0.5)
        };
        let err = plan::<8, 2>(forearm(), &problem, None, None, 0).unwrap_err();
        let message = err.to_string();
        assert!(
            message.starts_with("no movement found: the end posture cannot be held"),
            "{message}"
        );
        assert!(
            message.contains("the end posture cannot be held"),
            "{message}"
        );
    }

    #[test]
    fn a_reach_too_fast_for_the_excitation_limits_is_no_solution() {
        let problem = Problem {
            intervals: 20,
            ..Problem::reach(0.0, -std::f64::consts::FRAC_PI_4, 0.05)
        };
        let err = plan::<8, 2>(forearm(), &problem, None, None, 0).unwrap_err();
        assert!(matches!(err, PlanError::NoSolution { .. }), "{err}");
    }

    #[test]
    fn bad_problems_name_the_value() {
        let message = |problem: Problem| {
            plan::<8, 2>(forearm(), &problem, None, None, 0)
                .unwrap_err()
                .to_string()
        };
        let reach = Problem::reach(0.0, -0.5, 0.5);
        assert_eq!(
            message(Problem::reach(0.0, -0.5, -1.0)),
            "duration = -1: must be positive"
        );
        let mut timed = reach;
        timed.cost.final_time = 1.0;
        assert!(message(timed).starts_with("final_time_weight = 1: prices a free duration"));
        let mut free = reach;
        free.cost.excitation = 0.0;
        assert!(message(free).contains("the cost needs a positive weight"));
        let uneven = plan::<8, 2>(forearm(), &reach, Some(&[0.0, 0.6, 0.5, 1.0]), None, 0);
        assert!(
            uneven
                .unwrap_err()
                .to_string()
                .starts_with("mesh = 4: must run from 0 to 1")
        );
    }

    /// Slack rates may not pump force into the neighbouring points (review of issue 17: with
    /// complementarity point by point, elbow6's TRImed saw-toothed between 0 and 196 N and the
    /// plan replayed 10° off).
    #[test]
    fn the_elbow6_reverse_with_slack_triceps_replays_open_loop() {
        let p = crate::muscle_set::elbow6_set().params::<6>().unwrap();
        let problem = Problem {
            intervals: 25,
            ..Problem::reach(-std::f64::consts::FRAC_PI_4, 0.0, 0.5)
        };
        let plan = plan::<20, 6>(&p, &problem, None, None, 0).unwrap();
        assert!(
            plan.replay.final_error_deg.abs() < 0.01,
            "{:?}",
            plan.replay
        );
    }
}
