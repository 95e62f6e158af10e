//! The FMI layer shared by the project's FMUs, after the Reference-FMUs: one core and one
//! variable table per FMU, served as FMI 3.0 and FMI 2.0 co-simulation (and, for a model
//! with a [`Continuous`] view, Model Exchange) from the same shared library. [`instance`]
//! holds every entry point's logic with both standards' allowed-state checks, [`export_fmi3`](crate::export_fmi3) and [`export_fmi2`](crate::export_fmi2)
//! export the C symbols for one [`Model`] (the fmi3* and fmi2* names do not clash), and each
//! FMU is a variable table ([`description`], which writes both model descriptions) plus a
//! [`Model`] that maps it onto the core.

pub mod arena;
pub mod boundary;
pub mod choice;
pub mod description;
pub mod export;
pub mod export2;
pub mod instance;
pub mod lqr;
pub mod parameters;
pub mod plant;
pub mod reference;
pub mod rows;
pub mod set;
pub mod store;
pub mod units;

use description::{Description, Variable};

/// The plant's C entry points as its library exports them, for the unit tests of the two
/// boundaries.
#[cfg(test)]
mod plant_symbols {
    crate::export_fmi3!(crate::fmi::plant::PlantModel);
    crate::export_fmi2!(crate::fmi::plant::PlantModel);
}

/// Where a message goes: the log categories of [`description::LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// Messages a model hands to the instance's logger.
pub trait Log {
    fn log(&self, category: Category, message: &str);
}

/// A sink for messages nobody asked for.
pub struct Quiet;

impl Log for Quiet {
    fn log(&self, _: Category, _: &str) {}
}

/// Why a communication step failed; the model is back in its state before the step.
#[derive(Debug, Clone, PartialEq)]
pub struct StepFailure(pub String);

/// An FMU's model behind the shared layer. The layer has already checked every value
/// reference, type, range and state before it calls a setter.
pub trait Model: Clone + 'static {
    /// The variable table and the rest of the model description.
    fn description() -> &'static Description;

    /// Why no instance of this model can be made (its muscle set is unusable), if so:
    /// instantiation fails with this message before anything else is asked of the model.
    fn availability() -> Result<(), String> {
        Ok(())
    }

    /// A model with every variable at its start value.
    fn new() -> Self;

    /// The variable with value reference `vr`: every get and set looks up each of its
    /// value references here. A model with a variable table answers from its index.
    fn variable(&self, vr: u32) -> Option<&'static Variable> {
        Self::description().variable(vr)
    }

    /// The value of a Float64 variable other than the independent one (time), which the
    /// instance answers itself.
    fn float64(&self, vr: u32) -> f64;

    /// The values of the Float64 variables `vrs`, none of them the independent one, into
    /// `values` (as many): one [`Model::float64`] each, unless the model shares the work
    /// among them.
    fn float64s(&self, vrs: &[u32], values: &mut [f64]) {
        for (&vr, value) in vrs.iter().zip(values) {
            *value = self.float64(vr);
        }
    }

    fn set_float64(&mut self, vr: u32, value: f64);

    /// The value of an Enumeration or Int64 variable.
    fn int64(&self, vr: u32) -> i64;

    fn set_int64(&mut self, vr: u32, value: i64);

    /// The value of a Boolean variable, stored as 0 or 1 like a Float64.
    fn boolean(&self, vr: u32) -> bool {
        self.float64(vr) != 0.0
    }

    fn set_boolean(&mut self, vr: u32, value: bool) {
        self.set_float64(vr, f64::from(u8::from(value)));
    }

    /// The text of a String variable; the layer asks only a model whose table has some.
    fn string(&self, _vr: u32) -> &str {
        ""
    }

    fn set_string(&mut self, _vr: u32, _text: &str) {}

    /// Computes the initial state from the parameters at `start_time`; the error names the
    /// offending parameter or the reason.
    fn initialize(&mut self, start_time: f64, log: &dyn Log) -> Result<(), String>;

    /// Advances the model to `t_end`. On failure the model is as it was before the call (the
    /// layer keeps no copy: a model knows the little a step changes).
    fn step(&mut self, t_end: f64, log: &dyn Log) -> Result<(), StepFailure>;

    /// The model's whole state as bytes, for fmi3SerializeFMUState.
    fn encode(&self, out: &mut Vec<u8>);

    /// Reads what [`Model::encode`] wrote; the error says what is wrong. `initialized` is
    /// false for a state saved before the model was (re)initialised from its parameters,
    /// which it will be before any use.
    fn decode(bytes: &[u8], initialized: bool) -> Result<Self, String>;

    /// The continuous-time view for Model Exchange and directional derivatives, for a model
    /// whose description has a [`description::ModelExchange`]; None otherwise.
    fn continuous(&mut self) -> Option<&mut dyn Continuous> {
        None
    }
}

/// A model as an ODE with state events, for an importer's own solver (Model Exchange), and
/// its Jacobian (directional and adjoint derivatives, in either interface). The layer has
/// checked the state machine, the counts and the values before it calls these.
pub trait Continuous {
    /// The continuous states' names, in order.
    fn state_names(&self) -> &'static [&'static str];

    /// Prepares Model Exchange after initialisation at `time`; the error names the
    /// parameter that rules it out.
    fn start(&mut self, time: f64, log: &dyn Log) -> Result<(), String>;

    fn set_time(&mut self, time: f64);

    fn states(&self, out: &mut [f64]);

    /// Why the finite states `x` are outside the model's domain, naming the state; None
    /// when the model can evaluate them.
    fn domain_error(&self, x: &[f64]) -> Option<String>;

    /// What an importer whose solver hands over states outside the domain (or not finite)
    /// should know: the likely cause and the way out.
    fn solver_advice(&self) -> &'static str;

    /// Replaces the states at `time`; every value is finite and in the domain.
    fn set_states(&mut self, time: f64, x: &[f64]);

    fn nominals(&self, out: &mut [f64]);

    fn derivatives(&self, out: &mut [f64]);

    fn event_indicators(&self, out: &mut [f64]);

    /// Event Mode: brings the discrete state (modes) up to date with the continuous state at
    /// `time`; the states themselves do not jump. True when the right-hand side has changed
    /// discontinuously since the last event (a mode switched, an input jumped), so that the
    /// importer's solver must restart.
    fn update_discrete_states(&mut self, time: f64, log: &dyn Log) -> bool;

    /// After an accepted integrator step at `time`.
    fn completed_integrator_step(&mut self, time: f64, log: &dyn Log);

    /// ∂unknowns/∂knowns at the current state and inputs, row-major (one row per unknown);
    /// the error names a value reference that is no unknown or no known.
    fn jacobian(&self, unknowns: &[u32], knowns: &[u32]) -> Result<Vec<f64>, String>;
}
