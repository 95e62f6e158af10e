//! The plant model behind a set's plant FMU: its table's rows mapped onto [`AnyPlant`].

use crate::codec::{Reader, Writer};
use crate::fmi::choice::Initialization;
use crate::fmi::description::{Description, Variable};
use crate::fmi::parameters::{self, choice};
use crate::fmi::rows::{MuscleQuantity, Physical, Source, Stored, Table};
use crate::fmi::set::{SetSpec, SetTables};
use crate::fmi::store::Store;
use crate::fmi::{Category, Continuous, Log, Model, Quiet, StepFailure};
use crate::formulation::{
    ForceVelocity, ForearmSystem, FormulationKind, Inputs, PhysicalState, slack_bit,
};
use crate::integrator::{Mode, OdeSystem};
use crate::operating_point::operating_point;
use crate::params::Params;
use crate::physiology::{Excursion, Limit, Monitor};
use crate::plant::{AnyPlant, Outputs, Tolerances};
use crate::seconds::Seconds;
use crate::tendon;
use std::marker::PhantomData;

/// The plant model of the set `S` with `M` muscles; N = 2 + 3M force–velocity states,
/// NF = 2 + 4M full states, R = 2 + 5M physical outputs (the expansion of
/// [`crate::plant_fmu`] computes them).
#[derive(Debug, Clone)]
pub struct PlantModel<S: SetSpec, const M: usize, const N: usize, const NF: usize, const R: usize> {
    /// The parameters and inputs.
    pub(super) store: Store,
    pub(super) holding: [f64; M],
    pub(super) plant: AnyPlant<M, N, NF>,
    pub(super) outputs: Outputs<M, N>,
    /// The physiological limits the trajectory is beyond, so that each excursion is
    /// logged once.
    pub(super) limits: Monitor,
    set: PhantomData<S>,
}

/// Logs each crossing of a physiological limit: a warning when the trajectory passes it, an
/// event when it comes back. The first tendon that pushes in a run also gets `cause`: what
/// made such a state, and the way out.
pub(super) fn log_excursions(
    crossings: &[Excursion],
    limits: &mut Monitor,
    cause: impl Fn() -> String,
    log: &dyn Log,
) {
    for crossing in crossings {
        if !crossing.entered {
            log.log(Category::Events, &crossing.to_string());
        } else if crossing.limit == Limit::Compression && limits.explain_compression() {
            log.log(Category::Warning, &format!("{crossing}. {}", cause()));
        } else {
            log.log(Category::Warning, &crossing.to_string());
        }
    }
}

/// Why the FMU's own integrator can leave a tendon pushing: its tolerance.
fn co_simulation_cause(rtol: f64) -> String {
    format!(
        "A slack tendon keeps its force, so the FMU's integrator located the tendon's slack \
         event too loosely at rtol = {rtol}: lower rtol (at the default 1e-6 the Chapter V \
         scenarios stay within 1e-5 N of zero)"
    )
}

impl<S: SetSpec, const M: usize, const N: usize, const NF: usize, const R: usize>
    PlantModel<S, M, N, NF, R>
{
    pub(super) fn tables() -> &'static SetTables {
        S::tables().expect("instantiation checked the set")
    }

    pub(super) fn table() -> &'static Table {
        &Self::tables().plant
    }

    pub(super) fn formulation(&self) -> FormulationKind {
        choice(&self.store, Stored::Formulation)
    }

    pub(super) fn tolerances(&self) -> Tolerances {
        Tolerances {
            rtol: self.store.value(Stored::Rtol),
            atol: self.store.value(Stored::Atol),
            ..Tolerances::default()
        }
    }

    pub(super) fn inputs(&self) -> Inputs<M> {
        Inputs {
            excitation: std::array::from_fn(|i| self.store.value(Stored::Excitation(i))),
            external_moment: self.store.value(Stored::ExternalMoment),
        }
    }

    /// The core's parameters from the stored values.
    pub(super) fn params(&self) -> Params<M> {
        parameters::params(&self.store, &parameters::template::<S, M>())
    }

    /// The initial.* values, in the order of [`PhysicalState`]'s fields.
    fn initial_values(&self) -> PhysicalState<M> {
        let v = |k| self.store.value(Stored::Initial(k));
        let block = |b: usize| std::array::from_fn(|i| v(2 + b * M + i));
        PhysicalState {
            angle: v(0),
            velocity: v(1),
            tendon_force: block(0),
            fiber_length: block(1),
            fiber_velocity: block(2),
            activation: block(3),
        }
    }

    /// The initial physical state the parameters call for, and its holding excitation.
    fn initial_state(&self, p: &Params<M>) -> Result<(PhysicalState<M>, [f64; M]), String> {
        let s = self.initial_values();
        match choice::<Initialization>(&self.store, Stored::Initialization) {
            Initialization::Equilibrium => {
                let op = operating_point(p, s.angle).map_err(|e| {
                    format!(
                        "initialization = equilibrium at initial.elbow.angle = {} rad: {e}",
                        s.angle
                    )
                })?;
                Ok((op.state, op.excitation))
            }
            Initialization::RestSlack => Ok((PhysicalState::at_rest_slack(p, s.angle), [0.0; M])),
            Initialization::Explicit => {
                // The formulation's own states are taken; the others follow from them.
                let state = match self.formulation() {
                    FormulationKind::Full => s,
                    FormulationKind::ForceVelocity => PhysicalState::from_tendon_forces(
                        p,
                        s.angle,
                        s.velocity,
                        s.tendon_force,
                        s.fiber_velocity,
                        s.activation,
                    ),
                    FormulationKind::LengthVelocity => PhysicalState {
                        tendon_force: std::array::from_fn(|i| {
                            let mp = &p.muscles[i];
                            let strain =
                                tendon::strain(s.tendon_length(p, i), mp.tendon_slack_length);
                            tendon::force(strain, mp.max_isometric_force)
                        }),
                        ..s
                    },
                };
                Ok((state, [0.0; M]))
            }
        }
    }

    /// The force–velocity state of the current physical state (in any formulation: the
    /// derivatives and Jacobians are of that state vector).
    pub(super) fn force_velocity_state(&self) -> [f64; N] {
        <ForceVelocity as crate::formulation::Formulation<N, M>>::state(
            &self.plant.physical_state(),
        )
    }

    /// The plant as the force–velocity ODE under the current inputs.
    pub(super) fn system(&self) -> ForearmSystem<'_, ForceVelocity, M> {
        ForearmSystem {
            params: self.plant.params(),
            inputs: self.inputs(),
            formulation: ForceVelocity,
        }
    }

    pub(super) fn state_derivatives(&self) -> [f64; N] {
        let x = self.force_velocity_state();
        self.system()
            .derivative(self.plant.time(), &x, self.plant.mode())
    }

    pub(super) fn guards(&self) -> [f64; M] {
        self.system()
            .event_indicators(&self.force_velocity_state(), self.plant.mode())
    }

    /// Logs the limit crossings of the FMU's own integration (the initial state, the
    /// communication steps), where a pushing tendon means too loose an `rtol`.
    fn log_own_excursions(&mut self, crossings: &[Excursion], log: &dyn Log) {
        let rtol = self.tolerances().rtol;
        log_excursions(
            crossings,
            &mut self.limits,
            || co_simulation_cause(rtol),
            log,
        );
    }

    /// Logs the tendons whose mode differs between `before` and now, at `time`.
    /// `time` is formatted only when a tendon changed mode (every doStep calls this).
    pub(super) fn log_mode_changes(&self, before: Mode, time: std::fmt::Arguments, log: &dyn Log) {
        let changed = self.plant.mode() ^ before;
        for (i, name) in self.plant.params().names().iter().enumerate() {
            let bit = slack_bit(i);
            if changed & bit != 0 {
                let now = if self.plant.mode() & bit != 0 {
                    "slack"
                } else {
                    "taut"
                };
                log.log(
                    Category::Events,
                    &format!("{name} tendon turned {now} {time}"),
                );
            }
        }
    }

    /// The value of a computed variable, by its source; None for a source no plant computes.
    pub(super) fn read(&self, source: Source) -> Option<f64> {
        let o = &self.outputs;
        let s = &o.state;
        Some(match source {
            Source::Signal(k) => o.signals[k],
            Source::Physical(Physical::Angle) => s.angle,
            Source::Physical(Physical::Velocity) => s.velocity,
            Source::Physical(Physical::Muscle(i, q)) => match q {
                MuscleQuantity::Activation => s.activation[i],
                MuscleQuantity::TendonForce => s.tendon_force[i],
                MuscleQuantity::FiberLength => s.fiber_length[i],
                MuscleQuantity::FiberVelocity => s.fiber_velocity[i],
                MuscleQuantity::TendonStrain => o.tendon_strain[i],
            },
            Source::Derivative(k) => self.state_derivatives()[k],
            Source::Guard(i) => self.guards()[i],
            Source::Holding(i) => self.holding[i],
            Source::Stored(stored) => self.store.value(stored),
            // The instance answers the time itself; the plant's is the same.
            Source::Time => self.plant.time(),
            Source::Gain(..)
            | Source::OperatingState(_)
            | Source::OperatingExcitation(_)
            | Source::IntegralGain(_)
            | Source::Integral
            | Source::Schedule(..)
            | Source::Excitation(_) => return None,
        })
    }
}

impl<S: SetSpec, const M: usize, const N: usize, const NF: usize, const R: usize> Model
    for PlantModel<S, M, N, NF, R>
{
    fn description() -> &'static Description {
        S::tables().map_or(&crate::fmi::description::UNUSABLE, |t| t.plant.description)
    }

    fn availability() -> Result<(), String> {
        parameters::availability::<S, M>()
    }

    fn new() -> Self {
        let params = parameters::template::<S, M>();
        let plant = AnyPlant::new(
            FormulationKind::ForceVelocity,
            params,
            &PhysicalState::at_rest_slack(&params, 0.0),
            0.0,
            Tolerances::default(),
        )
        .expect("the defaults are valid");
        let mut model = Self {
            store: Store::new(Self::table()),
            holding: [0.0; M],
            outputs: plant.outputs(),
            plant,
            limits: Monitor::new(),
            set: PhantomData,
        };
        // Outputs read before initialisation show the state it will start from.
        model
            .initialize(0.0, &Quiet)
            .expect("the default initial state exists");
        model
    }

    fn variable(&self, vr: u32) -> Option<&'static Variable> {
        self.store.table().variable(vr)
    }

    fn float64(&self, vr: u32) -> f64 {
        let table = self.store.table();
        let k = table.checked_position(vr);
        let row = &table.rows[k];
        match row.source {
            Source::Stored(_) => self.store.at(k),
            source => self.read(source).unwrap_or_else(|| {
                panic!("{}: the plant computes no {source:?}", row.variable.name)
            }),
        }
    }

    fn set_float64(&mut self, vr: u32, value: f64) {
        let k = self.store.table().checked_position(vr);
        self.store.set_at(k, value);
    }

    fn int64(&self, vr: u32) -> i64 {
        let k = self.store.table().checked_position(vr);
        self.store.at(k) as i64
    }

    fn set_int64(&mut self, vr: u32, value: i64) {
        self.set_float64(vr, value as f64);
    }

    fn initialize(&mut self, start_time: f64, log: &dyn Log) -> Result<(), String> {
        let params = self.params();
        params.validate().map_err(|e| e.to_string())?;
        let (state, holding) = self.initial_state(&params)?;
        let formulation = self.formulation();
        self.plant = AnyPlant::new(formulation, params, &state, start_time, self.tolerances())
            .map_err(|e| e.to_string())?;
        self.holding = holding;
        self.outputs = self.plant.outputs();
        log.log(
            Category::Events,
            &format!(
                "initialised: {} formulation, θ = {} rad at t = {} s",
                formulation.name(),
                state.angle,
                Seconds(start_time)
            ),
        );
        self.limits = Monitor::new();
        let crossings = self.limits.observe(&params, start_time, &state);
        self.log_own_excursions(&crossings, log);
        Ok(())
    }

    fn step(&mut self, t_end: f64, log: &dyn Log) -> Result<(), StepFailure> {
        let mode_before = self.plant.mode();
        let inputs = self.inputs();
        // The inputs over the step belong in the message: they are what a master can change.
        let failure = |e: &dyn std::fmt::Display| {
            let table = Self::table();
            let mut named: Vec<String> = (0..M)
                .map(|i| {
                    let vr = table.vr(Source::Stored(Stored::Excitation(i)));
                    let name = vr.map_or("?", |vr| table.name(vr));
                    format!("{name} = {}", inputs.excitation[i])
                })
                .collect();
            named.push(format!("external_moment = {} N·m", inputs.external_moment));
            StepFailure(format!("{e} (inputs {})", named.join(", ")))
        };
        // The plant's own parameters: fixed once initialised, so the store's values.
        let params = *self.plant.params();
        let limits_before = self.limits;
        let limits = &mut self.limits;
        let mut crossings = vec![];
        // On failure the plant rolls itself back; the monitor is put back here.
        self.plant
            .step_watching(inputs, t_end, |t, s| {
                crossings.extend(limits.observe(&params, t, s))
            })
            .map_err(|e| {
                self.limits = limits_before;
                failure(&e)
            })?;
        self.log_own_excursions(&crossings, log);
        self.log_mode_changes(
            mode_before,
            format_args!("before t = {} s", Seconds(t_end)),
            log,
        );
        self.outputs = self.plant.outputs();
        Ok(())
    }

    fn encode(&self, out: &mut Vec<u8>) {
        let mut w = Writer(out);
        self.store.encode(&mut w);
        w.f64s(&self.holding);
        self.plant.encode(&mut w);
        w.u128(self.limits.bits());
    }

    fn decode(bytes: &[u8], initialized: bool) -> Result<Self, String> {
        let malformed = |e: crate::codec::Malformed| format!("malformed plant state: {}", e.0);
        let mut r = Reader::new(bytes);
        let store = Store::new(Self::table())
            .decode(&mut r)
            .map_err(|e| format!("malformed plant state: {e}"))?;
        let holding = r.f64s().map_err(malformed)?;
        let template = parameters::template::<S, M>();
        let plant = AnyPlant::decode(&template, &mut r).map_err(malformed)?;
        let limits = Monitor::from_bits(r.u128().map_err(malformed)?)
            .ok_or("malformed plant state: unknown physiological-limit bits")?;
        r.finish().map_err(malformed)?;
        let model = Self {
            store,
            holding,
            outputs: plant.outputs(),
            plant,
            limits,
            set: PhantomData,
        };
        // Before initialisation the plant is rebuilt from the parameters (which may name
        // another formulation by then); after it, they must agree.
        if initialized && model.plant.kind() != model.formulation() {
            return Err("malformed plant state: formulation mismatch".into());
        }
        Ok(model)
    }

    fn continuous(&mut self) -> Option<&mut dyn Continuous> {
        Some(self)
    }
}
