//! The FMI 2 C boundary: every fmi2 function of fmi2Functions.h for one [`Model`], mapped
//! onto the same [`Instance`] as the FMI 3 functions: fmi2Real is Float64, fmi2Integer
//! carries the Enumeration and Int64 values, fmi2SetupExperiment and fmi2EnterInitializationMode
//! together do what fmi3EnterInitializationMode does, and the instance's version
//! ([`Version::Fmi2`]) gives the FMI 2.0 state machine (error and stepFailed states, no
//! fmi2Get in "instantiated"). Co-simulation only: the Model Exchange functions, the
//! derivatives and the asynchronous step are refused with an error naming the capability
//! flag. [`export_fmi2!`](crate::export_fmi2) instantiates the symbols in an FMU's cdylib.

use super::Model;
use super::boundary::{self, Access, Values, c_string, run, slice, slice_mut};
use super::instance::{Instance, Interface, Sink, State, Status, Version, allowed};
use fmi_sys::fmi2::*;
use std::ffi::c_char;

/// The importer's logger and environment, copied from its fmi2CallbackFunctions (the
/// struct itself lives only during fmi2Instantiate).
pub struct Callbacks {
    environment: fmi2ComponentEnvironment,
    logger: fmi2CallbackLogger,
}

/// A status as fmi2Status.
pub fn status_code(status: Status) -> fmi2Status {
    match status {
        Status::Ok => fmi2Status_fmi2OK,
        Status::Warning => fmi2Status_fmi2Warning,
        Status::Discard => fmi2Status_fmi2Discard,
        Status::Error => fmi2Status_fmi2Error,
        Status::Fatal => fmi2Status_fmi2Fatal,
    }
}

impl Sink for Callbacks {
    const VERSION: Version = Version::Fmi2;

    /// The logger takes a printf format: the message goes as one, every `%` doubled.
    fn emit(&self, status: Status, category: &str, instance: &str, message: &str) {
        if let Some(logger) = self.logger {
            let instance = c_string(instance);
            let category = c_string(category);
            let message = c_string(&message.replace('%', "%%"));
            // SAFETY: the importer gave this logger for this environment; the strings live
            // until it returns, and the format has no conversion left.
            unsafe {
                logger(
                    self.environment,
                    instance.as_ptr(),
                    status_code(status),
                    category.as_ptr(),
                    message.as_ptr(),
                )
            }
        }
    }
}

/// Runs `body` on the instance: a null or unknown component is fmi2Error, a panic
/// fmi2Fatal.
///
/// # Safety
/// `c` is null, or a pointer this library returned and has not freed.
pub unsafe fn with<M: Model>(
    c: fmi2Component,
    function: &str,
    body: impl FnOnce(&mut Instance<M, Callbacks>) -> Status,
) -> fmi2Status {
    // SAFETY: as this function's contract.
    status_code(unsafe { run::<M, Callbacks>(c, function, |h| body(&mut h.instance)) })
}

pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr().cast()
}

pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr().cast()
}

/// fmi2Instantiate: a co-simulation or Model Exchange instance, or null with a message.
/// Without `functions` there is nobody to tell why.
///
/// # Safety
/// Pointers are null or valid as the standard requires.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: as this function's contract: a valid struct during this call.
    let functions = unsafe { *functions };
    let callbacks = Callbacks {
        environment: functions.componentEnvironment,
        logger: functions.logger,
    };
    #[allow(non_upper_case_globals)]
    let interface = || match fmu_type {
        fmi2Type_fmi2CoSimulation => Ok(Interface::CoSimulation),
        fmi2Type_fmi2ModelExchange => Ok(Interface::ModelExchange),
        _ => Err(format!(
            "fmi2Instantiate: fmuType = {fmu_type} is neither fmi2ModelExchange (0) nor \
             fmi2CoSimulation (1)"
        )),
    };
    // SAFETY: as this function's contract.
    unsafe {
        boundary::instantiate::<M, Callbacks>(
            "fmi2Instantiate",
            instance_name,
            fmu_guid,
            logging_on != 0,
            callbacks,
            interface,
        )
    }
}

/// fmi2FreeInstance: frees the instance and its FMU states; null is ignored.
///
/// # Safety
/// As [`with`].
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    // SAFETY: as this function's contract.
    unsafe { boundary::free::<M, Callbacks>(c) }
}

/// # Safety
/// As [`with`]; `categories` points to `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: as this function's contract.
    status_code(unsafe {
        boundary::set_debug_logging::<M, Callbacks>(c, logging_on != 0, n, categories)
    })
}

/// # Safety
/// As [`with`].
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(c, "fmi2SetupExperiment", |i| {
            i.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start_time,
                (stop_time_defined != 0).then_some(stop_time),
            )
        })
    }
}

/// Why this FMU provides a function in no state, for the message of
/// [`boundary::unsupported`].
pub mod reason {
    pub const NO_INPUT_INTERPOLATION: &str = "canInterpolateInputs = false";
    pub const NO_OUTPUT_DERIVATIVES: &str = "maxOutputDerivativeOrder = 0";
    pub const SYNCHRONOUS: &str = "canRunAsynchronuously = false: fmi2DoStep never returns \
                                   fmi2Pending, so there is no step in progress to cancel";
}

/// fmi2SetContinuousStates.
///
/// # Safety
/// As [`with`]; `x` points to `nx` values or is null.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    let function = "fmi2SetContinuousStates";
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(c, function, |i| match slice(x, nx) {
            Some(x) => i.set_continuous_states(x),
            None => i.error(format!("{function}: x is null with nx = {nx}")),
        })
    }
}

/// fmi2NewDiscreteStates: no further iteration, no termination, no time event, the
/// nominals stay; valuesOfContinuousStatesChanged when the solver must restart (see
/// [`Instance::update_discrete_states`]).
///
/// # Safety
/// As [`with`]; `event_info` is null or writable.
pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    let function = "fmi2NewDiscreteStates";
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(c, function, |i| {
            if event_info.is_null() {
                return i.error(format!("{function}: eventInfo is null"));
            }
            match i.update_discrete_states() {
                Ok(restart) => {
                    // SAFETY: checked non-null; writable as this function's contract.
                    *event_info = fmi2EventInfo {
                        newDiscreteStatesNeeded: 0,
                        terminateSimulation: 0,
                        nominalsOfContinuousStatesChanged: 0,
                        valuesOfContinuousStatesChanged: restart.into(),
                        nextEventTimeDefined: 0,
                        nextEventTime: 0.0,
                    };
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

/// fmi2GetDirectionalDerivative: dvUnknown = J dvKnown.
///
/// # Safety
/// As [`with`]; the arrays are null or have the lengths given.
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknowns: *const fmi2ValueReference,
    n_unknowns: usize,
    knowns: *const fmi2ValueReference,
    n_knowns: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    let function = "fmi2GetDirectionalDerivative";
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(c, function, |i| {
            let arrays = (
                slice(unknowns, n_unknowns),
                slice(knowns, n_knowns),
                slice(dv_known, n_knowns),
                slice_mut(dv_unknown, n_unknowns),
            );
            let (Some(unknowns), Some(knowns), Some(seed), Some(sensitivity)) = arrays else {
                return i.error(format!(
                    "{function}: vUnknown_ref, vKnown_ref, dvKnown or dvUnknown is null with a \
                     non-zero length"
                ));
            };
            i.directional_derivative(unknowns, knowns, seed, sensitivity)
        })
    }
}

/// The states of fmi2Get* (not "instantiated").
pub const GET: u16 = Version::Fmi2.get_allowed();

/// fmi2Get{Real, Integer} (`values` a `*mut T`) and fmi2Set{Real, Integer} (a `*const T`):
/// `call` on the value references and values, checked for null.
///
/// # Safety
/// As [`with`]; both arrays have `nvr` elements, or are null.
pub unsafe fn values<M: Model, P: Values>(
    c: fmi2Component,
    function: &str,
    vrs: *const fmi2ValueReference,
    nvr: usize,
    values: P,
    call: Access<M, Callbacks, P>,
) -> fmi2Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(c, function, |i| {
            match (slice(vrs, nvr), values.slice(nvr)) {
                (Some(vrs), Some(values)) => call(i, vrs, values),
                _ => i.error(format!("{function}: vr or value is null with nvr = {nvr}")),
            }
        })
    }
}

/// fmi2GetInteger: the Enumeration values (their items numbered from 1) and the Int64
/// values.
pub fn get_integers<M: Model, S: Sink>(
    i: &mut Instance<M, S>,
    vrs: &[u32],
    values: &mut [fmi2Integer],
) -> Status {
    let mut wide = vec![0; vrs.len()];
    let status = i.get_int64(vrs, &mut wide);
    if status != Status::Ok {
        return status;
    }
    for ((value, &item), &vr) in values.iter_mut().zip(&wide).zip(vrs) {
        let Ok(narrow) = fmi2Integer::try_from(item) else {
            let name = i.model().variable(vr).map_or("?", |v| v.name);
            return i.error(format!(
                "fmi2GetInteger: {name} = {item} does not fit in an fmi2Integer"
            ));
        };
        *value = narrow;
    }
    status
}

/// fmi2SetInteger: values of Enumeration and Int64 variables.
pub fn set_integers<M: Model, S: Sink>(
    i: &mut Instance<M, S>,
    vrs: &[u32],
    values: &[fmi2Integer],
) -> Status {
    let wide: Vec<i64> = values.iter().map(|&v| i64::from(v)).collect();
    i.set_int64(vrs, &wide)
}

/// fmi2GetBoolean: fmi2True (1) or fmi2False (0).
pub fn get_booleans<M: Model, S: Sink>(
    i: &mut Instance<M, S>,
    vrs: &[u32],
    values: &mut [fmi2Boolean],
) -> Status {
    let mut flags = vec![false; vrs.len()];
    let status = i.get_boolean(vrs, &mut flags);
    if status == Status::Ok {
        for (value, &flag) in values.iter_mut().zip(&flags) {
            *value = fmi2Boolean::from(flag);
        }
    }
    status
}

/// fmi2SetBoolean: fmi2Boolean is an int, and any value but 0 is true.
pub fn set_booleans<M: Model, S: Sink>(
    i: &mut Instance<M, S>,
    vrs: &[u32],
    values: &[fmi2Boolean],
) -> Status {
    let flags: Vec<bool> = values.iter().map(|&v| v != 0).collect();
    i.set_boolean(vrs, &flags)
}

/// fmi2DoStep. noSetFMUStatePriorToCurrentPoint changes nothing: every state stays
/// restorable.
///
/// # Safety
/// As [`with`].
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(c, "fmi2DoStep", |i| {
            i.do_step(current_communication_point, communication_step_size)
                .0
        })
    }
}

/// What an fmi2Get*Status call asks (fmi2StatusKind).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

impl StatusKind {
    const ALL: [(fmi2StatusKind, Self, &'static str); 4] = [
        (
            fmi2StatusKind_fmi2DoStepStatus,
            Self::DoStepStatus,
            "fmi2DoStepStatus",
        ),
        (
            fmi2StatusKind_fmi2PendingStatus,
            Self::PendingStatus,
            "fmi2PendingStatus",
        ),
        (
            fmi2StatusKind_fmi2LastSuccessfulTime,
            Self::LastSuccessfulTime,
            "fmi2LastSuccessfulTime",
        ),
        (
            fmi2StatusKind_fmi2Terminated,
            Self::Terminated,
            "fmi2Terminated",
        ),
    ];

    fn from_code(code: fmi2StatusKind) -> Option<Self> {
        Self::ALL.iter().find(|k| k.0 == code).map(|k| k.1)
    }

    fn name(self) -> &'static str {
        Self::ALL.iter().find(|k| k.1 == self).map_or("", |k| k.2)
    }
}

/// The answer of an fmi2Get*Status call, or why there is none.
pub enum Answer<T> {
    Value(T),
    /// fmi2Discard, with the reason (FMI 2.0, 4.2.3: "If a status is required which cannot
    /// be retrieved by the slave it returns fmi2Discard").
    None(&'static str),
}

/// An fmi2Get*Status call: the state and the arguments checked, then `answer` for the
/// kind asked.
///
/// # Safety
/// As [`with`]; `value` is null or writable.
pub unsafe fn status<M: Model, T>(
    c: fmi2Component,
    function: &str,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: fn(&Instance<M, Callbacks>, StatusKind) -> Answer<T>,
) -> fmi2Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(c, function, |i| {
            if let Err(status) = i.check(function, allowed::STATUS) {
                return status;
            }
            let Some(kind) = StatusKind::from_code(kind) else {
                return i.error(format!("{function}: s = {kind} is not an fmi2StatusKind"));
            };
            if value.is_null() {
                return i.error(format!("{function}: value is null"));
            }
            match answer(i, kind) {
                Answer::Value(v) => {
                    *value = v;
                    Status::Ok
                }
                Answer::None(why) => i.discard(format!("{function}({}): {why}", kind.name())),
            }
        })
    }
}

/// What each fmi2Get*Status call answers, for [`status`].
pub mod answer {
    use super::{Answer, Callbacks, Instance, Model, StatusKind, fmi2Boolean};
    use super::{fmi2Integer, fmi2Real, fmi2Status, fmi2String};

    /// Why a status kind has no answer.
    const SYNCHRONOUS: &str = "defined while fmi2DoStep is pending; this FMU steps \
                               synchronously (canRunAsynchronuously = false)";
    const OTHER_TYPE: &str = "not a status of this function's type";

    /// fmi2GetStatus: fmi2DoStepStatus only means something after fmi2Pending.
    pub fn status<M: Model>(_: &Instance<M, Callbacks>, kind: StatusKind) -> Answer<fmi2Status> {
        match kind {
            StatusKind::DoStepStatus => Answer::None(SYNCHRONOUS),
            _ => Answer::None(OTHER_TYPE),
        }
    }

    /// fmi2GetRealStatus: fmi2LastSuccessfulTime, where the last completed step ended
    /// (after a discarded step: where it started).
    pub fn real<M: Model>(i: &Instance<M, Callbacks>, kind: StatusKind) -> Answer<fmi2Real> {
        match kind {
            StatusKind::LastSuccessfulTime => Answer::Value(i.time()),
            _ => Answer::None(OTHER_TYPE),
        }
    }

    /// fmi2GetIntegerStatus: FMI 2.0 has no such status.
    pub fn integer<M: Model>(_: &Instance<M, Callbacks>, _: StatusKind) -> Answer<fmi2Integer> {
        Answer::None("FMI 2.0 defines no Integer status")
    }

    /// fmi2GetBooleanStatus: fmi2Terminated is false, the slave never asks to end the
    /// simulation.
    pub fn boolean<M: Model>(_: &Instance<M, Callbacks>, kind: StatusKind) -> Answer<fmi2Boolean> {
        match kind {
            StatusKind::Terminated => Answer::Value(0),
            _ => Answer::None(OTHER_TYPE),
        }
    }

    /// fmi2GetStringStatus: fmi2PendingStatus only means something after fmi2Pending.
    pub fn string<M: Model>(_: &Instance<M, Callbacks>, kind: StatusKind) -> Answer<fmi2String> {
        match kind {
            StatusKind::PendingStatus => Answer::None(SYNCHRONOUS),
            _ => Answer::None(OTHER_TYPE),
        }
    }
}

/// Exports every fmi2 function of fmi2Functions.h (FMI 2.0.4) for the model type `$model`,
/// in a module `fmi2_functions`, each checked at compile time against `fmi-sys`'s function
/// type. Each entry point with the shape of others is one line: an arm per shape writes
/// it.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        pub mod fmi2_functions {
            use $crate::fmi::export2 as x;
            use $crate::fmi::export2::fmi_sys_types::*;
            use $crate::fmi::instance::Instance;

            type Model = $model;

            macro_rules! check {
                ($name:ident, $ty:ident) => {
                    const _: $ty = Some($name);
                };
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                x::get_types_platform()
            }
            check!(fmi2GetTypesPlatform, fmi2GetTypesPlatformTYPE);

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                x::get_version()
            }
            check!(fmi2GetVersion, fmi2GetVersionTYPE);

            $crate::export_fmi2!(@forward fmi2SetDebugLogging, fmi2SetDebugLoggingTYPE, set_debug_logging(logging_on: fmi2Boolean, n: usize, categories: *const fmi2String));

            /// # Safety
            /// As the FMI standard requires of the importer.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: fmi2String,
                fmu_type: fmi2Type,
                fmu_guid: fmi2String,
                _fmu_resource_location: fmi2String,
                functions: *const fmi2CallbackFunctions,
                _visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe { x::instantiate::<Model>(instance_name, fmu_type, fmu_guid, functions, logging_on) }
            }
            check!(fmi2Instantiate, fmi2InstantiateTYPE);

            /// # Safety
            /// As the FMI standard requires of the importer.
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { x::free_instance::<Model>(c) }
            }
            check!(fmi2FreeInstance, fmi2FreeInstanceTYPE);

            $crate::export_fmi2!(@forward fmi2SetupExperiment, fmi2SetupExperimentTYPE, setup_experiment(tolerance_defined: fmi2Boolean, tolerance: fmi2Real, start_time: fmi2Real, stop_time_defined: fmi2Boolean, stop_time: fmi2Real));
            $crate::export_fmi2!(@transition fmi2EnterInitializationMode, fmi2EnterInitializationModeTYPE, Instance::enter_set_up_initialization_mode);
            $crate::export_fmi2!(@transition fmi2ExitInitializationMode, fmi2ExitInitializationModeTYPE, Instance::exit_initialization_mode);
            $crate::export_fmi2!(@transition fmi2Terminate, fmi2TerminateTYPE, Instance::terminate);
            $crate::export_fmi2!(@transition fmi2Reset, fmi2ResetTYPE, Instance::reset);

            $crate::export_fmi2!(@values fmi2GetReal, fmi2GetRealTYPE, *mut fmi2Real, Instance::get_float64);
            $crate::export_fmi2!(@values fmi2GetInteger, fmi2GetIntegerTYPE, *mut fmi2Integer, x::get_integers);
            $crate::export_fmi2!(@values fmi2GetBoolean, fmi2GetBooleanTYPE, *mut fmi2Boolean, x::get_booleans);
            $crate::export_fmi2!(@values fmi2GetString, fmi2GetStringTYPE, *mut fmi2String, Instance::get_string);
            $crate::export_fmi2!(@values fmi2SetReal, fmi2SetRealTYPE, *const fmi2Real, Instance::set_float64);
            $crate::export_fmi2!(@values fmi2SetInteger, fmi2SetIntegerTYPE, *const fmi2Integer, x::set_integers);
            $crate::export_fmi2!(@values fmi2SetBoolean, fmi2SetBooleanTYPE, *const fmi2Boolean, x::set_booleans);
            $crate::export_fmi2!(@values fmi2SetString, fmi2SetStringTYPE, *const fmi2String, $crate::fmi::boundary::set_strings);

            $crate::export_fmi2!(@shared fmi2GetFMUstate, fmi2GetFMUstateTYPE, get_fmu_state(state: *mut fmi2FMUstate));
            $crate::export_fmi2!(@shared fmi2SetFMUstate, fmi2SetFMUstateTYPE, set_fmu_state(state: fmi2FMUstate));
            $crate::export_fmi2!(@shared fmi2FreeFMUstate, fmi2FreeFMUstateTYPE, free_fmu_state(state: *mut fmi2FMUstate));
            $crate::export_fmi2!(@shared fmi2SerializedFMUstateSize, fmi2SerializedFMUstateSizeTYPE, serialized_fmu_state_size(state: fmi2FMUstate, size: *mut usize));
            $crate::export_fmi2!(@shared fmi2SerializeFMUstate, fmi2SerializeFMUstateTYPE, serialize_fmu_state(state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize));
            $crate::export_fmi2!(@shared fmi2DeSerializeFMUstate, fmi2DeSerializeFMUstateTYPE, deserialize_fmu_state(bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate));

            $crate::export_fmi2!(@transition fmi2EnterEventMode, fmi2EnterEventModeTYPE, Instance::enter_event_mode);
            $crate::export_fmi2!(@transition fmi2EnterContinuousTimeMode, fmi2EnterContinuousTimeModeTYPE, Instance::enter_continuous_time_mode);
            $crate::export_fmi2!(@vector fmi2GetContinuousStates, fmi2GetContinuousStatesTYPE, Instance::get_continuous_states);
            $crate::export_fmi2!(@vector fmi2GetDerivatives, fmi2GetDerivativesTYPE, Instance::get_derivatives);
            $crate::export_fmi2!(@vector fmi2GetEventIndicators, fmi2GetEventIndicatorsTYPE, Instance::get_event_indicators);
            $crate::export_fmi2!(@vector fmi2GetNominalsOfContinuousStates, fmi2GetNominalsOfContinuousStatesTYPE, Instance::get_nominals);
            $crate::export_fmi2!(@shared fmi2SetTime, fmi2SetTimeTYPE, set_time(time: fmi2Real));
            $crate::export_fmi2!(@forward fmi2SetContinuousStates, fmi2SetContinuousStatesTYPE, set_continuous_states(x: *const fmi2Real, nx: usize));
            $crate::export_fmi2!(@shared fmi2CompletedIntegratorStep, fmi2CompletedIntegratorStepTYPE, completed_integrator_step(no_set_fmu_state_prior: fmi2Boolean, enter_event_mode: *mut fmi2Boolean, terminate_simulation: *mut fmi2Boolean));
            $crate::export_fmi2!(@forward fmi2NewDiscreteStates, fmi2NewDiscreteStatesTYPE, new_discrete_states(event_info: *mut fmi2EventInfo));
            $crate::export_fmi2!(@forward fmi2GetDirectionalDerivative, fmi2GetDirectionalDerivativeTYPE, get_directional_derivative(unknowns: *const fmi2ValueReference, n_unknowns: usize, knowns: *const fmi2ValueReference, n_knowns: usize, dv_known: *const fmi2Real, dv_unknown: *mut fmi2Real));

            $crate::export_fmi2!(@unsupported fmi2SetRealInputDerivatives, fmi2SetRealInputDerivativesTYPE, (_vr: *const fmi2ValueReference, _nvr: usize, _order: *const fmi2Integer, _value: *const fmi2Real), NO_INPUT_INTERPOLATION);
            $crate::export_fmi2!(@unsupported fmi2GetRealOutputDerivatives, fmi2GetRealOutputDerivativesTYPE, (_vr: *const fmi2ValueReference, _nvr: usize, _order: *const fmi2Integer, _value: *mut fmi2Real), NO_OUTPUT_DERIVATIVES);
            $crate::export_fmi2!(@forward fmi2DoStep, fmi2DoStepTYPE, do_step(current_communication_point: fmi2Real, communication_step_size: fmi2Real, no_set_fmu_state_prior_to_current_point: fmi2Boolean));
            $crate::export_fmi2!(@unsupported fmi2CancelStep, fmi2CancelStepTYPE, (), SYNCHRONOUS);

            $crate::export_fmi2!(@status fmi2GetStatus, fmi2GetStatusTYPE, fmi2Status, status);
            $crate::export_fmi2!(@status fmi2GetRealStatus, fmi2GetRealStatusTYPE, fmi2Real, real);
            $crate::export_fmi2!(@status fmi2GetIntegerStatus, fmi2GetIntegerStatusTYPE, fmi2Integer, integer);
            $crate::export_fmi2!(@status fmi2GetBooleanStatus, fmi2GetBooleanStatusTYPE, fmi2Boolean, boolean);
            $crate::export_fmi2!(@status fmi2GetStringStatus, fmi2GetStringStatusTYPE, fmi2String, string);
        }
    };
    // An entry point that passes its arguments on to the function of the same name in
    // export2.
    (@forward $name:ident, $ty:ident, $function:ident($($arg:ident: $arg_ty:ty),*)) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, $($arg: $arg_ty),*) -> fmi2Status {
            unsafe { x::$function::<Model>(c, $($arg),*) }
        }
        check!($name, $ty);
    };
    // An entry point whose body boundary shares with FMI 3: `$function` there.
    (@shared $name:ident, $ty:ident, $function:ident($($arg:ident: $arg_ty:ty),*)) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, $($arg: $arg_ty),*) -> fmi2Status {
            x::status_code(unsafe { $crate::fmi::boundary::$function::<Model, x::Callbacks>(c, $($arg),*) })
        }
        check!($name, $ty);
    };
    // fmi2Get{Real, Integer} (`$values` a `*mut`) or fmi2Set{Real, Integer} (a `*const`).
    (@values $name:ident, $ty:ident, $values:ty, $call:path) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: $values) -> fmi2Status {
            unsafe { x::values::<Model, $values>(c, stringify!($name), vr, nvr, value, $call) }
        }
        check!($name, $ty);
    };
    (@status $name:ident, $ty:ident, $value:ty, $answer:ident) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, s: fmi2StatusKind, value: *mut $value) -> fmi2Status {
            unsafe { x::status::<Model, $value>(c, stringify!($name), s, value, x::answer::$answer) }
        }
        check!($name, $ty);
    };
    (@vector $name:ident, $ty:ident, $call:path) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, values: *mut fmi2Real, n: usize) -> fmi2Status {
            x::status_code(unsafe { $crate::fmi::boundary::get_vector::<Model, x::Callbacks>(c, stringify!($name), values, n, $call) })
        }
        check!($name, $ty);
    };
    (@transition $name:ident, $ty:ident, $call:path) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component) -> fmi2Status {
            unsafe { x::with::<Model>(c, stringify!($name), $call) }
        }
        check!($name, $ty);
    };
    (@unsupported $name:ident, $ty:ident, ($($arg:ident: $arg_ty:ty),*), $reason:ident) => {
        /// Not provided by this FMU: logs and returns fmi2Error.
        ///
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, $($arg: $arg_ty),*) -> fmi2Status {
            x::status_code(unsafe { $crate::fmi::boundary::unsupported::<Model, x::Callbacks>(c, stringify!($name), x::reason::$reason) })
        }
        check!($name, $ty);
    };
    (@no_type $name:ident, $ty:ident, $values:ty, $allowed:expr) => {
        /// This FMU has no variables of this type.
        ///
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            _value: $values,
        ) -> fmi2Status {
            x::status_code(unsafe { $crate::fmi::boundary::no_variables_of_type::<Model, x::Callbacks>(c, stringify!($name), $allowed, nvr, vr) })
        }
        check!($name, $ty);
    };
}

/// The fmi-sys types the exported functions use, for [`export_fmi2!`].
pub mod fmi_sys_types {
    pub use fmi_sys::fmi2::*;
}

/// The state an instance is in, for tests of the state machine.
///
/// # Safety
/// As [`with`].
pub unsafe fn state_of<M: Model>(c: fmi2Component) -> Option<State> {
    // SAFETY: as this function's contract.
    unsafe { boundary::state_of::<M, Callbacks>(c) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::export;
    use crate::fmi::plant::{self, PlantModel};
    use crate::fmi::plant_symbols::fmi2_functions::*;
    use crate::fmi::plant_symbols::fmi3GetFloat64;
    use fmi_sys::fmi2::logger::callback_logger_handler;
    use std::cell::RefCell;
    use std::ffi::CString;
    use std::ptr::{null, null_mut};

    thread_local! {
        /// (instance name, level, text) of every message this thread's instances logged.
        static LOGGED: RefCell<Vec<(String, log::Level, String)>> = const { RefCell::new(Vec::new()) };
    }

    /// The `log` records of fmi-sys's C logger, kept per thread.
    struct Capture;

    impl log::Log for Capture {
        fn enabled(&self, _: &log::Metadata) -> bool {
            true
        }

        fn log(&self, record: &log::Record) {
            let entry = (
                record.target().to_owned(),
                record.level(),
                record.args().to_string(),
            );
            LOGGED.with(|logged| logged.borrow_mut().push(entry));
        }

        fn flush(&self) {}
    }

    static CAPTURE: Capture = Capture;

    /// Callbacks whose logger formats like printf (fmi-sys's variadic C handler).
    fn callbacks() -> fmi2CallbackFunctions {
        // A second call in the same process finds the logger set: fine.
        let _ = log::set_logger(&CAPTURE);
        log::set_max_level(log::LevelFilter::Trace);
        fmi2CallbackFunctions {
            logger: Some(callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        }
    }

    fn logged() -> Vec<(String, log::Level, String)> {
        LOGGED.with(|logged| logged.borrow().clone())
    }

    /// The text of the last message logged.
    fn last() -> String {
        logged().pop().unwrap().2
    }

    fn new_component(name: &str, fmu_type: fmi2Type, guid: &str) -> fmi2Component {
        let (name, guid) = (CString::new(name).unwrap(), CString::new(guid).unwrap());
        let functions = callbacks();
        // SAFETY: valid strings and callbacks for the duration of the call.
        unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                null(),
                &functions,
                0,
                0,
            )
        }
    }

    /// A plant instance in stepComplete at t = 1 ms.
    fn stepping(name: &str) -> fmi2Component {
        let c = new_component(
            name,
            fmi2Type_fmi2CoSimulation,
            plant::DESCRIPTION.instantiation_token,
        );
        assert!(!c.is_null());
        // SAFETY: a live component.
        unsafe {
            let setup = fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            assert_eq!(setup, fmi2Status_fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status_fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Status_fmi2OK);
            assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 0), fmi2Status_fmi2OK);
        }
        c
    }

    #[test]
    fn the_logger_gets_the_instance_name_and_a_message_printf_leaves_alone() {
        let sink = Callbacks {
            environment: null_mut(),
            logger: callbacks().logger,
        };
        sink.emit(
            Status::Warning,
            "logStatusWarning",
            "arm",
            "12.00 % of %s, %d%%",
        );
        let last = logged().pop().unwrap();
        assert_eq!(
            last,
            ("arm".into(), log::Level::Warn, "12.00 % of %s, %d%%".into())
        );
    }

    #[test]
    fn instantiation_refuses_an_unknown_type_a_foreign_guid_and_no_callbacks() {
        let token = plant::DESCRIPTION.instantiation_token;
        let me = new_component("me", fmi2Type_fmi2ModelExchange, token);
        assert!(!me.is_null(), "the plant provides Model Exchange");
        // SAFETY: a live component, freed once.
        unsafe { fmi2FreeInstance(me) };
        assert!(new_component("me", 7, token).is_null());
        let (name, _, text) = logged().pop().unwrap();
        assert_eq!(name, "me");
        assert!(text.contains("fmuType = 7"), "{text}");
        let (name, lqr_token) = (
            CString::new("lqr").unwrap(),
            CString::new(crate::fmi::lqr::DESCRIPTION.instantiation_token).unwrap(),
        );
        let functions = callbacks();
        // SAFETY: valid strings and callbacks for the duration of the call.
        let lqr = unsafe {
            instantiate::<crate::fmi::lqr::LqrModel>(
                name.as_ptr(),
                fmi2Type_fmi2ModelExchange,
                lqr_token.as_ptr(),
                &functions,
                0,
            )
        };
        assert!(lqr.is_null());
        let text = last();
        assert!(text.contains("co-simulation only"), "{text}");
        assert!(new_component("other", fmi2Type_fmi2CoSimulation, "{0}").is_null());
        assert!(last().contains("fmi2Instantiate: fmuGUID \"{0}\""));
        assert!(new_component(" ", fmi2Type_fmi2CoSimulation, token).is_null());
        assert!(last().contains("instanceName"));
        let name = CString::new("x").unwrap();
        let guid = CString::new(token).unwrap();
        // SAFETY: valid strings; no callbacks at all.
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                null(),
                null(),
                0,
                0,
            )
        };
        assert!(c.is_null());
    }

    /// The library holds FMI 3 instances and FMI 2 components side by side: neither is
    /// taken for the other.
    #[test]
    fn a_component_of_one_version_is_refused_by_the_other() {
        let c = stepping("fmi2");
        let mut value = f64::NAN;
        // SAFETY: a live FMI 2 component, passed where FMI 3 expects an instance.
        unsafe {
            let status = fmi3GetFloat64(c, &plant::ANGLE, 1, &mut value, 1);
            assert_eq!(status, fmi_sys::fmi3::fmi3Status_fmi3Error);
            assert_eq!(export::state_of::<PlantModel>(c), None);
            assert_eq!(state_of::<PlantModel>(c), Some(State::StepMode));
            assert_eq!(
                fmi2GetReal(c, &plant::ANGLE, 1, &mut value),
                fmi2Status_fmi2OK
            );
            fmi2FreeInstance(c);
            assert_eq!(state_of::<PlantModel>(c), None);
        }
    }

    #[test]
    fn integers_carry_the_enumerations() {
        let c = new_component(
            "enums",
            fmi2Type_fmi2CoSimulation,
            plant::DESCRIPTION.instantiation_token,
        );
        let vrs = [plant::FORMULATION_VR, plant::INITIALIZATION_VR];
        // SAFETY: a live component; two value references, two values.
        unsafe {
            assert_eq!(
                fmi2SetInteger(c, vrs.as_ptr(), 2, [1, 2].as_ptr()),
                fmi2Status_fmi2OK
            );
            assert_eq!(
                fmi2SetInteger(c, vrs.as_ptr(), 1, [4].as_ptr()),
                fmi2Status_fmi2Error
            );
            assert!(last().contains("fmi2SetInteger: formulation = 4 is not an item"));
            assert_eq!(state_of::<PlantModel>(c), Some(State::Error));
            let mut values = [0; 2];
            assert_eq!(
                fmi2GetInteger(c, vrs.as_ptr(), 2, values.as_mut_ptr()),
                fmi2Status_fmi2OK
            );
            assert_eq!(values, [1, 2], "the rejected call changed nothing");
            assert_eq!(
                fmi2GetInteger(c, vrs.as_ptr(), 2, null_mut()),
                fmi2Status_fmi2Error
            );
            assert!(last().contains("vr or value is null with nvr = 2"));
            fmi2FreeInstance(c);
        }
    }

    /// fmi2Get*Status (4.2.3): after a discarded step the last successful time is the
    /// step's start and the slave does not ask to terminate; what it cannot tell is
    /// fmi2Discard; a kind that is none or a null value is fmi2Error.
    #[test]
    fn status_queries_after_a_discarded_step() {
        let c = stepping("status");
        // SAFETY: a live component; each value pointer is writable or null.
        unsafe {
            let moment = [1e300];
            assert_eq!(
                fmi2SetReal(c, &plant::EXTERNAL_MOMENT, 1, moment.as_ptr()),
                fmi2Status_fmi2OK
            );
            assert_eq!(fmi2DoStep(c, 1e-3, 1e-3, 0), fmi2Status_fmi2Discard);
            assert_eq!(state_of::<PlantModel>(c), Some(State::StepFailed));
            let mut time = f64::NAN;
            let status = fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut time);
            assert_eq!((status, time), (fmi2Status_fmi2OK, 1e-3));
            let mut terminated = 1;
            let status = fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut terminated);
            assert_eq!((status, terminated), (fmi2Status_fmi2OK, 0));
            let mut step_status = fmi2Status_fmi2Pending;
            let status = fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut step_status);
            assert_eq!(status, fmi2Status_fmi2Discard);
            assert!(last().contains("fmi2GetStatus(fmi2DoStepStatus)"));
            let mut text: fmi2String = null();
            let status = fmi2GetStringStatus(c, fmi2StatusKind_fmi2PendingStatus, &mut text);
            assert_eq!((status, text), (fmi2Status_fmi2Discard, null()));
            let mut integer = 7;
            let status = fmi2GetIntegerStatus(c, fmi2StatusKind_fmi2Terminated, &mut integer);
            assert_eq!((status, integer), (fmi2Status_fmi2Discard, 7));
            assert_eq!(
                state_of::<PlantModel>(c),
                Some(State::StepFailed),
                "a discard keeps the state"
            );
            assert_eq!(fmi2GetRealStatus(c, 42, &mut time), fmi2Status_fmi2Error);
            assert!(last().contains("s = 42 is not an fmi2StatusKind"));
            fmi2FreeInstance(c);
            let c = stepping("status");
            let status = fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, null_mut());
            assert_eq!(status, fmi2Status_fmi2Error);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn a_panic_is_fatal_and_every_later_call_too() {
        let c = stepping("panic");
        // SAFETY: a live component.
        unsafe {
            let status = with::<PlantModel>(c, "fmi2DoStep", |_| panic!("a test panic"));
            assert_eq!(status, fmi2Status_fmi2Fatal);
            assert!(last().contains("fmi2DoStep: internal error: a test panic"));
            assert_eq!(state_of::<PlantModel>(c), Some(State::Broken));
            let reset = fmi2Reset(c);
            assert_eq!(reset, fmi2Status_fmi2Fatal);
            assert!(last().contains("fatal (after fmi2Fatal)"));
            fmi2FreeInstance(c);
        }
    }
}
