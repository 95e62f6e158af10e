//! The FMI 3 C boundary: every fmi3 function of the standard's header for one [`Model`].
//! Raw pointers are checked and turned into slices and references here and in
//! [`super::boundary`], each body runs under `catch_unwind`, and the safe [`Instance`] does
//! the rest. [`export_fmi3!`](crate::export_fmi3) instantiates the symbols in an FMU's
//! cdylib.

use super::Model;
use super::boundary::{self, Access, Values, c_string, run, slice, slice_mut};
use super::instance::{Instance, Interface, Sink, State, Status, Version};
use fmi_sys::fmi3::*;
use std::ffi::c_char;

/// The importer's log callback and environment.
pub struct Callback {
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
}

/// A status as fmi3Status.
pub fn status_code(status: Status) -> fmi3Status {
    match status {
        Status::Ok => fmi3Status_fmi3OK,
        Status::Warning => fmi3Status_fmi3Warning,
        Status::Discard => fmi3Status_fmi3Discard,
        Status::Error => fmi3Status_fmi3Error,
        Status::Fatal => fmi3Status_fmi3Fatal,
    }
}

impl Sink for Callback {
    const VERSION: Version = Version::Fmi3;

    /// FMI 3's callback has no instance name: the message starts with it.
    fn emit(&self, status: Status, category: &str, instance: &str, message: &str) {
        if let Some(log) = self.log {
            let category = c_string(category);
            let message = c_string(&format!("{instance}: {message}"));
            // SAFETY: the importer gave this callback for this environment; both strings
            // live until it returns.
            unsafe {
                log(
                    self.environment,
                    status_code(status),
                    category.as_ptr(),
                    message.as_ptr(),
                )
            }
        }
    }
}

/// Runs `body` on the instance: a null or unknown instance is fmi3Error, a panic fmi3Fatal.
///
/// # Safety
/// `instance` is null, or a pointer this library returned and has not freed.
pub unsafe fn with<M: Model>(
    instance: fmi3Instance,
    function: &str,
    body: impl FnOnce(&mut Instance<M, Callback>) -> Status,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    status_code(unsafe { run::<M, Callback>(instance, function, |h| body(&mut h.instance)) })
}

pub fn get_version() -> *const c_char {
    fmi3Version.as_ptr().cast()
}

/// fmi3InstantiateCoSimulation (`interface` CoSimulation; event mode is refused,
/// hasEventMode = false) and fmi3InstantiateModelExchange (ModelExchange, `event_mode_used`
/// false; an FMU without a ModelExchange element refuses it with a message).
///
/// # Safety
/// Pointers are null or valid as the standard requires.
pub unsafe fn instantiate<M: Model>(
    interface: Interface,
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    event_mode_used: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let callback = Callback {
        environment: instance_environment,
        log: log_message,
    };
    let names = Callback::VERSION.names();
    let function = match interface {
        Interface::CoSimulation => names.instantiate,
        Interface::ModelExchange => names.instantiate_model_exchange,
    };
    let interface = || match event_mode_used {
        false => Ok(interface),
        true => Err(format!(
            "{function}: event mode is not supported (hasEventMode = false)"
        )),
    };
    // SAFETY: as this function's contract.
    unsafe {
        boundary::instantiate::<M, Callback>(
            function,
            instance_name,
            instantiation_token,
            logging_on,
            callback,
            interface,
        )
    }
}

/// fmi3InstantiateScheduledExecution: not provided.
pub fn instantiate_other(
    kind: &str,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let callback = Callback {
        environment: instance_environment,
        log: log_message,
    };
    let function = format!("fmi3Instantiate{kind}");
    callback.emit(
        Status::Error,
        "logStatusError",
        &function,
        "this FMU provides no Scheduled Execution",
    );
    std::ptr::null_mut()
}

/// fmi3FreeInstance: allowed in every state; frees the instance and its FMU states.
///
/// # Safety
/// `instance` is null, or a pointer this library returned and has not freed.
pub unsafe fn free_instance<M: Model>(instance: fmi3Instance) {
    // SAFETY: as this function's contract.
    unsafe { boundary::free::<M, Callback>(instance) }
}

/// # Safety
/// As [`with`]; `categories` points to `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: Model>(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    status_code(unsafe {
        boundary::set_debug_logging::<M, Callback>(instance, logging_on, n, categories)
    })
}

/// # Safety
/// As [`with`].
pub unsafe fn enter_initialization_mode<M: Model>(
    instance: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3EnterInitializationMode", |i| {
            i.enter_initialization_mode(
                tolerance_defined.then_some(tolerance),
                start_time,
                stop_time_defined.then_some(stop_time),
            )
        })
    }
}

/// Why this FMU provides a function in no state, for the message of
/// [`boundary::unsupported`].
pub mod reason {
    pub const NO_EVENT_MODE: &str = "hasEventMode = false: it has no Event Mode";
    pub const NO_STRUCTURAL_PARAMETERS: &str =
        "no structural parameters: it has no Configuration Mode";
    pub const NO_CLOCKS: &str = "it has no Clock variables";
    pub const NO_DEPENDENCIES: &str = "providesPerElementDependencies = false";
    pub const NO_OUTPUT_DERIVATIVES: &str = "maxOutputDerivativeOrder = 0";
    pub const SCHEDULED_EXECUTION: &str = "a Scheduled Execution function";
}

/// fmi3Get{Float64, Int64, Boolean, String} (`values` a `*mut T`) and fmi3Set{…} (a
/// `*const T`): `call` on the value references and values, checked for null.
///
/// # Safety
/// As [`with`]; the arrays have the lengths given, or are null.
pub unsafe fn values<M: Model, P: Values>(
    instance: fmi3Instance,
    function: &str,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: P,
    n_values: usize,
    call: Access<M, Callback, P>,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, function, |i| {
            match (slice(vrs, n_vrs), values.slice(n_values)) {
                (Some(vrs), Some(values)) => call(i, vrs, values),
                _ => i.error(format!(
                    "{function}: valueReferences or values is null with nValueReferences = \
                     {n_vrs}, nValues = {n_values}"
                )),
            }
        })
    }
}

/// fmi3DoStep. noSetFMUStatePriorToCurrentPoint changes nothing: every state stays
/// restorable.
///
/// # Safety
/// As [`with`]; the out-pointers are null (refused) or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    instance: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3DoStep", |i| {
            let outputs = [
                ("eventHandlingNeeded", event_handling_needed.is_null()),
                ("terminateSimulation", terminate_simulation.is_null()),
                ("earlyReturn", early_return.is_null()),
                ("lastSuccessfulTime", last_successful_time.is_null()),
            ];
            if let Some((name, _)) = outputs.iter().find(|(_, null)| *null) {
                return i.error(format!(
                    "fmi3DoStep: {name} is null: the standard requires all four output \
                     arguments (eventHandlingNeeded, terminateSimulation, earlyReturn, \
                     lastSuccessfulTime)"
                ));
            }
            let (status, reached) = i.do_step(current_communication_point, communication_step_size);
            // Checked above: none is null.
            *event_handling_needed = false;
            *terminate_simulation = false;
            *early_return = false;
            *last_successful_time = reached;
            status
        })
    }
}

/// The state an instance is in, for tests of the state machine.
///
/// # Safety
/// As [`with`].
pub unsafe fn state_of<M: Model>(instance: fmi3Instance) -> Option<State> {
    // SAFETY: as this function's contract.
    unsafe { boundary::state_of::<M, Callback>(instance) }
}

/// Writes `value` through an output argument; false if it is null.
///
/// # Safety
/// A non-null `pointer` is valid for writing.
unsafe fn put<T>(pointer: *mut T, value: T) -> bool {
    if pointer.is_null() {
        return false;
    }
    // SAFETY: as this function's contract.
    unsafe { pointer.write(value) };
    true
}

/// fmi3SetContinuousStates.
///
/// # Safety
/// As [`with`]; `states` points to `n` values or is null.
pub unsafe fn set_continuous_states<M: Model>(
    instance: fmi3Instance,
    states: *const fmi3Float64,
    n: usize,
) -> fmi3Status {
    let function = "fmi3SetContinuousStates";
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, function, |i| match slice(states, n) {
            Some(x) => i.set_continuous_states(x),
            None => i.error(format!("{function}: continuousStates is null with n = {n}")),
        })
    }
}

/// fmi3GetNumberOfContinuousStates, fmi3GetNumberOfEventIndicators.
///
/// # Safety
/// As [`with`]; `n` is null or writable.
pub unsafe fn number_of<M: Model>(
    instance: fmi3Instance,
    function: &str,
    n: *mut usize,
    call: fn(&mut Instance<M, Callback>) -> Result<usize, Status>,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, function, |i| match call(i) {
            // SAFETY: as this function's contract.
            Ok(value) => match put(n, value) {
                true => Status::Ok,
                false => i.error(format!("{function}: the output argument is null")),
            },
            Err(status) => status,
        })
    }
}

/// fmi3UpdateDiscreteStates: no further iteration, no termination, no time event, the
/// nominals stay; valuesOfContinuousStatesChanged when the solver must restart (see
/// [`Instance::update_discrete_states`]).
///
/// # Safety
/// As [`with`]; the output arguments are null or writable.
pub unsafe fn update_discrete_states<M: Model>(
    instance: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    let function = "fmi3UpdateDiscreteStates";
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, function, |i| {
            let flags = [
                discrete_states_need_update,
                terminate_simulation,
                nominals_changed,
                values_changed,
                next_event_time_defined,
            ];
            if flags.iter().any(|f| f.is_null()) || next_event_time.is_null() {
                return i.error(format!("{function}: an output argument is null"));
            }
            match i.update_discrete_states() {
                Ok(restart) => {
                    // In the order of `flags`: only valuesOfContinuousStatesChanged can be set.
                    let values = [false, false, false, restart, false];
                    for (flag, value) in flags.into_iter().zip(values) {
                        // SAFETY: checked non-null; writable as this function's contract.
                        put(flag, value);
                    }
                    // SAFETY: as above.
                    put(next_event_time, 0.0);
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

/// fmi3GetDirectionalDerivative (`adjoint` false) and fmi3GetAdjointDerivative.
///
/// # Safety
/// As [`with`]; each array is null or has the length given.
#[allow(clippy::too_many_arguments)]
pub unsafe fn derivative<M: Model>(
    instance: fmi3Instance,
    adjoint: bool,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    let function = if adjoint {
        "fmi3GetAdjointDerivative"
    } else {
        "fmi3GetDirectionalDerivative"
    };
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, function, |i| {
            let arrays = (
                slice(unknowns, n_unknowns),
                slice(knowns, n_knowns),
                slice(seed, n_seed),
                slice_mut(sensitivity, n_sensitivity),
            );
            let (Some(unknowns), Some(knowns), Some(seed), Some(sensitivity)) = arrays else {
                return i.error(format!(
                    "{function}: unknowns, knowns, seed or sensitivity is null with a \
                     non-zero length"
                ));
            };
            if adjoint {
                i.adjoint_derivative(unknowns, knowns, seed, sensitivity)
            } else {
                i.directional_derivative(unknowns, knowns, seed, sensitivity)
            }
        })
    }
}

/// Exports every fmi3 function of the FMI 3.0 header for the model type `$model`, each
/// checked at compile time against `fmi-sys`'s function type. Each entry point with the
/// shape of others is one line: an arm per shape writes it.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::export_fmi3!(@functions $model);
    };
    (@functions $model:ty) => {
        use $crate::fmi::export as x;
        use $crate::fmi::instance::Instance;
        use $crate::fmi::export::fmi_sys_types::*;

        macro_rules! check {
            ($name:ident, $ty:ident) => {
                const _: $ty = Some($name);
            };
        }

        #[unsafe(no_mangle)]
        pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
            x::get_version()
        }
        check!(fmi3GetVersion, fmi3GetVersionTYPE);

        $crate::export_fmi3!(@forward $model, fmi3SetDebugLogging, fmi3SetDebugLoggingTYPE, set_debug_logging(logging_on: fmi3Boolean, n: usize, categories: *const fmi3String));

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            instance_name: fmi3String,
            instantiation_token: fmi3String,
            _resource_path: fmi3String,
            _visible: fmi3Boolean,
            logging_on: fmi3Boolean,
            instance_environment: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
        ) -> fmi3Instance {
            unsafe {
                x::instantiate::<$model>(
                    $crate::fmi::instance::Interface::ModelExchange,
                    instance_name,
                    instantiation_token,
                    false,
                    logging_on,
                    instance_environment,
                    log_message,
                )
            }
        }
        check!(fmi3InstantiateModelExchange, fmi3InstantiateModelExchangeTYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
            instance_name: fmi3String,
            instantiation_token: fmi3String,
            _resource_path: fmi3String,
            _visible: fmi3Boolean,
            logging_on: fmi3Boolean,
            event_mode_used: fmi3Boolean,
            _early_return_allowed: fmi3Boolean,
            _required_intermediate_variables: *const fmi3ValueReference,
            _n_required_intermediate_variables: usize,
            instance_environment: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
            _intermediate_update: fmi3IntermediateUpdateCallback,
        ) -> fmi3Instance {
            unsafe {
                x::instantiate::<$model>(
                    $crate::fmi::instance::Interface::CoSimulation,
                    instance_name,
                    instantiation_token,
                    event_mode_used,
                    logging_on,
                    instance_environment,
                    log_message,
                )
            }
        }
        check!(fmi3InstantiateCoSimulation, fmi3InstantiateCoSimulationTYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
            _instance_name: fmi3String,
            _instantiation_token: fmi3String,
            _resource_path: fmi3String,
            _visible: fmi3Boolean,
            _logging_on: fmi3Boolean,
            instance_environment: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
            _clock_update: fmi3ClockUpdateCallback,
            _lock_preemption: fmi3LockPreemptionCallback,
            _unlock_preemption: fmi3UnlockPreemptionCallback,
        ) -> fmi3Instance {
            x::instantiate_other("ScheduledExecution", instance_environment, log_message)
        }
        check!(fmi3InstantiateScheduledExecution, fmi3InstantiateScheduledExecutionTYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
            unsafe { x::free_instance::<$model>(instance) }
        }
        check!(fmi3FreeInstance, fmi3FreeInstanceTYPE);

        $crate::export_fmi3!(@forward $model, fmi3EnterInitializationMode, fmi3EnterInitializationModeTYPE, enter_initialization_mode(tolerance_defined: fmi3Boolean, tolerance: fmi3Float64, start_time: fmi3Float64, stop_time_defined: fmi3Boolean, stop_time: fmi3Float64));
        $crate::export_fmi3!(@transition $model, fmi3ExitInitializationMode, fmi3ExitInitializationModeTYPE, Instance::exit_initialization_mode);
        $crate::export_fmi3!(@transition $model, fmi3Terminate, fmi3TerminateTYPE, Instance::terminate);
        $crate::export_fmi3!(@transition $model, fmi3Reset, fmi3ResetTYPE, Instance::reset);

        $crate::export_fmi3!(@transition $model, fmi3EnterEventMode, fmi3EnterEventModeTYPE, Instance::enter_event_mode);
        $crate::export_fmi3!(@unsupported $model, fmi3EnterConfigurationMode, fmi3EnterConfigurationModeTYPE, (), NO_STRUCTURAL_PARAMETERS);
        $crate::export_fmi3!(@unsupported $model, fmi3ExitConfigurationMode, fmi3ExitConfigurationModeTYPE, (), NO_STRUCTURAL_PARAMETERS);
        $crate::export_fmi3!(@unsupported $model, fmi3EvaluateDiscreteStates, fmi3EvaluateDiscreteStatesTYPE, (), NO_EVENT_MODE);
        $crate::export_fmi3!(@transition $model, fmi3EnterContinuousTimeMode, fmi3EnterContinuousTimeModeTYPE, Instance::enter_continuous_time_mode);
        $crate::export_fmi3!(@unsupported $model, fmi3EnterStepMode, fmi3EnterStepModeTYPE, (), NO_EVENT_MODE);

        $crate::export_fmi3!(@values $model, fmi3GetFloat64, fmi3GetFloat64TYPE, *mut fmi3Float64, Instance::get_float64);
        $crate::export_fmi3!(@values $model, fmi3SetFloat64, fmi3SetFloat64TYPE, *const fmi3Float64, Instance::set_float64);
        $crate::export_fmi3!(@values $model, fmi3GetInt64, fmi3GetInt64TYPE, *mut fmi3Int64, Instance::get_int64);
        $crate::export_fmi3!(@values $model, fmi3SetInt64, fmi3SetInt64TYPE, *const fmi3Int64, Instance::set_int64);
        $crate::export_fmi3!(@values $model, fmi3GetBoolean, fmi3GetBooleanTYPE, *mut fmi3Boolean, Instance::get_boolean);
        $crate::export_fmi3!(@values $model, fmi3SetBoolean, fmi3SetBooleanTYPE, *const fmi3Boolean, Instance::set_boolean);
        $crate::export_fmi3!(@values $model, fmi3GetString, fmi3GetStringTYPE, *mut fmi3String, Instance::get_string);
        $crate::export_fmi3!(@values $model, fmi3SetString, fmi3SetStringTYPE, *const fmi3String, $crate::fmi::boundary::set_strings);

        $crate::export_fmi3!(@no_type $model, fmi3GetFloat32, fmi3GetFloat32TYPE, *mut fmi3Float32, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetInt8, fmi3GetInt8TYPE, *mut fmi3Int8, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetUInt8, fmi3GetUInt8TYPE, *mut fmi3UInt8, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetInt16, fmi3GetInt16TYPE, *mut fmi3Int16, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetUInt16, fmi3GetUInt16TYPE, *mut fmi3UInt16, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetInt32, fmi3GetInt32TYPE, *mut fmi3Int32, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetUInt32, fmi3GetUInt32TYPE, *mut fmi3UInt32, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetUInt64, fmi3GetUInt64TYPE, *mut fmi3UInt64, GET);
        $crate::export_fmi3!(@no_type $model, fmi3SetFloat32, fmi3SetFloat32TYPE, *const fmi3Float32, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetInt8, fmi3SetInt8TYPE, *const fmi3Int8, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetUInt8, fmi3SetUInt8TYPE, *const fmi3UInt8, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetInt16, fmi3SetInt16TYPE, *const fmi3Int16, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetUInt16, fmi3SetUInt16TYPE, *const fmi3UInt16, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetInt32, fmi3SetInt32TYPE, *const fmi3Int32, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetUInt32, fmi3SetUInt32TYPE, *const fmi3UInt32, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetUInt64, fmi3SetUInt64TYPE, *const fmi3UInt64, SET);
        $crate::export_fmi3!(@no_type $model, fmi3GetBinary, fmi3GetBinaryTYPE, (_sizes: *mut usize, _values: *mut fmi3Binary, _n_values: usize), GET);
        $crate::export_fmi3!(@no_type $model, fmi3SetBinary, fmi3SetBinaryTYPE, (_sizes: *const usize, _values: *const fmi3Binary, _n_values: usize), SET);

        $crate::export_fmi3!(@unsupported $model, fmi3GetClock, fmi3GetClockTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _values: *mut fmi3Clock), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3SetClock, fmi3SetClockTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _values: *const fmi3Clock), NO_CLOCKS);

        $crate::export_fmi3!(@unsupported $model, fmi3GetNumberOfVariableDependencies, fmi3GetNumberOfVariableDependenciesTYPE, (_vr: fmi3ValueReference, _n: *mut usize), NO_DEPENDENCIES);
        $crate::export_fmi3!(@unsupported $model, fmi3GetVariableDependencies, fmi3GetVariableDependenciesTYPE, (_dependent: fmi3ValueReference, _element_indices_of_dependent: *mut usize, _independents: *mut fmi3ValueReference, _element_indices_of_independents: *mut usize, _dependency_kinds: *mut fmi3DependencyKind, _n: usize), NO_DEPENDENCIES);

        $crate::export_fmi3!(@shared $model, fmi3GetFMUState, fmi3GetFMUStateTYPE, get_fmu_state(state: *mut fmi3FMUState));
        $crate::export_fmi3!(@shared $model, fmi3SetFMUState, fmi3SetFMUStateTYPE, set_fmu_state(state: fmi3FMUState));
        $crate::export_fmi3!(@shared $model, fmi3FreeFMUState, fmi3FreeFMUStateTYPE, free_fmu_state(state: *mut fmi3FMUState));
        $crate::export_fmi3!(@shared $model, fmi3SerializedFMUStateSize, fmi3SerializedFMUStateSizeTYPE, serialized_fmu_state_size(state: fmi3FMUState, size: *mut usize));
        $crate::export_fmi3!(@shared $model, fmi3SerializeFMUState, fmi3SerializeFMUStateTYPE, serialize_fmu_state(state: fmi3FMUState, bytes: *mut fmi3Byte, size: usize));
        $crate::export_fmi3!(@shared $model, fmi3DeserializeFMUState, fmi3DeserializeFMUStateTYPE, deserialize_fmu_state(bytes: *const fmi3Byte, size: usize, state: *mut fmi3FMUState));

        $crate::export_fmi3!(@unsupported $model, fmi3GetIntervalDecimal, fmi3GetIntervalDecimalTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3GetIntervalFraction, fmi3GetIntervalFractionTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3GetShiftDecimal, fmi3GetShiftDecimalTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _shifts: *mut fmi3Float64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3GetShiftFraction, fmi3GetShiftFractionTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3SetIntervalDecimal, fmi3SetIntervalDecimalTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _intervals: *const fmi3Float64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3SetIntervalFraction, fmi3SetIntervalFractionTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3SetShiftDecimal, fmi3SetShiftDecimalTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _shifts: *const fmi3Float64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3SetShiftFraction, fmi3SetShiftFractionTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3GetOutputDerivatives, fmi3GetOutputDerivativesTYPE, (_vrs: *const fmi3ValueReference, _n_vrs: usize, _orders: *const fmi3Int32, _values: *mut fmi3Float64, _n_values: usize), NO_OUTPUT_DERIVATIVES);
        $crate::export_fmi3!(@unsupported $model, fmi3ActivateModelPartition, fmi3ActivateModelPartitionTYPE, (_clock_reference: fmi3ValueReference, _activation_time: fmi3Float64), SCHEDULED_EXECUTION);

        $crate::export_fmi3!(@shared $model, fmi3SetTime, fmi3SetTimeTYPE, set_time(time: fmi3Float64));
        $crate::export_fmi3!(@forward $model, fmi3SetContinuousStates, fmi3SetContinuousStatesTYPE, set_continuous_states(states: *const fmi3Float64, n: usize));
        $crate::export_fmi3!(@vector $model, fmi3GetContinuousStates, fmi3GetContinuousStatesTYPE, Instance::get_continuous_states);
        $crate::export_fmi3!(@vector $model, fmi3GetContinuousStateDerivatives, fmi3GetContinuousStateDerivativesTYPE, Instance::get_derivatives);
        $crate::export_fmi3!(@vector $model, fmi3GetEventIndicators, fmi3GetEventIndicatorsTYPE, Instance::get_event_indicators);
        $crate::export_fmi3!(@vector $model, fmi3GetNominalsOfContinuousStates, fmi3GetNominalsOfContinuousStatesTYPE, Instance::get_nominals);
        $crate::export_fmi3!(@number_of $model, fmi3GetNumberOfContinuousStates, fmi3GetNumberOfContinuousStatesTYPE, Instance::number_of_continuous_states);
        $crate::export_fmi3!(@number_of $model, fmi3GetNumberOfEventIndicators, fmi3GetNumberOfEventIndicatorsTYPE, Instance::number_of_event_indicators);
        $crate::export_fmi3!(@shared $model, fmi3CompletedIntegratorStep, fmi3CompletedIntegratorStepTYPE, completed_integrator_step(no_set_fmu_state_prior_to_current_point: fmi3Boolean, enter_event_mode: *mut fmi3Boolean, terminate_simulation: *mut fmi3Boolean));
        $crate::export_fmi3!(@forward $model, fmi3UpdateDiscreteStates, fmi3UpdateDiscreteStatesTYPE, update_discrete_states(discrete_states_need_update: *mut fmi3Boolean, terminate_simulation: *mut fmi3Boolean, nominals_changed: *mut fmi3Boolean, values_changed: *mut fmi3Boolean, next_event_time_defined: *mut fmi3Boolean, next_event_time: *mut fmi3Float64));

        $crate::export_fmi3!(@derivative $model, fmi3GetDirectionalDerivative, fmi3GetDirectionalDerivativeTYPE, false);
        $crate::export_fmi3!(@derivative $model, fmi3GetAdjointDerivative, fmi3GetAdjointDerivativeTYPE, true);

        $crate::export_fmi3!(@forward $model, fmi3DoStep, fmi3DoStepTYPE, do_step(current_communication_point: fmi3Float64, communication_step_size: fmi3Float64, no_set_fmu_state_prior_to_current_point: fmi3Boolean, event_handling_needed: *mut fmi3Boolean, terminate_simulation: *mut fmi3Boolean, early_return: *mut fmi3Boolean, last_successful_time: *mut fmi3Float64));
    };
    // An entry point that passes its arguments on to `$function` of export, after the
    // instance and the `[$extra]` arguments if any.
    (@forward $model:ty, $name:ident, $ty:ident, $function:ident $([$($extra:expr),*])? ($($arg:ident: $arg_ty:ty),*)) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $arg_ty),*) -> fmi3Status {
            unsafe { x::$function::<$model>(instance, $($($extra,)*)? $($arg),*) }
        }
        check!($name, $ty);
    };
    // An entry point whose body boundary shares with FMI 2: `$function` there.
    (@shared $model:ty, $name:ident, $ty:ident, $function:ident($($arg:ident: $arg_ty:ty),*)) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $arg_ty),*) -> fmi3Status {
            x::status_code(unsafe { $crate::fmi::boundary::$function::<$model, x::Callback>(instance, $($arg),*) })
        }
        check!($name, $ty);
    };
    // fmi3Get{VariableType} (`$values` a `*mut`) or fmi3Set{VariableType} (a `*const`).
    (@values $model:ty, $name:ident, $ty:ident, $values:ty, $call:path) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, vrs: *const fmi3ValueReference, n_vrs: usize, values: $values, n_values: usize) -> fmi3Status {
            unsafe { x::values::<$model, $values>(instance, stringify!($name), vrs, n_vrs, values, n_values, $call) }
        }
        check!($name, $ty);
    };
    (@vector $model:ty, $name:ident, $ty:ident, $call:path) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, values: *mut fmi3Float64, n: usize) -> fmi3Status {
            x::status_code(unsafe { $crate::fmi::boundary::get_vector::<$model, x::Callback>(instance, stringify!($name), values, n, $call) })
        }
        check!($name, $ty);
    };
    (@number_of $model:ty, $name:ident, $ty:ident, $call:path) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, n: *mut usize) -> fmi3Status {
            unsafe { x::number_of::<$model>(instance, stringify!($name), n, $call) }
        }
        check!($name, $ty);
    };
    // fmi3GetDirectionalDerivative ($adjoint false) and fmi3GetAdjointDerivative.
    (@derivative $model:ty, $name:ident, $ty:ident, $adjoint:expr) => {
        $crate::export_fmi3!(@forward $model, $name, $ty, derivative[$adjoint](unknowns: *const fmi3ValueReference, n_unknowns: usize, knowns: *const fmi3ValueReference, n_knowns: usize, seed: *const fmi3Float64, n_seed: usize, sensitivity: *mut fmi3Float64, n_sensitivity: usize));
    };
    (@transition $model:ty, $name:ident, $ty:ident, $call:path) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance) -> fmi3Status {
            unsafe { x::with::<$model>(instance, stringify!($name), $call) }
        }
        check!($name, $ty);
    };
    (@unsupported $model:ty, $name:ident, $ty:ident, ($($arg:ident: $arg_ty:ty),*), $reason:ident) => {
        /// Not provided by this FMU: logs and returns fmi3Error.
        ///
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $arg_ty),*) -> fmi3Status {
            x::status_code(unsafe { $crate::fmi::boundary::unsupported::<$model, x::Callback>(instance, stringify!($name), x::reason::$reason) })
        }
        check!($name, $ty);
    };
    // A getter or setter with the arguments after the value references given.
    (@no_type $model:ty, $name:ident, $ty:ident, ($($arg:ident: $arg_ty:ty),*), $allowed:ident) => {
        /// This FMU has no variables of this type.
        ///
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            n_vrs: usize,
            $($arg: $arg_ty),*
        ) -> fmi3Status {
            x::status_code(unsafe {
                $crate::fmi::boundary::no_variables_of_type::<$model, x::Callback>(
                    instance,
                    stringify!($name),
                    $crate::fmi::instance::allowed::$allowed,
                    n_vrs,
                    vrs,
                )
            })
        }
        check!($name, $ty);
    };
    // A getter or setter of one value per value reference.
    (@no_type $model:ty, $name:ident, $ty:ident, $values:ty, $allowed:ident) => {
        $crate::export_fmi3!(@no_type $model, $name, $ty, (_values: $values, _n_values: usize), $allowed);
    };
}

/// The fmi-sys types the exported functions use, for [`export_fmi3!`].
pub mod fmi_sys_types {
    pub use fmi_sys::fmi3::*;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::plant::{self, PlantModel};
    use crate::fmi::plant_symbols::*;
    use std::ffi::CString;
    use std::ptr::{null, null_mut};

    /// A plant instance in Step Mode at t = 0, without a logger.
    fn stepping() -> fmi3Instance {
        let name = CString::new("export").unwrap();
        let token = CString::new(plant::DESCRIPTION.instantiation_token).unwrap();
        // SAFETY: valid strings, no callbacks; the instance is live until freed.
        unsafe {
            let i = instantiate::<PlantModel>(
                Interface::CoSimulation,
                name.as_ptr(),
                token.as_ptr(),
                false,
                false,
                null_mut(),
                None,
            );
            assert!(!i.is_null());
            let enter = fmi3EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0);
            assert_eq!(enter, fmi3Status_fmi3OK);
            assert_eq!(fmi3ExitInitializationMode(i), fmi3Status_fmi3OK);
            i
        }
    }

    /// The instance's time, read through fmi3GetFloat64.
    fn time(i: fmi3Instance) -> f64 {
        let mut t = f64::NAN;
        // SAFETY: a live instance; one value reference, one value.
        let status = unsafe { fmi3GetFloat64(i, &plant::TIME, 1, &mut t, 1) };
        assert_eq!(status, fmi3Status_fmi3OK);
        t
    }

    #[test]
    fn do_step_refuses_null_output_arguments_before_stepping() {
        for null_argument in 0..4 {
            let i = stepping();
            let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
            let pick = |k: usize, p: *mut bool| if k == null_argument { null_mut() } else { p };
            // SAFETY: a live instance; each output is writable or null.
            let status = unsafe {
                fmi3DoStep(
                    i,
                    0.0,
                    1e-3,
                    false,
                    pick(0, &mut event),
                    pick(1, &mut terminate),
                    pick(2, &mut early),
                    if null_argument == 3 {
                        null_mut()
                    } else {
                        &mut last
                    },
                )
            };
            assert_eq!(status, fmi3Status_fmi3Error, "output {null_argument} null");
            // SAFETY: still live.
            assert_eq!(
                unsafe { state_of::<PlantModel>(i) },
                Some(State::Terminated)
            );
            assert_eq!(time(i), 0.0, "no step was taken");
            // SAFETY: live, freed once.
            unsafe { fmi3FreeInstance(i) };
        }
    }

    #[test]
    fn types_without_variables_follow_the_get_and_set_states() {
        let i = stepping();
        // SAFETY: a live instance; no value references.
        unsafe {
            assert_eq!(fmi3Terminate(i), fmi3Status_fmi3OK);
            let get = fmi3GetInt32(i, null(), 0, null_mut(), 0);
            assert_eq!(get, fmi3Status_fmi3OK, "fmi3Get* is allowed in Terminated");
            let set = fmi3SetInt32(i, null(), 0, null(), 0);
            assert_eq!(set, fmi3Status_fmi3Error, "fmi3Set* is not");
            fmi3FreeInstance(i);
        }
    }

    /// A thread that found an instance live before does not follow its pointer once another
    /// thread has freed it.
    #[test]
    fn an_instance_freed_on_another_thread_is_refused() {
        let i = stepping();
        assert_eq!(time(i), 0.0, "found live");
        let address = i as usize;
        // SAFETY: live, freed once, on the other thread.
        std::thread::spawn(move || unsafe { fmi3FreeInstance(address as fmi3Instance) })
            .join()
            .expect("frees");
        let mut t = f64::NAN;
        // SAFETY: a freed pointer, which the library refuses without following it.
        let status = unsafe { fmi3GetFloat64(i, &plant::TIME, 1, &mut t, 1) };
        assert_eq!(status, fmi3Status_fmi3Error);
        assert!(t.is_nan(), "nothing was read");
    }

    #[test]
    fn a_panic_is_fatal_and_only_free_instance_is_left() {
        let i = stepping();
        // SAFETY: a live instance.
        unsafe {
            let status = with::<PlantModel>(i, "fmi3DoStep", |_| panic!("a test panic"));
            assert_eq!(status, fmi3Status_fmi3Fatal);
            assert_eq!(state_of::<PlantModel>(i), Some(State::Broken));
            assert_eq!(fmi3Reset(i), fmi3Status_fmi3Fatal);
            fmi3FreeInstance(i);
            assert_eq!(state_of::<PlantModel>(i), None, "freed");
        }
    }
}
