//! Explicit Dormand–Prince 5(4) integrator for an FMU's doStep.
//!
//! - Error per step against `atol_i + rtol·|x_i|` in an RMS norm, PI step-size control
//!   (Hairer, Nørsett & Wanner, *Solving ODEs I*, II.4 and IV.2), the FSAL stage reused.
//! - A call that lands on its end in one step, shorter than the step the tolerance allows (a
//!   closed loop's 1 ms doStep against about 2.5 ms), first tries the cheaper
//!   Bogacki–Shampine 3(2) pair (`bogacki_shampine.rs`), and takes the Dormand–Prince step
//!   when that pair's estimate is not within a tenth of the tolerance.
//! - Lands exactly on every requested end time and resumes there with the step size it had
//!   ([`Integrator::advance_to`]), or steps on past it and answers from the dense output
//!   ([`Integrator::advance_interpolating`]: small communication steps, unchanged inputs).
//! - Discrete modes: the system's right-hand side is evaluated with the mode frozen over each
//!   step, so every step integrates a smooth field. After an accepted step the mode the system
//!   calls for is checked; a change is located by bisection on the dense output (Shampine's
//!   fourth-order interpolant, or the cubic Hermite one after a Bogacki–Shampine landing),
//!   the step is redone up to that instant, and the integration
//!   restarts there in the new mode with a fresh first stage.
//! - The whole state is a plain `Copy` value with a little-endian byte form.
//! - Failures (a non-finite value, a step below the floor, too many steps) are errors; the
//!   last accepted state stays in place.
//!
//! Why hand-written: at 1 ms communication steps a doStep is at most a step or two of an
//! 8-state system, often only an interpolation, so per-call overhead dominates. This code
//! allocates nothing, keeps its state (the step in progress included) in a value the FMU can
//! copy and serialise, and handles the tendon-slack switch exactly; the
//! crates on offer (e.g. `differential-equations`) own their state in solver objects and
//! locate events through callbacks that do not fit a copyable, resumable FMU state.

use thiserror::Error;

mod bogacki_shampine;

/// A system's discrete mode: one bit per switch (the slack tendons of the forearm).
pub type Mode = u32;

/// A right-hand side dx/dt = f(t, x; mode) with an optional discrete mode.
pub trait OdeSystem<const N: usize> {
    /// The derivative at `t`, `x` in the discrete mode `mode`.
    fn derivative(&self, t: f64, x: &[f64; N], mode: Mode) -> [f64; N];

    /// The mode the system calls for at `t`, `x` when it was in `mode`.
    fn next_mode(&self, _t: f64, _x: &[f64; N], mode: Mode) -> Mode {
        mode
    }
}

/// Tolerances and limits of the integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings<const N: usize> {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance of each state, in the state's unit.
    pub atol: [f64; N],
    /// Smallest step the controller may take, in s.
    pub min_step: f64,
    /// Largest step, in s.
    pub max_step: f64,
    /// Steps (accepted and rejected) allowed in one call of [`Integrator::advance_to`].
    pub max_steps_per_call: u64,
    /// How a step that ends on a requested time is taken.
    pub landing: Landing,
}

/// The method of a landing step: the step of [`Integrator::advance_to`] that ends exactly on
/// the requested time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Landing {
    /// Bogacki–Shampine 3(2) first (three evaluations) when the call is one landing step,
    /// Dormand–Prince when its estimate fails.
    #[default]
    ThirdOrderFirst,
    /// Dormand–Prince alone (six evaluations), as every other step: for comparison.
    DormandPrince,
}

impl<const N: usize> Default for Settings<N> {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: [1e-8; N],
            min_step: 1e-12,
            max_step: f64::INFINITY,
            max_steps_per_call: 1_000_000,
            landing: Landing::default(),
        }
    }
}

/// Counters of the work done since the integrator was created.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Stats {
    pub accepted: u64,
    pub rejected: u64,
    pub evaluations: u64,
    pub mode_switches: u64,
}

/// Why an integration stopped.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum IntegrationError {
    #[error("state {index} is not finite at t = {t} s")]
    NonFinite { t: f64, index: usize },
    #[error("step size {step:e} s fell below the floor {min_step:e} s at t = {t} s")]
    StepTooSmall { t: f64, step: f64, min_step: f64 },
    #[error("{steps} steps did not reach t = {target} s from t = {t} s")]
    TooManySteps { t: f64, target: f64, steps: u64 },
    #[error(
        "the system is stiff at t = {t} s (step {step:e} s limited by stability): {steps} steps \
         did not reach t = {target} s"
    )]
    Stiff {
        t: f64,
        target: f64,
        steps: u64,
        step: f64,
    },
    #[error("cannot integrate from t = {t} s to t = {target} s")]
    InvalidTarget { t: f64, target: f64 },
}

/// One accepted step with its dense output.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment<const N: usize> {
    pub t0: f64,
    pub t1: f64,
    /// The mode the step was integrated in.
    pub mode: Mode,
    h: f64,
    x0: [f64; N],
    x1: [f64; N],
    /// The stages k1, k3 … k7 (k2 has no weight in the interpolant); of a Bogacki–Shampine
    /// step only k1 and its last stage, in the places of k1 and k7.
    stages: [[f64; N]; 6],
    /// A Bogacki–Shampine step: the cubic Hermite interpolant instead of Shampine's.
    cubic: bool,
}

impl<const N: usize> Segment<N> {
    /// A step from `t` of size `h` with the cubic Hermite interpolant of its ends' states and
    /// derivatives.
    fn hermite(
        t: f64,
        h: f64,
        mode: Mode,
        x0: &[f64; N],
        x1: &[f64; N],
        f0: &[f64; N],
        f1: &[f64; N],
    ) -> Self {
        let zero = [0.0; N];
        Self {
            t0: t,
            t1: t + h,
            mode,
            h,
            x0: *x0,
            x1: *x1,
            stages: [*f0, zero, zero, zero, zero, *f1],
            cubic: true,
        }
    }

    /// The state at the end of the step, t1.
    pub fn end(&self) -> &[f64; N] {
        &self.x1
    }

    /// The interpolated state at `t` in [t0, t1]. The interpolant's coefficients are formed
    /// here, not with every step: most steps are never interpolated.
    pub fn eval(&self, t: f64) -> [f64; N] {
        let h = self.t1 - self.t0;
        let s = if h > 0.0 { (t - self.t0) / h } else { 1.0 };
        let s1 = 1.0 - s;
        let (x, hk) = (&self.x0, self.h);
        let [k1, k3, k4, k5, k6, k7] = &self.stages;
        std::array::from_fn(|i| {
            let r2 = self.x1[i] - x[i];
            let r3 = hk * k1[i] - r2;
            let r4 = r2 - hk * k7[i] - r3;
            // Without the quartic term this is the cubic Hermite interpolant.
            let r5 = if self.cubic {
                0.0
            } else {
                hk * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i])
            };
            x[i] + s * (r2 + s1 * (r3 + s * (r4 + s1 * r5)))
        })
    }
}

/// x + h·Σ aⱼ kⱼ, summed in the order given. Plain loops over constant lengths, so that they
/// unroll: the closures of `array::from_fn` over a slice of terms did not.
#[inline(always)]
fn stage<const N: usize, const S: usize>(
    x: &[f64; N],
    h: f64,
    a: [f64; S],
    k: [&[f64; N]; S],
) -> [f64; N] {
    let mut out = *x;
    for i in 0..N {
        let mut sum = a[0] * k[0][i];
        for j in 1..S {
            sum += a[j] * k[j][i];
        }
        out[i] += h * sum;
    }
    out
}

// Dormand–Prince 5(4) tableau.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Fifth minus fourth order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Shampine's dense output.
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

// Step-size control (Hairer's DOPRI5 defaults).
const SAFETY: f64 = 0.9;
const PI_BETA: f64 = 0.04;
const PI_ALPHA: f64 = 0.2 - 0.75 * PI_BETA;
const MAX_GROWTH: f64 = 10.0;
const MAX_SHRINK: f64 = 5.0;
/// h·|λ| beyond which a step counts as limited by stability (Hairer's 3.25).
const STIFF_PRODUCT: f64 = 3.25;
/// Consecutive stability-limited steps that make the system count as stiff.
const STIFF_COUNT: u32 = 15;
/// The Bogacki–Shampine landing is taken when its estimate is within this fraction of the
/// tolerance. Dormand–Prince's 1 ms landing errs far below the tolerance, and the FMU's global
/// error is set by that; at 1 the pair's local errors, near the tolerance, added up to 10³
/// tolerances over 3 s of the forearm at low activation (measured by `cargo xtask bench`),
/// at 0.1 to what Dormand–Prince gives.
const LANDING_ACCEPTANCE: f64 = 0.1;
/// The largest landing estimate kept: one that failed, or was not finite, holds the pair off
/// for four landings (halved at each), then it is tried again.
const LANDING_ESTIMATE_CAP: f64 = 16.0 * LANDING_ACCEPTANCE;

/// The state of an integration: time, state, mode, step-size history and counters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Integrator<const N: usize> {
    t: f64,
    x: [f64; N],
    mode: Mode,
    settings: Settings<N>,
    /// The next step to try; 0 until the first step chooses one.
    step: f64,
    /// The last accepted error norm, for the PI controller.
    previous_error: f64,
    /// The last Bogacki–Shampine landing's error norm, halved at each landing that skipped
    /// the pair: predicts whether the next one passes.
    landing_estimate: f64,
    /// f(t, x) in `mode`, valid when `first_stage_valid`.
    first_stage: [f64; N],
    first_stage_valid: bool,
    stiff_steps: u32,
    nonstiff_steps: u32,
    stats: Stats,
    /// Set when the integration has run past the time asked for (see
    /// [`Integrator::advance_interpolating`]): that time, with its state from the step in
    /// progress.
    ahead: Option<Ahead<N>>,
}

/// A requested time inside the step in progress, answered from its dense output.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Ahead<const N: usize> {
    t: f64,
    x: [f64; N],
    /// The step in progress: t ∈ [t0, t1), and t1 is the integration's time.
    segment: Segment<N>,
}

struct Trial<const N: usize> {
    x: [f64; N],
    error: f64,
    segment: Segment<N>,
    last_stage: [f64; N],
    /// h·|λ| estimated by a Dormand–Prince step; None for a Bogacki–Shampine one.
    stability_product: Option<f64>,
}

impl<const N: usize> Integrator<N> {
    /// Starts at `t`, `x` in `mode`.
    pub fn new(t: f64, x: [f64; N], mode: Mode, settings: Settings<N>) -> Self {
        Self {
            t,
            x,
            mode,
            settings,
            step: 0.0,
            previous_error: 1e-4,
            landing_estimate: 0.0,
            first_stage: [0.0; N],
            first_stage_valid: false,
            stiff_steps: 0,
            nonstiff_steps: 0,
            stats: Stats::default(),
            ahead: None,
        }
    }

    /// The time reached: the last requested time.
    pub fn time(&self) -> f64 {
        self.ahead.as_ref().map_or(self.t, |a| a.t)
    }

    /// The state at [`Self::time`].
    pub fn state(&self) -> &[f64; N] {
        self.ahead.as_ref().map_or(&self.x, |a| &a.x)
    }

    /// The mode at [`Self::time`].
    pub fn mode(&self) -> Mode {
        self.ahead.as_ref().map_or(self.mode, |a| a.segment.mode)
    }

    /// The end of the step in progress and its state, when the integration has run past
    /// [`Self::time`].
    pub fn front(&self) -> Option<(f64, &[f64; N])> {
        self.ahead.as_ref().map(|_| (self.t, &self.x))
    }

    pub fn settings(&self) -> &Settings<N> {
        &self.settings
    }

    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Forgets the first stage: call when the right-hand side changed (an input jumped).
    /// A step in progress past [`Self::time`] is given up: the integration resumes from the
    /// state there.
    pub fn restart(&mut self) {
        self.pull_back();
        self.first_stage_valid = false;
        self.previous_error = 1e-4;
    }

    /// As [`Self::restart`], for a change of the right-hand side that `update` can apply to
    /// the first stage f(t, x) in place (it gets x and the stage), saving its evaluation.
    /// After a step in progress is given up there is no first stage to update.
    pub fn restart_updating(&mut self, update: impl FnOnce(&[f64; N], &mut [f64; N])) {
        self.pull_back();
        if self.first_stage_valid {
            update(&self.x, &mut self.first_stage);
        }
        self.previous_error = 1e-4;
    }

    /// Makes the requested time the integration's own, from the dense output.
    fn pull_back(&mut self) {
        if let Some(ahead) = self.ahead.take() {
            self.t = ahead.t;
            self.x = ahead.x;
            self.mode = ahead.segment.mode;
            self.first_stage_valid = false;
        }
    }

    /// Replaces the state and mode; the step-size history is dropped.
    pub fn reset(&mut self, t: f64, x: [f64; N], mode: Mode) {
        *self = Self::new(t, x, mode, self.settings);
    }

    /// Integrates to exactly `t_end`.
    pub fn advance_to<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        t_end: f64,
    ) -> Result<(), IntegrationError> {
        self.advance_observed(system, t_end, |_| {})
    }

    /// Integrates to exactly `t_end`, handing every accepted step to `observer`.
    pub fn advance_observed<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        t_end: f64,
        observer: impl FnMut(&Segment<N>),
    ) -> Result<(), IntegrationError> {
        self.check_target(t_end)?;
        self.pull_back();
        self.advance(system, t_end, true, observer)
    }

    /// Integrates to `t_end` with the steps the tolerance allows, not cut at `t_end`: the
    /// last one may run past it, and [`Self::state`] at `t_end` comes from its dense output
    /// (the fourth-order interpolant: between step ends its error can be a few times the
    /// step's, see the tests). A later call for a time inside that step is answered from it
    /// without a step; a [`Self::restart`] (the inputs changed) resumes from the state at
    /// the requested time. This is how a co-simulation FMU with small communication steps
    /// and inputs that rarely change avoids cutting every step to the communication step.
    pub fn advance_interpolating<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        t_end: f64,
        observer: impl FnMut(&Segment<N>),
    ) -> Result<(), IntegrationError> {
        self.check_target(t_end)?;
        if let Some(ahead) = &mut self.ahead {
            if t_end < self.t {
                ahead.t = t_end;
                ahead.x = ahead.segment.eval(t_end);
                return Ok(());
            }
            // The step in progress ends by t_end: its end is exact, and the start of the rest.
            self.ahead = None;
        }
        self.advance(system, t_end, false, observer)
    }

    fn check_target(&self, t_end: f64) -> Result<(), IntegrationError> {
        let t = self.time();
        if t_end.is_finite() && t_end >= t {
            Ok(())
        } else {
            Err(IntegrationError::InvalidTarget { t, target: t_end })
        }
    }

    /// After a step that ended past `t_end` (only when not landing): `t_end` is answered
    /// from that step, the step in progress.
    fn keep_if_past(&mut self, t_end: f64, segment: &Segment<N>) {
        if self.t > t_end {
            self.ahead = Some(Ahead {
                t: t_end,
                x: segment.eval(t_end),
                segment: *segment,
            });
        }
    }

    /// Steps until t_end is reached, landing on it exactly when `land`.
    fn advance<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        t_end: f64,
        land: bool,
        mut observer: impl FnMut(&Segment<N>),
    ) -> Result<(), IntegrationError> {
        let mut steps = 0u64;
        while self.t < t_end {
            if steps >= self.settings.max_steps_per_call {
                return Err(self.too_many_steps(t_end, steps));
            }
            steps += 1;
            if !self.first_stage_valid {
                let (t, x) = (self.t, self.x);
                self.first_stage = self.evaluate(system, t, &x)?;
                self.first_stage_valid = true;
            }
            if self.step <= 0.0 {
                self.step = self.initial_step(system, t_end - self.t)?;
            }
            let remaining = t_end - self.t;
            let landing = land && self.step * 1.01 >= remaining;
            let h = if landing { remaining } else { self.step };
            // A call that is one landing step is a communication step shorter than the step the
            // tolerance allows; a landing after other steps is the remainder of a longer span.
            let short = if landing && steps == 1 {
                self.short_landing(system, h)
            } else {
                None
            };
            let mut trial = match short.map_or_else(|| self.trial_step(system, h), Some) {
                Some(trial) if trial.error <= 1.0 => trial,
                rejected => {
                    self.reject(rejected.map(|trial| trial.error), h)?;
                    continue;
                }
            };
            let new_mode = system.next_mode(self.t + h, &trial.x, self.mode);
            if new_mode != self.mode {
                self.switch_mode(system, &trial, t_end, &mut observer)?;
                continue;
            }
            self.stats.accepted += 1;
            // The step-size history is Dormand–Prince's own: a landing step shorter than the
            // step it allows, or taken by the other pair, leaves it as it was.
            if let Some(product) = trial.stability_product {
                self.note_stability(product);
                if !landing || h >= self.step {
                    let growth =
                        (trial.error.powf(PI_ALPHA) / self.previous_error.powf(PI_BETA) / SAFETY)
                            .clamp(1.0 / MAX_GROWTH, MAX_SHRINK);
                    self.previous_error = trial.error.max(1e-4);
                    self.step = (h / growth).min(self.settings.max_step);
                }
            }
            self.t = if landing { t_end } else { self.t + h };
            self.x = trial.x;
            self.first_stage = trial.last_stage;
            // The segment ends where the integration stands (t + (t_end − t) can round an ulp
            // past t_end), so that an observer comparing times with t_end sees every end.
            trial.segment.t1 = self.t;
            observer(&trial.segment);
            self.keep_if_past(t_end, &trial.segment);
        }
        Ok(())
    }

    /// The landing step of size `h` by the Bogacki–Shampine pair, if the settings ask for it,
    /// the last such landing's estimate predicts a pass, and its estimate is within
    /// [`LANDING_ACCEPTANCE`]; None sends the step to Dormand–Prince (the pair's evaluations
    /// are counted).
    fn short_landing<S: OdeSystem<N>>(&mut self, system: &S, h: f64) -> Option<Trial<N>> {
        if self.settings.landing != Landing::ThirdOrderFirst {
            return None;
        }
        if self.landing_estimate > LANDING_ACCEPTANCE {
            // The pair is tried again once the halved estimate would pass.
            self.landing_estimate *= 0.5;
            return None;
        }
        self.stats.evaluations += 3;
        let at = (self.t, &self.x, self.mode);
        let step = bogacki_shampine::step(system, &self.settings, at, &self.first_stage, h);
        // Capped, so that a failed or non-finite estimate holds the pair off for a few
        // landings only (halved at each), not for good.
        self.landing_estimate = step
            .as_ref()
            .map_or(LANDING_ESTIMATE_CAP, |s| s.error.min(LANDING_ESTIMATE_CAP));
        let step = step?;
        (step.error <= LANDING_ACCEPTANCE).then_some(Trial {
            x: step.x,
            error: step.error,
            segment: step.segment,
            last_stage: step.last_stage,
            stability_product: None,
        })
    }

    fn evaluate<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        t: f64,
        x: &[f64; N],
    ) -> Result<[f64; N], IntegrationError> {
        self.stats.evaluations += 1;
        let dx = system.derivative(t, x, self.mode);
        match dx.iter().position(|v| !v.is_finite()) {
            Some(index) => Err(IntegrationError::NonFinite { t: self.t, index }),
            None => Ok(dx),
        }
    }

    /// One Dormand–Prince step of size `h` from the current state; None if a stage or the
    /// result is not finite.
    fn trial_step<S: OdeSystem<N>>(&mut self, system: &S, h: f64) -> Option<Trial<N>> {
        let t = self.t;
        let x = &self.x;
        let k1 = &self.first_stage;
        let mode = self.mode;
        let k2 = system.derivative(t + C2 * h, &stage(x, h, [A21], [k1]), mode);
        let k3 = system.derivative(t + C3 * h, &stage(x, h, [A31, A32], [k1, &k2]), mode);
        let k4 = system.derivative(
            t + C4 * h,
            &stage(x, h, [A41, A42, A43], [k1, &k2, &k3]),
            mode,
        );
        let k5 = system.derivative(
            t + C5 * h,
            &stage(x, h, [A51, A52, A53, A54], [k1, &k2, &k3, &k4]),
            mode,
        );
        let x6 = stage(x, h, [A61, A62, A63, A64, A65], [k1, &k2, &k3, &k4, &k5]);
        let k6 = system.derivative(t + h, &x6, mode);
        let x7 = stage(x, h, [A71, A73, A74, A75, A76], [k1, &k3, &k4, &k5, &k6]);
        let k7 = system.derivative(t + h, &x7, mode);
        self.stats.evaluations += 6;

        let mut sum = 0.0;
        let mut stiff_num = 0.0;
        let mut stiff_den = 0.0;
        for i in 0..N {
            let e =
                h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            let scale = self.settings.atol[i] + self.settings.rtol * x[i].abs().max(x7[i].abs());
            sum += (e / scale).powi(2);
            stiff_num += (k7[i] - k6[i]).powi(2);
            stiff_den += (x7[i] - x6[i]).powi(2);
        }
        let error = (sum / N as f64).sqrt();
        if !error.is_finite() || k7.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let stability_product = if stiff_den > 0.0 {
            h * (stiff_num / stiff_den).sqrt()
        } else {
            0.0
        };
        Some(Trial {
            x: x7,
            error,
            segment: Segment {
                t0: t,
                t1: t + h,
                mode,
                h,
                x0: *x,
                x1: x7,
                stages: [*k1, k3, k4, k5, k6, k7],
                cubic: false,
            },
            last_stage: k7,
            stability_product: Some(stability_product),
        })
    }

    /// Shrinks the step after a rejected trial (`error` None: the trial was not finite).
    fn reject(&mut self, error: Option<f64>, h: f64) -> Result<(), IntegrationError> {
        self.stats.rejected += 1;
        let shrink = match error {
            Some(error) => (error.powf(PI_ALPHA) / SAFETY).min(MAX_SHRINK),
            None => 4.0,
        };
        self.step = h / shrink;
        if self.step < self.settings.min_step {
            return Err(match error {
                None => IntegrationError::NonFinite {
                    t: self.t,
                    index: self.x.iter().position(|v| !v.is_finite()).unwrap_or(0),
                },
                Some(_) => IntegrationError::StepTooSmall {
                    t: self.t,
                    step: self.step,
                    min_step: self.settings.min_step,
                },
            });
        }
        Ok(())
    }

    /// The trial step crossed a mode boundary: locate it, step exactly up to it, switch.
    fn switch_mode<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        trial: &Trial<N>,
        t_end: f64,
        observer: &mut impl FnMut(&Segment<N>),
    ) -> Result<(), IntegrationError> {
        let segment = &trial.segment;
        let (mut before, mut after) = (segment.t0, segment.t1);
        let tolerance = 1e-13 * segment.t1.abs().max(segment.t1 - segment.t0);
        while after - before > tolerance {
            let mid = 0.5 * (before + after);
            if system.next_mode(mid, &segment.eval(mid), self.mode) == self.mode {
                before = mid;
            } else {
                after = mid;
            }
        }
        let h = before - self.t;
        if h > 0.0 {
            // The step up to the boundary is shorter than an accepted one, so its error is
            // within tolerance; it is taken as it comes.
            let mut exact = self
                .trial_step(system, h)
                .ok_or(IntegrationError::NonFinite {
                    t: self.t,
                    index: 0,
                })?;
            self.t = before;
            self.x = exact.x;
            self.stats.accepted += 1;
            exact.segment.t1 = before;
            observer(&exact.segment);
            self.keep_if_past(t_end, &exact.segment);
        }
        self.mode = system.next_mode(after, &segment.eval(after), self.mode);
        self.stats.mode_switches += 1;
        self.first_stage_valid = false;
        Ok(())
    }

    fn note_stability(&mut self, product: f64) {
        if product > STIFF_PRODUCT {
            self.nonstiff_steps = 0;
            self.stiff_steps = (self.stiff_steps + 1).min(STIFF_COUNT);
        } else {
            self.nonstiff_steps += 1;
            if self.nonstiff_steps >= 6 {
                self.stiff_steps = 0;
            }
        }
    }

    fn too_many_steps(&self, target: f64, steps: u64) -> IntegrationError {
        if self.stiff_steps >= STIFF_COUNT {
            IntegrationError::Stiff {
                t: self.t,
                target,
                steps,
                step: self.step,
            }
        } else {
            IntegrationError::TooManySteps {
                t: self.t,
                target,
                steps,
            }
        }
    }

    /// Hairer's starting step: an explicit Euler probe of the second derivative.
    fn initial_step<S: OdeSystem<N>>(
        &mut self,
        system: &S,
        span: f64,
    ) -> Result<f64, IntegrationError> {
        let f0 = self.first_stage;
        let scale: [f64; N] =
            std::array::from_fn(|i| self.settings.atol[i] + self.settings.rtol * self.x[i].abs());
        let rms = |v: &dyn Fn(usize) -> f64| {
            ((0..N).map(|i| (v(i) / scale[i]).powi(2)).sum::<f64>() / N as f64).sqrt()
        };
        let norm_f = rms(&|i| f0[i]);
        let norm_x = rms(&|i| self.x[i]);
        let mut h = if norm_f <= 1e-5 || norm_x <= 1e-5 {
            1e-6
        } else {
            0.01 * norm_x / norm_f
        };
        h = h.min(self.settings.max_step).min(span);
        let probe: [f64; N] = std::array::from_fn(|i| self.x[i] + h * f0[i]);
        let f1 = self.evaluate(system, self.t + h, &probe)?;
        let second = rms(&|i| f1[i] - f0[i]) / h;
        let largest = second.max(norm_f);
        let h1 = if largest <= 1e-15 {
            (h * 1e-3).max(1e-6)
        } else {
            (0.01 / largest).powf(0.2)
        };
        Ok((100.0 * h)
            .min(h1)
            .min(self.settings.max_step)
            .max(self.settings.min_step))
    }

    /// Bytes of [`Self::to_le_bytes`] without a step in progress (`AHEAD_LEN` more with
    /// one).
    pub const ENCODED_LEN: usize = 8 * (3 * N + 14) + 6;

    /// The whole integrator as little-endian bytes (settings included).
    pub fn to_le_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(Self::ENCODED_LEN + Self::AHEAD_LEN);
        let mut f = |v: f64| out.extend_from_slice(&v.to_le_bytes());
        f(self.t);
        self.x.iter().for_each(|&v| f(v));
        f(self.settings.rtol);
        self.settings.atol.iter().for_each(|&v| f(v));
        f(self.settings.min_step);
        f(self.settings.max_step);
        f(self.step);
        f(self.previous_error);
        f(self.landing_estimate);
        self.first_stage.iter().for_each(|&v| f(v));
        for v in [
            self.settings.max_steps_per_call,
            u64::from(self.stiff_steps),
            u64::from(self.nonstiff_steps),
            self.stats.accepted,
            self.stats.rejected,
            self.stats.evaluations,
            self.stats.mode_switches,
        ] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&self.mode.to_le_bytes());
        out.push(u8::from(self.first_stage_valid));
        out.push(match self.settings.landing {
            Landing::ThirdOrderFirst => 0,
            Landing::DormandPrince => 1,
        });
        if let Some(ahead) = &self.ahead {
            let segment = &ahead.segment;
            let mut f = |v: f64| out.extend_from_slice(&v.to_le_bytes());
            for v in [ahead.t, segment.t0, segment.t1, segment.h] {
                f(v);
            }
            for v in segment
                .x0
                .iter()
                .chain(&segment.x1)
                .chain(segment.stages.iter().flatten())
            {
                f(*v);
            }
            out.extend_from_slice(&segment.mode.to_le_bytes());
        }
        out
    }

    /// Bytes that [`Self::to_le_bytes`] appends for a step in progress past the requested
    /// time.
    const AHEAD_LEN: usize = 8 * (4 + 8 * N) + 4;

    /// Reads what [`Self::to_le_bytes`] wrote; None if the length or a field is wrong.
    pub fn from_le_bytes(bytes: &[u8]) -> Option<Self> {
        let (bytes, ahead) = match bytes.len() {
            n if n == Self::ENCODED_LEN => (bytes, None),
            n if n == Self::ENCODED_LEN + Self::AHEAD_LEN => {
                let (own, ahead) = bytes.split_at(Self::ENCODED_LEN);
                (own, Some(ahead))
            }
            _ => return None,
        };
        let mut words = bytes
            .chunks_exact(8)
            .map(|c| c.try_into().expect("8 bytes"));
        let mut f = || f64::from_le_bytes(words.next().expect("length checked"));
        let t = f();
        let x = std::array::from_fn(|_| f());
        let rtol = f();
        let atol = std::array::from_fn(|_| f());
        let min_step = f();
        let max_step = f();
        let step = f();
        let previous_error = f();
        let landing_estimate = f();
        let first_stage = std::array::from_fn(|_| f());
        let mut u = || f().to_bits();
        let max_steps_per_call = u();
        let stiff_steps = u32::try_from(u()).ok()?;
        let nonstiff_steps = u32::try_from(u()).ok()?;
        let stats = Stats {
            accepted: u(),
            rejected: u(),
            evaluations: u(),
            mode_switches: u(),
        };
        let tail = &bytes[Self::ENCODED_LEN - 6..];
        let first_stage_valid = match tail[4] {
            0 => false,
            1 => true,
            _ => return None,
        };
        let landing = match tail[5] {
            0 => Landing::ThirdOrderFirst,
            1 => Landing::DormandPrince,
            _ => return None,
        };
        Some(Self {
            t,
            x,
            mode: Mode::from_le_bytes(tail[..4].try_into().expect("4 bytes")),
            settings: Settings {
                rtol,
                atol,
                min_step,
                max_step,
                max_steps_per_call,
                landing,
            },
            step,
            previous_error,
            landing_estimate,
            first_stage,
            first_stage_valid,
            stiff_steps,
            nonstiff_steps,
            stats,
            ahead: match ahead {
                None => None,
                Some(bytes) => Some(Self::ahead_from_le_bytes(bytes, t, &x)?),
            },
        })
    }

    /// The step in progress of [`Self::from_le_bytes`]; None unless its times are ordered
    /// (the requested time inside the step, which ends at the integration's time `front` and
    /// state `x`) and every value finite.
    fn ahead_from_le_bytes(bytes: &[u8], front: f64, x: &[f64; N]) -> Option<Ahead<N>> {
        let mut words = bytes
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")));
        let mut f = || words.next().expect("length checked");
        let [t, t0, t1, h] = std::array::from_fn(|_| f());
        let x0 = std::array::from_fn(|_| f());
        let x1 = std::array::from_fn(|_| f());
        let stages = std::array::from_fn(|_| std::array::from_fn(|_| f()));
        let segment = Segment {
            t0,
            t1,
            mode: Mode::from_le_bytes(bytes[Self::AHEAD_LEN - 4..].try_into().expect("4 bytes")),
            h,
            x0,
            x1,
            stages,
            // A step runs past the requested time only when not landing: a Dormand–Prince one.
            cubic: false,
        };
        let finite = [t, t0, t1, h]
            .iter()
            .chain(&x0)
            .chain(&x1)
            .chain(stages.iter().flatten())
            .all(|v| v.is_finite());
        let ordered = h > 0.0 && t0 <= t && t < t1 && t1 == front && &segment.x1 == x;
        (finite && ordered).then(|| Ahead {
            t,
            x: segment.eval(t),
            segment,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x'' = −x as a first-order system: x = (cos t, −sin t).
    struct Oscillator;
    impl OdeSystem<2> for Oscillator {
        fn derivative(&self, _t: f64, x: &[f64; 2], _mode: Mode) -> [f64; 2] {
            [x[1], -x[0]]
        }
    }

    /// x' = x cos t: x = exp(sin t), a non-autonomous smooth problem.
    struct Exponential;
    impl OdeSystem<1> for Exponential {
        fn derivative(&self, t: f64, x: &[f64; 1], _mode: Mode) -> [f64; 1] {
            [x[0] * t.cos()]
        }
    }

    /// A ball under gravity that bounces off the floor with no loss: mode 1 while in
    /// contact with a stiff spring. Tests the located switch against the closed form.
    struct Bouncer;
    impl OdeSystem<2> for Bouncer {
        fn derivative(&self, _t: f64, x: &[f64; 2], mode: Mode) -> [f64; 2] {
            let contact = if mode == 1 { -1e4 * x[0] } else { 0.0 };
            [x[1], -9.81 + contact]
        }
        fn next_mode(&self, _t: f64, x: &[f64; 2], _mode: Mode) -> Mode {
            Mode::from(x[0] < 0.0)
        }
    }

    fn fixed_steps<S: OdeSystem<N>, const N: usize>(
        system: &S,
        x0: [f64; N],
        t_end: f64,
        n: usize,
    ) -> [f64; N] {
        // A huge tolerance: every step is accepted, and the step is forced by max_step.
        let settings = Settings {
            rtol: 1e3,
            atol: [1e3; N],
            max_step: t_end / n as f64,
            ..Settings::default()
        };
        let mut integrator = Integrator::new(0.0, x0, 0, settings);
        integrator.step = t_end / n as f64;
        integrator.advance_to(system, t_end).unwrap();
        assert_eq!(integrator.stats().rejected, 0);
        *integrator.state()
    }

    #[test]
    fn fifth_order_convergence_on_the_harmonic_oscillator() {
        let t_end: f64 = 2.0;
        let exact = [t_end.cos(), -t_end.sin()];
        let errors: Vec<f64> = [8, 16, 32, 64]
            .iter()
            .map(|&n| {
                let x = fixed_steps(&Oscillator, [1.0, 0.0], t_end, n);
                (x[0] - exact[0]).hypot(x[1] - exact[1])
            })
            .collect();
        for pair in errors.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!(
                (order - 5.0).abs() < 0.3,
                "observed order {order}: {errors:?}"
            );
        }
    }

    #[test]
    fn fifth_order_convergence_on_a_non_autonomous_problem() {
        let t_end: f64 = 3.0;
        let exact = t_end.sin().exp();
        let errors: Vec<f64> = [16, 32, 64, 128]
            .iter()
            .map(|&n| (fixed_steps(&Exponential, [1.0], t_end, n)[0] - exact).abs())
            .collect();
        for pair in errors.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!(
                (order - 5.0).abs() < 0.4,
                "observed order {order}: {errors:?}"
            );
        }
    }

    #[test]
    fn dense_output_is_fourth_order_in_the_interior() {
        // Local interpolation error at the step's midpoint scales as h⁵.
        let errors: Vec<f64> = [0.2, 0.1, 0.05]
            .iter()
            .map(|&h| {
                let mut integrator = Integrator::new(0.0, [1.0, 0.0], 0, Settings::default());
                integrator.first_stage = Oscillator.derivative(0.0, &[1.0, 0.0], 0);
                let trial = integrator.trial_step(&Oscillator, h).unwrap();
                let mid = trial.segment.eval(0.5 * h);
                (mid[0] - (0.5 * h).cos()).hypot(mid[1] + (0.5 * h).sin())
            })
            .collect();
        for pair in errors.windows(2) {
            let order = (pair[0] / pair[1]).log2();
            assert!(order > 4.7, "observed local order {order}: {errors:?}");
        }
    }

    #[test]
    fn adaptive_error_follows_the_tolerance() {
        let t_end: f64 = 10.0;
        let mut previous = f64::INFINITY;
        for rtol in [1e-4, 1e-6, 1e-8, 1e-10] {
            let settings = Settings {
                rtol,
                atol: [rtol; 2],
                ..Settings::default()
            };
            let mut integrator = Integrator::new(0.0, [1.0, 0.0], 0, settings);
            integrator.advance_to(&Oscillator, t_end).unwrap();
            let x = integrator.state();
            let error = (x[0] - t_end.cos()).hypot(x[1] + t_end.sin());
            assert!(error < 100.0 * rtol, "rtol {rtol}: error {error}");
            assert!(error < previous);
            previous = error;
        }
    }

    #[test]
    fn lands_exactly_on_communication_points_and_resumes() {
        let mut integrator = Integrator::new(0.0, [1.0], 0, Settings::default());
        let mut t = 0.0;
        for k in 1..=1000 {
            let target = k as f64 * 1e-3;
            integrator.advance_to(&Exponential, target).unwrap();
            assert_eq!(integrator.time(), target);
            t = target;
        }
        assert!((integrator.state()[0] - f64::sin(t).exp()).abs() < 1e-7);
        // Short landing steps do not reset the step size the controller found.
        let mut coarse = Integrator::new(0.0, [1.0], 0, Settings::default());
        coarse.advance_to(&Exponential, 1.0).unwrap();
        assert!(integrator.stats().accepted <= 1000 + coarse.stats().accepted);
    }

    #[test]
    fn interpolated_communication_points_keep_the_steps_and_the_accuracy() {
        // 1 ms communication points on exp(sin t): answered from the steps the tolerance
        // allows, as many as one call to 1 s takes, near the exact value at every point.
        let mut integrator = Integrator::new(0.0, [1.0], 0, Settings::default());
        let mut worst: f64 = 0.0;
        for k in 1..=1000 {
            let target = k as f64 * 1e-3;
            integrator
                .advance_interpolating(&Exponential, target, |_| {})
                .unwrap();
            assert_eq!(integrator.time(), target);
            worst = worst.max((integrator.state()[0] - target.sin().exp()).abs());
        }
        // Six steps of ~0.17 s for the second: between step ends the fourth-order
        // interpolant errs by a few times rtol·|x| (8e-6 here, |x| ≤ e).
        assert!(worst < 5.0 * 1e-6 * 1f64.exp(), "worst error {worst}");
        let mut coarse = Integrator::new(0.0, [1.0], 0, Settings::default());
        coarse.advance_to(&Exponential, 1.0).unwrap();
        let (fine, coarse) = (integrator.stats(), coarse.stats());
        assert!(
            fine.evaluations <= coarse.evaluations + 7,
            "{fine:?} against {coarse:?}"
        );
        // The landing integration takes a step per communication point.
        let mut landing = Integrator::new(0.0, [1.0], 0, Settings::default());
        for k in 1..=1000 {
            landing.advance_to(&Exponential, k as f64 * 1e-3).unwrap();
        }
        assert!(landing.stats().evaluations > 5 * fine.evaluations);
    }

    #[test]
    fn a_restart_inside_a_step_resumes_from_the_interpolated_state() {
        let mut integrator = Integrator::new(0.0, [1.0, 0.0], 0, Settings::default());
        integrator
            .advance_interpolating(&Oscillator, 0.1, |_| {})
            .unwrap();
        integrator
            .advance_interpolating(&Oscillator, 0.1005, |_| {})
            .unwrap();
        let (front, _) = integrator.front().expect("the step runs past 0.1005 s");
        assert!(front > 0.1005);
        let (t, x) = (integrator.time(), *integrator.state());
        integrator.restart();
        assert_eq!((integrator.time(), *integrator.state()), (t, x));
        assert!(integrator.front().is_none());
        integrator.advance_to(&Oscillator, 2.0).unwrap();
        assert!((integrator.state()[0] - 2.0_f64.cos()).abs() < 1e-6);
    }

    #[test]
    fn a_step_in_progress_is_saved_and_continues_bit_for_bit() {
        let mut original = Integrator::new(0.0, [1.0, 0.0], 0, Settings::default());
        for k in 1..=1234 {
            original
                .advance_interpolating(&Oscillator, k as f64 * 1e-3, |_| {})
                .unwrap();
        }
        assert!(original.front().is_some(), "1.234 s lies inside a step");
        let bytes = original.to_le_bytes();
        let mut decoded = Integrator::<2>::from_le_bytes(&bytes).unwrap();
        assert_eq!(decoded, original);
        for k in 1235..=2000 {
            let target = k as f64 * 1e-3;
            original
                .advance_interpolating(&Oscillator, target, |_| {})
                .unwrap();
            decoded
                .advance_interpolating(&Oscillator, target, |_| {})
                .unwrap();
        }
        assert_eq!(decoded, original);
        // A requested time outside the saved step, a value that is not finite, or a step that
        // does not end in the saved state is refused.
        let own = Integrator::<2>::ENCODED_LEN;
        let x1 = own + 8 * (4 + 2);
        for (offset, value) in [(own, 5.0), (own, f64::NAN), (own + 8, 2.0), (x1, 7.0)] {
            let mut bad = bytes.clone();
            bad[offset..offset + 8].copy_from_slice(&f64::to_le_bytes(value));
            assert!(
                Integrator::<2>::from_le_bytes(&bad).is_none(),
                "{offset} {value}"
            );
        }
    }

    #[test]
    fn observed_steps_end_where_the_integration_stands() {
        // From 0.0172… a landing step to 0.0485… is t + (t_end − t), one ulp past t_end
        // (found by review): the observer must see the step end at t_end itself.
        let mut integrator = Integrator::new(0.0, [1.0, 0.0], 0, Settings::default());
        integrator
            .advance_to(&Oscillator, 0.017245127608206037)
            .unwrap();
        let t_end = 0.04853132873335871;
        let mut ends = vec![];
        integrator
            .advance_observed(&Oscillator, t_end, |segment| ends.push(segment.t1))
            .unwrap();
        assert_eq!(ends.last(), Some(&t_end), "{ends:?}");
        assert_eq!(integrator.time(), t_end);
    }

    #[test]
    fn a_copy_taken_mid_run_continues_bit_for_bit() {
        let mut original = Integrator::new(0.0, [1.0, 0.0], 0, Settings::default());
        original.advance_to(&Oscillator, 1.234).unwrap();
        let mut copy = original;
        let mut decoded = Integrator::<2>::from_le_bytes(&original.to_le_bytes()).unwrap();
        assert_eq!(decoded, original);
        for k in 1..=50 {
            let target = 1.234 + k as f64 * 0.1;
            original.advance_to(&Oscillator, target).unwrap();
            copy.advance_to(&Oscillator, target).unwrap();
            decoded.advance_to(&Oscillator, target).unwrap();
        }
        assert_eq!(copy, original);
        assert_eq!(decoded, original);
        assert_eq!(
            original.state().map(f64::to_bits),
            copy.state().map(f64::to_bits)
        );
    }

    #[test]
    fn malformed_bytes_are_rejected() {
        let bytes = Integrator::new(0.0, [1.0, 0.0], 0, Settings::default()).to_le_bytes();
        assert!(Integrator::<2>::from_le_bytes(&bytes[..bytes.len() - 1]).is_none());
        assert!(Integrator::<3>::from_le_bytes(&bytes).is_none());
        // The last two bytes: the first stage's validity, then the landing method.
        for at in [bytes.len() - 2, bytes.len() - 1] {
            let mut bad = bytes.clone();
            bad[at] = 7;
            assert!(Integrator::<2>::from_le_bytes(&bad).is_none(), "byte {at}");
        }
    }

    #[test]
    fn located_mode_switch_matches_the_closed_form() {
        // Dropped from 1 m, the ball reaches the floor at t = sqrt(2/g).
        let settings = Settings {
            rtol: 1e-10,
            atol: [1e-12; 2],
            ..Settings::default()
        };
        let mut integrator = Integrator::new(0.0, [1.0, 0.0], 0, settings);
        let mut switch_time = None;
        integrator
            .advance_observed(&Bouncer, 0.46, |segment| {
                if switch_time.is_none() && segment.eval(segment.t1)[0] <= 1e-9 {
                    switch_time = Some(segment.t1);
                }
            })
            .unwrap();
        let impact = (2.0 / 9.81_f64).sqrt();
        assert!((switch_time.unwrap() - impact).abs() < 1e-9);
        assert_eq!(integrator.stats().mode_switches, 1);
        assert_eq!(integrator.mode(), 1);
        // Both phases conserve energy: after the bounce the ball flies with g·1 m of it.
        integrator.advance_to(&Bouncer, 0.8).unwrap();
        assert_eq!(integrator.mode(), 0);
        assert_eq!(integrator.stats().mode_switches, 2);
        let [x, v] = *integrator.state();
        let energy = 9.81 * x + 0.5 * v * v;
        assert!((energy - 9.81).abs() < 1e-6 * 9.81, "energy {energy}");
    }

    /// 1000 landings of 1 ms on `system` from `x0`, with `landing`.
    fn landing_every_ms<S: OdeSystem<N>, const N: usize>(
        system: &S,
        x0: [f64; N],
        landing: Landing,
    ) -> Integrator<N> {
        let settings = Settings {
            landing,
            ..Settings::default()
        };
        let mut integrator = Integrator::new(0.0, x0, 0, settings);
        for k in 1..=1000 {
            integrator.restart();
            integrator.advance_to(system, k as f64 * 1e-3).unwrap();
        }
        integrator
    }

    #[test]
    fn landing_steps_take_the_third_order_pair_where_it_meets_the_tolerance() {
        // exp(sin t) landed every 1 ms from a fresh first stage: the Bogacki–Shampine pair
        // takes every step (three evaluations and the first stage), as accurately.
        let third = landing_every_ms(&Exponential, [1.0], Landing::ThirdOrderFirst);
        let fifth = landing_every_ms(&Exponential, [1.0], Landing::DormandPrince);
        let exact = 1f64.sin().exp();
        for integrator in [&third, &fifth] {
            assert!((integrator.state()[0] - exact).abs() < 1e-7 * exact);
            assert_eq!(integrator.stats().rejected, 0);
        }
        // One more: the first step size's probe.
        assert_eq!(third.stats().evaluations, 1 + 1000 * (1 + 3));
        assert_eq!(fifth.stats().evaluations, 1 + 1000 * (1 + 6));
    }

    /// x' = −3000 (x − sin t) + cos t: x = sin t + (x0 − 0) e^(−3000 t), h|λ| = 3 at 1 ms,
    /// past the Bogacki–Shampine pair's stability limit (2.51) and inside Dormand–Prince's
    /// (3.31).
    struct MildlyStiff;
    impl OdeSystem<1> for MildlyStiff {
        fn derivative(&self, t: f64, x: &[f64; 1], _mode: Mode) -> [f64; 1] {
            [-3000.0 * (x[0] - t.sin()) + t.cos()]
        }
    }

    #[test]
    fn a_landing_past_the_pairs_stability_limit_is_refused_not_taken_inaccurate() {
        let third = landing_every_ms(&MildlyStiff, [0.0], Landing::ThirdOrderFirst);
        let fifth = landing_every_ms(&MildlyStiff, [0.0], Landing::DormandPrince);
        for integrator in [&third, &fifth] {
            let error = (integrator.state()[0] - 1f64.sin()).abs();
            // The tolerance is 8.5e-7 here; an unstable step taken would double the error at
            // every step.
            assert!(error < 1e-5, "error {error}, {:?}", integrator.stats());
        }
        // The unstable pair's growing error shows in its estimate and Dormand–Prince takes
        // those landings over: more than the pair's three evaluations per landing.
        assert!(
            third.stats().evaluations > 1000 * (1 + 3),
            "{:?}",
            third.stats()
        );
    }

    #[test]
    fn a_switch_inside_a_third_order_landing_is_located() {
        // The ball's free flight is quadratic in t, so the cubic interpolant of a
        // Bogacki–Shampine landing is exact and the floor is found as from Dormand–Prince.
        let land = |landing: Landing| {
            let settings = Settings {
                landing,
                ..Settings::default()
            };
            let mut integrator = Integrator::new(0.0, [1.0, 0.0], 0, settings);
            let mut switch_time = None;
            for k in 1..=460 {
                integrator.restart();
                integrator
                    .advance_observed(&Bouncer, k as f64 * 1e-3, |segment| {
                        if switch_time.is_none() && segment.eval(segment.t1)[0] <= 1e-9 {
                            switch_time = Some(segment.t1);
                        }
                    })
                    .unwrap();
            }
            (integrator, switch_time.unwrap())
        };
        let (integrator, switch_time) = land(Landing::ThirdOrderFirst);
        let impact = (2.0 / 9.81_f64).sqrt();
        assert!((switch_time - impact).abs() < 1e-9);
        assert_eq!(integrator.stats().mode_switches, 1);
        assert_eq!(integrator.mode(), 1);
        // The pair landed the steps: fewer evaluations than Dormand–Prince alone.
        let (alone, _) = land(Landing::DormandPrince);
        assert!(
            integrator.stats().evaluations < alone.stats().evaluations * 2 / 3,
            "{:?} against {:?}",
            integrator.stats(),
            alone.stats()
        );
    }

    struct Blowup;
    impl OdeSystem<1> for Blowup {
        fn derivative(&self, _t: f64, x: &[f64; 1], _mode: Mode) -> [f64; 1] {
            [x[0] * x[0]]
        }
    }

    #[test]
    fn a_finite_time_blowup_is_an_error_not_a_nan() {
        // x' = x², x(0) = 1 explodes at t = 1.
        let mut integrator = Integrator::new(0.0, [1.0], 0, Settings::default());
        let err = integrator.advance_to(&Blowup, 2.0).unwrap_err();
        assert!(matches!(
            err,
            IntegrationError::StepTooSmall { .. }
                | IntegrationError::NonFinite { .. }
                | IntegrationError::TooManySteps { .. }
        ));
        // The last good state stays: finite, just past the pole by the integration error.
        assert!(integrator.time() < 1.001 && integrator.state()[0].is_finite());
    }

    struct Stiff;
    impl OdeSystem<1> for Stiff {
        fn derivative(&self, t: f64, x: &[f64; 1], _mode: Mode) -> [f64; 1] {
            [-1e7 * (x[0] - t.cos())]
        }
    }

    #[test]
    fn a_stiff_system_fails_with_a_clear_error_in_bounded_time() {
        let settings = Settings {
            max_steps_per_call: 20_000,
            ..Settings::default()
        };
        let mut integrator = Integrator::new(0.0, [1.0], 0, settings);
        let err = integrator.advance_to(&Stiff, 10.0).unwrap_err();
        assert!(matches!(err, IntegrationError::Stiff { .. }), "{err}");
        assert!(err.to_string().contains("stiff"));
    }

    #[test]
    fn bad_targets_are_rejected() {
        let mut integrator = Integrator::new(1.0, [1.0], 0, Settings::default());
        for target in [0.5, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                integrator.advance_to(&Exponential, target),
                Err(IntegrationError::InvalidTarget { .. })
            ));
        }
        integrator.advance_to(&Exponential, 1.0).unwrap();
        assert_eq!(integrator.stats().evaluations, 0);
    }
}
