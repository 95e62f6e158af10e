//! Sequences of fmi3 calls with arbitrary arguments on one instance of either FMU, through the
//! core crate's safe `Instance` API. Checked after every call: no panic and never fmi3Fatal;
//! fmi3Error leaves the instance Terminated; a Warning, Discard or Error comes with a message
//! of that status when its category is on; after a successful doStep every variable is
//! finite; a saved state serializes to a blob that deserializes and serializes to itself.

#![no_main]

use arbitrary::Arbitrary;
use forearm::fmi::Model;
use forearm::fmi::description::{Causality, LOG_CATEGORIES};
use forearm::fmi::instance::{SavedState, State, Status};
use forearm::fmi::lqr::LqrModel;
use forearm::fmi::plant::PlantModel;
use forearm_fuzz::{Fixture, Value, value_references};
use libfuzzer_sys::fuzz_target;
use std::cell::RefCell;

#[derive(Arbitrary, Debug)]
struct Input {
    lqr: bool,
    calls: Vec<Call>,
}

#[derive(Arbitrary, Debug)]
enum Vr {
    /// The variable at this position of the table.
    Table(u8),
    Any(u32),
}

#[derive(Arbitrary, Debug)]
enum Call {
    SetFloat64(Vec<(Vr, Value)>),
    SetInt64(Vec<(Vr, i8)>),
    GetFloat64(Vec<Vr>),
    GetInt64(Vec<Vr>),
    EnterInitializationMode {
        tolerance: Option<Value>,
        start: Value,
        stop: Option<Value>,
    },
    ExitInitializationMode,
    /// From the instance's time if `now`, else from `t`; h is capped at 1 s.
    DoStep {
        now: bool,
        t: Value,
        h: Value,
    },
    Terminate,
    Reset,
    GetFmuState,
    SetFmuState(u8),
    /// Serializes a saved state and deserializes it into a new one.
    Serialize(u8),
    Deserialize(Vec<u8>),
    /// Categories by index; past the last, an unknown name.
    SetDebugLogging {
        on: bool,
        categories: Vec<u8>,
    },
}

/// A state handed out, with what the fuzzer knows of it.
struct Saved<M: Model> {
    state: SavedState<M>,
    time: f64,
    /// Saved at a point where the model held the initial state of its parameters (a
    /// parameter set since the last initialisation makes a blob that may not deserialize,
    /// a known bug: see tests/python/test_state_transfer.py).
    consistent: bool,
}

struct Session<'a, M: Model> {
    fixture: &'a mut Fixture<M>,
    /// The instance's time as the calls have reported it.
    time: f64,
    consistent: bool,
    saved: Vec<Saved<M>>,
    /// Which of LOG_CATEGORIES are on, mirroring the instance's filter.
    logging: [bool; LOG_CATEGORIES.len()],
}

/// The most states a run keeps, so that memory stays bounded whatever the input.
const MAX_SAVED: usize = 64;

impl<'a, M: Model> Session<'a, M> {
    /// A session on the fixture, reset to a new instance.
    fn new(fixture: &'a mut Fixture<M>) -> Self {
        fixture.reset();
        Self {
            fixture,
            time: 0.0,
            consistent: true,
            saved: Vec::new(),
            logging: [false, true, true, true, true, false],
        }
    }

    fn vr(vr: &Vr) -> u32 {
        let variables = M::description().variables;
        match *vr {
            Vr::Table(k) => variables[usize::from(k) % variables.len()].value_reference,
            Vr::Any(vr) => vr,
        }
    }

    fn pick(&self, k: u8) -> Option<&Saved<M>> {
        (!self.saved.is_empty()).then(|| &self.saved[usize::from(k) % self.saved.len()])
    }

    fn keep(&mut self, state: SavedState<M>, time: f64, consistent: bool) {
        if self.saved.len() < MAX_SAVED {
            self.saved.push(Saved {
                state,
                time,
                consistent,
            });
        }
    }

    /// Whether messages of `status` pass the filter.
    fn logged(&self, status: Status) -> bool {
        let category = match status {
            Status::Ok => 0,
            Status::Warning => 1,
            Status::Discard => 2,
            Status::Error => 3,
            Status::Fatal => 4,
        };
        self.logging[category] || self.logging[5]
    }

    fn call(&mut self, call: &Call) {
        let before = self.fixture.messages.count();
        let status = self.status_of(call);
        assert_ne!(status, Status::Fatal, "{call:?}");
        if status == Status::Error {
            assert_eq!(self.fixture.instance.state(), State::Terminated, "{call:?}");
        }
        if status != Status::Ok && self.logged(status) {
            assert!(
                self.fixture.messages.logged_since(before, status),
                "{call:?}: {status:?} without a message"
            );
        }
    }

    fn status_of(&mut self, call: &Call) -> Status {
        let description = M::description();
        match call {
            Call::SetFloat64(values) => {
                let vrs: Vec<u32> = values.iter().map(|(vr, _)| Self::vr(vr)).collect();
                let values: Vec<f64> = values
                    .iter()
                    .zip(&vrs)
                    .map(|((_, value), &vr)| value.of(description.variable(vr), -1.0, 1.0))
                    .collect();
                let status = self.fixture.instance.set_float64(&vrs, &values);
                let parameter = vrs.iter().any(|&vr| {
                    description
                        .variable(vr)
                        .is_some_and(|v| v.causality != Causality::Input)
                });
                if status <= Status::Warning && parameter {
                    self.consistent = false;
                }
                status
            }
            Call::SetInt64(values) => {
                let vrs: Vec<u32> = values.iter().map(|(vr, _)| Self::vr(vr)).collect();
                let values: Vec<i64> = values.iter().map(|&(_, v)| i64::from(v)).collect();
                let status = self.fixture.instance.set_int64(&vrs, &values);
                if status == Status::Ok && !vrs.is_empty() {
                    self.consistent = false;
                }
                status
            }
            Call::GetFloat64(vrs) => {
                let vrs: Vec<u32> = vrs.iter().map(Self::vr).collect();
                self.fixture
                    .instance
                    .get_float64(&vrs, &mut vec![0.0; vrs.len()])
            }
            Call::GetInt64(vrs) => {
                let vrs: Vec<u32> = vrs.iter().map(Self::vr).collect();
                self.fixture
                    .instance
                    .get_int64(&vrs, &mut vec![0; vrs.len()])
            }
            Call::EnterInitializationMode {
                tolerance,
                start,
                stop,
            } => {
                let start = start.of(None, -10.0, 10.0);
                let status = self.fixture.instance.enter_initialization_mode(
                    tolerance.map(|t| t.of(None, 0.0, 1e-3)),
                    start,
                    stop.map(|s| s.of(None, -10.0, 20.0)),
                );
                if status == Status::Ok {
                    self.time = start;
                }
                status
            }
            Call::ExitInitializationMode => {
                let status = self.fixture.instance.exit_initialization_mode();
                if status == Status::Ok {
                    self.consistent = true;
                }
                status
            }
            Call::DoStep { now, t, h } => {
                let t = if *now {
                    self.time
                } else {
                    t.of(None, -1.0, 10.0)
                };
                let h = h.of(None, 0.0, 0.01);
                let (status, reached) = self
                    .fixture
                    .instance
                    .do_step(t, if h > 1.0 { 1.0 } else { h });
                self.time = reached;
                if status == Status::Ok {
                    self.assert_finite();
                }
                status
            }
            Call::Terminate => self.fixture.instance.terminate(),
            Call::Reset => {
                let status = self.fixture.instance.reset();
                if status == Status::Ok {
                    self.time = 0.0;
                    self.consistent = true;
                }
                status
            }
            Call::GetFmuState => match self.fixture.instance.save() {
                Ok(state) => {
                    self.keep(state, self.time, self.consistent);
                    Status::Ok
                }
                Err(status) => status,
            },
            Call::SetFmuState(k) => match self.pick(*k) {
                Some(saved) => {
                    let (time, consistent) = (saved.time, saved.consistent);
                    let state = saved.state.clone();
                    let status = self.fixture.instance.restore(&state);
                    if status == Status::Ok {
                        (self.time, self.consistent) = (time, consistent);
                    }
                    status
                }
                None => Status::Ok,
            },
            Call::Serialize(k) => self.serialize(*k),
            // An accepted state is not kept: the deserialize target exercises those.
            Call::Deserialize(bytes) => match self.fixture.instance.deserialize(bytes) {
                Ok(_) => Status::Ok,
                Err(status) => status,
            },
            Call::SetDebugLogging { on, categories } => {
                let names: Vec<&str> = categories
                    .iter()
                    .map(|&k| {
                        LOG_CATEGORIES
                            .get(usize::from(k))
                            .map_or("logNonsense", |c| c.0)
                    })
                    .collect();
                let status = self.fixture.instance.set_debug_logging(*on, &names);
                if status != Status::Fatal {
                    self.mirror_logging(*on, &names);
                }
                status
            }
        }
    }

    fn serialize(&mut self, k: u8) -> Status {
        let Some(saved) = self.pick(k) else {
            return Status::Ok;
        };
        let (state, time, consistent) = (saved.state.clone(), saved.time, saved.consistent);
        let bytes = match self.fixture.instance.serialize(&state) {
            Ok(bytes) => bytes,
            Err(status) => return status,
        };
        match self.fixture.instance.deserialize(&bytes) {
            Ok(copy) => {
                let again = self
                    .fixture
                    .instance
                    .serialize(&copy)
                    .expect("serializable");
                assert_eq!(again, bytes, "the round trip changed the blob");
                self.keep(copy, time, consistent);
                Status::Ok
            }
            Err(status) => {
                assert!(!consistent, "a consistent state's blob was refused");
                status
            }
        }
    }

    /// As Instance::set_debug_logging: no names is all categories; names apply in order up
    /// to the first unknown one.
    fn mirror_logging(&mut self, on: bool, names: &[&str]) {
        if names.is_empty() {
            self.logging = [on; LOG_CATEGORIES.len()];
        }
        for name in names {
            match LOG_CATEGORIES.iter().position(|c| c.0 == *name) {
                Some(k) => self.logging[k] = on,
                None => break,
            }
        }
    }

    /// Every Float64 variable is finite after a successful step.
    fn assert_finite(&mut self) {
        let (floats, _) = value_references::<M>();
        let mut values = vec![0.0; floats.len()];
        assert_eq!(
            self.fixture.instance.get_float64(&floats, &mut values),
            Status::Ok
        );
        for (vr, value) in floats.iter().zip(&values) {
            assert!(
                value.is_finite(),
                "value reference {vr} = {value} after a step"
            );
        }
    }
}

fn run<M: Model>(fixture: &mut Fixture<M>, calls: &[Call]) {
    let mut session = Session::new(fixture);
    for call in calls {
        session.call(call);
    }
}

thread_local! {
    static PLANT: RefCell<Fixture<PlantModel>> = RefCell::new(Fixture::new(None));
    static LQR: RefCell<Fixture<LqrModel>> = RefCell::new(Fixture::new(None));
}

fuzz_target!(|input: Input| {
    if input.lqr {
        LQR.with_borrow_mut(|fixture| run(fixture, &input.calls));
    } else {
        PLANT.with_borrow_mut(|fixture| run(fixture, &input.calls));
    }
});
