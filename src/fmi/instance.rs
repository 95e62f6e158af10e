//! One FMU instance: the co-simulation and Model Exchange state machines of FMI 3.0 and
//! FMI 2.0 (the interface is chosen at instantiation), argument and value checks, logging, and saved FMU states. Safe Rust; the C boundaries are in
//! [`super::export`] (FMI 3) and [`super::export2`] (FMI 2), which map their types onto the
//! same methods. The version is the sink's ([`Sink::VERSION`]): it names the functions and
//! states in messages and decides the few rules in which the two standards differ.

use super::description::{Causality, Kind, LOG_CATEGORIES, Variability, Variable};
use super::{Category, Log, Model};
use crate::codec::{Reader, Writer};
use std::borrow::Cow;
use std::cell::RefCell;
use std::fmt;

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

/// The FMI version an instance serves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Version {
    Fmi2,
    Fmi3,
}

/// The names of one version's functions, arguments and types, for messages.
#[derive(Debug)]
pub struct Names {
    pub standard: &'static str,
    pub instantiate: &'static str,
    /// The instantiation argument that must equal the model description's token.
    pub token: &'static str,
    pub set_debug_logging: &'static str,
    /// The function that receives startTime and stopTime.
    pub setup_experiment: &'static str,
    pub enter_initialization_mode: &'static str,
    pub exit_initialization_mode: &'static str,
    pub terminate: &'static str,
    pub reset: &'static str,
    pub get_float: &'static str,
    pub set_float: &'static str,
    pub get_enumeration: &'static str,
    pub set_enumeration: &'static str,
    pub do_step: &'static str,
    pub get_fmu_state: &'static str,
    pub set_fmu_state: &'static str,
    pub free_fmu_state: &'static str,
    pub serialized_fmu_state_size: &'static str,
    pub serialize_fmu_state: &'static str,
    pub deserialize_fmu_state: &'static str,
    /// The FMU-state argument of those functions.
    pub fmu_state: &'static str,
    pub float_type: &'static str,
    pub enumeration_type: &'static str,
    /// Model Exchange and the derivatives.
    pub instantiate_model_exchange: &'static str,
    pub set_time: &'static str,
    pub set_continuous_states: &'static str,
    pub get_continuous_states: &'static str,
    pub get_derivatives: &'static str,
    pub get_event_indicators: &'static str,
    pub get_nominals: &'static str,
    pub completed_integrator_step: &'static str,
    pub enter_event_mode: &'static str,
    /// fmi3UpdateDiscreteStates, fmi2NewDiscreteStates.
    pub update_discrete_states: &'static str,
    pub enter_continuous_time_mode: &'static str,
    pub get_directional_derivative: &'static str,
    /// FMI 3 only.
    pub get_adjoint_derivative: &'static str,
    pub get_number_of_continuous_states: &'static str,
    pub get_number_of_event_indicators: &'static str,
}

const FMI3_NAMES: Names = Names {
    standard: "FMI 3.0",
    instantiate: "fmi3InstantiateCoSimulation",
    token: "instantiationToken",
    set_debug_logging: "fmi3SetDebugLogging",
    setup_experiment: "fmi3EnterInitializationMode",
    enter_initialization_mode: "fmi3EnterInitializationMode",
    exit_initialization_mode: "fmi3ExitInitializationMode",
    terminate: "fmi3Terminate",
    reset: "fmi3Reset",
    get_float: "fmi3GetFloat64",
    set_float: "fmi3SetFloat64",
    get_enumeration: "fmi3GetInt64",
    set_enumeration: "fmi3SetInt64",
    do_step: "fmi3DoStep",
    get_fmu_state: "fmi3GetFMUState",
    set_fmu_state: "fmi3SetFMUState",
    free_fmu_state: "fmi3FreeFMUState",
    serialized_fmu_state_size: "fmi3SerializedFMUStateSize",
    serialize_fmu_state: "fmi3SerializeFMUState",
    deserialize_fmu_state: "fmi3DeserializeFMUState",
    fmu_state: "FMUState",
    float_type: "Float64",
    enumeration_type: "Enumeration (accessed as Int64)",
    instantiate_model_exchange: "fmi3InstantiateModelExchange",
    set_time: "fmi3SetTime",
    set_continuous_states: "fmi3SetContinuousStates",
    get_continuous_states: "fmi3GetContinuousStates",
    get_derivatives: "fmi3GetContinuousStateDerivatives",
    get_event_indicators: "fmi3GetEventIndicators",
    get_nominals: "fmi3GetNominalsOfContinuousStates",
    completed_integrator_step: "fmi3CompletedIntegratorStep",
    enter_event_mode: "fmi3EnterEventMode",
    update_discrete_states: "fmi3UpdateDiscreteStates",
    enter_continuous_time_mode: "fmi3EnterContinuousTimeMode",
    get_directional_derivative: "fmi3GetDirectionalDerivative",
    get_adjoint_derivative: "fmi3GetAdjointDerivative",
    get_number_of_continuous_states: "fmi3GetNumberOfContinuousStates",
    get_number_of_event_indicators: "fmi3GetNumberOfEventIndicators",
};

const FMI2_NAMES: Names = Names {
    standard: "FMI 2.0",
    instantiate: "fmi2Instantiate",
    token: "fmuGUID",
    set_debug_logging: "fmi2SetDebugLogging",
    setup_experiment: "fmi2SetupExperiment",
    enter_initialization_mode: "fmi2EnterInitializationMode",
    exit_initialization_mode: "fmi2ExitInitializationMode",
    terminate: "fmi2Terminate",
    reset: "fmi2Reset",
    get_float: "fmi2GetReal",
    set_float: "fmi2SetReal",
    get_enumeration: "fmi2GetInteger",
    set_enumeration: "fmi2SetInteger",
    do_step: "fmi2DoStep",
    get_fmu_state: "fmi2GetFMUstate",
    set_fmu_state: "fmi2SetFMUstate",
    free_fmu_state: "fmi2FreeFMUstate",
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize",
    serialize_fmu_state: "fmi2SerializeFMUstate",
    deserialize_fmu_state: "fmi2DeSerializeFMUstate",
    fmu_state: "FMUstate",
    float_type: "Real",
    enumeration_type: "Enumeration (accessed as Integer)",
    instantiate_model_exchange: "fmi2Instantiate",
    set_time: "fmi2SetTime",
    set_continuous_states: "fmi2SetContinuousStates",
    get_continuous_states: "fmi2GetContinuousStates",
    get_derivatives: "fmi2GetDerivatives",
    get_event_indicators: "fmi2GetEventIndicators",
    get_nominals: "fmi2GetNominalsOfContinuousStates",
    completed_integrator_step: "fmi2CompletedIntegratorStep",
    enter_event_mode: "fmi2EnterEventMode",
    update_discrete_states: "fmi2NewDiscreteStates",
    enter_continuous_time_mode: "fmi2EnterContinuousTimeMode",
    get_directional_derivative: "fmi2GetDirectionalDerivative",
    get_adjoint_derivative: "fmi2GetAdjointDerivative (FMI 3 only)",
    get_number_of_continuous_states: "numberOfContinuousStates (FMI 3 only)",
    get_number_of_event_indicators: "numberOfEventIndicators (FMI 3 only)",
};

impl Version {
    pub fn names(self) -> &'static Names {
        match self {
            Self::Fmi2 => &FMI2_NAMES,
            Self::Fmi3 => &FMI3_NAMES,
        }
    }

    /// Where an error leads: FMI 3 to Terminated (2.3.1), FMI 2 to its error state (4.2.4).
    fn after_error(self) -> State {
        match self {
            Self::Fmi2 => State::Error,
            Self::Fmi3 => State::Terminated,
        }
    }

    /// Where a discarded step leaves the instance: FMI 3 in Step Mode ("the same state as
    /// before the call"), FMI 2 in stepFailed (4.2.4).
    fn after_discard(self) -> State {
        match self {
            Self::Fmi2 => State::StepFailed,
            Self::Fmi3 => State::StepMode,
        }
    }

    /// Where the getters are allowed: FMI 3 in every state of FMU State Settable, FMI 2
    /// from fmi2EnterInitializationMode on ("instantiated" has no fmi2Get*, 4.2.4).
    pub const fn get_allowed(self) -> u16 {
        match self {
            Self::Fmi2 => allowed::SETTABLE & !allowed::INSTANTIATED,
            Self::Fmi3 => allowed::SETTABLE,
        }
    }

    /// Where fmi3EnterEventMode is allowed: Continuous-Time Mode (3.2.1); FMI 2 also in
    /// Event Mode (3.2.3's table).
    const fn enter_event_mode_allowed(self) -> u16 {
        match self {
            Self::Fmi2 => allowed::EVENT | allowed::CONTINUOUS,
            Self::Fmi3 => allowed::CONTINUOUS,
        }
    }

    /// Where the nominals are: FMI 2 from instantiated on (3.2.3), FMI 3 with the other
    /// continuous-state getters.
    const fn nominals_allowed(self) -> u16 {
        match self {
            Self::Fmi2 => allowed::DERIVATIVES | allowed::INSTANTIATED,
            Self::Fmi3 => allowed::DERIVATIVES,
        }
    }

    /// A state read from a serialized FMU state, in this version's state machine: FMI 3
    /// has no stepFailed or error state of its own.
    fn admit(self, state: State) -> State {
        match (self, state) {
            (Self::Fmi3, State::StepFailed) => State::StepMode,
            (Self::Fmi3, State::Error) => State::Terminated,
            _ => state,
        }
    }
}

/// The states of the co-simulation and Model Exchange state machines this FMU can be in (no
/// configuration mode: it has no structural parameters or clocks; no asynchronous step for
/// FMI 2; Event Mode in Model Exchange only).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    /// FMI 3 Step Mode, FMI 2 stepComplete.
    StepMode,
    Terminated,
    /// After a fatal error: only freeing the instance is left.
    Broken,
    /// FMI 2 only: after fmi2DoStep returned fmi2Discard.
    StepFailed,
    /// FMI 2 only: after fmi2Error (FMI 3 goes to Terminated).
    Error,
    /// Model Exchange: Event Mode, FMI 2 eventMode.
    EventMode,
    /// Model Exchange: Continuous-Time Mode, FMI 2 continuousTimeMode.
    ContinuousTimeMode,
}

impl State {
    fn bit(self) -> u16 {
        match self {
            Self::Instantiated => allowed::INSTANTIATED,
            Self::InitializationMode => allowed::INITIALIZATION,
            Self::StepMode => allowed::STEP,
            Self::Terminated => allowed::TERMINATED,
            Self::Broken => 16,
            Self::StepFailed => allowed::STEP_FAILED,
            Self::Error => allowed::ERROR,
            Self::EventMode => allowed::EVENT,
            Self::ContinuousTimeMode => allowed::CONTINUOUS,
        }
    }

    /// The standard's name of the state.
    fn name(self, version: Version) -> &'static str {
        match (version, self) {
            (Version::Fmi3, Self::Instantiated) => "Instantiated",
            (Version::Fmi3, Self::InitializationMode) => "InitializationMode",
            (Version::Fmi3, Self::StepMode) => "StepMode",
            (Version::Fmi3, Self::Terminated) => "Terminated",
            (Version::Fmi3, Self::Broken) => "StartAndEnd (after fmi3Fatal)",
            (Version::Fmi2, Self::Instantiated) => "instantiated",
            (Version::Fmi2, Self::InitializationMode) => "initializationMode",
            (Version::Fmi2, Self::StepMode) => "stepComplete",
            (Version::Fmi2, Self::Terminated) => "terminated",
            (Version::Fmi2, Self::Broken) => "fatal (after fmi2Fatal)",
            (Version::Fmi3, Self::EventMode) => "EventMode",
            (Version::Fmi3, Self::ContinuousTimeMode) => "ContinuousTimeMode",
            (Version::Fmi2, Self::EventMode) => "eventMode",
            (Version::Fmi2, Self::ContinuousTimeMode) => "continuousTimeMode",
            (_, Self::StepFailed) => "stepFailed",
            (_, Self::Error) => "error",
        }
    }

    fn code(self) -> u8 {
        self.bit().trailing_zeros() as u8
    }

    fn from_code(code: u8) -> Option<Self> {
        [
            Self::Instantiated,
            Self::InitializationMode,
            Self::StepMode,
            Self::Terminated,
            Self::StepFailed,
            Self::Error,
            Self::EventMode,
            Self::ContinuousTimeMode,
        ]
        .into_iter()
        .find(|s| s.code() == code)
    }
}

/// Sets of states in which a function may be called. FMI 3 never reaches stepFailed or
/// error, so the sets that contain them mean the same in both versions.
pub mod allowed {
    pub const INSTANTIATED: u16 = 1;
    pub const INITIALIZATION: u16 = 2;
    pub const STEP: u16 = 4;
    pub const TERMINATED: u16 = 8;
    pub const STEP_FAILED: u16 = 32;
    pub const ERROR: u16 = 64;
    pub const EVENT: u16 = 128;
    pub const CONTINUOUS: u16 = 256;
    /// Every state but after a fatal error: FMI 3's "FMU state settable" super state, the
    /// FMI 2 states of fmi2SetFMUstate, fmi2Reset and fmi2SetDebugLogging.
    pub const SETTABLE: u16 = INSTANTIATED
        | INITIALIZATION
        | STEP
        | TERMINATED
        | STEP_FAILED
        | ERROR
        | EVENT
        | CONTINUOUS;
    /// fmi3Get* (FMI 2: [`super::Version::get_allowed`]).
    pub const GET: u16 = SETTABLE;
    /// fmi3Set*, fmi2Set*: further restricted by each variable's causality and variability.
    pub const SET: u16 = INSTANTIATED | INITIALIZATION | STEP | EVENT | CONTINUOUS;
    /// fmi3Terminate (Step Mode; Event and Continuous-Time Mode, super state Initialized),
    /// fmi2Terminate (stepComplete, stepFailed; eventMode, continuousTimeMode).
    pub const TERMINATE: u16 = STEP | STEP_FAILED | EVENT | CONTINUOUS;
    /// fmi2Get*Status (stepComplete, stepFailed, terminated).
    pub const STATUS: u16 = STEP | STEP_FAILED | TERMINATED;
    /// The continuous states, their derivatives, the event indicators and the directional
    /// derivatives: FMI 3 in Initialization, Event, Continuous-Time Mode and Terminated
    /// (2.3.4–2.3.6, 3.2.1), in co-simulation in Step Mode too; FMI 2 also in error
    /// (3.2.3's table, 4.2.4's for fmi2GetDirectionalDerivative, condition 7).
    pub const DERIVATIVES: u16 =
        INITIALIZATION | STEP | STEP_FAILED | EVENT | CONTINUOUS | TERMINATED | ERROR;
    /// fmi3GetNumberOfContinuousStates, fmi3GetNumberOfEventIndicators (2.3.2, 2.3.5).
    pub const NUMBER_OF: u16 = INSTANTIATED | EVENT;
}

/// A message sink provided by the importer (see [`super::export`], [`super::export2`]).
pub trait Sink: 'static {
    /// The FMI version of the importer's callbacks.
    const VERSION: Version;

    fn emit(&self, status: Status, category: &str, instance: &str, message: &str);
}

/// Which log categories are on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Filter([bool; LOG_CATEGORIES.len()]);

impl Filter {
    fn new(logging_on: bool) -> Self {
        // Warnings, discards, errors and fatal errors are reported unless switched off;
        // events and the trace of every call only when logging is on.
        Self([logging_on, true, true, true, true, logging_on])
    }

    fn index(category: Category) -> usize {
        match category {
            Category::Events => 0,
            Category::Warning => 1,
            Category::Discard => 2,
            Category::Error => 3,
            Category::Fatal => 4,
        }
    }

    /// logAll, the trace of every call.
    const ALL: usize = 5;

    fn enabled(&self, category: Category) -> bool {
        self.0[Self::index(category)] || self.0[Self::ALL]
    }
}

/// A Float64 variable's [min, max], unbounded where it declares none.
fn range(v: &Variable) -> (f64, f64) {
    (
        v.min().unwrap_or(f64::NEG_INFINITY),
        v.max().unwrap_or(f64::INFINITY),
    )
}

/// A saved FMU state: the model and the instance's own variables.
#[derive(Debug, Clone)]
pub struct SavedState<M> {
    model: M,
    state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    initialized: bool,
}

/// Header of a serialized FMU state.
const MAGIC: &[u8; 8] = b"FOREARM\0";
/// Version of the serialized format; a blob of another version is rejected. Version 2: the
/// controller's state holds the parameters of its design too. Both FMI versions write and
/// read it (the FMI 2 states stepFailed and error have codes of their own).
const FORMAT_VERSION: u8 = 2;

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
        let expected = M::description().instantiation_token;
        let function = match interface {
            Interface::CoSimulation => n.instantiate,
            Interface::ModelExchange => n.instantiate_model_exchange,
        };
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

    /// The variable's type, for messages.
    fn kind_name(&self, kind: &Kind) -> &'static str {
        match kind {
            Kind::Float64 { .. } => self.names().float_type,
            Kind::Enumeration { .. } => self.names().enumeration_type,
        }
    }

    fn status_of(category: Category) -> Status {
        match category {
            Category::Events => Status::Ok,
            Category::Warning => Status::Warning,
            Category::Discard => Status::Discard,
            Category::Error => Status::Error,
            Category::Fatal => Status::Fatal,
        }
    }

    fn category_name(category: Category) -> &'static str {
        LOG_CATEGORIES[Filter::index(category)].0
    }

    /// A line of the call trace (category logAll).
    fn trace(&self, message: fmt::Arguments) {
        if self.filter.0[Filter::ALL] {
            self.sink
                .emit(Status::Ok, "logAll", &self.name, &message.to_string());
        }
    }

    /// Reports an error: logged, and the instance goes to the state the standard says
    /// (FMI 3: Terminated; FMI 2: error). After a fatal error nothing is allowed any more:
    /// every error is fatal.
    pub fn error(&mut self, message: impl fmt::Display) -> Status {
        if self.state == State::Broken {
            self.log(Category::Fatal, &message.to_string());
            return Status::Fatal;
        }
        self.log(Category::Error, &message.to_string());
        self.state = S::VERSION.after_error();
        Status::Error
    }

    /// Reports a fatal error: after it only freeing the instance is allowed.
    pub fn fatal(&mut self, message: impl fmt::Display) -> Status {
        self.log(Category::Fatal, &message.to_string());
        self.state = State::Broken;
        Status::Fatal
    }

    /// Fails unless the current state is in `allowed`.
    pub fn check(&mut self, function: &str, allowed: u16) -> Result<(), Status> {
        self.trace(format_args!("{function}"));
        if self.state.bit() & allowed != 0 {
            return Ok(());
        }
        Err(self.error(format!(
            "{function}: illegal call sequence: not allowed in state {}",
            self.state_name()
        )))
    }

    /// A function this FMU provides in no state; `reason` says why (a capability flag or
    /// the interface type it belongs to).
    pub fn unsupported(&mut self, function: &str, reason: &str) -> Status {
        self.trace(format_args!("{function}"));
        self.error(format!(
            "{function}: not provided by this co-simulation FMU ({reason}); called in state {}",
            self.state_name()
        ))
    }

    /// fmi3SetDebugLogging, fmi2SetDebugLogging; `categories` empty: all of them.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status {
        if categories.is_empty() {
            self.filter = Filter([logging_on; LOG_CATEGORIES.len()]);
            return Status::Ok;
        }
        for name in categories {
            match LOG_CATEGORIES.iter().position(|(c, _)| c == name) {
                Some(k) => self.filter.0[k] = logging_on,
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(c, _)| *c).collect();
                    return self.error(format!(
                        "{}: unknown log category {name:?}; the categories are {}",
                        self.names().set_debug_logging,
                        known.join(", ")
                    ));
                }
            }
        }
        Status::Ok
    }

    /// Checks and keeps the experiment's times (the arguments of fmi3EnterInitializationMode
    /// and of fmi2SetupExperiment).
    fn experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Status> {
        let function = self.names().setup_experiment;
        if !start_time.is_finite() {
            return Err(self.error(format!(
                "{function}: startTime = {start_time} is not finite"
            )));
        }
        if let Some(stop) = stop_time
            && (stop.is_nan() || stop < start_time)
        {
            return Err(self.error(format!(
                "{function}: stopTime = {stop} must be a number not before startTime = \
                 {start_time}"
            )));
        }
        if let Some(tolerance) = tolerance {
            // The FMU's own rtol and atol parameters govern its integrator.
            self.trace(format_args!("tolerance {tolerance} noted; rtol/atol apply"));
        }
        self.start_time = start_time;
        self.stop_time = stop_time;
        self.time = start_time;
        Ok(())
    }

    /// Initialization Mode at the experiment's start time.
    fn begin_initialization(&mut self) -> Status {
        self.initialized = false;
        self.state = State::InitializationMode;
        Status::Ok
    }

    /// fmi3EnterInitializationMode: the experiment and Initialization Mode in one call.
    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        let function = self.names().enter_initialization_mode;
        if let Err(status) = self.check(function, allowed::INSTANTIATED) {
            return status;
        }
        match self.experiment(tolerance, start_time, stop_time) {
            Ok(()) => self.begin_initialization(),
            Err(status) => status,
        }
    }

    /// fmi2SetupExperiment: the experiment, for fmi2EnterInitializationMode. Without it the
    /// experiment starts at 0 s and has no stop time.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        let function = self.names().setup_experiment;
        if let Err(status) = self.check(function, allowed::INSTANTIATED) {
            return status;
        }
        match self.experiment(tolerance, start_time, stop_time) {
            Ok(()) => Status::Ok,
            Err(status) => status,
        }
    }

    /// fmi2EnterInitializationMode: Initialization Mode for the experiment set up.
    pub fn enter_set_up_initialization_mode(&mut self) -> Status {
        let function = self.names().enter_initialization_mode;
        match self.check(function, allowed::INSTANTIATED) {
            Ok(()) => self.begin_initialization(),
            Err(status) => status,
        }
    }

    /// Computes the initial state if a parameter changed since the last time.
    fn ensure_initialized(&mut self, function: &str) -> Result<(), Status> {
        if self.initialized {
            return Ok(());
        }
        let buffer = Buffer::default();
        let result = self.model.initialize(self.start_time, &buffer);
        self.flush(buffer);
        match result {
            Ok(()) => {
                self.initialized = true;
                Ok(())
            }
            Err(message) => Err(self.error(format!("{function}: {message}"))),
        }
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        let function = self.names().exit_initialization_mode;
        if let Err(status) = self.check(function, allowed::INITIALIZATION) {
            return status;
        }
        self.initialized = false;
        if let Err(status) = self.ensure_initialized(function) {
            return status;
        }
        if self.interface == Interface::ModelExchange {
            let (buffer, start) = (Buffer::default(), self.start_time);
            let result = self.continuous().start(start, &buffer);
            self.flush(buffer);
            if let Err(message) = result {
                return self.error(format!("{function}: {message}"));
            }
            // 3.2.1, 2.3.5: Model Exchange goes on in Event Mode.
            self.state = State::EventMode;
        } else {
            self.state = State::StepMode;
        }
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        match self.check(self.names().terminate, allowed::TERMINATE) {
            Ok(()) => {
                self.state = State::Terminated;
                Status::Ok
            }
            Err(status) => status,
        }
    }

    pub fn reset(&mut self) -> Status {
        if let Err(status) = self.check(self.names().reset, allowed::SETTABLE) {
            return status;
        }
        self.model = M::new();
        self.state = State::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.initialized = true;
        self.log(Category::Events, "reset to the start values");
        Status::Ok
    }

    /// The variable `vr`, if it is of the kind `float` (Float64) or not (Enumeration).
    fn variable(
        &mut self,
        function: &str,
        vr: u32,
        float: bool,
    ) -> Result<&'static Variable, Status> {
        let Some(v) = M::description().variable(vr) else {
            return Err(self.error(format!("{function}: no variable has value reference {vr}")));
        };
        let is_float = matches!(v.kind, Kind::Float64 { .. });
        if is_float != float {
            return Err(self.error(format!(
                "{function}: {} (value reference {vr}) is of type {}",
                v.name,
                self.kind_name(&v.kind)
            )));
        }
        Ok(v)
    }

    fn check_counts(
        &mut self,
        function: &str,
        n_vrs: usize,
        n_values: usize,
    ) -> Result<(), Status> {
        if n_vrs == n_values {
            Ok(())
        } else {
            Err(self.error(format!(
                "{function}: nValues = {n_values} but the {n_vrs} value references name {n_vrs} \
                 scalar values"
            )))
        }
    }

    /// Whether `v` may be set in the current state (FMI 3.0, 2.2.6; FMI 2.0, 2.2.7 and the
    /// footnotes of 4.2.4). Inputs are accepted in every state that allows setting, in
    /// FMI 2 too: 4.2.4's footnote 1 keeps them out of "instantiated", but an input set
    /// there only acts from the start, FMI 3 and the Reference-FMUs accept it, and fmpy's
    /// simulate_fmu sets input start values there.
    fn settable(&mut self, function: &str, v: &Variable) -> Result<(), Status> {
        let ok = match (v.causality, v.variability) {
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, Variability::Fixed) => {
                matches!(self.state, State::Instantiated | State::InitializationMode)
            }
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let what: Cow<str> = match v.causality {
            Causality::Parameter => format!(
                "a fixed parameter, settable before {} only",
                self.names().exit_initialization_mode
            )
            .into(),
            Causality::Input => unreachable!("inputs are settable"),
            Causality::Independent => "the independent variable".into(),
            Causality::CalculatedParameter => "a calculated parameter".into(),
            Causality::Output => "an output".into(),
            Causality::Local => "a local variable".into(),
        };
        Err(self.error(format!(
            "{function}: {} cannot be set in state {}: it is {what}",
            v.name,
            self.state_name()
        )))
    }

    /// The state check of a getter; in initialisation mode, values computed from the
    /// parameters (outputs, calculated parameters) are brought up to date first. FMI 2.0
    /// (4.2.4, footnote 2) allows only those there: outputs and initial unknowns.
    fn before_get(&mut self, function: &str, vrs: &[u32]) -> Result<(), Status> {
        self.check(function, S::VERSION.get_allowed())?;
        if self.state != State::InitializationMode {
            return Ok(());
        }
        let variables = vrs.iter().filter_map(|&vr| M::description().variable(vr));
        let initial_unknown = |v: &Variable| {
            matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            ) || M::description()
                .initial_unknowns
                .iter()
                .any(|(vr, _)| *vr == v.value_reference)
        };
        if S::VERSION == Version::Fmi2
            && let Some(v) = variables.clone().find(|v| !initial_unknown(v))
        {
            return Err(self.error(format!(
                "{function}: {} cannot be read in state {}: FMI 2.0 allows only outputs and \
                 initial unknowns there",
                v.name,
                self.state_name()
            )));
        }
        let mut computed = variables.map(|v| v.causality);
        if computed.any(|c| !matches!(c, Causality::Parameter | Causality::Input)) {
            self.ensure_initialized(function)?;
        }
        Ok(())
    }

    pub fn get_float64(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        let f = self.names().get_float;
        if let Err(status) = self.before_get(f, vrs) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = match self.variable(f, vr, true) {
                // The instance keeps the time (the experiment, the steps).
                Ok(v) if v.causality == Causality::Independent => self.time,
                Ok(_) => self.model.float64(vr),
                Err(status) => return status,
            };
        }
        Status::Ok
    }

    pub fn get_int64(&mut self, vrs: &[u32], values: &mut [i64]) -> Status {
        let f = self.names().get_enumeration;
        if let Err(status) = self.before_get(f, vrs) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            if let Err(status) = self.variable(f, vr, false) {
                return status;
            }
            *value = self.model.int64(vr);
        }
        Status::Ok
    }

    /// fmi3SetFloat64, fmi2SetReal: every value is checked before any is applied.
    /// Non-finite values and parameters outside their range are errors; inputs outside
    /// theirs are clamped with a warning.
    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        let f = self.names().set_float;
        if let Err(status) = self.check(f, allowed::SET) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        // Every value is checked before any is set, so that a refused call changes nothing and
        // warns of nothing; the second pass finds again what the first checked (no allocation
        // per call) and clamps the inputs.
        let mut status = Status::Ok;
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = match self.variable(f, vr, true) {
                Ok(v) => v,
                Err(status) => return status,
            };
            if let Err(status) = self.settable(f, v) {
                return status;
            }
            if !value.is_finite() {
                return self.error(format!("{f}: {} = {value} is not finite", v.name));
            }
            let (min, max) = range(v);
            if !(min..=max).contains(&value) && v.causality != Causality::Input {
                return self.error(format!(
                    "{f}: {} = {value} is outside its range [{min}, {max}]",
                    v.name
                ));
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = M::description().variable(vr).expect("checked above");
            let (min, max) = range(v);
            let clamped = value.clamp(min, max);
            if clamped != value {
                self.log(
                    Category::Warning,
                    &format!(
                        "{f}: {} = {value} is outside its range [{min}, {max}]: clamped to {clamped}",
                        v.name
                    ),
                );
                status = Status::Warning;
            }
            self.model.set_float64(vr, clamped);
            if v.causality != Causality::Input {
                self.initialized = false;
            }
        }
        status
    }

    /// fmi3SetInt64, fmi2SetInteger: Enumeration values, each an item of its type.
    pub fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> Status {
        let f = self.names().set_enumeration;
        if let Err(status) = self.check(f, allowed::SET) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = match self.variable(f, vr, false) {
                Ok(v) => v,
                Err(status) => return status,
            };
            if let Err(status) = self.settable(f, v) {
                return status;
            }
            let Kind::Enumeration { declared_type, .. } = v.kind else {
                unreachable!("checked above");
            };
            if declared_type.name_of(value).is_none() {
                let items: Vec<String> = declared_type
                    .items
                    .iter()
                    .enumerate()
                    .map(|(k, (item, _))| format!("{} = {item}", k + 1))
                    .collect();
                return self.error(format!(
                    "{f}: {} = {value} is not an item of {} ({})",
                    v.name,
                    declared_type.name,
                    items.join(", ")
                ));
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.model.set_int64(vr, value);
        }
        self.initialized = false;
        Status::Ok
    }

    /// A doStep from `t` over `h`; returns the status and lastSuccessfulTime. An
    /// integration failure is a discard with the model as it was before the call.
    pub fn do_step(&mut self, t: f64, h: f64) -> (Status, f64) {
        let f = self.names().do_step;
        if let Err(status) = self.check(f, allowed::STEP) {
            return (status, self.time);
        }
        if !t.is_finite() || !h.is_finite() || h <= 0.0 {
            let status = self.error(format!(
                "{f}: currentCommunicationPoint = {t}, communicationStepSize = {h}: the step \
                 must be finite and positive"
            ));
            return (status, self.time);
        }
        let tolerance = 1e-9 * self.time.abs().max(1.0);
        if (t - self.time).abs() > tolerance {
            let status = self.error(format!(
                "{f}: currentCommunicationPoint = {t} s does not match the instance's time {} s",
                self.time
            ));
            return (status, self.time);
        }
        // The master's own clock sets the end, so that no rounding drift accumulates.
        let target = t + h;
        if let Some(stop) = self.stop_time
            && target > stop + 1e-9 * stop.abs().max(1.0)
        {
            let status = self.error(format!(
                "{f}: the step to {target} s passes the stopTime {stop} s"
            ));
            return (status, self.time);
        }
        let buffer = Buffer::default();
        let result = self.model.step(target, &buffer);
        self.flush(buffer);
        match result {
            Ok(()) => {
                self.time = target;
                (Status::Ok, target)
            }
            Err(failure) => {
                self.state = S::VERSION.after_discard();
                self.log(
                    Category::Discard,
                    &format!(
                        "{f}: the step from {t} s to {target} s was discarded: {}; the state stays \
                         at {t} s",
                        failure.0
                    ),
                );
                (Status::Discard, self.time)
            }
        }
    }

    /// The instance's time: where the last completed step ended (fmi2LastSuccessfulTime).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// A request this FMU has no answer to: logged, a discard, the state unchanged.
    pub fn discard(&mut self, message: impl fmt::Display) -> Status {
        self.log(Category::Discard, &message.to_string());
        Status::Discard
    }

    /// A copy of the current state for fmi3GetFMUState, fmi2GetFMUstate.
    pub fn save(&mut self) -> Result<SavedState<M>, Status> {
        self.check(self.names().get_fmu_state, allowed::SETTABLE)?;
        Ok(SavedState {
            model: self.model.clone(),
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            initialized: self.initialized,
        })
    }

    /// fmi3SetFMUState, fmi2SetFMUstate. A state of the other interface's state machine
    /// (Step Mode; Event or Continuous-Time Mode) is refused.
    pub fn restore(&mut self, saved: &SavedState<M>) -> Status {
        let f = self.names().set_fmu_state;
        if let Err(status) = self.check(f, allowed::SETTABLE) {
            return status;
        }
        let model_exchange = matches!(saved.state, State::EventMode | State::ContinuousTimeMode);
        let co_simulation = matches!(saved.state, State::StepMode | State::StepFailed);
        let foreign = match self.interface {
            Interface::CoSimulation => model_exchange,
            Interface::ModelExchange => co_simulation,
        };
        if foreign {
            return self.error(format!(
                "{f}: the state was saved in {} by an instance of the other interface \
                 (co-simulation or Model Exchange)",
                saved.state.name(S::VERSION)
            ));
        }
        self.model = saved.model.clone();
        self.state = saved.state;
        self.time = saved.time;
        self.start_time = saved.start_time;
        self.stop_time = saved.stop_time;
        self.initialized = saved.initialized;
        Status::Ok
    }

    /// The serialized form of a saved state: header, payload, CRC-32.
    pub fn serialize(&mut self, saved: &SavedState<M>) -> Result<Vec<u8>, Status> {
        self.check(self.names().serialize_fmu_state, allowed::SETTABLE)?;
        let mut payload = Vec::new();
        saved.model.encode(&mut payload);
        let mut out = Vec::with_capacity(payload.len() + 128);
        out.extend_from_slice(MAGIC);
        let mut w = Writer(&mut out);
        w.u8(FORMAT_VERSION)
            .bytes(M::description().instantiation_token.as_bytes())
            .u8(saved.state.code())
            .u8(u8::from(saved.initialized))
            .f64(saved.time)
            .f64(saved.start_time)
            .f64(saved.stop_time.unwrap_or(f64::NAN))
            .bytes(&payload);
        let checksum = crc32fast::hash(&out);
        Writer(&mut out).u32(checksum);
        Ok(out)
    }

    /// Reads a serialized state, of either FMI version; a truncated, corrupted or foreign
    /// blob is an error.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<SavedState<M>, Status> {
        let f = self.names().deserialize_fmu_state;
        self.check(f, allowed::SETTABLE)?;
        match Self::parse(bytes) {
            Ok(saved) => Ok(SavedState {
                state: S::VERSION.admit(saved.state),
                ..saved
            }),
            Err(reason) => {
                Err(self.error(format!("{f}: rejected {} bytes: {reason}", bytes.len())))
            }
        }
    }

    fn parse(bytes: &[u8]) -> Result<SavedState<M>, String> {
        if bytes.len() < MAGIC.len() + 4 || &bytes[..MAGIC.len()] != MAGIC {
            return Err("not a state of this project's FMUs (no header)".into());
        }
        let (body, tail) = bytes.split_at(bytes.len() - 4);
        let stored = u32::from_le_bytes(tail.try_into().expect("4 bytes"));
        if crc32fast::hash(body) != stored {
            return Err("the checksum does not match: the data is corrupted".into());
        }
        let malformed = |e: crate::codec::Malformed| e.0.to_string();
        let mut r = Reader::new(&body[MAGIC.len()..]);
        let version = r.u8().map_err(malformed)?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "format version {version}, this FMU reads version {FORMAT_VERSION}"
            ));
        }
        let token = r.bytes().map_err(malformed)?;
        let expected = M::description().instantiation_token;
        if token != expected.as_bytes() {
            return Err(format!(
                "it belongs to another FMU (instantiation token {:?}, expected {expected:?})",
                String::from_utf8_lossy(token)
            ));
        }
        let state = State::from_code(r.u8().map_err(malformed)?).ok_or("unknown FMI state")?;
        let initialized = match r.u8().map_err(malformed)? {
            0 => false,
            1 => true,
            _ => return Err("malformed flag".into()),
        };
        let time = r.f64().map_err(malformed)?;
        let start_time = r.f64().map_err(malformed)?;
        let stop = r.f64().map_err(malformed)?;
        // An intact checksum does not make the times possible (a foreign or crafted writer).
        if !(time.is_finite() && start_time.is_finite()) || time < start_time {
            return Err(format!(
                "time = {time} s, startTime = {start_time} s: both must be finite, time not \
                 before startTime"
            ));
        }
        // NaN stands for no stop time; +∞ is a stop time fmi3EnterInitializationMode accepts.
        if stop < start_time {
            return Err(format!(
                "stopTime = {stop} s is before startTime = {start_time} s"
            ));
        }
        let model = M::decode(r.bytes().map_err(malformed)?, initialized)?;
        r.finish().map_err(malformed)?;
        Ok(SavedState {
            model,
            state,
            time,
            start_time,
            stop_time: (!stop.is_nan()).then_some(stop),
            initialized,
        })
    }
}

/// Model Exchange (FMI 3.0 chapter 3, FMI 2.0 chapter 3) and the directional and adjoint
/// derivatives of both interfaces.
impl<M: Model, S: Sink> Instance<M, S> {
    /// The model's continuous view; the description promised one (checked at instantiation
    /// for Model Exchange, by the derivative functions for co-simulation).
    fn continuous(&mut self) -> &mut dyn super::Continuous {
        self.model
            .continuous()
            .expect("a model with a ModelExchange description has a continuous view")
    }

    /// The number of continuous states and event indicators of the description.
    fn sizes() -> (usize, usize) {
        M::description().model_exchange.map_or((0, 0), |me| {
            (me.derivatives.len(), me.event_indicators.len())
        })
    }

    /// The state check of a Model Exchange function: Model Exchange instances only, in the
    /// states `allowed`.
    fn check_exchange(&mut self, function: &str, allowed: u16) -> Result<(), Status> {
        if self.interface != Interface::ModelExchange {
            self.trace(format_args!("{function}"));
            return Err(self.error(format!(
                "{function}: a Model Exchange function, called on a co-simulation instance \
                 (in state {})",
                self.state_name()
            )));
        }
        self.check(function, allowed)
    }

    /// Checks that the importer's array has the size the description gives.
    fn check_size(
        &mut self,
        function: &str,
        argument: &str,
        n: usize,
        expected: usize,
    ) -> Result<(), Status> {
        if n == expected {
            Ok(())
        } else {
            Err(self.error(format!(
                "{function}: {argument} = {n}, but this FMU has {expected}"
            )))
        }
    }

    /// fmi3GetNumberOfContinuousStates.
    pub fn number_of_continuous_states(&mut self) -> Result<usize, Status> {
        let f = self.names().get_number_of_continuous_states;
        self.check_exchange(f, allowed::NUMBER_OF)?;
        Ok(Self::sizes().0)
    }

    /// fmi3GetNumberOfEventIndicators.
    pub fn number_of_event_indicators(&mut self) -> Result<usize, Status> {
        let f = self.names().get_number_of_event_indicators;
        self.check_exchange(f, allowed::NUMBER_OF)?;
        Ok(Self::sizes().1)
    }

    /// fmi3SetTime, fmi2SetTime (Continuous-Time Mode).
    pub fn set_time(&mut self, time: f64) -> Status {
        let f = self.names().set_time;
        if let Err(status) = self.check_exchange(f, allowed::CONTINUOUS) {
            return status;
        }
        if !time.is_finite() {
            return self.error(format!("{f}: time = {time} is not finite"));
        }
        self.time = time;
        self.continuous().set_time(time);
        Status::Ok
    }

    /// fmi3SetContinuousStates, fmi2SetContinuousStates: every value finite, else an error
    /// naming the state, and in the model's domain, else a discard naming it (a smaller step
    /// may still succeed); nothing is applied then.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        let f = self.names().set_continuous_states;
        if let Err(status) = self.check_exchange(f, allowed::CONTINUOUS) {
            return status;
        }
        if let Err(status) = self.check_size(f, "nContinuousStates", x.len(), Self::sizes().0) {
            return status;
        }
        let names = self.continuous().state_names();
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let advice = self.continuous().solver_advice();
            return self.error(format!(
                "{f}: {} (continuous state {k}) = {} is not finite, so the importer's solver has \
                 diverged; nothing is applied. {advice}",
                names[k], x[k]
            ));
        }
        // Outside the domain a smaller step may still succeed: a discard, as FMI recommends.
        if let Some(reason) = self.continuous().domain_error(x) {
            return self.discard(format!("{f}: {reason}; nothing is applied"));
        }
        let time = self.time;
        self.continuous().set_states(time, x);
        Status::Ok
    }

    /// The common part of the getters of continuous-state vectors: state, interface and
    /// size checks, initialisation in Initialization Mode, then `read`.
    fn read_vector(
        &mut self,
        function: &str,
        allowed: u16,
        argument: &str,
        out: &mut [f64],
        expected: usize,
        read: fn(&dyn super::Continuous, &mut [f64]),
    ) -> Status {
        if let Err(status) = self.check_exchange(function, allowed) {
            return status;
        }
        if let Err(status) = self.check_size(function, argument, out.len(), expected) {
            return status;
        }
        if self.state == State::InitializationMode
            && let Err(status) = self.ensure_initialized(function)
        {
            return status;
        }
        read(self.continuous(), out);
        Status::Ok
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Status {
        let f = self.names().get_continuous_states;
        let n = Self::sizes().0;
        self.read_vector(
            f,
            allowed::DERIVATIVES,
            "nContinuousStates",
            out,
            n,
            |c, o| c.states(o),
        )
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Status {
        let f = self.names().get_derivatives;
        let n = Self::sizes().0;
        self.read_vector(
            f,
            allowed::DERIVATIVES,
            "nContinuousStates",
            out,
            n,
            |c, o| c.derivatives(o),
        )
    }

    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> Status {
        let f = self.names().get_event_indicators;
        let n = Self::sizes().1;
        self.read_vector(
            f,
            allowed::DERIVATIVES,
            "nEventIndicators",
            out,
            n,
            |c, o| c.event_indicators(o),
        )
    }

    /// The states' nominal sizes, the integrator's own (1 rad, 1 rad/s, Fo, vmax, 1).
    pub fn get_nominals(&mut self, out: &mut [f64]) -> Status {
        let f = self.names().get_nominals;
        let n = Self::sizes().0;
        let allowed = S::VERSION.nominals_allowed();
        self.read_vector(f, allowed, "nContinuousStates", out, n, |c, o| {
            c.nominals(o)
        })
    }

    /// fmi3CompletedIntegratorStep, fmi2CompletedIntegratorStep: the physiological limits
    /// are watched here; never an event or a termination.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), Status> {
        let f = self.names().completed_integrator_step;
        self.check_exchange(f, allowed::CONTINUOUS)?;
        let (buffer, time) = (Buffer::default(), self.time);
        self.continuous().completed_integrator_step(time, &buffer);
        self.flush(buffer);
        Ok((false, false))
    }

    /// fmi3EnterEventMode, fmi2EnterEventMode.
    pub fn enter_event_mode(&mut self) -> Status {
        let f = self.names().enter_event_mode;
        match self.check_exchange(f, S::VERSION.enter_event_mode_allowed()) {
            Ok(()) => {
                self.state = State::EventMode;
                Status::Ok
            }
            Err(status) => status,
        }
    }

    /// fmi3UpdateDiscreteStates, fmi2NewDiscreteStates: the tendon modes follow the state.
    /// No further iteration, no termination, no time event, and the states and nominals keep
    /// their values. Returns whether the importer must restart its solver: the right-hand
    /// side jumped (a tendon changed mode, an input was set to another value). That is
    /// reported as valuesOfContinuousStatesChanged, the flag on which importers such as
    /// fmusim restart; the values themselves are the same, so re-reading them is harmless.
    pub fn update_discrete_states(&mut self) -> Result<bool, Status> {
        let f = self.names().update_discrete_states;
        self.check_exchange(f, allowed::EVENT)?;
        let (buffer, time) = (Buffer::default(), self.time);
        let restart = self.continuous().update_discrete_states(time, &buffer);
        self.flush(buffer);
        Ok(restart)
    }

    /// fmi3EnterContinuousTimeMode, fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time_mode(&mut self) -> Status {
        let f = self.names().enter_continuous_time_mode;
        match self.check_exchange(f, allowed::EVENT) {
            Ok(()) => {
                self.state = State::ContinuousTimeMode;
                Status::Ok
            }
            Err(status) => status,
        }
    }

    /// The Jacobian ∂unknowns/∂knowns, row-major, after the state and argument checks of
    /// the derivative functions (`seed` and `sensitivity` sizes as `function` wants them).
    fn jacobian_for(
        &mut self,
        function: &str,
        unknowns: &[u32],
        knowns: &[u32],
        sizes: [(&str, usize, usize); 2],
    ) -> Result<Vec<f64>, Status> {
        self.check(function, allowed::DERIVATIVES)?;
        if M::description().model_exchange.is_none() {
            return Err(self.error(format!(
                "{function}: not provided by this FMU (providesDirectionalDerivative(s) = \
                 false); called in state {}",
                self.state_name()
            )));
        }
        for (argument, n, expected) in sizes {
            self.check_size(function, argument, n, expected)?;
        }
        if self.state == State::InitializationMode {
            self.ensure_initialized(function)?;
        }
        match self.continuous().jacobian(unknowns, knowns) {
            Ok(j) => Ok(j),
            Err(message) => Err(self.error(format!("{function}: {message}"))),
        }
    }

    /// fmi3GetDirectionalDerivative, fmi2GetDirectionalDerivative: sensitivity = J seed.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Status {
        let f = self.names().get_directional_derivative;
        let sizes = [
            ("nSeed", seed.len(), knowns.len()),
            ("nSensitivity", sensitivity.len(), unknowns.len()),
        ];
        let j = match self.jacobian_for(f, unknowns, knowns, sizes) {
            Ok(j) => j,
            Err(status) => return status,
        };
        for (i, value) in sensitivity.iter_mut().enumerate() {
            let row = &j[i * knowns.len()..(i + 1) * knowns.len()];
            *value = row.iter().zip(seed).map(|(a, b)| a * b).sum();
        }
        Status::Ok
    }

    /// fmi3GetAdjointDerivative: sensitivity = seedᵀ J, one value per known.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Status {
        let f = self.names().get_adjoint_derivative;
        let sizes = [
            ("nSeed", seed.len(), unknowns.len()),
            ("nSensitivity", sensitivity.len(), knowns.len()),
        ];
        let j = match self.jacobian_for(f, unknowns, knowns, sizes) {
            Ok(j) => j,
            Err(status) => return status,
        };
        for (k, value) in sensitivity.iter_mut().enumerate() {
            *value = (0..unknowns.len())
                .map(|i| seed[i] * j[i * knowns.len() + k])
                .sum();
        }
        Status::Ok
    }
}

impl<M: Model, S: Sink> Instance<M, S> {
    fn log(&self, category: Category, message: &str) {
        if self.filter.enabled(category) {
            self.sink.emit(
                Self::status_of(category),
                Self::category_name(category),
                &self.name,
                message,
            );
        }
    }
}

impl<M: Model, S: Sink> Instance<M, S> {
    /// Logs what a model call reported.
    fn flush(&self, buffer: Buffer) {
        for (category, message) in buffer.0.into_inner() {
            self.log(category, &message);
        }
    }
}

/// Collects a model's messages while the model is borrowed.
#[derive(Default)]
struct Buffer(RefCell<Vec<(Category, String)>>);

impl Log for Buffer {
    fn log(&self, category: Category, message: &str) {
        self.0.borrow_mut().push((category, message.to_owned()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::lqr::{self, LqrModel};
    use crate::fmi::plant::{self, PlantModel};
    use std::rc::Rc;

    type Messages = Rc<RefCell<Vec<(Status, String, String)>>>;

    /// Keeps every message; an FMI 3 importer, or an FMI 2 one for `FMI2 = true`.
    #[derive(Clone, Default)]
    struct Recording<const FMI2: bool>(Messages);

    type Recorder = Recording<false>;
    type Recorder2 = Recording<true>;

    impl<const FMI2: bool> Sink for Recording<FMI2> {
        const VERSION: Version = if FMI2 { Version::Fmi2 } else { Version::Fmi3 };

        fn emit(&self, status: Status, category: &str, instance: &str, message: &str) {
            self.0.borrow_mut().push((
                status,
                category.to_owned(),
                format!("{instance}: {message}"),
            ));
        }
    }

    fn instance() -> (Instance<PlantModel, Recorder>, Messages) {
        let recorder = Recorder::default();
        let messages = recorder.0.clone();
        let token = plant::DESCRIPTION.instantiation_token;
        let instance = Instance::new("test", token, false, recorder)
            .map_err(|(_, message)| message)
            .unwrap();
        (instance, messages)
    }

    fn last(messages: &Messages) -> String {
        messages
            .borrow()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    fn stepping() -> (Instance<PlantModel, Recorder>, Messages) {
        let (mut i, messages) = instance();
        assert_eq!(i.enter_initialization_mode(None, 0.0, None), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        (i, messages)
    }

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

    #[test]
    fn unsupported_functions_are_errors_naming_the_reason_and_the_state() {
        let (mut i, messages) = stepping();
        assert_eq!(
            i.unsupported("fmi3GetClock", "it has no Clock variables"),
            Status::Error
        );
        let message = last(&messages);
        assert!(
            message.contains("fmi3GetClock")
                && message.contains("no Clock variables")
                && message.contains("StepMode"),
            "{message}"
        );
        assert_eq!(i.state(), State::Terminated);
    }

    /// FMI 3.0, 2.3.1: after fmi3Fatal only fmi3FreeInstance is left; every other call
    /// returns fmi3Fatal again, logged, and the state stays.
    #[test]
    fn after_fatal_every_call_is_fatal() {
        let (mut i, messages) = stepping();
        let saved = i.save().unwrap();
        let bytes = i.serialize(&saved).unwrap();
        assert_eq!(i.fatal("fmi3DoStep: internal error: test"), Status::Fatal);
        let mut value = [0.0];
        let mut choice = [0];
        let statuses = [
            (
                "fmi3EnterInitializationMode",
                i.enter_initialization_mode(None, 0.0, None),
            ),
            ("fmi3ExitInitializationMode", i.exit_initialization_mode()),
            ("fmi3Terminate", i.terminate()),
            ("fmi3Reset", i.reset()),
            ("fmi3GetFloat64", i.get_float64(&[plant::ANGLE], &mut value)),
            ("fmi3SetFloat64", i.set_float64(&[plant::U1], &[0.5])),
            (
                "fmi3GetInt64",
                i.get_int64(&[plant::FORMULATION_VR], &mut choice),
            ),
            ("fmi3SetInt64", i.set_int64(&[plant::FORMULATION_VR], &[1])),
            ("fmi3DoStep", i.do_step(0.0, 1e-3).0),
            ("fmi3GetFMUState", i.save().err().unwrap_or(Status::Ok)),
            ("fmi3SetFMUState", i.restore(&saved)),
            (
                "fmi3SerializeFMUState",
                i.serialize(&saved).err().unwrap_or(Status::Ok),
            ),
            (
                "fmi3DeserializeFMUState",
                i.deserialize(&bytes).err().unwrap_or(Status::Ok),
            ),
            (
                "fmi3SetDebugLogging",
                i.check("fmi3SetDebugLogging", allowed::SETTABLE)
                    .err()
                    .unwrap_or(Status::Ok),
            ),
            (
                "fmi3GetClock",
                i.unsupported("fmi3GetClock", "it has no Clock variables"),
            ),
        ];
        for (function, status) in statuses {
            assert_eq!(status, Status::Fatal, "{function} after fmi3Fatal");
            let logged = messages.borrow().iter().any(|(s, _, m)| {
                *s == Status::Fatal && m.contains(function) && m.contains("after fmi3Fatal")
            });
            assert!(
                logged,
                "{function}: no fatal message naming it and the state"
            );
        }
        assert_eq!(i.state(), State::Broken);
    }

    #[test]
    fn the_independent_variable_reads_the_instance_time_on_both_fmus() {
        fn time_of<M: Model>(token: &str, time_vr: u32) {
            let mut i = Instance::<M, Recorder>::new("t", token, false, Recorder::default())
                .map_err(|(_, message)| message)
                .unwrap();
            let mut t = [f64::NAN];
            assert_eq!(i.enter_initialization_mode(None, 2.5, None), Status::Ok);
            assert_eq!(i.get_float64(&[time_vr], &mut t), Status::Ok);
            assert_eq!(t, [2.5], "the start time");
            assert_eq!(i.exit_initialization_mode(), Status::Ok);
            assert_eq!(i.do_step(2.5, 0.25).0, Status::Ok);
            assert_eq!(i.get_float64(&[time_vr], &mut t), Status::Ok);
            assert_eq!(t, [2.75], "the end of the step");
        }
        time_of::<PlantModel>(plant::DESCRIPTION.instantiation_token, plant::TIME);
        time_of::<LqrModel>(lqr::DESCRIPTION.instantiation_token, lqr::TIME);
    }

    #[test]
    fn an_illegal_call_is_an_error_that_terminates() {
        let (mut i, messages) = instance();
        assert_eq!(i.do_step(0.0, 1e-3).0, Status::Error);
        assert_eq!(i.state(), State::Terminated);
        let message = last(&messages);
        assert!(
            message.contains("fmi3DoStep: illegal call sequence"),
            "{message}"
        );
        assert!(message.contains("Instantiated"), "{message}");
        // Terminated: getters still work, stepping does not, reset does.
        let mut value = [0.0];
        assert_eq!(i.get_float64(&[plant::ANGLE], &mut value), Status::Ok);
        assert_eq!(i.terminate(), Status::Error);
        assert_eq!(i.reset(), Status::Ok);
        assert_eq!(i.state(), State::Instantiated);
    }

    #[test]
    fn after_reset_the_instance_behaves_like_a_new_one() {
        let (mut i, _) = stepping();
        i.set_float64(&[plant::U1], &[1.0]);
        for k in 0..100 {
            i.do_step(k as f64 * 1e-3, 1e-3);
        }
        assert_eq!(i.reset(), Status::Ok);
        let (fresh, _) = instance();
        let vrs: Vec<u32> = plant::VARIABLES
            .iter()
            .filter(|v| matches!(v.kind, Kind::Float64 { .. }))
            .map(|v| v.value_reference)
            .collect();
        let (mut a, mut b) = (vec![0.0; vrs.len()], vec![0.0; vrs.len()]);
        assert_eq!(i.get_float64(&vrs, &mut a), Status::Ok);
        let mut fresh = fresh;
        assert_eq!(fresh.get_float64(&vrs, &mut b), Status::Ok);
        assert_eq!(a, b);
    }

    #[test]
    fn values_are_checked_and_named_before_any_is_applied() {
        let (mut i, messages) = instance();
        let status = i.set_float64(&[plant::FOREARM_MASS, plant::GRAVITY], &[2.0, f64::NAN]);
        assert_eq!(status, Status::Error);
        assert!(
            last(&messages).contains("gravity = NaN"),
            "{}",
            last(&messages)
        );
        assert_eq!(
            i.model().float64(plant::FOREARM_MASS),
            1.43,
            "nothing was applied"
        );
        let (mut i, messages) = instance();
        assert_eq!(
            i.set_float64(&[plant::FOREARM_MASS], &[-1.0]),
            Status::Error
        );
        assert!(last(&messages).contains("forearm.mass = -1 is outside its range [0, 50]"));
        let (mut i, messages) = instance();
        assert_eq!(i.set_float64(&[plant::ANGLE], &[0.1]), Status::Error);
        assert!(
            last(&messages).contains("elbow.angle cannot be set"),
            "{}",
            last(&messages)
        );
        let (mut i, messages) = instance();
        assert_eq!(i.set_int64(&[plant::FORMULATION_VR], &[4]), Status::Error);
        assert!(last(&messages).contains("formulation = 4 is not an item of Formulation"));
        let (mut i, messages) = instance();
        assert_eq!(
            i.set_float64(&[plant::U1, plant::U2], &[0.5]),
            Status::Error
        );
        assert!(
            last(&messages).contains("nValues = 1"),
            "{}",
            last(&messages)
        );
        let (mut i, messages) = instance();
        assert_eq!(i.get_float64(&[9999], &mut [0.0]), Status::Error);
        assert!(last(&messages).contains("value reference 9999"));
    }

    #[test]
    fn inputs_out_of_range_are_clamped_with_a_warning() {
        let (mut i, messages) = stepping();
        assert_eq!(i.set_float64(&[plant::U1], &[1.5]), Status::Warning);
        assert!(last(&messages).contains("u1 = 1.5 is outside its range [0, 1]: clamped to 1"));
        assert_eq!(i.model().float64(plant::U1), 1.0);
    }

    #[test]
    fn a_refused_call_neither_sets_nor_warns() {
        // u1 would be clamped, but u2 = NaN refuses the call: nothing is set, and the log
        // holds the refusal alone, not a clamping that did not happen.
        let (mut i, messages) = stepping();
        let before = messages.borrow().len();
        assert_eq!(
            i.set_float64(&[plant::U1, plant::U2], &[1.5, f64::NAN]),
            Status::Error
        );
        let logged: Vec<String> = messages.borrow()[before..]
            .iter()
            .map(|(_, _, m)| m.clone())
            .collect();
        assert_eq!(logged.len(), 1, "{logged:?}");
        assert!(logged[0].contains("u2 = NaN is not finite"), "{logged:?}");
        assert_eq!(i.model().float64(plant::U1), 0.0);
    }

    #[test]
    fn fixed_parameters_are_fixed_once_stepping() {
        let (mut i, messages) = stepping();
        assert_eq!(i.set_float64(&[plant::HAND_MASS], &[5.0]), Status::Error);
        assert!(last(&messages).contains("hand_mass cannot be set in state StepMode"));
    }

    #[test]
    fn an_unusable_parameter_set_fails_initialisation_with_the_cores_message() {
        let (mut i, messages) = instance();
        assert_eq!(i.set_float64(&[plant::FOREARM_MASS], &[0.0]), Status::Ok);
        assert_eq!(i.enter_initialization_mode(None, 0.0, None), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Error);
        let message = last(&messages);
        assert!(
            message.contains("fmi3ExitInitializationMode: forearm.mass = 0"),
            "{message}"
        );
        assert_eq!(i.state(), State::Terminated);
    }

    #[test]
    fn in_initialization_mode_outputs_follow_the_parameters_and_parameters_stay_readable() {
        let (mut i, _) = instance();
        i.enter_initialization_mode(None, 0.0, None);
        assert_eq!(i.set_float64(&[plant::INITIAL], &[0.3]), Status::Ok);
        let mut angle = [0.0];
        assert_eq!(i.get_float64(&[plant::ANGLE], &mut angle), Status::Ok);
        assert_eq!(angle, [0.3], "the equilibrium at the new angle");
        assert_eq!(i.set_float64(&[plant::FOREARM_MASS], &[0.0]), Status::Ok);
        let mut mass = [1.0];
        assert_eq!(i.get_float64(&[plant::FOREARM_MASS], &mut mass), Status::Ok);
        assert_eq!(mass, [0.0]);
        assert_eq!(i.get_float64(&[plant::ANGLE], &mut angle), Status::Error);
    }

    #[test]
    fn do_step_checks_its_arguments() {
        let (mut i, messages) = stepping();
        assert_eq!(i.do_step(0.5, 1e-3).0, Status::Error);
        assert!(last(&messages).contains("does not match the instance's time 0 s"));
        for h in [0.0, -1.0, f64::NAN] {
            let (mut i, _) = stepping();
            assert_eq!(i.do_step(0.0, h).0, Status::Error);
        }
        let (mut i, _) = instance();
        i.enter_initialization_mode(None, 0.0, Some(0.01));
        i.exit_initialization_mode();
        assert_eq!(i.do_step(0.0, 0.02).0, Status::Error, "past the stop time");
    }

    #[test]
    fn a_failed_step_is_discarded_and_leaves_the_state() {
        let (mut i, messages) = instance();
        let masses = [plant::BICEPS_PARAMETERS, plant::TRICEPS_PARAMETERS];
        assert_eq!(i.set_float64(&masses, &[1e-6, 1e-6]), Status::Ok);
        assert_eq!(i.set_float64(&[plant::U1], &[1.0]), Status::Ok);
        i.enter_initialization_mode(None, 0.0, None);
        i.exit_initialization_mode();
        let mut before = [0.0; 2];
        i.get_float64(&[plant::ANGLE, plant::TENDON_FORCE], &mut before);
        let (status, reached) = i.do_step(0.0, 1.0);
        assert_eq!((status, reached), (Status::Discard, 0.0));
        assert!(last(&messages).contains("stiff"), "{}", last(&messages));
        assert_eq!(i.state(), State::StepMode);
        let mut after = [0.0; 2];
        i.get_float64(&[plant::ANGLE, plant::TENDON_FORCE], &mut after);
        assert_eq!(before, after);
    }

    #[test]
    fn a_blob_with_a_valid_checksum_but_a_refused_value_is_rejected() {
        // Found by fuzz/deserialize: a blob's CRC only shows it is intact, not that its
        // writer checked the values; u_min = NaN restored made fmi3GetFloat64(u1) panic.
        let recorder = Recorder::default();
        let messages = recorder.0.clone();
        let mut i: Instance<LqrModel, Recorder> = Instance::new(
            "test",
            lqr::DESCRIPTION.instantiation_token,
            false,
            recorder,
        )
        .map_err(|(_, message)| message)
        .unwrap();
        for (value, reason) in [
            (f64::NAN, "u_min = NaN is not finite"),
            (2.0, "u_min = 2 is outside its range [0, 1]"),
        ] {
            let mut saved = i.save().unwrap();
            saved.model.set_float64(lqr::U_MIN, value);
            let bytes = i.serialize(&saved).unwrap();
            assert!(i.deserialize(&bytes).is_err(), "u_min = {value} restored");
            assert!(last(&messages).contains(reason), "{}", last(&messages));
        }
    }

    #[test]
    fn a_blob_with_a_valid_checksum_but_impossible_times_is_rejected() {
        // With a NaN time fmi3DoStep would accept any communication point.
        let (mut i, messages) = stepping();
        let good = i.save().unwrap();
        let with = |edit: &dyn Fn(&mut SavedState<PlantModel>)| {
            let mut saved = good.clone();
            edit(&mut saved);
            saved
        };
        for (saved, reason) in [
            (with(&|s| s.time = f64::NAN), "time = NaN s"),
            (with(&|s| s.time = f64::INFINITY), "time = inf s"),
            (
                with(&|s| s.time = s.start_time - 1.0),
                "time not before startTime",
            ),
            (
                with(&|s| s.stop_time = Some(s.start_time - 1.0)),
                "is before startTime",
            ),
        ] {
            let bytes = i.serialize(&saved).unwrap();
            assert!(i.deserialize(&bytes).is_err(), "{reason}: accepted");
            assert!(last(&messages).contains(reason), "{}", last(&messages));
        }
        let endless = with(&|s| s.stop_time = Some(f64::INFINITY));
        let bytes = i.serialize(&endless).unwrap();
        assert!(
            i.deserialize(&bytes).is_ok(),
            "an infinite stop time is a stop time"
        );
    }

    #[test]
    fn serialized_states_round_trip_and_bad_blobs_are_rejected() {
        let (mut i, _) = stepping();
        i.set_float64(&[plant::U1], &[0.3]);
        for k in 0..50 {
            i.do_step(k as f64 * 1e-3, 1e-3);
        }
        let saved = i.save().unwrap();
        let bytes = i.serialize(&saved).unwrap();
        for k in 50..80 {
            i.do_step(k as f64 * 1e-3, 1e-3);
        }
        let mut end = [0.0];
        i.get_float64(&[plant::ANGLE], &mut end);
        let restored = i.deserialize(&bytes).unwrap();
        assert_eq!(i.restore(&restored), Status::Ok);
        for k in 50..80 {
            i.do_step(k as f64 * 1e-3, 1e-3);
        }
        let mut again = [0.0];
        i.get_float64(&[plant::ANGLE], &mut again);
        assert_eq!(end, again);
        let mut flipped = bytes.clone();
        flipped[bytes.len() / 2] ^= 0x10;
        for (blob, reason) in [
            (&bytes[..bytes.len() - 1], "checksum"),
            (&flipped[..], "checksum"),
            (&b"not a state at all"[..], "no header"),
            (&[][..], "no header"),
        ] {
            let (mut fresh, messages) = stepping();
            assert!(fresh.deserialize(blob).is_err());
            assert_eq!(fresh.state(), State::Terminated);
            assert!(last(&messages).contains(reason), "{}", last(&messages));
        }
        let mut foreign = bytes.clone();
        let token = plant::DESCRIPTION.instantiation_token.as_bytes();
        let at = foreign
            .windows(token.len())
            .position(|w| w == token)
            .unwrap();
        foreign[at + 1] = b'0';
        let body = foreign.len() - 4;
        let checksum = crc32fast::hash(&foreign[..body]).to_le_bytes();
        foreign[body..].copy_from_slice(&checksum);
        let (mut fresh, messages) = stepping();
        assert!(fresh.deserialize(&foreign).is_err());
        assert!(
            last(&messages).contains("belongs to another FMU"),
            "{}",
            last(&messages)
        );
    }

    #[test]
    fn log_categories_filter_messages() {
        let (mut i, messages) = instance();
        assert_eq!(i.set_debug_logging(true, &["logAll"]), Status::Ok);
        i.set_float64(&[plant::U1], &[0.2]);
        assert!(messages.borrow().iter().any(|m| m.1 == "logAll"));
        assert_eq!(i.set_debug_logging(false, &[]), Status::Ok);
        let count = messages.borrow().len();
        i.set_float64(&[plant::FOREARM_MASS], &[-1.0]);
        assert_eq!(messages.borrow().len(), count, "errors switched off too");
        let (mut i, messages) = instance();
        assert_eq!(i.set_debug_logging(true, &["logNonsense"]), Status::Error);
        assert!(last(&messages).contains("unknown log category \"logNonsense\""));
    }

    // --- FMI 2.0 ---------------------------------------------------------------------------

    fn instance2() -> (Instance<PlantModel, Recorder2>, Messages) {
        let recorder = Recorder2::default();
        let messages = recorder.0.clone();
        let token = plant::DESCRIPTION.instantiation_token;
        let instance = Instance::new("fmi2", token, false, recorder)
            .map_err(|(_, message)| message)
            .unwrap();
        (instance, messages)
    }

    /// An FMI 2 plant instance brought to `state` by the calls FMI 2.0 (4.2.4) leads
    /// through: stepComplete after one step, stepFailed after a discarded step, error after
    /// an illegal call.
    fn reach2(state: State) -> (Instance<PlantModel, Recorder2>, Messages) {
        let (mut i, messages) = instance2();
        if state == State::Instantiated {
            return (i, messages);
        }
        assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
        assert_eq!(i.enter_set_up_initialization_mode(), Status::Ok);
        if state == State::InitializationMode {
            return (i, messages);
        }
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        assert_eq!(i.do_step(0.0, 1e-3).0, Status::Ok);
        match state {
            State::StepMode => {}
            State::StepFailed => {
                assert_eq!(
                    i.set_float64(&[plant::EXTERNAL_MOMENT], &[1e300]),
                    Status::Ok
                );
                // A step the integrator cannot make (an absurd moment) is discarded.
                assert_eq!(i.do_step(1e-3, 1e-3).0, Status::Discard);
            }
            State::Terminated => assert_eq!(i.terminate(), Status::Ok),
            State::Error => assert_eq!(i.enter_set_up_initialization_mode(), Status::Error),
            _ => unreachable!("not an FMI 2 state of this FMU"),
        }
        assert_eq!(i.state(), state);
        (i, messages)
    }

    const FMI2_STATES: [State; 6] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepMode,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ];

    type Call2 = fn(&mut Instance<PlantModel, Recorder2>) -> Status;

    /// The rows of the FMI 2.0.4 co-simulation table (4.2.4) that the instance decides: the
    /// states a call is allowed in (footnotes 2, 3, 6, 7, 8 resolved for the variable
    /// used) and the state it leads to. Every other cell must be fmi2Error naming the
    /// function and the state, and lead to the error state.
    #[test]
    fn fmi2_calls_follow_the_standards_table() {
        use State::*;
        let all: &[State] = &FMI2_STATES;
        let rows: [(&str, Call2, &[State], Option<State>); 16] = [
            (
                "fmi2SetupExperiment",
                |i| i.setup_experiment(None, 0.0, None),
                &[Instantiated],
                None,
            ),
            (
                "fmi2EnterInitializationMode",
                |i| i.enter_set_up_initialization_mode(),
                &[Instantiated],
                Some(InitializationMode),
            ),
            (
                "fmi2ExitInitializationMode",
                |i| i.exit_initialization_mode(),
                &[InitializationMode],
                Some(StepMode),
            ),
            (
                "fmi2Terminate",
                |i| i.terminate(),
                &[StepMode, StepFailed],
                Some(Terminated),
            ),
            ("fmi2Reset", |i| i.reset(), all, Some(Instantiated)),
            // Footnote 2 (an output), 8 and 7: every state but instantiated.
            (
                "fmi2GetReal",
                |i| i.get_float64(&[plant::ANGLE], &mut [0.0]),
                &[InitializationMode, StepMode, StepFailed, Terminated, Error],
                None,
            ),
            // An Enumeration parameter: footnote 2 excludes it in initializationMode.
            (
                "fmi2GetInteger",
                |i| i.get_int64(&[plant::FORMULATION_VR], &mut [0]),
                &[StepMode, StepFailed, Terminated, Error],
                None,
            ),
            // Footnotes 3, 6: an input in initializationMode and stepComplete; footnote 1
            // excludes instantiated, where it is accepted beyond the standard (see settable).
            (
                "fmi2SetReal",
                |i| i.set_float64(&[plant::U1], &[0.5]),
                &[Instantiated, InitializationMode, StepMode],
                None,
            ),
            // A fixed parameter: initial = exact (1, 3), not tunable (6).
            (
                "fmi2SetReal",
                |i| i.set_float64(&[plant::HAND_MASS], &[1.0]),
                &[Instantiated, InitializationMode],
                None,
            ),
            (
                "fmi2SetInteger",
                |i| i.set_int64(&[plant::FORMULATION_VR], &[1]),
                &[Instantiated, InitializationMode],
                None,
            ),
            (
                "fmi2DoStep",
                |i| {
                    let t = i.time();
                    i.do_step(t, 1e-3).0
                },
                &[StepMode],
                None,
            ),
            (
                "fmi2GetFMUstate",
                |i| i.save().err().unwrap_or(Status::Ok),
                all,
                None,
            ),
            (
                "fmi2SetFMUstate",
                |i| {
                    let s = reach2(State::StepMode).0.save().unwrap();
                    i.restore(&s)
                },
                all,
                Some(StepMode),
            ),
            (
                "fmi2SerializeFMUstate",
                |i| {
                    let s = reach2(State::StepMode).0.save().unwrap();
                    i.serialize(&s).err().unwrap_or(Status::Ok)
                },
                all,
                None,
            ),
            (
                "fmi2DeSerializeFMUstate",
                |i| {
                    let mut source = reach2(State::StepMode).0;
                    let saved = source.save().unwrap();
                    let bytes = source.serialize(&saved).unwrap();
                    i.deserialize(&bytes).err().unwrap_or(Status::Ok)
                },
                all,
                None,
            ),
            (
                "fmi2SetDebugLogging",
                |i| {
                    i.check("fmi2SetDebugLogging", allowed::SETTABLE)
                        .err()
                        .unwrap_or(Status::Ok)
                },
                all,
                None,
            ),
        ];
        let mut failures = vec![];
        for (function, call, states, next) in rows {
            for state in FMI2_STATES {
                let (mut i, messages) = reach2(state);
                let status = call(&mut i);
                let allowed = states.contains(&state);
                let expected = if allowed { Status::Ok } else { Status::Error };
                let after = if allowed {
                    next.unwrap_or(state)
                } else {
                    Error
                };
                if status != expected || i.state() != after {
                    failures.push(format!(
                        "{function} in {state:?}: {status:?}, now {:?} (expected {expected:?}, {after:?})",
                        i.state()
                    ));
                }
                if !allowed {
                    let message = last(&messages);
                    let named =
                        message.contains(function) && message.contains(state.name(Version::Fmi2));
                    if !named {
                        failures.push(format!("{function} in {state:?}: message {message:?}"));
                    }
                }
            }
        }
        assert!(failures.is_empty(), "{}", failures.join("\n"));
    }

    #[test]
    fn fmi2_messages_use_fmi2_names() {
        let (mut i, messages) = instance2();
        assert_eq!(i.get_float64(&[plant::ANGLE], &mut [0.0]), Status::Error);
        assert!(
            last(&messages)
                .contains("fmi2GetReal: illegal call sequence: not allowed in state instantiated"),
            "{}",
            last(&messages)
        );
        let (mut i, messages) = instance2();
        assert_eq!(i.set_float64(&[plant::GRAVITY], &[f64::NAN]), Status::Error);
        assert!(last(&messages).contains("fmi2SetReal: gravity = NaN is not finite"));
        assert_eq!(i.state(), State::Error);
        let (mut i, messages) = instance2();
        assert_eq!(i.set_int64(&[plant::FORMULATION_VR], &[0]), Status::Error);
        assert!(last(&messages).contains("fmi2SetInteger: formulation = 0 is not an item"));
        let (mut i, messages) = reach2(State::StepMode);
        assert_eq!(
            i.get_float64(&[plant::FORMULATION_VR], &mut [0.0]),
            Status::Error
        );
        assert!(
            last(&messages).contains("is of type Enumeration (accessed as Integer)"),
            "{}",
            last(&messages)
        );
        let (mut i, messages) = instance2();
        assert_eq!(i.setup_experiment(None, 1.0, Some(0.5)), Status::Error);
        assert!(last(&messages).contains("fmi2SetupExperiment: stopTime = 0.5"));
    }

    #[test]
    fn fmi2_initialization_mode_reads_outputs_and_initial_unknowns_only() {
        let (mut i, messages) = reach2(State::InitializationMode);
        assert_eq!(i.set_float64(&[plant::U1], &[0.5]), Status::Ok);
        let mut value = [0.0; 2];
        assert_eq!(
            i.get_float64(&[plant::ANGLE, plant::HOLDING_U1], &mut value),
            Status::Ok
        );
        assert_eq!(
            i.get_float64(&[plant::ANGLE, plant::FOREARM_MASS], &mut value),
            Status::Error
        );
        assert!(
            last(&messages).contains("forearm.mass cannot be read in state initializationMode"),
            "{}",
            last(&messages)
        );
    }

    #[test]
    fn fmi2_start_time_comes_from_setup_experiment() {
        let (mut i, _) = instance2();
        assert_eq!(i.setup_experiment(Some(1e-6), 2.5, Some(3.0)), Status::Ok);
        assert_eq!(i.enter_set_up_initialization_mode(), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        let mut t = [f64::NAN];
        assert_eq!(i.get_float64(&[plant::TIME], &mut t), Status::Ok);
        assert_eq!(t, [2.5]);
        assert_eq!(
            i.do_step(0.0, 0.1).0,
            Status::Error,
            "the first step starts at startTime"
        );
        let (mut i, _) = instance2();
        i.setup_experiment(None, 2.5, Some(3.0));
        i.enter_set_up_initialization_mode();
        i.exit_initialization_mode();
        assert_eq!(i.do_step(2.5, 0.5), (Status::Ok, 3.0));
        assert_eq!(i.do_step(3.0, 0.1).0, Status::Error, "past stopTime");
    }

    /// stepFailed (4.2.4): values readable, fmi2DoStep not allowed; fmi2SetFMUstate of a
    /// state saved before the step returns to stepComplete, and the retry with a sane
    /// input succeeds.
    #[test]
    fn fmi2_a_discarded_step_leaves_step_failed_and_a_saved_state_recovers() {
        let (mut i, messages) = reach2(State::StepMode);
        let before = i.save().unwrap();
        assert_eq!(
            i.set_float64(&[plant::EXTERNAL_MOMENT], &[1e300]),
            Status::Ok
        );
        assert_eq!(i.do_step(1e-3, 1e-3), (Status::Discard, 1e-3));
        assert_eq!(i.state(), State::StepFailed);
        assert!(last(&messages).contains("fmi2DoStep: the step from 0.001 s"));
        assert_eq!(i.time(), 1e-3, "fmi2LastSuccessfulTime");
        let mut angle = [f64::NAN];
        assert_eq!(i.get_float64(&[plant::ANGLE], &mut angle), Status::Ok);
        assert!(angle[0].is_finite());
        assert_eq!(i.restore(&before), Status::Ok);
        assert_eq!(i.state(), State::StepMode);
        assert_eq!(i.do_step(1e-3, 1e-3), (Status::Ok, 2e-3));
    }

    /// The error state (4.2.4): readable for diagnosis, fmi2Terminate and fmi2DoStep
    /// refused, fmi2Reset and fmi2SetFMUstate the ways out.
    #[test]
    fn fmi2_after_an_error_only_reset_and_saved_states_lead_on() {
        let (mut i, _) = reach2(State::StepMode);
        let before = i.save().unwrap();
        assert_eq!(i.set_float64(&[plant::U1], &[f64::INFINITY]), Status::Error);
        assert_eq!(i.state(), State::Error);
        assert_eq!(i.get_float64(&[plant::ANGLE], &mut [0.0]), Status::Ok);
        assert_eq!(i.terminate(), Status::Error);
        assert_eq!(i.restore(&before), Status::Ok);
        assert_eq!(i.state(), State::StepMode);
        assert_eq!(i.do_step(1e-3, 1e-3).0, Status::Ok);
        assert_eq!(i.enter_set_up_initialization_mode(), Status::Error);
        assert_eq!(i.reset(), Status::Ok);
        assert_eq!(i.state(), State::Instantiated);
    }

    /// One core, one state format: a state serialized through either interface restores
    /// through the other and continues bit for bit; FMI 2's own states become the FMI 3
    /// states they correspond to.
    fn exchange<S: Sink + Default + Into<Messages> + Clone>() -> (Instance<PlantModel, S>, Messages)
    {
        let sink = S::default();
        let messages: Messages = sink.clone().into();
        let token = plant::DESCRIPTION.instantiation_token;
        let i = Instance::instantiate(Interface::ModelExchange, "me", token, false, sink)
            .map_err(|(_, message)| message)
            .unwrap();
        (i, messages)
    }

    impl<const FMI2: bool> From<Recording<FMI2>> for Messages {
        fn from(r: Recording<FMI2>) -> Self {
            r.0
        }
    }

    /// FMI 3.0, 3.2: Instantiated → Initialization Mode → Event Mode → Continuous-Time Mode
    /// and back; FMI 2.0's table (3.2.3) the same with eventMode and continuousTimeMode.
    #[test]
    fn model_exchange_follows_both_state_machines() {
        fn run<S: Sink + Default + Clone + Into<Messages>>(event: &str, continuous: &str) {
            let (mut i, messages) = exchange::<S>();
            let mut x = [0.0; 8];
            // Not yet: states are set in Continuous-Time Mode only.
            assert_eq!(i.set_continuous_states(&x), Status::Error);
            assert!(
                last(&messages).contains("not allowed in state"),
                "{}",
                last(&messages)
            );
            let (mut i, _) = exchange::<S>();
            if S::VERSION == Version::Fmi2 {
                assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
                assert_eq!(i.enter_set_up_initialization_mode(), Status::Ok);
            } else {
                assert_eq!(i.number_of_continuous_states(), Ok(8));
                assert_eq!(i.number_of_event_indicators(), Ok(2));
                assert_eq!(i.enter_initialization_mode(None, 0.0, None), Status::Ok);
            }
            assert_eq!(i.get_continuous_states(&mut x), Status::Ok);
            assert_eq!(i.exit_initialization_mode(), Status::Ok);
            assert_eq!(i.state_name(), event);
            assert_eq!(
                i.do_step(0.0, 1e-3).0,
                Status::Error,
                "no doStep in Model Exchange"
            );
            let (mut i, messages) = {
                let (mut i, messages) = exchange::<S>();
                if S::VERSION == Version::Fmi2 {
                    i.setup_experiment(None, 0.0, None);
                    i.enter_set_up_initialization_mode();
                } else {
                    i.enter_initialization_mode(None, 0.0, None);
                }
                assert_eq!(i.exit_initialization_mode(), Status::Ok);
                (i, messages)
            };
            assert_eq!(i.update_discrete_states(), Ok(false));
            assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
            assert_eq!(i.state_name(), continuous);
            assert_eq!(i.set_time(0.01), Status::Ok);
            assert_eq!(i.get_continuous_states(&mut x), Status::Ok);
            let mut dx = [0.0; 8];
            assert_eq!(i.get_derivatives(&mut dx), Status::Ok);
            // dθ/dt = θ̇; with u1 = 0 instead of the holding excitation a1 decays (3.3).
            assert_eq!(dx[0], x[1]);
            assert!(dx[6] < 0.0, "{dx:?}");
            let mut z = [0.0; 2];
            assert_eq!(i.get_event_indicators(&mut z), Status::Ok);
            assert_eq!(i.get_event_indicators(&mut [0.0; 3]), Status::Error);
            assert!(
                last(&messages).contains("nEventIndicators = 3"),
                "{}",
                last(&messages)
            );
            let (mut i, messages) = {
                let (mut i, messages) = exchange::<S>();
                if S::VERSION == Version::Fmi2 {
                    i.setup_experiment(None, 0.0, None);
                    i.enter_set_up_initialization_mode();
                } else {
                    i.enter_initialization_mode(None, 0.0, None);
                }
                i.exit_initialization_mode();
                i.enter_continuous_time_mode();
                (i, messages)
            };
            x[2] = f64::NAN;
            assert_eq!(i.set_continuous_states(&x), Status::Error);
            let message = last(&messages);
            assert!(
                message.contains(i.names().set_continuous_states)
                    && message.contains("biceps.tendon_force (continuous state 2) = NaN"),
                "{message}"
            );
        }
        run::<Recorder>("EventMode", "ContinuousTimeMode");
        run::<Recorder2>("eventMode", "continuousTimeMode");
    }

    #[test]
    fn directional_and_adjoint_derivatives_are_one_jacobian() {
        let (mut i, _) = stepping();
        let unknowns = [plant::DERIVATIVE + 1, plant::Y1 + 4];
        let knowns = [plant::ANGLE, plant::TENDON_FORCE, plant::EXTERNAL_MOMENT];
        let mut columns = [[0.0; 2]; 3];
        for (k, column) in columns.iter_mut().enumerate() {
            let mut seed = [0.0; 3];
            seed[k] = 1.0;
            assert_eq!(
                i.directional_derivative(&unknowns, &knowns, &seed, column),
                Status::Ok
            );
        }
        for r in 0..2 {
            let mut seed = [0.0; 2];
            seed[r] = 1.0;
            let mut row = [0.0; 3];
            assert_eq!(
                i.adjoint_derivative(&unknowns, &knowns, &seed, &mut row),
                Status::Ok
            );
            for k in 0..3 {
                assert_eq!(row[k], columns[k][r]);
            }
        }
        assert!(columns[2][0] > 0.0 && columns[2][1] == 0.0);
        // Wrong sizes are errors naming the argument.
        assert_eq!(
            i.directional_derivative(&unknowns, &knowns, &[1.0], &mut [0.0; 2]),
            Status::Error
        );
    }

    #[test]
    fn serialized_states_cross_between_fmi_versions() {
        let run = |i: &mut dyn FnMut(f64) -> [f64; 2]| {
            (0..30)
                .map(|k| i(1e-3 * (k + 5) as f64))
                .collect::<Vec<_>>()
        };
        let (mut fmi2, _) = reach2(State::StepMode);
        fmi2.set_float64(&[plant::U1], &[0.4]);
        for k in 1..5 {
            fmi2.do_step(1e-3 * k as f64, 1e-3);
        }
        let saved = fmi2.save().unwrap();
        let bytes = fmi2.serialize(&saved).unwrap();
        let mut step2 = |t: f64| {
            fmi2.do_step(t, 1e-3);
            let mut v = [0.0; 2];
            fmi2.get_float64(&[plant::ANGLE, plant::TENDON_FORCE], &mut v);
            v
        };
        let expected = run(&mut step2);
        let (mut fmi3, _) = stepping();
        let saved = fmi3.deserialize(&bytes).unwrap();
        assert_eq!(fmi3.restore(&saved), Status::Ok);
        let mut step3 = |t: f64| {
            fmi3.do_step(t, 1e-3);
            let mut v = [0.0; 2];
            fmi3.get_float64(&[plant::ANGLE, plant::TENDON_FORCE], &mut v);
            v
        };
        assert_eq!(run(&mut step3), expected);

        for (state, as_fmi3) in [
            (State::StepFailed, State::StepMode),
            (State::Error, State::Terminated),
        ] {
            let (mut source, _) = reach2(state);
            let saved = source.save().unwrap();
            let bytes = source.serialize(&saved).unwrap();
            let (mut fmi3, _) = stepping();
            let saved = fmi3.deserialize(&bytes).unwrap();
            assert_eq!(fmi3.restore(&saved), Status::Ok);
            assert_eq!(fmi3.state(), as_fmi3, "{state:?}");
            let (mut fmi2, _) = instance2();
            let saved = fmi2.deserialize(&bytes).unwrap();
            assert_eq!(fmi2.restore(&saved), Status::Ok);
            assert_eq!(fmi2.state(), state);
        }
    }
}
