//! `forearm_master`: a compiled FMI 3 co-simulation master for Python.
//!
//! ```python
//! import forearm_master
//! plant = forearm_master.Fmu("target/fmu/forearm_plant.fmu")   # unpacked and loaded once
//! instance = plant.instantiate("plant")
//! instance.setFloat64([vr], [1.5])                             # fmpy's FMU3Slave names
//! rows = forearm_master.run(instance, recorded=[vr_angle], duration=3.0, step=1e-3)
//! ```
//!
//! [`Fmu`](PyFmu) loads an FMU (a .fmu, unpacked into a temporary folder, or an unpacked
//! folder) once; its instances have the calls of fmpy's `FMU3Slave` that the parameter
//! studies make, under the same names, and keep the messages the FMU logged (`messages`).
//! [`closed_loop`] and [`run`] are the studies' two runs (src/master.rs), with the GIL
//! released; they return the recorded values as a 2-D numpy array, a row per communication
//! point. A call the FMU refuses raises `FMICallException`: fmpy's sentence, the instance and
//! what the FMU logged during the call, and fmpy's `function` and `status` attributes; the
//! instance's `messages` keep every message. The runs call Python's signal handlers every
//! 10 000 steps (Ctrl-C stops them) and after they end. One thread at a time per instance.

mod fmu;
mod master;

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyMemoryError, PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::Arc;

create_exception!(
    forearm_master,
    FMICallException,
    PyException,
    "An FMI call returned fmi3Discard, fmi3Error or fmi3Fatal: fmpy's sentence, the instance \
     and the FMU's reasons. Attributes: function and status (as fmpy's), instance (its name), \
     messages (the (status, text) pairs of status Discard or worse logged during the call)."
);

fn to_python(error: fmu::Error) -> PyErr {
    let text = error.to_string();
    match error {
        fmu::Error::Call {
            function,
            status,
            instance,
            reasons,
        } => Python::attach(|py| {
            let raised = FMICallException::new_err(text);
            let value = raised.value(py);
            let attributes = value
                .setattr("function", function)
                .and_then(|()| value.setattr("status", status))
                .and_then(|()| value.setattr("instance", instance))
                .and_then(|()| value.setattr("messages", reasons));
            match attributes {
                Ok(()) => raised,
                Err(failed) => failed,
            }
        }),
        fmu::Error::Load(_) => PyOSError::new_err(text),
        fmu::Error::Argument(_) => PyValueError::new_err(text),
        fmu::Error::Memory(_) => PyMemoryError::new_err(text),
        fmu::Error::Interrupted => PyRuntimeError::new_err(text),
    }
}

/// Runs `work` with the GIL released, handing it a check that re-attaches and runs Python's
/// signal handlers: an exception a handler raises (KeyboardInterrupt) stops the work and is
/// raised, as is one from a signal that came after the work's last check.
fn detached<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&mut dyn FnMut() -> Result<(), fmu::Error>) -> Result<T, fmu::Error> + Send,
) -> PyResult<T> {
    let mut raised = None;
    let done = py.detach(|| {
        let mut signals = || {
            Python::attach(|py| py.check_signals()).map_err(|e| {
                raised = Some(e);
                fmu::Error::Interrupted
            })
        };
        work(&mut signals)
    });
    match (done, raised) {
        (Err(fmu::Error::Interrupted), Some(raised)) => Err(raised),
        (done, _) => {
            let value = done.map_err(to_python)?;
            py.check_signals()?;
            Ok(value)
        }
    }
}

/// An FMI 3 co-simulation FMU, unpacked and its library loaded once for all its instances.
#[pyclass(name = "Fmu", module = "forearm_master", frozen)]
struct PyFmu(Arc<fmu::Fmu>);

#[pymethods]
impl PyFmu {
    /// Loads the .fmu at `path`, or the unpacked FMU in the folder `path`.
    #[new]
    fn new(path: PathBuf) -> PyResult<Self> {
        fmu::Fmu::load(&path)
            .map(|f| Self(Arc::new(f)))
            .map_err(to_python)
    }

    #[getter]
    fn model_identifier(&self) -> &str {
        self.0.model_identifier()
    }

    /// The folder the FMU's files are in.
    #[getter]
    fn directory(&self) -> PathBuf {
        self.0.directory().to_path_buf()
    }

    /// A new co-simulation instance (fmi3InstantiateCoSimulation, logging off as fmpy's
    /// default: the FMU still reports its warnings and failures).
    fn instantiate(&self, instance_name: &str) -> PyResult<PyInstance> {
        fmu::Instance::new(self.0.clone(), instance_name)
            .map(PyInstance)
            .map_err(to_python)
    }
}

/// A co-simulation instance; its methods take fmpy's `FMU3Slave` names and arguments. One
/// thread at a time: a call from a second thread during a run raises RuntimeError.
#[pyclass(name = "Instance", module = "forearm_master")]
struct PyInstance(fmu::Instance);

#[pymethods]
impl PyInstance {
    /// The (fmi3Status, message) pairs the FMU logged since `clear_messages`.
    #[getter]
    fn messages(&self) -> Vec<(u32, String)> {
        self.0.messages()
    }

    fn clear_messages(&mut self) {
        self.0.clear_messages();
    }

    #[pyo3(name = "setFloat64")]
    fn set_float64(&mut self, vr: Vec<u32>, values: Vec<f64>) -> PyResult<()> {
        self.0.set_float64(&vr, &values).map_err(to_python)
    }

    #[pyo3(name = "getFloat64")]
    fn get_float64(&mut self, vr: Vec<u32>) -> PyResult<Vec<f64>> {
        let mut values = vec![0.0; vr.len()];
        self.0.get_float64(&vr, &mut values).map_err(to_python)?;
        Ok(values)
    }

    /// Int64 and Enumeration variables.
    #[pyo3(name = "setInt64")]
    fn set_int64(&mut self, vr: Vec<u32>, values: Vec<i64>) -> PyResult<()> {
        self.0.set_int64(&vr, &values).map_err(to_python)
    }

    #[pyo3(name = "getInt64")]
    fn get_int64(&mut self, vr: Vec<u32>) -> PyResult<Vec<i64>> {
        let mut values = vec![0; vr.len()];
        self.0.get_int64(&vr, &mut values).map_err(to_python)?;
        Ok(values)
    }

    #[pyo3(name = "setBoolean")]
    fn set_boolean(&mut self, vr: Vec<u32>, values: Vec<bool>) -> PyResult<()> {
        self.0.set_boolean(&vr, &values).map_err(to_python)
    }

    #[pyo3(name = "getBoolean")]
    fn get_boolean(&mut self, vr: Vec<u32>) -> PyResult<Vec<bool>> {
        let mut values = vec![false; vr.len()];
        self.0.get_boolean(&vr, &mut values).map_err(to_python)?;
        Ok(values)
    }

    #[pyo3(name = "enterInitializationMode", signature = (tolerance=None, startTime=0.0, stopTime=None))]
    #[allow(non_snake_case)] // fmpy's keyword names
    fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        startTime: f64,
        stopTime: Option<f64>,
    ) -> PyResult<()> {
        self.0
            .enter_initialization_mode(tolerance, startTime, stopTime)
            .map_err(to_python)
    }

    #[pyo3(name = "exitInitializationMode")]
    fn exit_initialization_mode(&mut self) -> PyResult<()> {
        self.0.exit_initialization_mode().map_err(to_python)
    }

    /// (eventHandlingNeeded, terminateSimulation, earlyReturn, lastSuccessfulTime).
    #[pyo3(name = "doStep")]
    fn do_step(&mut self, py: Python<'_>, t: f64, step: f64) -> PyResult<(bool, bool, bool, f64)> {
        let instance = &mut self.0;
        detached(py, |_| instance.do_step(t, step))
    }

    fn reset(&mut self) -> PyResult<()> {
        self.0.reset().map_err(to_python)
    }

    fn terminate(&mut self) -> PyResult<()> {
        self.0.terminate().map_err(to_python)
    }

    /// Frees the instance now (else when it is garbage-collected); later calls fail.
    #[pyo3(name = "freeInstance")]
    fn free_instance(&mut self) {
        self.0.free();
    }
}

fn rows_array(py: Python<'_>, rows: Vec<f64>, width: usize) -> PyResult<Bound<'_, PyArray2<f64>>> {
    let count = rows.len().checked_div(width).unwrap_or(0);
    Array2::from_shape_vec((count, width), rows)
        .map(|a| a.into_pyarray(py))
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// The closed loop of xtask/python/demo.py's `couple`, call for call, on two instances in
/// Instantiated whose parameters are set; all arguments after them are keywords, value
/// references but `initialization` = (value reference, value) and `perturbation`. Returns
/// an array of steps + 1 rows [t, recorded…, u…]; leaves both instances in Step Mode.
#[pyfunction]
#[pyo3(signature = (plant, controller, *, duration, step, perturbation, operating_point, initialization, initial, plant_outputs, controller_inputs, controller_outputs, plant_inputs, recorded))]
#[allow(clippy::too_many_arguments)] // the Python keywords
fn closed_loop<'py>(
    py: Python<'py>,
    mut plant: PyRefMut<'py, PyInstance>,
    mut controller: PyRefMut<'py, PyInstance>,
    duration: f64,
    step: f64,
    perturbation: Vec<f64>,
    operating_point: Vec<u32>,
    initialization: (u32, i64),
    initial: Vec<u32>,
    plant_outputs: Vec<u32>,
    controller_inputs: Vec<u32>,
    controller_outputs: Vec<u32>,
    plant_inputs: Vec<u32>,
    recorded: Vec<u32>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let coupling = master::Coupling {
        operating_point,
        initialization,
        initial,
        perturbation,
        plant_outputs,
        controller_inputs,
        controller_outputs,
        plant_inputs,
        recorded,
    };
    let width = 1 + coupling.recorded.len() + coupling.controller_outputs.len();
    let (plant, controller) = (&mut plant.0, &mut controller.0);
    let rows = detached(py, |signals| {
        master::closed_loop(plant, controller, &coupling, duration, step, signals)
    })?;
    rows_array(py, rows, width)
}

/// One FMU alone, as forearm_sweep's worker runs it: initialised at 0, stepped every `step`
/// s for `duration` s. Returns the `recorded` values after initialization and after every
/// step (steps + 1 rows), or no rows if `recorded` is empty (nothing is read then).
#[pyfunction]
#[pyo3(signature = (instance, *, recorded, duration, step))]
fn run<'py>(
    py: Python<'py>,
    mut instance: PyRefMut<'py, PyInstance>,
    recorded: Vec<u32>,
    duration: f64,
    step: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let instance = &mut instance.0;
    let rows = detached(py, |signals| {
        master::run(instance, &recorded, duration, step, signals)
    })?;
    rows_array(py, rows, recorded.len())
}

/// A compiled FMI 3 co-simulation master for the forearm FMUs (xtask/pymaster, docs/sweeps.md).
///
/// Fmu(path) loads a .fmu or an unpacked FMU once; Fmu.instantiate(name) makes an Instance,
/// whose calls have fmpy's FMU3Slave names (setFloat64, doStep, ...) and which keeps the
/// messages the FMU logged. closed_loop(plant, controller, ...) and run(instance, ...) run a
/// whole closed loop or single-FMU run with the GIL released and return the recorded rows as
/// a numpy array. A refused call raises FMICallException.
#[pymodule]
fn forearm_master(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // numpy's C API now, at import, where a failure is an ImportError: rust-numpy loads it at
    // the first array otherwise, and panics if it fails there (a pending Ctrl-C).
    m.py().import("numpy")?;
    PyArray1::<f64>::zeros(m.py(), 0, false);
    m.add_class::<PyFmu>()?;
    m.add_class::<PyInstance>()?;
    m.add_function(wrap_pyfunction!(closed_loop, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add("FMICallException", m.py().get_type::<FMICallException>())?;
    Ok(())
}
