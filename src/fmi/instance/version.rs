//! The FMI version an instance serves: the names of its functions, arguments and types for
//! messages, and the few rules in which FMI 3.0 and FMI 2.0 differ (where an error or a
//! discarded step leads, where the getters, fmi3EnterEventMode and the nominals are
//! allowed, which state a serialized FMU state becomes).

use super::state::{State, allowed};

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
    /// The Int64 (FMI 2: Integer) getter and setter, which serve the Enumerations too.
    pub get_integer: &'static str,
    pub set_integer: &'static str,
    pub get_boolean: &'static str,
    pub set_boolean: &'static str,
    pub get_string: &'static str,
    pub set_string: &'static str,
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
    pub integer_type: &'static str,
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
    get_integer: "fmi3GetInt64",
    set_integer: "fmi3SetInt64",
    get_boolean: "fmi3GetBoolean",
    set_boolean: "fmi3SetBoolean",
    get_string: "fmi3GetString",
    set_string: "fmi3SetString",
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
    integer_type: "Int64",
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
    get_integer: "fmi2GetInteger",
    set_integer: "fmi2SetInteger",
    get_boolean: "fmi2GetBoolean",
    set_boolean: "fmi2SetBoolean",
    get_string: "fmi2GetString",
    set_string: "fmi2SetString",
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
    integer_type: "Integer",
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
    pub(super) fn after_error(self) -> State {
        match self {
            Self::Fmi2 => State::Error,
            Self::Fmi3 => State::Terminated,
        }
    }

    /// Where a discarded step leaves the instance: FMI 3 in Step Mode ("the same state as
    /// before the call"), FMI 2 in stepFailed (4.2.4).
    pub(super) fn after_discard(self) -> State {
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
    pub(super) const fn enter_event_mode_allowed(self) -> u16 {
        match self {
            Self::Fmi2 => allowed::EVENT | allowed::CONTINUOUS,
            Self::Fmi3 => allowed::CONTINUOUS,
        }
    }

    /// Where the nominals are: FMI 2 from instantiated on (3.2.3), FMI 3 with the other
    /// continuous-state getters.
    pub(super) const fn nominals_allowed(self) -> u16 {
        match self {
            Self::Fmi2 => allowed::DERIVATIVES | allowed::INSTANTIATED,
            Self::Fmi3 => allowed::DERIVATIVES,
        }
    }

    /// A state read from a serialized FMU state, in this version's state machine: FMI 3
    /// has no stepFailed or error state of its own.
    pub(super) fn admit(self, state: State) -> State {
        match (self, state) {
            (Self::Fmi3, State::StepFailed) => State::StepMode,
            (Self::Fmi3, State::Error) => State::Terminated,
            _ => state,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{instance2, last, reach2};
    use super::super::{State, Status};
    use crate::fmi::plant;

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
}
