//! What the FMI 3 and FMI 2 C boundaries ([`super::export`], [`super::export2`]) share: the
//! registry of live instances, the handle that owns an instance's FMU states, panics turned
//! into fatal errors, and raw pointers checked and turned into slices and strings. With
//! those two modules, the only `unsafe` code.

use super::Model;
use super::instance::{Instance, Interface, SavedState, Sink, State, Status, allowed};
use std::any::TypeId;
use std::cell::Cell;
use std::collections::HashMap;
use std::ffi::{CStr, CString, c_char, c_void};
use std::hash::{BuildHasherDefault, Hasher};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

/// What an instance pointer (`fmi3Instance`, `fmi2Component`) points to: the instance and
/// the FMU states it handed out.
pub struct Handle<M: Model, S: Sink> {
    pub instance: Instance<M, S>,
    states: Vec<*mut SavedState<M>>,
}

/// Addresses of the live instances of this library, with the type of each handle (an FMI 3
/// and an FMI 2 instance of the same model are different types), so that a dangling,
/// foreign or other-version pointer is refused instead of followed.
static LIVE: Mutex<Option<Registry>> = Mutex::new(None);

/// Instance addresses to handle types. Every call looks its instance up here (unless
/// [`FOUND`] has it), so the keys are hashed by one multiplication: they are addresses of distinct boxes, not attacker-chosen
/// (SipHash, the default, cost more than a doStep's checks).
type Registry = HashMap<usize, TypeId, BuildHasherDefault<AddressHasher>>;

/// Fibonacci hashing of an address.
#[derive(Default)]
struct AddressHasher(u64);

impl Hasher for AddressHasher {
    /// The product's well-mixed high half in the low bits, where the table picks buckets
    /// (boxes are 16-byte aligned, so the product's own low bits are always zero).
    fn finish(&self) -> u64 {
        self.0.rotate_left(32)
    }

    fn write(&mut self, bytes: &[u8]) {
        for &byte in bytes {
            self.0 = (self.0.rotate_left(8) ^ u64::from(byte)).wrapping_mul(0x9E37_79B9_7F4A_7C15);
        }
    }

    fn write_usize(&mut self, address: usize) {
        self.0 = (address as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
}

fn live() -> std::sync::MutexGuard<'static, Option<Registry>> {
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// How many instances have been freed: an entry of [`FOUND`] made before a free may name the
/// freed instance, and is looked up in [`LIVE`] again.
static FREED: AtomicU64 = AtomicU64::new(0);

thread_local! {
    /// The instance this thread last found in [`LIVE`]: its address, handle type and the
    /// [`FREED`] count then. A master calls one instance several times in a row (a step's
    /// gets, sets and doStep), and the repeats skip the lock and the hash. No destructor:
    /// nothing to run at thread exit after the library is unloaded.
    static FOUND: Cell<Option<(usize, TypeId, u64)>> = const { Cell::new(None) };
}

/// A C string without interior NULs.
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).expect("NULs replaced")
}

/// fmi3SetString, fmi2SetString: the importer's NUL-terminated texts, each null or not
/// UTF-8 refused by the instance after it has checked the value references.
pub fn set_strings<M: Model, S: Sink>(
    i: &mut Instance<M, S>,
    vrs: &[u32],
    values: &[*const std::ffi::c_char],
) -> super::instance::Status {
    let texts: Vec<Result<&str, &str>> = values
        .iter()
        .map(|&p| {
            if p.is_null() {
                return Err("is null");
            }
            // SAFETY: a non-null fmi3String or fmi2String is NUL-terminated (the standards'
            // contract on the importer).
            let text = unsafe { std::ffi::CStr::from_ptr(p) };
            text.to_str().map_err(|_| "is not UTF-8")
        })
        .collect();
    i.set_string(vrs, &texts)
}

/// Boxes `instance` and registers its address; returns the pointer for the importer.
pub fn register<M: Model, S: Sink>(instance: Instance<M, S>) -> *mut c_void {
    let pointer = Box::into_raw(Box::new(Handle {
        instance,
        states: Vec::new(),
    }));
    live()
        .get_or_insert_with(Registry::default)
        .insert(pointer as usize, TypeId::of::<Handle<M, S>>());
    pointer.cast()
}

/// fmiInstantiate*: the instance named `instance_name` for `token`, registered, or null
/// with a message to `sink`. `interface` gives the interface the call asks for, or the
/// message that refuses it; `function` names the call while there is no instance name.
///
/// # Safety
/// `instance_name` and `token` are null or NUL-terminated strings.
pub unsafe fn instantiate<M: Model, S: Sink>(
    function: &str,
    instance_name: *const c_char,
    token: *const c_char,
    logging_on: bool,
    sink: S,
    interface: impl FnOnce() -> Result<Interface, String>,
) -> *mut c_void {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: as this function's contract.
        let (name, token) = unsafe { (text(instance_name), text(token)) };
        let (Some(name), Some(token)) = (name, token) else {
            let argument = S::VERSION.names().token;
            let message = format!("instanceName and {argument} must be UTF-8 strings");
            sink.emit(Status::Error, "logStatusError", function, &message);
            return std::ptr::null_mut();
        };
        let refused = |sink: &S, message: &str| {
            sink.emit(Status::Error, "logStatusError", name, message);
            std::ptr::null_mut()
        };
        let interface = match interface() {
            Ok(interface) => interface,
            Err(message) => return refused(&sink, &message),
        };
        match Instance::<M, S>::instantiate(interface, name, token, logging_on, sink) {
            Ok(instance) => register(instance),
            Err((sink, message)) => refused(&sink, &message),
        }
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// The handle behind `instance`, if it is a live instance of this library of this type.
///
/// # Safety
/// `instance` is null, or a pointer this library returned and has not freed.
unsafe fn handle<'a, M: Model, S: Sink>(instance: *mut c_void) -> Option<&'a mut Handle<M, S>> {
    let entry = (
        instance as usize,
        TypeId::of::<Handle<M, S>>(),
        FREED.load(Ordering::Acquire),
    );
    let known = FOUND.get() == Some(entry) || {
        let live = live().as_ref().and_then(|map| map.get(&entry.0).copied()) == Some(entry.1);
        if live {
            FOUND.set(Some(entry));
        }
        live
    };
    // SAFETY: a registered address of this type is a live Box<Handle<M, S>>.
    known.then(|| unsafe { &mut *instance.cast::<Handle<M, S>>() })
}

/// Frees the instance behind `instance` and its FMU states; ignores anything else (null, a
/// freed or foreign pointer), as both standards' fmiFreeInstance do for null. A panic while
/// dropping is caught: there is no status to report it with.
///
/// # Safety
/// As [`handle`].
pub unsafe fn free<M: Model, S: Sink>(instance: *mut c_void) {
    let removed = {
        let mut live = live();
        let removed = live.as_mut().is_some_and(|map| {
            map.get(&(instance as usize)) == Some(&TypeId::of::<Handle<M, S>>())
                && map.remove(&(instance as usize)).is_some()
        });
        if removed {
            // Before the box is dropped: no thread's FOUND entry passes it from now on.
            FREED.fetch_add(1, Ordering::Release);
        }
        // Dropped with the last instance: importers (fmpy) unload the library after each
        // free, and a table that outlived it would be lost at dlclose.
        if live.as_ref().is_some_and(HashMap::is_empty) {
            *live = None;
        }
        removed
    };
    if removed {
        // SAFETY: the address was registered by `register` and is removed now, once.
        let handle = unsafe { Box::from_raw(instance.cast::<Handle<M, S>>()) };
        let _ = catch_unwind(AssertUnwindSafe(move || {
            for state in &handle.states {
                // SAFETY: each registered state is a live Box this instance allocated.
                drop(unsafe { Box::from_raw(*state) });
            }
        }));
    }
}

/// The message of a panic payload.
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| (*s).to_owned())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `body` on the instance: a null or unknown instance is an error (with nobody to log
/// to), a panic a fatal error.
///
/// # Safety
/// As [`handle`].
pub unsafe fn run<M: Model, S: Sink>(
    instance: *mut c_void,
    function: &str,
    body: impl FnOnce(&mut Handle<M, S>) -> Status,
) -> Status {
    // SAFETY: as this function's contract.
    let Some(h) = (unsafe { handle::<M, S>(instance) }) else {
        return Status::Error;
    };
    let pointer: *mut Handle<M, S> = h;
    match catch_unwind(AssertUnwindSafe(|| body(h))) {
        Ok(status) => status,
        Err(payload) => {
            // SAFETY: the handle outlives the call; the body's borrow ended with the panic.
            let h = unsafe { &mut *pointer };
            let message = panic_message(payload.as_ref());
            h.instance
                .fatal(format!("{function}: internal error: {message}"))
        }
    }
}

/// The state an instance is in, for tests of the state machines.
///
/// # Safety
/// As [`handle`].
pub unsafe fn state_of<M: Model, S: Sink>(instance: *mut c_void) -> Option<State> {
    // SAFETY: as this function's contract.
    unsafe { handle::<M, S>(instance) }.map(|h| h.instance.state())
}

/// The values argument of a get call (`*mut T`, written) or a set call (`*const T`, read).
pub trait Values: Copy {
    /// What the instance's getter or setter takes: `&mut [T]` or `&[T]`.
    type Slice<'a>
    where
        Self: 'a;

    /// The `n` values; None if the pointer is null while `n > 0`.
    ///
    /// # Safety
    /// A non-null pointer points to `n` valid elements, writable for `*mut T`.
    unsafe fn slice<'a>(self, n: usize) -> Option<Self::Slice<'a>>;
}

impl<T> Values for *mut T {
    type Slice<'a>
        = &'a mut [T]
    where
        T: 'a;

    unsafe fn slice<'a>(self, n: usize) -> Option<&'a mut [T]> {
        // SAFETY: as this function's contract.
        unsafe { slice_mut(self, n) }
    }
}

impl<T> Values for *const T {
    type Slice<'a>
        = &'a [T]
    where
        T: 'a;

    unsafe fn slice<'a>(self, n: usize) -> Option<&'a [T]> {
        // SAFETY: as this function's contract.
        unsafe { slice(self, n) }
    }
}

/// What a get or set call does with its checked arrays: reads the variables of the value
/// references into the values, or sets them to the values.
pub type Access<M, S, P> =
    for<'a> fn(&mut Instance<M, S>, &[u32], <P as Values>::Slice<'a>) -> Status;

/// A slice from a C array; None if the pointer is null while `n > 0`.
///
/// # Safety
/// A non-null `pointer` points to `n` valid elements.
pub unsafe fn slice<'a, T>(pointer: *const T, n: usize) -> Option<&'a [T]> {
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
pub unsafe fn slice_mut<'a, T>(pointer: *mut T, n: usize) -> Option<&'a mut [T]> {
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
pub unsafe fn text<'a>(pointer: *const c_char) -> Option<&'a str> {
    if pointer.is_null() {
        return None;
    }
    // SAFETY: as this function's contract.
    unsafe { CStr::from_ptr(pointer) }.to_str().ok()
}

/// The category names of fmiSetDebugLogging, then the call.
///
/// # Safety
/// As [`handle`]; `categories` points to `n` C strings when `n > 0`.
pub unsafe fn set_debug_logging<M: Model, S: Sink>(
    instance: *mut c_void,
    logging_on: bool,
    n: usize,
    categories: *const *const c_char,
) -> Status {
    let function = S::VERSION.names().set_debug_logging;
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| {
            let i = &mut h.instance;
            if let Err(status) = i.check(function, allowed::SETTABLE) {
                return status;
            }
            let Some(pointers) = slice(categories, n) else {
                return i.error(format!("{function}: categories is null"));
            };
            let mut names = Vec::with_capacity(n);
            for &p in pointers {
                match text(p) {
                    Some(name) => names.push(name),
                    None => return i.error(format!("{function}: a category is null or not UTF-8")),
                }
            }
            i.set_debug_logging(logging_on, &names)
        })
    }
}

/// A getter or setter of a type this FMU has no variables of: fine for zero value
/// references in the `allowed` states.
///
/// # Safety
/// As [`handle`]; `value_references` points to `n_value_references` elements or is null.
pub unsafe fn no_variables_of_type<M: Model, S: Sink>(
    instance: *mut c_void,
    function: &str,
    allowed: u16,
    n_value_references: usize,
    value_references: *const u32,
) -> Status {
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| {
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

/// A function this FMU does not provide, for `reason`: logged, an error.
///
/// # Safety
/// As [`handle`].
pub unsafe fn unsupported<M: Model, S: Sink>(
    instance: *mut c_void,
    function: &str,
    reason: &str,
) -> Status {
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| {
            h.instance.unsupported(function, reason)
        })
    }
}

/// fmiSetTime.
///
/// # Safety
/// As [`handle`].
pub unsafe fn set_time<M: Model, S: Sink>(instance: *mut c_void, time: f64) -> Status {
    let function = S::VERSION.names().set_time;
    // SAFETY: as this function's contract.
    unsafe { run::<M, S>(instance, function, |h| h.instance.set_time(time)) }
}

/// A getter of a continuous-state vector: fmiGetContinuousStates, the derivatives
/// (fmi3GetContinuousStateDerivatives, fmi2GetDerivatives), fmiGetEventIndicators,
/// fmiGetNominalsOfContinuousStates.
///
/// # Safety
/// As [`handle`]; `values` points to `n` writable values or is null.
pub unsafe fn get_vector<M: Model, S: Sink>(
    instance: *mut c_void,
    function: &str,
    values: *mut f64,
    n: usize,
    call: fn(&mut Instance<M, S>, &mut [f64]) -> Status,
) -> Status {
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| match slice_mut(values, n) {
            Some(out) => call(&mut h.instance, out),
            None => h
                .instance
                .error(format!("{function}: the output array is null with n = {n}")),
        })
    }
}

/// fmiCompletedIntegratorStep, with the version's Boolean. noSetFMUStatePriorToCurrentPoint
/// changes nothing: every state stays restorable.
///
/// # Safety
/// As [`handle`]; the output arguments are null or writable.
pub unsafe fn completed_integrator_step<M: Model, S: Sink>(
    instance: *mut c_void,
    _no_set_fmu_state_prior_to_current_point: impl Copy,
    enter_event_mode: *mut (impl From<bool> + Copy),
    terminate_simulation: *mut (impl From<bool> + Copy),
) -> Status {
    let function = S::VERSION.names().completed_integrator_step;
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| {
            let i = &mut h.instance;
            if enter_event_mode.is_null() || terminate_simulation.is_null() {
                return i.error(format!(
                    "{function}: enterEventMode or terminateSimulation is null"
                ));
            }
            match i.completed_integrator_step() {
                Ok((event, terminate)) => {
                    // SAFETY: checked non-null; writable as this function's contract.
                    enter_event_mode.write(From::from(event));
                    terminate_simulation.write(From::from(terminate));
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

impl<M: Model, S: Sink> Handle<M, S> {
    fn owns(&self, state: *mut c_void) -> bool {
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
        slot: *mut *mut c_void,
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
            let argument = self.instance.names().fmu_state;
            self.instance.error(format!(
                "{function}: *{argument} is not null and not a state of this instance"
            ))
        }
    }

    /// The state behind `state` if this instance handed it out.
    fn saved(&mut self, function: &str, state: *mut c_void) -> Result<SavedState<M>, Status> {
        if self.owns(state) {
            // SAFETY: an owned state is a live Box<SavedState<M>>.
            Ok(unsafe { &*state.cast::<SavedState<M>>() }.clone())
        } else {
            let argument = self.instance.names().fmu_state;
            Err(self.instance.error(format!(
                "{function}: {argument} is not a state of this instance"
            )))
        }
    }
}

/// A byte of a serialized FMU state as C passes it: fmi3Byte is uint8_t, fmi2Byte char.
pub trait Byte: Copy {}

impl Byte for u8 {}

impl Byte for i8 {}

/// fmiGetFMUState.
///
/// # Safety
/// As [`handle`]; `state` is null or valid for reads and writes.
pub unsafe fn get_fmu_state<M: Model, S: Sink>(
    instance: *mut c_void,
    state: *mut *mut c_void,
) -> Status {
    let names = S::VERSION.names();
    let function = names.get_fmu_state;
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| {
            if state.is_null() {
                return h
                    .instance
                    .error(format!("{function}: {} is null", names.fmu_state));
            }
            match h.instance.save() {
                Ok(saved) => h.store(function, state, saved),
                Err(status) => status,
            }
        })
    }
}

/// fmiSetFMUState.
///
/// # Safety
/// As [`handle`].
pub unsafe fn set_fmu_state<M: Model, S: Sink>(
    instance: *mut c_void,
    state: *mut c_void,
) -> Status {
    let function = S::VERSION.names().set_fmu_state;
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| match h.saved(function, state) {
            Ok(saved) => h.instance.restore(&saved),
            Err(status) => status,
        })
    }
}

/// fmiFreeFMUState: a null state (or pointer to one) is ignored.
///
/// # Safety
/// As [`handle`]; `state` is null or valid for reads and writes.
pub unsafe fn free_fmu_state<M: Model, S: Sink>(
    instance: *mut c_void,
    state: *mut *mut c_void,
) -> Status {
    let names = S::VERSION.names();
    let function = names.free_fmu_state;
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| {
            if let Err(status) = h.instance.check(function, allowed::SETTABLE) {
                return status;
            }
            if state.is_null() || (*state).is_null() {
                return Status::Ok;
            }
            let pointer = *state;
            if !h.owns(pointer) {
                return h.instance.error(format!(
                    "{function}: {} is not a state of this instance",
                    names.fmu_state
                ));
            }
            h.states.retain(|&s| s != pointer.cast());
            drop(Box::from_raw(pointer.cast::<SavedState<M>>()));
            *state = std::ptr::null_mut();
            Status::Ok
        })
    }
}

/// fmiSerializedFMUStateSize.
///
/// # Safety
/// As [`handle`]; `size` is null or writable.
pub unsafe fn serialized_fmu_state_size<M: Model, S: Sink>(
    instance: *mut c_void,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    let function = S::VERSION.names().serialized_fmu_state_size;
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| {
            let saved = match h.saved(function, state) {
                Ok(saved) => saved,
                Err(status) => return status,
            };
            if size.is_null() {
                return h.instance.error(format!("{function}: size is null"));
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

/// fmiSerializeFMUState.
///
/// # Safety
/// As [`handle`]; `bytes` points to `size` writable bytes or is null.
pub unsafe fn serialize_fmu_state<M: Model, S: Sink>(
    instance: *mut c_void,
    state: *mut c_void,
    bytes: *mut impl Byte,
    size: usize,
) -> Status {
    let function = S::VERSION.names().serialize_fmu_state;
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| {
            let saved = match h.saved(function, state) {
                Ok(saved) => saved,
                Err(status) => return status,
            };
            let data = match h.instance.serialize(&saved) {
                Ok(data) => data,
                Err(status) => return status,
            };
            match slice_mut(bytes.cast::<u8>(), size) {
                Some(out) if out.len() == data.len() => {
                    out.copy_from_slice(&data);
                    Status::Ok
                }
                Some(_) => h.instance.error(format!(
                    "{function}: the buffer holds {size} bytes, the state needs {}",
                    data.len()
                )),
                None => h.instance.error(format!(
                    "{function}: serializedState is null (size = {size})"
                )),
            }
        })
    }
}

/// fmiDeserializeFMUState.
///
/// # Safety
/// As [`handle`]; `bytes` points to `size` bytes or is null; `state` is null or valid for
/// reads and writes.
pub unsafe fn deserialize_fmu_state<M: Model, S: Sink>(
    instance: *mut c_void,
    bytes: *const impl Byte,
    size: usize,
    state: *mut *mut c_void,
) -> Status {
    let names = S::VERSION.names();
    let function = names.deserialize_fmu_state;
    // SAFETY: as this function's contract.
    unsafe {
        run::<M, S>(instance, function, |h| {
            let (Some(data), false) = (slice(bytes.cast::<u8>(), size), state.is_null()) else {
                return h.instance.error(format!(
                    "{function}: serializedState or {} is null",
                    names.fmu_state
                ));
            };
            match h.instance.deserialize(data) {
                Ok(saved) => h.store(function, state, saved),
                Err(status) => status,
            }
        })
    }
}
