//! An FMI 3 co-simulation FMU loaded once (unpacked, its library open) and its instances.
//!
//! The `fmi` crate reads the model description and binds the library's C functions; the
//! instances are made here rather than through its `InstanceCS`, whose log callback hands the
//! messages to the `log` crate with fmi3Warning and fmi3Discard on one level: here each
//! instance's callback environment is its own message list, which keeps every message's status
//! and needs no global logger.

use fmi::fmi3::binding::{self, Fmi3Binding};
use fmi::fmi3::schema::Fmi3ModelDescription;
use fmi::schema::minimal::MinModelDescription;
use fmi::schema::traits::{FmiInterfaceType, FmiModelDescription};
use std::ffi::{CStr, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, PoisonError};

/// fmi3Warning: a call that returned more failed.
const WARNING: u32 = 1;

#[derive(Debug)]
pub enum Error {
    /// An FMI function returned fmi3Discard, fmi3Error or fmi3Fatal: which, on which instance,
    /// and the messages of status Discard or worse the FMU logged during the call.
    Call {
        function: &'static str,
        status: u32,
        instance: String,
        reasons: Vec<(u32, String)>,
    },
    /// The FMU could not be loaded or instantiated.
    Load(String),
    /// An argument the master refuses before calling the FMU.
    Argument(String),
    /// The recorded rows need more memory than the allocator gives.
    Memory(String),
    /// A Python signal handler raised during a run (the caller holds its exception).
    Interrupted,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            // fmpy's sentence (fmpy.fmi1.FMICallException) first, then the instance and why.
            Error::Call {
                function,
                status,
                instance,
                reasons,
            } => {
                let label = match status {
                    2 => "discard",
                    3 => "error",
                    4 => "fatal",
                    _ => "illegal return code",
                };
                write!(
                    f,
                    "{function} failed with status {status} ({label}). Instance {instance:?} "
                )?;
                if reasons.is_empty() {
                    f.write_str("logged no reason.")
                } else {
                    let said: Vec<&str> = reasons.iter().map(|(_, m)| m.as_str()).collect();
                    write!(f, "logged: {}", said.join("; "))
                }
            }
            Error::Load(message) | Error::Argument(message) | Error::Memory(message) => {
                f.write_str(message)
            }
            Error::Interrupted => f.write_str("interrupted by a signal"),
        }
    }
}

/// Where the FMU's files are: a temporary folder this process unpacked the .fmu into (removed
/// with the Fmu), or a folder the caller unpacked.
enum Folder {
    Unpacked(tempfile::TempDir),
    Given(PathBuf),
}

impl Folder {
    fn path(&self) -> &Path {
        match self {
            Folder::Unpacked(dir) => dir.path(),
            Folder::Given(path) => path,
        }
    }
}

/// An FMU unpacked and its library loaded, for any number of instances.
pub struct Fmu {
    binding: Fmi3Binding,
    model_identifier: String,
    token: CString,
    resources: CString,
    /// Dropped last: the library is unloaded before its folder goes.
    folder: Folder,
}

impl Fmu {
    /// Loads the FMU at `path`: a .fmu archive (unpacked into a temporary folder) or the folder
    /// of an unpacked one.
    pub fn load(path: &Path) -> Result<Self, Error> {
        let problem = |what: &dyn fmt::Display| Error::Load(format!("{}: {what}", path.display()));
        let folder = if path.is_dir() {
            Folder::Given(path.to_path_buf())
        } else {
            let file = std::fs::File::open(path).map_err(|e| problem(&e))?;
            let mut archive = zip::ZipArchive::new(file).map_err(|e| problem(&e))?;
            let dir = tempfile::Builder::new()
                .prefix("forearm-master-")
                .tempdir()
                .map_err(|e| problem(&e))?;
            archive.extract(dir.path()).map_err(|e| problem(&e))?;
            Folder::Unpacked(dir)
        };
        let root = std::path::absolute(folder.path()).map_err(|e| problem(&e))?;
        let xml = match std::fs::read_to_string(root.join("modelDescription.xml")) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(problem(&"not an FMU: no modelDescription.xml"));
            }
            read => read.map_err(|e| problem(&format!("modelDescription.xml: {e}")))?,
        };
        // The version first: an FMI 2 description read as FMI 3 fails on a field it lacks.
        let version = MinModelDescription::deserialize(&xml)
            .map_err(|e| problem(&format!("modelDescription.xml: {e}")))?
            .fmi_version;
        if !version.starts_with("3.") {
            return Err(problem(&format!(
                "an FMI {version} FMU; forearm_master loads FMI 3.0 only"
            )));
        }
        let description = Fmi3ModelDescription::deserialize(&xml)
            .map_err(|e| problem(&format!("modelDescription.xml: {e}")))?;
        let model_identifier = description
            .co_simulation
            .as_ref()
            .ok_or_else(|| problem(&"not an FMI 3 co-simulation FMU"))?
            .model_identifier()
            .to_owned();
        let platform = fmi::fmi3::platform_folder(std::env::consts::OS, std::env::consts::ARCH)
            .map_err(|e| problem(&e))?;
        let library = root.join("binaries").join(platform).join(format!(
            "{model_identifier}{}",
            std::env::consts::DLL_SUFFIX
        ));
        // SAFETY: loading runs the library's initialisers; an FMU's library is trusted code.
        let binding = unsafe { Fmi3Binding::new(&library) }
            .map_err(|e| problem(&format!("{}: {e}", library.display())))?;
        check_functions(&binding).map_err(|name| problem(&format!("exports no {name}")))?;
        // fmpy's resource path: the resources folder with a trailing separator.
        let resources = format!(
            "{}{}",
            root.join("resources").display(),
            std::path::MAIN_SEPARATOR
        );
        let text = |s: String| CString::new(s).map_err(|e| problem(&e));
        Ok(Self {
            binding,
            token: text(description.instantiation_token)?,
            resources: text(resources)?,
            model_identifier,
            folder,
        })
    }

    pub fn model_identifier(&self) -> &str {
        &self.model_identifier
    }

    pub fn directory(&self) -> &Path {
        self.folder.path()
    }
}

/// The first of the C functions the instances call that the library lacks, if any: a
/// missing one is refused at loading rather than met at a call.
fn check_functions(b: &Fmi3Binding) -> Result<(), &'static str> {
    let present = [
        (
            "fmi3InstantiateCoSimulation",
            b.fmi3InstantiateCoSimulation.is_ok(),
        ),
        ("fmi3FreeInstance", b.fmi3FreeInstance.is_ok()),
        (
            "fmi3EnterInitializationMode",
            b.fmi3EnterInitializationMode.is_ok(),
        ),
        (
            "fmi3ExitInitializationMode",
            b.fmi3ExitInitializationMode.is_ok(),
        ),
        ("fmi3DoStep", b.fmi3DoStep.is_ok()),
        ("fmi3Reset", b.fmi3Reset.is_ok()),
        ("fmi3Terminate", b.fmi3Terminate.is_ok()),
        ("fmi3GetFloat64", b.fmi3GetFloat64.is_ok()),
        ("fmi3SetFloat64", b.fmi3SetFloat64.is_ok()),
        ("fmi3GetInt64", b.fmi3GetInt64.is_ok()),
        ("fmi3SetInt64", b.fmi3SetInt64.is_ok()),
        ("fmi3GetBoolean", b.fmi3GetBoolean.is_ok()),
        ("fmi3SetBoolean", b.fmi3SetBoolean.is_ok()),
    ];
    match present.iter().find(|(_, ok)| !ok) {
        Some((name, _)) => Err(name),
        None => Ok(()),
    }
}

/// The messages an instance logged: (fmi3Status, text), in order.
type Messages = Mutex<Vec<(u32, String)>>;

/// The log callback: the environment is the instance's [`Messages`]. The FMU calls it on the
/// thread of the call that logs, during that call.
unsafe extern "C" fn log_message(
    environment: binding::fmi3InstanceEnvironment,
    status: binding::fmi3Status,
    _category: binding::fmi3String,
    message: binding::fmi3String,
) {
    if environment.is_null() {
        return;
    }
    // SAFETY: the environment is the Messages the instance owns until after fmi3FreeInstance.
    let messages = unsafe { &*(environment as *const Messages) };
    let text = if message.is_null() {
        String::new()
    } else {
        // SAFETY: the FMU passes a NUL-terminated string, valid during the call.
        unsafe { CStr::from_ptr(message) }
            .to_string_lossy()
            .into_owned()
    };
    messages
        .lock()
        .unwrap_or_else(PoisonError::into_inner)
        .push((status, text));
}

/// A co-simulation instance. Every FMI call takes `&mut self`: one thread at a time.
pub struct Instance {
    fmu: Arc<Fmu>,
    /// The instance name, for the errors.
    name: String,
    /// Null once freed.
    ptr: binding::fmi3Instance,
    /// The callback's environment, freed after the instance (hence a raw pointer, not a Box
    /// the callback would alias).
    messages: *mut Messages,
}

// SAFETY: FMI 3 lets an instance be called from any thread, one call at a time, which `&mut
// self` on every call ensures; the messages are behind a Mutex.
unsafe impl Send for Instance {}
// SAFETY: `&self` reaches only the Mutex-guarded messages.
unsafe impl Sync for Instance {}

impl Instance {
    /// fmi3InstantiateCoSimulation as fmpy calls it: not visible, logging off (the FMU still
    /// reports warnings and failures), no event mode, no early return.
    pub fn new(fmu: Arc<Fmu>, name: &str) -> Result<Self, Error> {
        let c_name = CString::new(name).map_err(|e| Error::Argument(format!("{name:?}: {e}")))?;
        let messages = Box::into_raw(Box::new(Messages::default()));
        // SAFETY: the strings live across the call; the environment outlives the instance.
        let ptr = unsafe {
            fmu.binding.fmi3InstantiateCoSimulation(
                c_name.as_ptr(),
                fmu.token.as_ptr(),
                fmu.resources.as_ptr(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                messages.cast(),
                Some(log_message),
                None,
            )
        };
        let instance = Self {
            fmu,
            name: name.to_owned(),
            ptr,
            messages,
        };
        if ptr.is_null() {
            let said: Vec<String> = instance.messages().into_iter().map(|(_, m)| m).collect();
            return Err(Error::Load(format!(
                "{}: fmi3InstantiateCoSimulation failed{}{}",
                instance.fmu.model_identifier,
                if said.is_empty() { "" } else { ": " },
                said.join("; ")
            )));
        }
        Ok(instance)
    }

    /// The messages logged since the last [`Instance::clear_messages`].
    pub fn messages(&self) -> Vec<(u32, String)> {
        self.logged().clone()
    }

    pub fn clear_messages(&mut self) {
        self.logged().clear();
    }

    fn logged(&self) -> std::sync::MutexGuard<'_, Vec<(u32, String)>> {
        // SAFETY: `messages` is valid until drop.
        let messages = unsafe { &*self.messages };
        messages.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// Before a call of `function`: the instance, or an error once it is freed, and how
    /// many messages it has logged so far.
    fn live(&self, function: &'static str) -> Result<(binding::fmi3Instance, usize), Error> {
        if self.ptr.is_null() {
            Err(Error::Argument(format!(
                "{function}: the {} instance {:?} was freed",
                self.fmu.model_identifier, self.name
            )))
        } else {
            Ok((self.ptr, self.logged().len()))
        }
    }

    /// After the call: an error for a status above fmi3Warning, with the messages of status
    /// Discard or worse logged since `before`.
    fn check(
        &self,
        function: &'static str,
        status: binding::fmi3Status,
        before: usize,
    ) -> Result<(), Error> {
        if status <= WARNING {
            return Ok(());
        }
        let reasons = self.logged()[before..]
            .iter()
            .filter(|(status, _)| *status > WARNING)
            .cloned()
            .collect();
        Err(Error::Call {
            function,
            status,
            instance: self.name.clone(),
            reasons,
        })
    }

    /// An error unless a setter gets one value per value reference.
    fn one_each(function: &'static str, vrs: usize, values: usize) -> Result<(), Error> {
        if vrs == values {
            Ok(())
        } else {
            Err(Error::Argument(format!(
                "{function}: vr has {vrs} value references, values has {values}: one value each"
            )))
        }
    }

    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error> {
        Self::one_each("fmi3SetFloat64", vrs.len(), values.len())?;
        let (ptr, before) = self.live("fmi3SetFloat64")?;
        // SAFETY: each pointer with its length; the FMU reads no further.
        let status = unsafe {
            self.fmu.binding.fmi3SetFloat64(
                ptr,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        };
        self.check("fmi3SetFloat64", status, before)
    }

    pub fn get_float64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Error> {
        let (ptr, before) = self.live("fmi3GetFloat64")?;
        // SAFETY: each pointer with its length; the FMU writes no further.
        let status = unsafe {
            self.fmu.binding.fmi3GetFloat64(
                ptr,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
                values.len(),
            )
        };
        self.check("fmi3GetFloat64", status, before)
    }

    pub fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> Result<(), Error> {
        Self::one_each("fmi3SetInt64", vrs.len(), values.len())?;
        let (ptr, before) = self.live("fmi3SetInt64")?;
        // SAFETY: as in `set_float64`.
        let status = unsafe {
            self.fmu.binding.fmi3SetInt64(
                ptr,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        };
        self.check("fmi3SetInt64", status, before)
    }

    pub fn get_int64(&mut self, vrs: &[u32], values: &mut [i64]) -> Result<(), Error> {
        let (ptr, before) = self.live("fmi3GetInt64")?;
        // SAFETY: as in `get_float64`.
        let status = unsafe {
            self.fmu.binding.fmi3GetInt64(
                ptr,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
                values.len(),
            )
        };
        self.check("fmi3GetInt64", status, before)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Error> {
        Self::one_each("fmi3SetBoolean", vrs.len(), values.len())?;
        let (ptr, before) = self.live("fmi3SetBoolean")?;
        // SAFETY: as in `set_float64` (fmi3Boolean is C's bool, Rust's bool).
        let status = unsafe {
            self.fmu.binding.fmi3SetBoolean(
                ptr,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        };
        self.check("fmi3SetBoolean", status, before)
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), Error> {
        let (ptr, before) = self.live("fmi3GetBoolean")?;
        // SAFETY: as in `get_float64`.
        let status = unsafe {
            self.fmu.binding.fmi3GetBoolean(
                ptr,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
                values.len(),
            )
        };
        self.check("fmi3GetBoolean", status, before)
    }

    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Error> {
        let (ptr, before) = self.live("fmi3EnterInitializationMode")?;
        // SAFETY: plain values.
        let status = unsafe {
            self.fmu.binding.fmi3EnterInitializationMode(
                ptr,
                tolerance.is_some(),
                tolerance.unwrap_or(0.0),
                start_time,
                stop_time.is_some(),
                stop_time.unwrap_or(0.0),
            )
        };
        self.check("fmi3EnterInitializationMode", status, before)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), Error> {
        let (ptr, before) = self.live("fmi3ExitInitializationMode")?;
        // SAFETY: the instance is live.
        let status = unsafe { self.fmu.binding.fmi3ExitInitializationMode(ptr) };
        self.check("fmi3ExitInitializationMode", status, before)
    }

    /// fmi3DoStep from `t` by `step` (noSetFMUStatePriorToCurrentPoint = true, as fmpy's
    /// default): (eventHandlingNeeded, terminateSimulation, earlyReturn, lastSuccessfulTime).
    pub fn do_step(&mut self, t: f64, step: f64) -> Result<(bool, bool, bool, f64), Error> {
        let (ptr, before) = self.live("fmi3DoStep")?;
        let (mut event, mut terminate, mut early, mut reached) = (false, false, false, 0.0);
        // SAFETY: the out-pointers are locals that outlive the call.
        let status = unsafe {
            self.fmu.binding.fmi3DoStep(
                ptr,
                t,
                step,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut reached,
            )
        };
        self.check("fmi3DoStep", status, before)?;
        Ok((event, terminate, early, reached))
    }

    pub fn reset(&mut self) -> Result<(), Error> {
        let (ptr, before) = self.live("fmi3Reset")?;
        // SAFETY: the instance is live.
        let status = unsafe { self.fmu.binding.fmi3Reset(ptr) };
        self.check("fmi3Reset", status, before)
    }

    pub fn terminate(&mut self) -> Result<(), Error> {
        let (ptr, before) = self.live("fmi3Terminate")?;
        // SAFETY: the instance is live.
        let status = unsafe { self.fmu.binding.fmi3Terminate(ptr) };
        self.check("fmi3Terminate", status, before)
    }

    /// fmi3FreeInstance; later calls fail (a second free does nothing).
    pub fn free(&mut self) {
        if !self.ptr.is_null() {
            // SAFETY: the instance is live and never used again.
            unsafe { self.fmu.binding.fmi3FreeInstance(self.ptr) };
            self.ptr = std::ptr::null_mut();
        }
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        self.free();
        // SAFETY: made by Box::into_raw in `new`; the FMU holds it no more.
        drop(unsafe { Box::from_raw(self.messages) });
    }
}
