//! The C boundary: every fmi3 function of the standard's header for one [`Model`]. This is
//! the only place with `unsafe`: raw pointers are checked and turned into slices and
//! references here, each body runs under `catch_unwind`, and the safe [`Instance`] does the
//! rest. [`export_fmi3!`](crate::export_fmi3) instantiates the symbols in an FMU's cdylib.

use super::Model;
use super::instance::{Instance, SavedState, Sink, State, Status, allowed};
use fmi_sys::fmi3::*;
use std::collections::HashSet;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;

/// The importer's log callback and environment.
pub struct Callback {
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
}

fn status_code(status: Status) -> fmi3Status {
    match status {
        Status::Ok => fmi3Status_fmi3OK,
        Status::Warning => fmi3Status_fmi3Warning,
        Status::Discard => fmi3Status_fmi3Discard,
        Status::Error => fmi3Status_fmi3Error,
        Status::Fatal => fmi3Status_fmi3Fatal,
    }
}

/// A C string without interior NULs.
fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).expect("NULs replaced")
}

impl Sink for Callback {
    fn emit(&self, status: Status, category: &str, message: &str) {
        if let Some(log) = self.log {
            let category = c_string(category);
            let message = c_string(message);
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

/// What an `fmi3Instance` points to: the instance and the FMU states it handed out.
pub struct Handle<M: Model> {
    instance: Instance<M, Callback>,
    states: Vec<*mut SavedState<M>>,
}

/// Addresses of the live instances of every FMU in this library, so that a dangling or
/// foreign pointer is refused instead of followed.
static LIVE: Mutex<Option<HashSet<usize>>> = Mutex::new(None);

fn live() -> std::sync::MutexGuard<'static, Option<HashSet<usize>>> {
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// The handle behind `instance`, if it is a live instance of this library.
///
/// # Safety
/// `instance` is null, or a pointer this library returned and has not freed.
unsafe fn handle<'a, M: Model>(instance: fmi3Instance) -> Option<&'a mut Handle<M>> {
    let known = live()
        .as_ref()
        .is_some_and(|set| set.contains(&(instance as usize)));
    // SAFETY: a registered address is a live Box<Handle<M>> of this FMU's model.
    known.then(|| unsafe { &mut *instance.cast::<Handle<M>>() })
}

/// The message of a panic payload.
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `body` on the instance: a null or unknown instance is fmi3Error, a panic fmi3Fatal.
///
/// # Safety
/// As [`handle`].
pub unsafe fn with<M: Model>(
    instance: fmi3Instance,
    function: &str,
    body: impl FnOnce(&mut Handle<M>) -> Status,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    let Some(h) = (unsafe { handle::<M>(instance) }) else {
        return fmi3Status_fmi3Error;
    };
    let pointer: *mut Handle<M> = h;
    match catch_unwind(AssertUnwindSafe(|| body(h))) {
        Ok(status) => status_code(status),
        Err(payload) => {
            // SAFETY: the handle outlives the call; the body's borrow ended with the panic.
            let h = unsafe { &mut *pointer };
            let message = panic_message(payload.as_ref());
            status_code(
                h.instance
                    .fatal(format!("{function}: internal error: {message}")),
            )
        }
    }
}

/// A slice from a C array; None if the pointer is null while `n > 0`.
///
/// # Safety
/// A non-null `pointer` points to `n` valid elements.
unsafe fn slice<'a, T>(pointer: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if pointer.is_null() {
        None
    } else {
        // SAFETY: as this function's contract.
        Some(unsafe { std::slice::from_raw_parts(pointer, n) })
    }
}

/// A mutable slice from a C array; None if the pointer is null while `n > 0`.
///
/// # Safety
/// A non-null `pointer` points to `n` valid, writable elements.
unsafe fn slice_mut<'a, T>(pointer: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if pointer.is_null() {
        None
    } else {
        // SAFETY: as this function's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(pointer, n) })
    }
}

/// A UTF-8 string from a C string; None if null or not UTF-8.
///
/// # Safety
/// A non-null `pointer` is a NUL-terminated string.
unsafe fn text<'a>(pointer: fmi3String) -> Option<&'a str> {
    if pointer.is_null() {
        return None;
    }
    // SAFETY: as this function's contract.
    unsafe { CStr::from_ptr(pointer) }.to_str().ok()
}

pub fn get_version() -> *const c_char {
    fmi3Version.as_ptr().cast()
}

/// fmi3InstantiateCoSimulation.
///
/// # Safety
/// Pointers are null or valid as the standard requires.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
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
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: as this function's contract.
        let (name, token) = unsafe { (text(instance_name), text(instantiation_token)) };
        let (Some(name), Some(token)) = (name, token) else {
            callback.emit(
                Status::Error,
                "logStatusError",
                "fmi3InstantiateCoSimulation: instanceName and instantiationToken must be UTF-8 strings",
            );
            return std::ptr::null_mut();
        };
        if event_mode_used {
            callback.emit(
                Status::Error,
                "logStatusError",
                &format!("fmi3InstantiateCoSimulation: {name}: event mode is not supported (hasEventMode = false)"),
            );
            return std::ptr::null_mut();
        }
        match Instance::<M, Callback>::new(name, token, logging_on, callback) {
            Ok(instance) => {
                let pointer = Box::into_raw(Box::new(Handle {
                    instance,
                    states: Vec::new(),
                }));
                live()
                    .get_or_insert_with(HashSet::new)
                    .insert(pointer as usize);
                pointer.cast()
            }
            Err((callback, message)) => {
                callback.emit(Status::Error, "logStatusError", &message);
                std::ptr::null_mut()
            }
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi3InstantiateModelExchange and fmi3InstantiateScheduledExecution: not provided.
pub fn instantiate_other(
    kind: &str,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let callback = Callback {
        environment: instance_environment,
        log: log_message,
    };
    callback.emit(
        Status::Error,
        "logStatusError",
        &format!("fmi3Instantiate{kind}: this FMU provides co-simulation only"),
    );
    std::ptr::null_mut()
}

/// fmi3FreeInstance: allowed in every state; frees the instance and its FMU states.
///
/// # Safety
/// As [`handle`].
pub unsafe fn free_instance<M: Model>(instance: fmi3Instance) {
    let removed = {
        let mut live = live();
        let removed = live
            .as_mut()
            .is_some_and(|set| set.remove(&(instance as usize)));
        // Dropped with the last instance: importers (fmpy) unload the library after each
        // fmi3FreeInstance, and a table that outlived it would be lost at dlclose.
        if live.as_ref().is_some_and(HashSet::is_empty) {
            *live = None;
        }
        removed
    };
    if removed {
        // SAFETY: the address was registered by instantiate and is removed now, once.
        let handle = unsafe { Box::from_raw(instance.cast::<Handle<M>>()) };
        for state in &handle.states {
            // SAFETY: each registered state is a live Box this instance allocated.
            drop(unsafe { Box::from_raw(*state) });
        }
    }
}

/// # Safety
/// As [`handle`]; `categories` points to `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: Model>(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3SetDebugLogging", |h| {
            let i = &mut h.instance;
            if let Err(status) = i.check("fmi3SetDebugLogging", allowed::SETTABLE) {
                return status;
            }
            let Some(pointers) = slice(categories, n) else {
                return i.error("fmi3SetDebugLogging: categories is null");
            };
            let mut names = Vec::with_capacity(n);
            for &p in pointers {
                match text(p) {
                    Some(name) => names.push(name),
                    None => return i.error("fmi3SetDebugLogging: a category is null or not UTF-8"),
                }
            }
            i.set_debug_logging(logging_on, &names)
        })
    }
}

/// # Safety
/// As [`handle`].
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
        with::<M>(instance, "fmi3EnterInitializationMode", |h| {
            h.instance.enter_initialization_mode(
                tolerance_defined.then_some(tolerance),
                start_time,
                stop_time_defined.then_some(stop_time),
            )
        })
    }
}

/// A call that only changes the state: ExitInitializationMode, Terminate, Reset.
///
/// # Safety
/// As [`handle`].
pub unsafe fn transition<M: Model>(
    instance: fmi3Instance,
    function: &str,
    call: fn(&mut Instance<M, Callback>) -> Status,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe { with::<M>(instance, function, |h| call(&mut h.instance)) }
}

/// Why this FMU provides a function in no state, for the message of [`unsupported`].
pub mod reason {
    pub const NO_EVENT_MODE: &str = "hasEventMode = false: it has no Event Mode";
    pub const NO_STRUCTURAL_PARAMETERS: &str =
        "no structural parameters: it has no Configuration Mode";
    pub const NO_CLOCKS: &str = "it has no Clock variables";
    pub const NO_DEPENDENCIES: &str = "providesPerElementDependencies = false";
    pub const NO_DIRECTIONAL_DERIVATIVES: &str = "providesDirectionalDerivatives = false";
    pub const NO_ADJOINT_DERIVATIVES: &str = "providesAdjointDerivatives = false";
    pub const NO_OUTPUT_DERIVATIVES: &str = "maxOutputDerivativeOrder = 0";
    pub const MODEL_EXCHANGE: &str = "a Model Exchange function";
    pub const SCHEDULED_EXECUTION: &str = "a Scheduled Execution function";
}

/// A function this FMU does not provide, for `reason`: logged, fmi3Error.
///
/// # Safety
/// As [`handle`].
pub unsafe fn unsupported<M: Model>(
    instance: fmi3Instance,
    function: &str,
    reason: &str,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, function, |h| {
            h.instance.unsupported(function, reason)
        })
    }
}

/// Get or set of a type this FMU has no variables of: fine for zero value references in
/// the `allowed` states (those of fmi3Get or of fmi3Set).
///
/// # Safety
/// As [`handle`].
pub unsafe fn no_variables_of_type<M: Model>(
    instance: fmi3Instance,
    function: &str,
    allowed: u8,
    n_value_references: usize,
    value_references: *const fmi3ValueReference,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, function, |h| {
            let i = &mut h.instance;
            if let Err(status) = i.check(function, allowed) {
                return status;
            }
            if n_value_references == 0 {
                return Status::Ok;
            }
            let first = slice(value_references, n_value_references).map(|v| v[0]);
            i.error(format!(
                "{function}: this FMU has no variable of that type (value reference {})",
                first.map_or("null".into(), |vr| vr.to_string())
            ))
        })
    }
}

/// The value references and values of a get or set call, checked for null pointers.
macro_rules! arrays {
    ($i:expr, $function:expr, $vrs:expr, $n_vrs:expr, $values:expr, $n_values:expr, $slice:ident) => {{
        // The caller's unsafe block: the arrays have the given lengths, or are null.
        let arrays = (slice($vrs, $n_vrs), $slice($values, $n_values));
        match arrays {
            (Some(vrs), Some(values)) => (vrs, values),
            _ => {
                return $i.error(format!(
                    "{}: valueReferences or values is null with nValueReferences = {}, nValues = {}",
                    $function, $n_vrs, $n_values
                ));
            }
        }
    }};
}

/// # Safety
/// As [`handle`]; the arrays have the lengths given, or are null.
pub unsafe fn get_float64<M: Model>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3GetFloat64", |h| {
            let i = &mut h.instance;
            let (vrs, values) =
                arrays!(i, "fmi3GetFloat64", vrs, n_vrs, values, n_values, slice_mut);
            i.get_float64(vrs, values)
        })
    }
}

/// # Safety
/// As [`get_float64`].
pub unsafe fn set_float64<M: Model>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3SetFloat64", |h| {
            let i = &mut h.instance;
            let (vrs, values) = arrays!(i, "fmi3SetFloat64", vrs, n_vrs, values, n_values, slice);
            i.set_float64(vrs, values)
        })
    }
}

/// # Safety
/// As [`get_float64`].
pub unsafe fn get_int64<M: Model>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: *mut fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3GetInt64", |h| {
            let i = &mut h.instance;
            let (vrs, values) = arrays!(i, "fmi3GetInt64", vrs, n_vrs, values, n_values, slice_mut);
            i.get_int64(vrs, values)
        })
    }
}

/// # Safety
/// As [`get_float64`].
pub unsafe fn set_int64<M: Model>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vrs: usize,
    values: *const fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3SetInt64", |h| {
            let i = &mut h.instance;
            let (vrs, values) = arrays!(i, "fmi3SetInt64", vrs, n_vrs, values, n_values, slice);
            i.set_int64(vrs, values)
        })
    }
}

/// # Safety
/// As [`handle`]; the out-pointers are null (refused) or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    instance: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3DoStep", |h| {
            let outputs = [
                ("eventHandlingNeeded", event_handling_needed.is_null()),
                ("terminateSimulation", terminate_simulation.is_null()),
                ("earlyReturn", early_return.is_null()),
                ("lastSuccessfulTime", last_successful_time.is_null()),
            ];
            if let Some((name, _)) = outputs.iter().find(|(_, null)| *null) {
                return h.instance.error(format!(
                    "fmi3DoStep: {name} is null: the standard requires all four output \
                     arguments (eventHandlingNeeded, terminateSimulation, earlyReturn, \
                     lastSuccessfulTime)"
                ));
            }
            let (status, reached) = h
                .instance
                .do_step(current_communication_point, communication_step_size);
            // Checked above: none is null.
            *event_handling_needed = false;
            *terminate_simulation = false;
            *early_return = false;
            *last_successful_time = reached;
            status
        })
    }
}

impl<M: Model> Handle<M> {
    fn owns(&self, state: fmi3FMUState) -> bool {
        self.states.contains(&state.cast())
    }

    /// Stores `saved` in `*slot`: into the state already there if it is one of this
    /// instance's, else in a new one.
    ///
    /// # Safety
    /// `slot` is valid for reads and writes.
    unsafe fn store(
        &mut self,
        function: &str,
        slot: *mut fmi3FMUState,
        saved: SavedState<M>,
    ) -> Status {
        // SAFETY: as this function's contract.
        let existing = unsafe { *slot };
        if existing.is_null() {
            let pointer = Box::into_raw(Box::new(saved));
            self.states.push(pointer);
            // SAFETY: as this function's contract.
            unsafe { *slot = pointer.cast() };
            Status::Ok
        } else if self.owns(existing) {
            // SAFETY: an owned state is a live Box<SavedState<M>>.
            unsafe { *existing.cast::<SavedState<M>>() = saved };
            Status::Ok
        } else {
            self.instance.error(format!(
                "{function}: *FMUState is not null and not a state of this instance"
            ))
        }
    }

    /// The state behind `state` if this instance handed it out.
    fn saved(&mut self, function: &str, state: fmi3FMUState) -> Result<&SavedState<M>, Status> {
        if self.owns(state) {
            // SAFETY: an owned state is a live Box<SavedState<M>>.
            Ok(unsafe { &*state.cast::<SavedState<M>>() })
        } else {
            Err(self.instance.error(format!(
                "{function}: FMUState is not a state of this instance"
            )))
        }
    }
}

/// # Safety
/// As [`handle`]; `state` is null or valid for reads and writes.
pub unsafe fn get_fmu_state<M: Model>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3GetFMUState", |h| {
            if state.is_null() {
                return h.instance.error("fmi3GetFMUState: FMUState is null");
            }
            match h.instance.save() {
                Ok(saved) => h.store("fmi3GetFMUState", state, saved),
                Err(status) => status,
            }
        })
    }
}

/// # Safety
/// As [`handle`].
pub unsafe fn set_fmu_state<M: Model>(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3SetFMUState", |h| {
            match h.saved("fmi3SetFMUState", state) {
                Ok(saved) => {
                    let saved = saved.clone();
                    h.instance.restore(&saved)
                }
                Err(status) => status,
            }
        })
    }
}

/// # Safety
/// As [`handle`]; `state` is null or valid for reads and writes.
pub unsafe fn free_fmu_state<M: Model>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3FreeFMUState", |h| {
            if let Err(status) = h.instance.check("fmi3FreeFMUState", allowed::SETTABLE) {
                return status;
            }
            if state.is_null() || (*state).is_null() {
                return Status::Ok;
            }
            let pointer = *state;
            if !h.owns(pointer) {
                return h
                    .instance
                    .error("fmi3FreeFMUState: FMUState is not a state of this instance");
            }
            h.states.retain(|&s| s != pointer.cast());
            drop(Box::from_raw(pointer.cast::<SavedState<M>>()));
            *state = std::ptr::null_mut();
            Status::Ok
        })
    }
}

/// # Safety
/// As [`handle`]; `size` is writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3SerializedFMUStateSize", |h| {
            let saved = match h.saved("fmi3SerializedFMUStateSize", state) {
                Ok(saved) => saved.clone(),
                Err(status) => return status,
            };
            if size.is_null() {
                return h.instance.error("fmi3SerializedFMUStateSize: size is null");
            }
            match h.instance.serialize(&saved) {
                Ok(bytes) => {
                    *size = bytes.len();
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

/// # Safety
/// As [`handle`]; `bytes` points to `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3SerializeFMUState", |h| {
            let saved = match h.saved("fmi3SerializeFMUState", state) {
                Ok(saved) => saved.clone(),
                Err(status) => return status,
            };
            let data = match h.instance.serialize(&saved) {
                Ok(data) => data,
                Err(status) => return status,
            };
            match slice_mut(bytes, size) {
                Some(out) if out.len() == data.len() => {
                    out.copy_from_slice(&data);
                    Status::Ok
                }
                Some(_) => h.instance.error(format!(
                    "fmi3SerializeFMUState: the buffer holds {size} bytes, the state needs {}",
                    data.len()
                )),
                None => h.instance.error(format!(
                    "fmi3SerializeFMUState: serializedState is null (size = {size})"
                )),
            }
        })
    }
}

/// # Safety
/// As [`handle`]; `bytes` points to `size` bytes; `state` is valid for reads and writes.
pub unsafe fn deserialize_fmu_state<M: Model>(
    instance: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: as this function's contract.
    unsafe {
        with::<M>(instance, "fmi3DeserializeFMUState", |h| {
            let (Some(data), false) = (slice(bytes, size), state.is_null()) else {
                return h
                    .instance
                    .error("fmi3DeserializeFMUState: serializedState or FMUState is null");
            };
            match h.instance.deserialize(data) {
                Ok(saved) => h.store("fmi3DeserializeFMUState", state, saved),
                Err(status) => status,
            }
        })
    }
}

/// The state an instance is in, for tests of the state machine.
///
/// # Safety
/// As [`handle`].
pub unsafe fn state_of<M: Model>(instance: fmi3Instance) -> Option<State> {
    // SAFETY: as this function's contract.
    unsafe { handle::<M>(instance) }.map(|h| h.instance.state())
}

/// Exports every fmi3 function of the FMI 3.0 header for the model type `$model`, each
/// checked at compile time against `fmi-sys`'s function type.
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

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SetDebugLogging(
            instance: fmi3Instance,
            logging_on: fmi3Boolean,
            n: usize,
            categories: *const fmi3String,
        ) -> fmi3Status {
            unsafe { x::set_debug_logging::<$model>(instance, logging_on, n, categories) }
        }
        check!(fmi3SetDebugLogging, fmi3SetDebugLoggingTYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            _instance_name: fmi3String,
            _instantiation_token: fmi3String,
            _resource_path: fmi3String,
            _visible: fmi3Boolean,
            _logging_on: fmi3Boolean,
            instance_environment: fmi3InstanceEnvironment,
            log_message: fmi3LogMessageCallback,
        ) -> fmi3Instance {
            x::instantiate_other("ModelExchange", instance_environment, log_message)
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
                x::instantiate_co_simulation::<$model>(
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

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3EnterInitializationMode(
            instance: fmi3Instance,
            tolerance_defined: fmi3Boolean,
            tolerance: fmi3Float64,
            start_time: fmi3Float64,
            stop_time_defined: fmi3Boolean,
            stop_time: fmi3Float64,
        ) -> fmi3Status {
            unsafe {
                x::enter_initialization_mode::<$model>(
                    instance,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
        }
        check!(fmi3EnterInitializationMode, fmi3EnterInitializationModeTYPE);

        $crate::export_fmi3!(@transition $model, fmi3ExitInitializationMode, fmi3ExitInitializationModeTYPE, Instance::exit_initialization_mode);
        $crate::export_fmi3!(@transition $model, fmi3Terminate, fmi3TerminateTYPE, Instance::terminate);
        $crate::export_fmi3!(@transition $model, fmi3Reset, fmi3ResetTYPE, Instance::reset);

        $crate::export_fmi3!(@unsupported $model, fmi3EnterEventMode, fmi3EnterEventModeTYPE, (), NO_EVENT_MODE);
        $crate::export_fmi3!(@unsupported $model, fmi3EnterConfigurationMode, fmi3EnterConfigurationModeTYPE, (), NO_STRUCTURAL_PARAMETERS);
        $crate::export_fmi3!(@unsupported $model, fmi3ExitConfigurationMode, fmi3ExitConfigurationModeTYPE, (), NO_STRUCTURAL_PARAMETERS);
        $crate::export_fmi3!(@unsupported $model, fmi3EvaluateDiscreteStates, fmi3EvaluateDiscreteStatesTYPE, (), NO_EVENT_MODE);
        $crate::export_fmi3!(@unsupported $model, fmi3EnterContinuousTimeMode, fmi3EnterContinuousTimeModeTYPE, (), MODEL_EXCHANGE);
        $crate::export_fmi3!(@unsupported $model, fmi3EnterStepMode, fmi3EnterStepModeTYPE, (), NO_EVENT_MODE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3GetFloat64(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            n_vrs: usize,
            values: *mut fmi3Float64,
            n_values: usize,
        ) -> fmi3Status {
            unsafe { x::get_float64::<$model>(instance, vrs, n_vrs, values, n_values) }
        }
        check!(fmi3GetFloat64, fmi3GetFloat64TYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SetFloat64(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            n_vrs: usize,
            values: *const fmi3Float64,
            n_values: usize,
        ) -> fmi3Status {
            unsafe { x::set_float64::<$model>(instance, vrs, n_vrs, values, n_values) }
        }
        check!(fmi3SetFloat64, fmi3SetFloat64TYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3GetInt64(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            n_vrs: usize,
            values: *mut fmi3Int64,
            n_values: usize,
        ) -> fmi3Status {
            unsafe { x::get_int64::<$model>(instance, vrs, n_vrs, values, n_values) }
        }
        check!(fmi3GetInt64, fmi3GetInt64TYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SetInt64(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            n_vrs: usize,
            values: *const fmi3Int64,
            n_values: usize,
        ) -> fmi3Status {
            unsafe { x::set_int64::<$model>(instance, vrs, n_vrs, values, n_values) }
        }
        check!(fmi3SetInt64, fmi3SetInt64TYPE);

        $crate::export_fmi3!(@no_type $model, fmi3GetFloat32, fmi3GetFloat32TYPE, *mut fmi3Float32, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetInt8, fmi3GetInt8TYPE, *mut fmi3Int8, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetUInt8, fmi3GetUInt8TYPE, *mut fmi3UInt8, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetInt16, fmi3GetInt16TYPE, *mut fmi3Int16, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetUInt16, fmi3GetUInt16TYPE, *mut fmi3UInt16, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetInt32, fmi3GetInt32TYPE, *mut fmi3Int32, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetUInt32, fmi3GetUInt32TYPE, *mut fmi3UInt32, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetUInt64, fmi3GetUInt64TYPE, *mut fmi3UInt64, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetBoolean, fmi3GetBooleanTYPE, *mut fmi3Boolean, GET);
        $crate::export_fmi3!(@no_type $model, fmi3GetString, fmi3GetStringTYPE, *mut fmi3String, GET);
        $crate::export_fmi3!(@no_type $model, fmi3SetFloat32, fmi3SetFloat32TYPE, *const fmi3Float32, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetInt8, fmi3SetInt8TYPE, *const fmi3Int8, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetUInt8, fmi3SetUInt8TYPE, *const fmi3UInt8, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetInt16, fmi3SetInt16TYPE, *const fmi3Int16, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetUInt16, fmi3SetUInt16TYPE, *const fmi3UInt16, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetInt32, fmi3SetInt32TYPE, *const fmi3Int32, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetUInt32, fmi3SetUInt32TYPE, *const fmi3UInt32, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetUInt64, fmi3SetUInt64TYPE, *const fmi3UInt64, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetBoolean, fmi3SetBooleanTYPE, *const fmi3Boolean, SET);
        $crate::export_fmi3!(@no_type $model, fmi3SetString, fmi3SetStringTYPE, *const fmi3String, SET);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3GetBinary(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            n_vrs: usize,
            _sizes: *mut usize,
            _values: *mut fmi3Binary,
            _n_values: usize,
        ) -> fmi3Status {
            unsafe {
                x::no_variables_of_type::<$model>(
                    instance,
                    "fmi3GetBinary",
                    $crate::fmi::instance::allowed::GET,
                    n_vrs,
                    vrs,
                )
            }
        }
        check!(fmi3GetBinary, fmi3GetBinaryTYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SetBinary(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            n_vrs: usize,
            _sizes: *const usize,
            _values: *const fmi3Binary,
            _n_values: usize,
        ) -> fmi3Status {
            unsafe {
                x::no_variables_of_type::<$model>(
                    instance,
                    "fmi3SetBinary",
                    $crate::fmi::instance::allowed::SET,
                    n_vrs,
                    vrs,
                )
            }
        }
        check!(fmi3SetBinary, fmi3SetBinaryTYPE);

        $crate::export_fmi3!(@unsupported $model, fmi3GetClock, fmi3GetClockTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _values: *mut fmi3Clock), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3SetClock, fmi3SetClockTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _values: *const fmi3Clock), NO_CLOCKS);

        $crate::export_fmi3!(@unsupported $model, fmi3GetNumberOfVariableDependencies, fmi3GetNumberOfVariableDependenciesTYPE, (_vr: fmi3ValueReference, _n: *mut usize), NO_DEPENDENCIES);
        $crate::export_fmi3!(@unsupported $model, fmi3GetVariableDependencies, fmi3GetVariableDependenciesTYPE, (_dependent: fmi3ValueReference, _element_indices_of_dependent: *mut usize, _independents: *mut fmi3ValueReference, _element_indices_of_independents: *mut usize, _dependency_kinds: *mut fmi3DependencyKind, _n: usize), NO_DEPENDENCIES);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
            unsafe { x::get_fmu_state::<$model>(instance, state) }
        }
        check!(fmi3GetFMUState, fmi3GetFMUStateTYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
            unsafe { x::set_fmu_state::<$model>(instance, state) }
        }
        check!(fmi3SetFMUState, fmi3SetFMUStateTYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
            unsafe { x::free_fmu_state::<$model>(instance, state) }
        }
        check!(fmi3FreeFMUState, fmi3FreeFMUStateTYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
            instance: fmi3Instance,
            state: fmi3FMUState,
            size: *mut usize,
        ) -> fmi3Status {
            unsafe { x::serialized_fmu_state_size::<$model>(instance, state, size) }
        }
        check!(fmi3SerializedFMUStateSize, fmi3SerializedFMUStateSizeTYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3SerializeFMUState(
            instance: fmi3Instance,
            state: fmi3FMUState,
            bytes: *mut fmi3Byte,
            size: usize,
        ) -> fmi3Status {
            unsafe { x::serialize_fmu_state::<$model>(instance, state, bytes, size) }
        }
        check!(fmi3SerializeFMUState, fmi3SerializeFMUStateTYPE);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3DeserializeFMUState(
            instance: fmi3Instance,
            bytes: *const fmi3Byte,
            size: usize,
            state: *mut fmi3FMUState,
        ) -> fmi3Status {
            unsafe { x::deserialize_fmu_state::<$model>(instance, bytes, size, state) }
        }
        check!(fmi3DeserializeFMUState, fmi3DeserializeFMUStateTYPE);

        $crate::export_fmi3!(@unsupported $model, fmi3GetDirectionalDerivative, fmi3GetDirectionalDerivativeTYPE, (_unknowns: *const fmi3ValueReference, _n_unknowns: usize, _knowns: *const fmi3ValueReference, _n_knowns: usize, _seed: *const fmi3Float64, _n_seed: usize, _sensitivity: *mut fmi3Float64, _n_sensitivity: usize), NO_DIRECTIONAL_DERIVATIVES);
        $crate::export_fmi3!(@unsupported $model, fmi3GetAdjointDerivative, fmi3GetAdjointDerivativeTYPE, (_unknowns: *const fmi3ValueReference, _n_unknowns: usize, _knowns: *const fmi3ValueReference, _n_knowns: usize, _seed: *const fmi3Float64, _n_seed: usize, _sensitivity: *mut fmi3Float64, _n_sensitivity: usize), NO_ADJOINT_DERIVATIVES);
        $crate::export_fmi3!(@unsupported $model, fmi3GetIntervalDecimal, fmi3GetIntervalDecimalTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3GetIntervalFraction, fmi3GetIntervalFractionTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3GetShiftDecimal, fmi3GetShiftDecimalTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _shifts: *mut fmi3Float64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3GetShiftFraction, fmi3GetShiftFractionTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3SetIntervalDecimal, fmi3SetIntervalDecimalTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _intervals: *const fmi3Float64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3SetIntervalFraction, fmi3SetIntervalFractionTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3SetShiftDecimal, fmi3SetShiftDecimalTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _shifts: *const fmi3Float64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3SetShiftFraction, fmi3SetShiftFractionTYPE, (_vrs: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64), NO_CLOCKS);
        $crate::export_fmi3!(@unsupported $model, fmi3UpdateDiscreteStates, fmi3UpdateDiscreteStatesTYPE, (_discrete_states_need_update: *mut fmi3Boolean, _terminate_simulation: *mut fmi3Boolean, _nominals_changed: *mut fmi3Boolean, _values_changed: *mut fmi3Boolean, _next_event_time_defined: *mut fmi3Boolean, _next_event_time: *mut fmi3Float64), NO_EVENT_MODE);
        $crate::export_fmi3!(@unsupported $model, fmi3CompletedIntegratorStep, fmi3CompletedIntegratorStepTYPE, (_no_set_fmu_state_prior: fmi3Boolean, _enter_event_mode: *mut fmi3Boolean, _terminate_simulation: *mut fmi3Boolean), MODEL_EXCHANGE);
        $crate::export_fmi3!(@unsupported $model, fmi3SetTime, fmi3SetTimeTYPE, (_time: fmi3Float64), MODEL_EXCHANGE);
        $crate::export_fmi3!(@unsupported $model, fmi3SetContinuousStates, fmi3SetContinuousStatesTYPE, (_states: *const fmi3Float64, _n: usize), MODEL_EXCHANGE);
        $crate::export_fmi3!(@unsupported $model, fmi3GetContinuousStateDerivatives, fmi3GetContinuousStateDerivativesTYPE, (_derivatives: *mut fmi3Float64, _n: usize), MODEL_EXCHANGE);
        $crate::export_fmi3!(@unsupported $model, fmi3GetEventIndicators, fmi3GetEventIndicatorsTYPE, (_indicators: *mut fmi3Float64, _n: usize), MODEL_EXCHANGE);
        $crate::export_fmi3!(@unsupported $model, fmi3GetContinuousStates, fmi3GetContinuousStatesTYPE, (_states: *mut fmi3Float64, _n: usize), MODEL_EXCHANGE);
        $crate::export_fmi3!(@unsupported $model, fmi3GetNominalsOfContinuousStates, fmi3GetNominalsOfContinuousStatesTYPE, (_nominals: *mut fmi3Float64, _n: usize), MODEL_EXCHANGE);
        $crate::export_fmi3!(@unsupported $model, fmi3GetNumberOfEventIndicators, fmi3GetNumberOfEventIndicatorsTYPE, (_n: *mut usize), MODEL_EXCHANGE);
        $crate::export_fmi3!(@unsupported $model, fmi3GetNumberOfContinuousStates, fmi3GetNumberOfContinuousStatesTYPE, (_n: *mut usize), MODEL_EXCHANGE);
        $crate::export_fmi3!(@unsupported $model, fmi3GetOutputDerivatives, fmi3GetOutputDerivativesTYPE, (_vrs: *const fmi3ValueReference, _n_vrs: usize, _orders: *const fmi3Int32, _values: *mut fmi3Float64, _n_values: usize), NO_OUTPUT_DERIVATIVES);
        $crate::export_fmi3!(@unsupported $model, fmi3ActivateModelPartition, fmi3ActivateModelPartitionTYPE, (_clock_reference: fmi3ValueReference, _activation_time: fmi3Float64), SCHEDULED_EXECUTION);

        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi3DoStep(
            instance: fmi3Instance,
            current_communication_point: fmi3Float64,
            communication_step_size: fmi3Float64,
            _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
            event_handling_needed: *mut fmi3Boolean,
            terminate_simulation: *mut fmi3Boolean,
            early_return: *mut fmi3Boolean,
            last_successful_time: *mut fmi3Float64,
        ) -> fmi3Status {
            unsafe {
                x::do_step::<$model>(
                    instance,
                    current_communication_point,
                    communication_step_size,
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                )
            }
        }
        check!(fmi3DoStep, fmi3DoStepTYPE);
    };
    (@transition $model:ty, $name:ident, $ty:ident, $call:path) => {
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance) -> fmi3Status {
            unsafe { x::transition::<$model>(instance, stringify!($name), $call) }
        }
        check!($name, $ty);
    };
    (@unsupported $model:ty, $name:ident, $ty:ident, (), $reason:ident) => {
        /// Not provided by this FMU: logs and returns fmi3Error.
        ///
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance) -> fmi3Status {
            unsafe { x::unsupported::<$model>(instance, stringify!($name), x::reason::$reason) }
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
            unsafe { x::unsupported::<$model>(instance, stringify!($name), x::reason::$reason) }
        }
        check!($name, $ty);
    };
    (@no_type $model:ty, $name:ident, $ty:ident, $values:ty, $allowed:ident) => {
        /// This FMU has no variables of this type.
        ///
        /// # Safety
        /// As the FMI standard requires of the importer.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vrs: *const fmi3ValueReference,
            n_vrs: usize,
            _values: $values,
            _n_values: usize,
        ) -> fmi3Status {
            unsafe {
                x::no_variables_of_type::<$model>(
                    instance,
                    stringify!($name),
                    $crate::fmi::instance::allowed::$allowed,
                    n_vrs,
                    vrs,
                )
            }
        }
        check!($name, $ty);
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
    use std::ptr::{null, null_mut};

    /// A plant instance in Step Mode at t = 0, without a logger.
    fn stepping() -> fmi3Instance {
        let name = CString::new("export").unwrap();
        let token = CString::new(plant::DESCRIPTION.instantiation_token).unwrap();
        // SAFETY: valid strings, no callbacks; the instance is live until freed.
        unsafe {
            let i = instantiate_co_simulation::<PlantModel>(
                name.as_ptr(),
                token.as_ptr(),
                false,
                false,
                null_mut(),
                None,
            );
            assert!(!i.is_null());
            let enter = enter_initialization_mode::<PlantModel>(i, false, 0.0, 0.0, false, 0.0);
            assert_eq!(enter, fmi3Status_fmi3OK);
            let exit = transition::<PlantModel>(
                i,
                "fmi3ExitInitializationMode",
                Instance::exit_initialization_mode,
            );
            assert_eq!(exit, fmi3Status_fmi3OK);
            i
        }
    }

    /// The instance's time, read through fmi3GetFloat64.
    fn time(i: fmi3Instance) -> f64 {
        let mut t = f64::NAN;
        // SAFETY: a live instance; one value reference, one value.
        let status = unsafe { get_float64::<PlantModel>(i, &plant::TIME, 1, &mut t, 1) };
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
                do_step::<PlantModel>(
                    i,
                    0.0,
                    1e-3,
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
            unsafe { free_instance::<PlantModel>(i) };
        }
    }

    #[test]
    fn types_without_variables_follow_the_get_and_set_states() {
        let i = stepping();
        // SAFETY: a live instance; no value references.
        unsafe {
            let terminate = transition::<PlantModel>(i, "fmi3Terminate", Instance::terminate);
            assert_eq!(terminate, fmi3Status_fmi3OK);
            let get =
                no_variables_of_type::<PlantModel>(i, "fmi3GetInt32", allowed::GET, 0, null());
            assert_eq!(get, fmi3Status_fmi3OK, "fmi3Get* is allowed in Terminated");
            let set =
                no_variables_of_type::<PlantModel>(i, "fmi3SetInt32", allowed::SET, 0, null());
            assert_eq!(set, fmi3Status_fmi3Error, "fmi3Set* is not");
            free_instance::<PlantModel>(i);
        }
    }

    #[test]
    fn a_panic_is_fatal_and_only_free_instance_is_left() {
        let i = stepping();
        // SAFETY: a live instance.
        unsafe {
            let status = with::<PlantModel>(i, "fmi3DoStep", |_| panic!("a test panic"));
            assert_eq!(status, fmi3Status_fmi3Fatal);
            assert_eq!(state_of::<PlantModel>(i), Some(State::Broken));
            let reset = transition::<PlantModel>(i, "fmi3Reset", Instance::reset);
            assert_eq!(reset, fmi3Status_fmi3Fatal);
            free_instance::<PlantModel>(i);
            assert_eq!(state_of::<PlantModel>(i), None, "freed");
        }
    }
}
