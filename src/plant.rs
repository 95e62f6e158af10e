//! The forearm as a simulated plant: parameters, inputs, the integrator's state, and the
//! derived outputs the FMU publishes.

use crate::codec::{Malformed, Reader, Writer};
use crate::formulation::{
    ForceVelocity, ForearmSystem, Formulation, FormulationKind, Full, Inputs, LengthVelocity,
    PhysicalState, activation_rates,
};
use crate::integrator::{
    IntegrationError, Integrator, Landing, Mode, OdeSystem, Segment, Settings,
};
use crate::params::{InvalidValue, Params, check_excitation};
use crate::sensors::{OutputMatrix, output_matrix, signals};
use crate::tendon;
use thiserror::Error;

/// Tolerances of the integration. `atol` is relative to each state's nominal magnitude
/// (1 rad, 1 rad/s, Fo, lo, vmax, 1), so one number fits states that differ by 10⁴ in size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: f64,
    /// Steps allowed in one call of [`Plant::advance_to`]: bounds the time a call can take.
    pub max_steps_per_call: u64,
    /// How a step that lands on a communication point is taken.
    pub landing: Landing,
}

impl Default for Tolerances {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: 1e-8,
            max_steps_per_call: 200_000,
            landing: Landing::default(),
        }
    }
}

impl Tolerances {
    pub fn validate(&self) -> Result<(), InvalidValue> {
        for (name, value) in [("rtol", self.rtol), ("atol", self.atol)] {
            if !(value.is_finite() && value > 0.0 && value < 1.0) {
                return Err(InvalidValue::new(name, value, "must lie in (0, 1)"));
            }
        }
        if self.max_steps_per_call == 0 {
            return Err(InvalidValue::new(
                "max_steps_per_call",
                0.0,
                "must be at least 1",
            ));
        }
        Ok(())
    }
}

/// Why the plant could not be built or stepped.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlantError {
    #[error(transparent)]
    Invalid(#[from] InvalidValue),
    #[error("integration failed: {0}")]
    Integration(IntegrationError),
}

/// Everything the plant publishes at an instant: `M` muscles, `S` = 2 + 3M signals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs<const M: usize = 2, const S: usize = 8> {
    pub state: PhysicalState<M>,
    /// Tendon strain εt = (lt − lts)/lts of each muscle.
    pub tendon_strain: [f64; M],
    /// The proprioceptor signals y = C x.
    pub signals: [f64; S],
}

impl<const M: usize, const S: usize> Outputs<M, S> {
    /// Derives the outputs of a physical state.
    pub fn new(p: &Params<M>, c: &OutputMatrix<S>, state: PhysicalState<M>) -> Self {
        let mut tendon_strain = [0.0; M];
        for (i, strain) in tendon_strain.iter_mut().enumerate() {
            *strain = tendon::strain(state.tendon_length(p, i), p.muscles[i].tendon_slack_length);
        }
        Self {
            state,
            tendon_strain,
            signals: signals(c, &state),
        }
    }
}

impl Outputs {
    /// Column names as in the interface, `time` excluded.
    pub const NAMES: [&'static str; 22] = [
        "elbow.angle",
        "elbow.velocity",
        "biceps.activation",
        "triceps.activation",
        "biceps.tendon_force",
        "triceps.tendon_force",
        "biceps.fiber_length",
        "triceps.fiber_length",
        "biceps.fiber_velocity",
        "triceps.fiber_velocity",
        "biceps.tendon_strain",
        "triceps.tendon_strain",
        "y1",
        "y2",
        "y3",
        "y4",
        "y5",
        "y6",
        "y7",
        "y8",
        "biceps.slack",
        "triceps.slack",
    ];

    /// The values in the order of [`Self::NAMES`]; `mode` gives the slack flags.
    pub fn values(&self, mode: Mode) -> [f64; 22] {
        let s = &self.state;
        let y = &self.signals;
        [
            s.angle,
            s.velocity,
            s.activation[0],
            s.activation[1],
            s.tendon_force[0],
            s.tendon_force[1],
            s.fiber_length[0],
            s.fiber_length[1],
            s.fiber_velocity[0],
            s.fiber_velocity[1],
            self.tendon_strain[0],
            self.tendon_strain[1],
            y[0],
            y[1],
            y[2],
            y[3],
            y[4],
            y[5],
            y[6],
            y[7],
            f64::from(mode & 1),
            f64::from((mode >> 1) & 1),
        ]
    }
}

/// Checks a physical state before it starts a simulation.
pub fn check_state<const M: usize>(
    p: &Params<M>,
    s: &PhysicalState<M>,
) -> Result<(), InvalidValue> {
    let named = |i: usize, quantity: &str| format!("{}.{quantity}", p.muscles[i].name);
    for (name, value) in [("elbow.angle", s.angle), ("elbow.velocity", s.velocity)] {
        if !value.is_finite() {
            return Err(InvalidValue::new(name, value, "must be finite"));
        }
    }
    for (quantity, values) in [
        ("tendon_force", &s.tendon_force),
        ("fiber_length", &s.fiber_length),
        ("fiber_velocity", &s.fiber_velocity),
    ] {
        if let Some(i) = (0..M).find(|&i| !values[i].is_finite()) {
            return Err(InvalidValue::new(
                named(i, quantity),
                values[i],
                "must be finite",
            ));
        }
    }
    for i in 0..M {
        let a = s.activation[i];
        if !(a.is_finite() && (0.0..=1.0).contains(&a)) {
            return Err(InvalidValue::new(
                named(i, "activation"),
                a,
                "must lie in [0, 1]",
            ));
        }
        if s.fiber_length[i].is_nan() || s.fiber_length[i] <= 0.0 {
            return Err(InvalidValue::new(
                named(i, "fiber_length"),
                s.fiber_length[i],
                "must be positive",
            ));
        }
        if s.tendon_force[i] < 0.0 {
            return Err(InvalidValue::new(
                named(i, "tendon_force"),
                s.tendon_force[i],
                "a tendon cannot push: must not be negative",
            ));
        }
        let strain = tendon::strain(s.tendon_length(p, i), p.muscles[i].tendon_slack_length);
        if strain < -1e-9 {
            return Err(InvalidValue::new(
                named(i, "tendon_strain"),
                strain,
                "a tendon starts taut or at its slack length: lm ≤ ltm(θ) − lts",
            ));
        }
    }
    Ok(())
}

/// The limb simulated in the formulation `F` with its N states, `M` muscles and `S` signals.
#[derive(Debug, Clone, Copy)]
pub struct Plant<const N: usize, F: Formulation<N, M>, const M: usize = 2, const S: usize = 8> {
    params: Params<M>,
    output_matrix: OutputMatrix<S>,
    inputs: Inputs<M>,
    integrator: Integrator<N>,
    formulation: F,
}

impl<const N: usize, F: Formulation<N, M>, const M: usize, const S: usize> Plant<N, F, M, S> {
    /// A plant at rest in `initial` at t = `t0`, with no excitation.
    pub fn new(
        params: Params<M>,
        initial: &PhysicalState<M>,
        t0: f64,
        tolerances: Tolerances,
    ) -> Result<Self, PlantError> {
        params.validate()?;
        tolerances.validate()?;
        check_state(&params, initial)?;
        let x = F::state(initial);
        let nominal = F::nominal(&params);
        let settings = Settings {
            rtol: tolerances.rtol,
            atol: nominal.map(|n| n * tolerances.atol),
            max_steps_per_call: tolerances.max_steps_per_call,
            landing: tolerances.landing,
            ..Settings::default()
        };
        let formulation = F::default();
        let system = ForearmSystem {
            params: &params,
            inputs: Inputs::default(),
            formulation,
        };
        let mode = system.next_mode(t0, &x, 0);
        Ok(Self {
            params,
            output_matrix: output_matrix(&params),
            inputs: Inputs::default(),
            integrator: Integrator::new(t0, x, mode, settings),
            formulation,
        })
    }

    pub fn params(&self) -> &Params<M> {
        &self.params
    }

    pub fn inputs(&self) -> Inputs<M> {
        self.inputs
    }

    pub fn time(&self) -> f64 {
        self.integrator.time()
    }

    pub fn integrator(&self) -> &Integrator<N> {
        &self.integrator
    }

    /// Sets the inputs for the coming steps; a change restarts the integrator's stages.
    pub fn set_inputs(&mut self, inputs: Inputs<M>) -> Result<(), InvalidValue> {
        for (i, &u) in inputs.excitation.iter().enumerate() {
            // The name is formatted only for the error: this runs at every landing step.
            check_excitation(format_args!("u{}", i + 1), u)?;
        }
        if !inputs.external_moment.is_finite() {
            return Err(InvalidValue::new(
                "external_moment",
                inputs.external_moment,
                "must be finite",
            ));
        }
        if inputs != self.inputs {
            let excitation_only = inputs.external_moment == self.inputs.external_moment;
            self.inputs = inputs;
            if excitation_only {
                // The excitations enter the activation rates alone: the first stage is
                // brought up to date there, exactly as an evaluation would give it.
                let params = &self.params;
                self.integrator.restart_updating(|x, rate| {
                    activation_rates(params, x, inputs.excitation, rate)
                });
            } else {
                self.integrator.restart();
            }
        }
        Ok(())
    }

    /// Integrates to exactly `t_end`; on failure the last accepted state stays.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), PlantError> {
        self.advance_observed(t_end, |_| {})
    }

    /// Integrates to `t_end`, handing each accepted step to `observer`.
    pub fn advance_observed(
        &mut self,
        t_end: f64,
        observer: impl FnMut(&Segment<N>),
    ) -> Result<(), PlantError> {
        let system = ForearmSystem {
            params: &self.params,
            inputs: self.inputs,
            formulation: self.formulation,
        };
        self.integrator
            .advance_observed(&system, t_end, observer)
            .map_err(PlantError::Integration)
    }

    /// A communication step: sets `inputs` and integrates to `t_end`. While the inputs stay
    /// the same it integrates with [`Integrator::advance_interpolating`], so that small
    /// communication steps are answered from the step in progress; a step whose inputs
    /// changed lands on `t_end`. `watch(t, state)` sees the physical state at each accepted
    /// step's end up to `t_end`, and at `t_end` when it lies inside a step: never a state
    /// past the time reached. On failure the plant is as it was before the call (inputs,
    /// state, step in progress and step-size history), so that an FMU can discard the step
    /// without a copy of itself.
    pub fn step_watching(
        &mut self,
        inputs: Inputs<M>,
        t_end: f64,
        mut watch: impl FnMut(f64, &PhysicalState<M>),
    ) -> Result<(), PlantError> {
        let (inputs_before, integrator_before) = (self.inputs, self.integrator);
        let changed = inputs != self.inputs;
        self.set_inputs(inputs)?;
        let params = &self.params;
        let system = ForearmSystem {
            params,
            inputs: self.inputs,
            formulation: self.formulation,
        };
        if let Some((front, x)) = self.integrator.front()
            && front <= t_end
        {
            watch(front, &F::physical(params, x));
        }
        let mut observe = |segment: &Segment<N>| {
            if segment.t1 <= t_end {
                watch(segment.t1, &F::physical(params, segment.end()));
            }
        };
        // Inputs that changed here are likely to change at the next point too (a closed
        // loop changes them at every step): a step past t_end would be given up there, so
        // this one lands on t_end.
        let result = if changed {
            self.integrator
                .advance_observed(&system, t_end, &mut observe)
        } else {
            self.integrator
                .advance_interpolating(&system, t_end, &mut observe)
        }
        .map_err(PlantError::Integration);
        match result {
            Ok(()) => {
                if self.integrator.front().is_some() {
                    watch(t_end, &F::physical(params, self.integrator.state()));
                }
            }
            Err(_) => {
                self.inputs = inputs_before;
                self.integrator = integrator_before;
            }
        }
        result
    }

    /// Replaces the state and mode at `t` (Model Exchange: the importer integrates).
    pub fn set_state(&mut self, t: f64, x: [f64; N], mode: Mode) {
        self.integrator.reset(t, x, mode);
    }

    /// The physical state now.
    pub fn physical_state(&self) -> PhysicalState<M> {
        F::physical(&self.params, self.integrator.state())
    }

    /// The physical state of a formulation state vector, e.g. from a dense output.
    pub fn physical_state_of(&self, x: &[f64; N]) -> PhysicalState<M> {
        F::physical(&self.params, x)
    }

    /// The outputs now.
    pub fn outputs(&self) -> Outputs<M, S> {
        Outputs::new(&self.params, &self.output_matrix, self.physical_state())
    }

    /// The outputs of a formulation state vector.
    pub fn outputs_of(&self, x: &[f64; N]) -> Outputs<M, S> {
        Outputs::new(&self.params, &self.output_matrix, self.physical_state_of(x))
    }

    fn encode(&self, w: &mut Writer) {
        self.params.encode(w);
        w.f64s(&self.inputs.excitation);
        w.f64s(&[self.inputs.external_moment]);
        w.bytes(&self.integrator.to_le_bytes());
    }

    /// Reads what [`Self::encode`] wrote, onto the muscle names and paths of `set`.
    fn decode(set: &Params<M>, r: &mut Reader) -> Result<Self, Malformed> {
        let params = Params::decode(set, r)?;
        let excitation = r.f64s()?;
        let [external_moment] = r.f64s()?;
        let integrator = Integrator::from_le_bytes(r.bytes()?)
            .ok_or(Malformed("the integrator state is malformed"))?;
        Ok(Self {
            output_matrix: output_matrix(&params),
            params,
            inputs: Inputs {
                excitation,
                external_moment,
            },
            integrator,
            formulation: F::default(),
        })
    }
}

/// A plant in a formulation chosen at run time: `M` muscles, N = 2 + 3M states of the
/// force–velocity and length–velocity formulations, NF = 2 + 4M of the full one.
#[derive(Debug, Clone, Copy)]
pub enum AnyPlant<const M: usize = 2, const N: usize = 8, const NF: usize = 10> {
    Full(Plant<NF, Full, M, N>),
    LengthVelocity(Plant<N, LengthVelocity, M, N>),
    ForceVelocity(Plant<N, ForceVelocity, M, N>),
}

/// Calls the same expression on whichever plant `$plant` holds.
macro_rules! dispatch {
    ($plant:expr, $p:ident => $body:expr) => {
        match $plant {
            AnyPlant::Full($p) => $body,
            AnyPlant::LengthVelocity($p) => $body,
            AnyPlant::ForceVelocity($p) => $body,
        }
    };
}

impl<const M: usize, const N: usize, const NF: usize> AnyPlant<M, N, NF> {
    pub fn new(
        kind: FormulationKind,
        params: Params<M>,
        initial: &PhysicalState<M>,
        t0: f64,
        tolerances: Tolerances,
    ) -> Result<Self, PlantError> {
        Ok(match kind {
            FormulationKind::Full => Self::Full(Plant::new(params, initial, t0, tolerances)?),
            FormulationKind::LengthVelocity => {
                Self::LengthVelocity(Plant::new(params, initial, t0, tolerances)?)
            }
            FormulationKind::ForceVelocity => {
                Self::ForceVelocity(Plant::new(params, initial, t0, tolerances)?)
            }
        })
    }

    pub fn kind(&self) -> FormulationKind {
        match self {
            Self::Full(_) => FormulationKind::Full,
            Self::LengthVelocity(_) => FormulationKind::LengthVelocity,
            Self::ForceVelocity(_) => FormulationKind::ForceVelocity,
        }
    }

    pub fn time(&self) -> f64 {
        dispatch!(self, p => p.time())
    }

    pub fn params(&self) -> &Params<M> {
        dispatch!(self, p => p.params())
    }

    /// The force–velocity plant, the one of Model Exchange.
    pub fn force_velocity_mut(&mut self) -> Option<&mut Plant<N, ForceVelocity, M, N>> {
        match self {
            Self::ForceVelocity(p) => Some(p),
            _ => None,
        }
    }

    /// The integrator's slack bits (see [`crate::formulation::slack_bit`]).
    pub fn mode(&self) -> Mode {
        dispatch!(self, p => p.integrator().mode())
    }

    pub fn set_inputs(&mut self, inputs: Inputs<M>) -> Result<(), InvalidValue> {
        dispatch!(self, p => p.set_inputs(inputs))
    }

    pub fn advance_to(&mut self, t_end: f64) -> Result<(), PlantError> {
        dispatch!(self, p => p.advance_to(t_end))
    }

    /// Integrates to `t_end`, calling `sample(t, outputs, mode)` at each of `times` that
    /// falls in (now, t_end], interpolated from the dense output.
    pub fn advance_sampled(
        &mut self,
        t_end: f64,
        times: &mut std::iter::Peekable<impl Iterator<Item = f64>>,
        mut sample: impl FnMut(f64, &Outputs<M, N>, Mode),
    ) -> Result<(), PlantError> {
        dispatch!(self, p => {
            let view = *p;
            p.advance_observed(t_end, |segment| {
                while let Some(&t) = times.peek() {
                    if t > segment.t1 {
                        break;
                    }
                    sample(t, &view.outputs_of(&segment.eval(t)), segment.mode);
                    times.next();
                }
            })
        })
    }

    /// See [`Plant::step_watching`].
    pub fn step_watching(
        &mut self,
        inputs: Inputs<M>,
        t_end: f64,
        mut watch: impl FnMut(f64, &PhysicalState<M>),
    ) -> Result<(), PlantError> {
        dispatch!(self, p => p.step_watching(inputs, t_end, &mut watch))
    }

    pub fn physical_state(&self) -> PhysicalState<M> {
        dispatch!(self, p => p.physical_state())
    }

    pub fn outputs(&self) -> Outputs<M, N> {
        dispatch!(self, p => p.outputs())
    }

    pub fn stats(&self) -> crate::integrator::Stats {
        dispatch!(self, p => p.integrator().stats())
    }

    /// Writes the whole plant: formulation, parameters, inputs and integrator.
    pub fn encode(&self, w: &mut Writer) {
        w.u8(match self.kind() {
            FormulationKind::Full => 0,
            FormulationKind::LengthVelocity => 1,
            FormulationKind::ForceVelocity => 2,
        });
        dispatch!(self, p => p.encode(w));
    }

    /// Reads what [`AnyPlant::encode`] wrote, onto the muscle names and paths of `set`.
    pub fn decode(set: &Params<M>, r: &mut Reader) -> Result<Self, Malformed> {
        Ok(match r.u8()? {
            0 => Self::Full(Plant::decode(set, r)?),
            1 => Self::LengthVelocity(Plant::decode(set, r)?),
            2 => Self::ForceVelocity(Plant::decode(set, r)?),
            _ => return Err(Malformed("unknown formulation")),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::operating_point::operating_point;
    use crate::physiology::{Limit, Monitor};
    use crate::scenario;

    fn light_muscles(mass: f64) -> scenario::Scenario {
        let mut s = scenario::active();
        s.params.muscles[0].muscle_mass = mass;
        s.params.muscles[1].muscle_mass = mass;
        s
    }

    #[test]
    fn a_stiff_muscle_mass_of_a_gram_still_integrates() {
        // Mm = 1e-3 kg puts an eigenvalue near −Bm/Mm = −1.5e5 /s: the explicit method runs
        // at its stability limit (≈ 2e-5 s steps) but stays accurate and finishes.
        let plant = light_muscles(1e-3)
            .run(FormulationKind::ForceVelocity, Tolerances::default())
            .unwrap();
        assert!(plant.stats().accepted > 50_000);
        let s = plant.physical_state();
        assert!(s.angle.is_finite() && s.tendon_force.iter().all(|f| f.is_finite()));
    }

    #[test]
    fn a_stiffer_system_fails_with_a_clear_error_in_bounded_work() {
        let s = light_muscles(1e-6);
        let tolerances = Tolerances::default();
        let mut plant = s.plant(FormulationKind::ForceVelocity, tolerances).unwrap();
        let err = plant.advance_to(0.1).unwrap_err();
        let PlantError::Integration(IntegrationError::Stiff { steps, .. }) = err else {
            panic!("expected a stiffness error, got {err}");
        };
        assert_eq!(steps, tolerances.max_steps_per_call);
        assert!(err.to_string().contains("stiff"), "{err}");
        // The last good state stays readable.
        assert!(plant.time() > 0.0 && plant.time() < 0.1);
        assert!(
            plant
                .outputs()
                .values(plant.mode())
                .iter()
                .all(|v| v.is_finite())
        );
    }

    fn at_operating_point() -> Plant<8, ForceVelocity> {
        let p = Params::default();
        let op = operating_point(&p, 0.0).unwrap();
        let mut plant = Plant::new(p, &op.state, 0.0, Tolerances::default()).unwrap();
        plant
            .set_inputs(Inputs {
                excitation: op.excitation,
                external_moment: 0.0,
            })
            .unwrap();
        plant
    }

    #[test]
    fn an_excitation_change_saves_an_evaluation_and_no_bit() {
        // Excitations new at every step, as a closed loop's: the first stage brought up to
        // date in place gives the trajectory a fresh evaluation gives, one evaluation less.
        let mut updated = at_operating_point();
        let p = *updated.params();
        let mut evaluated = updated.integrator;
        for k in 1..=200 {
            let u = [0.05 + 0.04 * (k as f64 * 0.07).sin(), 0.01 * (k % 3) as f64];
            let inputs = Inputs {
                excitation: u,
                external_moment: 0.0,
            };
            let t_end = k as f64 * 1e-3;
            updated.step_watching(inputs, t_end, |_, _| {}).unwrap();
            let system = ForearmSystem {
                params: &p,
                inputs,
                formulation: ForceVelocity,
            };
            evaluated.restart();
            evaluated.advance_to(&system, t_end).unwrap();
        }
        assert_eq!(updated.integrator.state(), evaluated.state());
        let (a, b) = (updated.integrator.stats(), evaluated.stats());
        // One evaluation saved per input change but the first (no first stage yet).
        assert_eq!(b.evaluations - a.evaluations, 199, "{a:?} {b:?}");
    }

    #[test]
    fn an_input_jump_is_seen_from_the_first_stage() {
        let mut plant = at_operating_point();
        plant.advance_to(0.5).unwrap();
        let jump = Inputs {
            excitation: [1.0, 0.3],
            external_moment: -0.5,
        };
        let mut fresh = Plant::<8, ForceVelocity>::new(
            *plant.params(),
            &plant.physical_state(),
            0.5,
            Tolerances::default(),
        )
        .unwrap();
        plant.set_inputs(jump).unwrap();
        fresh.set_inputs(jump).unwrap();
        plant.advance_to(0.5 + 2e-3).unwrap();
        fresh.advance_to(0.5 + 2e-3).unwrap();
        // A stale first stage would err by about h·(35/384)·Δ(da/dt) ≈ 1e-3 in activation.
        let (a, b) = (plant.physical_state(), fresh.physical_state());
        assert!((a.activation[0] - b.activation[0]).abs() < 1e-8);
        assert!((a.angle - b.angle).abs() < 1e-9);
    }

    #[test]
    fn the_operating_point_holds_and_a_copy_continues_bit_for_bit() {
        let mut plant = at_operating_point();
        plant.advance_to(1.0).unwrap();
        let mut copy = plant;
        for k in 1..=100 {
            plant.advance_to(1.0 + k as f64 * 1e-3).unwrap();
            copy.advance_to(1.0 + k as f64 * 1e-3).unwrap();
        }
        assert_eq!(plant.integrator(), copy.integrator());
        // The equilibrium is held (it is unstable only through round-off growth).
        assert!(plant.physical_state().angle.abs() < 1e-6);
    }

    #[test]
    fn an_encoded_plant_continues_bit_for_bit() {
        let s = scenario::active();
        for kind in FormulationKind::ALL {
            let mut plant: AnyPlant =
                AnyPlant::new(kind, s.params, &s.initial, 0.0, Tolerances::default()).unwrap();
            plant
                .set_inputs(Inputs {
                    excitation: [1.0, 0.0],
                    external_moment: 0.0,
                })
                .unwrap();
            plant.advance_to(0.05).unwrap();
            let mut bytes = Vec::new();
            plant.encode(&mut Writer(&mut bytes));
            let mut reader = Reader::new(&bytes);
            let mut copy: AnyPlant = AnyPlant::decode(&Params::default(), &mut reader).unwrap();
            reader.finish().unwrap();
            plant.advance_to(0.3).unwrap();
            copy.advance_to(0.3).unwrap();
            assert_eq!(plant.outputs(), copy.outputs());
            assert!(
                AnyPlant::<2, 8, 10>::decode(
                    &Params::default(),
                    &mut Reader::new(&bytes[..bytes.len() - 3])
                )
                .is_err()
            );
        }
    }

    #[test]
    fn bad_inputs_and_states_are_rejected_with_their_names() {
        let mut plant = at_operating_point();
        for (inputs, name) in [
            (
                Inputs {
                    excitation: [1.5, 0.0],
                    external_moment: 0.0,
                },
                "u1",
            ),
            (
                Inputs {
                    excitation: [0.0, f64::NAN],
                    external_moment: 0.0,
                },
                "u2",
            ),
            (
                Inputs {
                    excitation: [0.0, 0.0],
                    external_moment: f64::INFINITY,
                },
                "external_moment",
            ),
        ] {
            assert_eq!(plant.set_inputs(inputs).unwrap_err().name, name);
        }
        let p = Params::default();
        let mut s = PhysicalState::at_rest_slack(&p, 0.0);
        s.activation[1] = 2.0;
        let err = Plant::<8, ForceVelocity>::new(p, &s, 0.0, Tolerances::default()).unwrap_err();
        assert!(
            err.to_string().starts_with("triceps.activation = 2"),
            "{err}"
        );
        let mut s = PhysicalState::at_rest_slack(&p, 0.0);
        s.fiber_length[0] += 0.01;
        let err = Plant::<10, Full>::new(p, &s, 0.0, Tolerances::default()).unwrap_err();
        assert!(err.to_string().starts_with("biceps.tendon_strain"), "{err}");
        let bad = Tolerances {
            rtol: 0.0,
            ..Tolerances::default()
        };
        let s = PhysicalState::at_rest_slack(&p, 0.0);
        let err = Plant::<8, LengthVelocity>::new(p, &s, 0.0, bad).unwrap_err();
        assert!(err.to_string().starts_with("rtol = 0"), "{err}");
    }

    #[test]
    fn a_torn_tendon_is_seen_once_and_its_recovery_once() {
        // Released with the biceps tendon at 12 % strain (past rupture), the tendon recoils
        // within milliseconds: the watch sees the excursion at the start and its end once.
        let p = Params::default();
        let force = tendon::force(0.12, p.muscles[0].max_isometric_force);
        let initial =
            PhysicalState::from_tendon_forces(&p, 0.0, 0.0, [force, 0.0], [0.0; 2], [0.0; 2]);
        let mut plant: AnyPlant = AnyPlant::new(
            FormulationKind::ForceVelocity,
            p,
            &initial,
            0.0,
            Tolerances::default(),
        )
        .unwrap();
        let mut monitor = Monitor::new();
        let mut crossings = monitor.observe(&p, 0.0, &plant.physical_state());
        plant
            .step_watching(Inputs::default(), 0.2, |t, s| {
                crossings.extend(monitor.observe(&p, t, s))
            })
            .unwrap();
        let rupture: Vec<_> = crossings
            .iter()
            .filter(|c| c.limit == Limit::Rupture)
            .map(|c| (c.muscle, c.entered))
            .collect();
        assert_eq!(rupture, [(0, true), (0, false)], "{crossings:?}");
    }

    #[test]
    fn a_failed_step_leaves_the_plant_as_it_was() {
        // Ten steps cannot reach 1 s: the step fails part way, and the plant must be back
        // at its start with its old inputs, so that the step can be retried in smaller parts.
        let s = crate::scenario::active();
        let tolerances = Tolerances {
            max_steps_per_call: 10,
            ..Tolerances::default()
        };
        let mut plant = s.plant(FormulationKind::ForceVelocity, tolerances).unwrap();
        plant
            .step_watching(Inputs::default(), 1e-3, |_, _| {})
            .unwrap();
        let before = plant;
        let pulse = Inputs {
            excitation: [1.0, 0.0],
            external_moment: 0.0,
        };
        let mut watched = 0;
        let err = plant
            .step_watching(pulse, 1.0, |_, _| watched += 1)
            .unwrap_err();
        assert!(err.to_string().contains("10 steps"), "{err}");
        assert!(watched > 0, "the step made progress before it failed");
        assert_eq!(plant.time(), before.time());
        assert_eq!(plant.physical_state(), before.physical_state());
        // The retried step equals the same step from the copy, bit for bit: the inputs and
        // the first stage came back with the state.
        let mut copy = before;
        for plant in [&mut plant, &mut copy] {
            plant.step_watching(pulse, 2e-3, |_, _| {}).unwrap();
        }
        assert_eq!(plant.physical_state(), copy.physical_state());
    }
}
