//! One FMU instance: the co-simulation and Model Exchange state machines of FMI 3.0 and
//! FMI 2.0 (the interface is chosen at instantiation), argument and value checks, logging, and saved FMU states. Safe Rust; the C boundaries are in
//! [`super::export`] (FMI 3) and [`super::export2`] (FMI 2), which map their types onto the
//! same methods. The version is the sink's ([`Sink::VERSION`]): it names the functions and
//! states in messages and decides the few rules in which the two standards differ.
//!
//! By concern: `version` (the names, and the rules in which the two standards differ),
//! `state` (the state machines and the reports that move them), `lifecycle`
//! (initialisation, steps, termination, reset), `values` (the getters and setters and
//! their checks), `model_exchange` (Model Exchange and the derivatives), `fmu_state`
//! (saved and serialized FMU states) and `logging` (the importer's sink, the filter).

mod fmu_state;
mod lifecycle;
mod logging;
mod model_exchange;
mod state;
mod values;
mod version;

#[cfg(test)]
mod fmi2_table;
#[cfg(test)]
mod test_support;

pub use fmu_state::SavedState;
pub use logging::Sink;
pub use state::{State, allowed};
pub use version::{Names, Version};

use super::Model;
use logging::Filter;

/// The result of an fmi3 or fmi2 call (the two enumerations agree up to fmi2Pending, which
/// this FMU never returns).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// Which interface an instance serves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

/// An instance of the FMU whose model is `M`, for the importer behind `S`.
pub struct Instance<M: Model, S: Sink> {
    name: String,
    interface: Interface,
    sink: S,
    filter: Filter,
    state: State,
    model: M,
    start_time: f64,
    stop_time: Option<f64>,
    /// The instance's time: the communication point the next doStep must start from.
    time: f64,
    /// Whether the model holds the initial state of the current parameters.
    initialized: bool,
    /// The texts the last fmi3GetString or fmi2GetString returned: their pointers stay
    /// valid until the next such call (FMI 3.0, 2.2.6.1; FMI 2.0, 2.1.7).
    returned_strings: Vec<std::ffi::CString>,
}

impl<M: Model, S: Sink> Instance<M, S> {
    /// Checks the instantiation token and creates the instance; Err carries the message to
    /// log through the importer's callback.
    pub fn new(name: &str, token: &str, logging_on: bool, sink: S) -> Result<Self, (S, String)> {
        Self::instantiate(Interface::CoSimulation, name, token, logging_on, sink)
    }

    /// As [`Self::new`], for `interface`; Model Exchange needs a model with a continuous
    /// view ([`Model::continuous`]).
    pub fn instantiate(
        interface: Interface,
        name: &str,
        token: &str,
        logging_on: bool,
        sink: S,
    ) -> Result<Self, (S, String)> {
        let n = S::VERSION.names();
        let function = match interface {
            Interface::CoSimulation => n.instantiate,
            Interface::ModelExchange => n.instantiate_model_exchange,
        };
        if let Err(reason) = M::availability() {
            return Err((sink, format!("{function}: {reason}")));
        }
        let expected = M::description().instantiation_token;
        if interface == Interface::ModelExchange && M::description().model_exchange.is_none() {
            return Err((
                sink,
                format!(
                    "{function}: this FMU provides co-simulation only (its model description \
                     has no ModelExchange element)"
                ),
            ));
        }
        if name.trim().is_empty() {
            return Err((
                sink,
                format!(
                    "{function}: instanceName {name:?} is empty or white space ({} requires a \
                     character that is not white space)",
                    n.standard
                ),
            ));
        }
        if token != expected {
            return Err((
                sink,
                format!(
                    "{function}: {} {token:?} is not this FMU's {expected:?}: the \
                     modelDescription.xml does not belong to this binary",
                    n.token
                ),
            ));
        }
        let instance = Self {
            name: name.to_owned(),
            interface,
            sink,
            filter: Filter::new(logging_on),
            state: State::Instantiated,
            model: M::new(),
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            initialized: true,
            returned_strings: Vec::new(),
        };
        instance.trace(format_args!("{function}: {name} instantiated"));
        Ok(instance)
    }

    pub fn state(&self) -> State {
        self.state
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    /// The names of this instance's functions.
    pub fn names(&self) -> &'static Names {
        S::VERSION.names()
    }

    /// The name of the current state, as the instance's standard calls it.
    pub fn state_name(&self) -> &'static str {
        self.state.name(S::VERSION)
    }
}

#[cfg(test)]
mod tests {
    use super::test_support::Recorder;
    use super::*;
    use crate::fmi::plant::{self, PlantModel};

    #[test]
    fn a_wrong_token_is_refused_with_a_message() {
        let Err((_, message)) =
            Instance::<PlantModel, _>::new("x", "{nope}", false, Recorder::default())
        else {
            panic!("a wrong token must be refused");
        };
        assert!(message.contains("instantiationToken"), "{message}");
    }

    #[test]
    fn a_blank_instance_name_is_refused() {
        for name in ["", " \t "] {
            let token = plant::DESCRIPTION.instantiation_token;
            let Err((_, message)) =
                Instance::<PlantModel, _>::new(name, token, false, Recorder::default())
            else {
                panic!("the instance name {name:?} must be refused");
            };
            assert!(message.contains("instanceName"), "{message}");
        }
    }
}
