//! What the fuzz targets share: instances of either FMU through the core crate's safe
//! [`Instance`] API, a sink that keeps the statuses of the messages, and the variables.

use arbitrary::Arbitrary;
use forearm::fmi::Model;
use forearm::fmi::description::{Causality, Kind, Variable};
use forearm::fmi::instance::{Instance, SavedState, Sink, Status, Version};
use std::cell::RefCell;
use std::rc::Rc;

/// The statuses of the messages an instance logged, in order.
#[derive(Clone, Default)]
pub struct Messages(Rc<RefCell<Vec<Status>>>);

impl Messages {
    pub fn count(&self) -> usize {
        self.0.borrow().len()
    }

    fn clear(&self) {
        self.0.borrow_mut().clear();
    }

    /// Whether a message of `status` came after the first `since`.
    pub fn logged_since(&self, since: usize, status: Status) -> bool {
        self.0.borrow()[since..].contains(&status)
    }
}

impl Sink for Messages {
    const VERSION: Version = Version::Fmi3;

    fn emit(&self, status: Status, category: &str, _instance: &str, message: &str) {
        assert!(!category.is_empty() && !message.is_empty());
        self.0.borrow_mut().push(status);
    }
}

pub type Fuzzed<M> = Instance<M, Messages>;

/// A new instance of `M`'s FMU logging into `messages`.
pub fn instantiate<M: Model>(messages: &Messages) -> Fuzzed<M> {
    match Instance::new(
        "fuzz",
        M::description().instantiation_token,
        false,
        messages.clone(),
    ) {
        Ok(instance) => instance,
        Err((_, message)) => panic!("{message}"),
    }
}

/// The time of the step from communication point `k` at 1 ms.
pub fn time(k: usize) -> f64 {
    k as f64 * 1e-3
}

/// An instance of `M` after `steps` steps of 1 ms from its defaults.
fn stepping<M: Model>(messages: &Messages, steps: usize) -> Fuzzed<M> {
    let mut instance = instantiate::<M>(messages);
    assert_eq!(
        instance.enter_initialization_mode(None, 0.0, None),
        Status::Ok
    );
    assert_eq!(instance.exit_initialization_mode(), Status::Ok);
    for k in 0..steps {
        assert_eq!(instance.do_step(time(k), 1e-3).0, Status::Ok);
    }
    instance
}

/// An instance kept from one fuzz run to the next, since instantiating the controller
/// computes its LQR design, which would dominate every run. [`Fixture::reset`] restores the
/// state it had when made and the default log filter: then it is as good as new.
pub struct Fixture<M: Model> {
    pub instance: Fuzzed<M>,
    pub messages: Messages,
    good: SavedState<M>,
}

impl<M: Model> Fixture<M> {
    /// After `steps` steps (none: Instantiated).
    pub fn new(steps: Option<usize>) -> Self {
        let messages = Messages::default();
        let mut instance = match steps {
            Some(steps) => stepping::<M>(&messages, steps),
            None => instantiate::<M>(&messages),
        };
        let mut fixture = Self {
            good: instance.save().expect("a state in every state but Broken"),
            instance,
            messages,
        };
        fixture.reset();
        fixture
    }

    pub fn reset(&mut self) {
        assert_eq!(self.instance.restore(&self.good), Status::Ok);
        assert_eq!(self.instance.set_debug_logging(false, &[]), Status::Ok);
        let defaults = [
            "logStatusWarning",
            "logStatusDiscard",
            "logStatusError",
            "logStatusFatal",
        ];
        assert_eq!(self.instance.set_debug_logging(true, &defaults), Status::Ok);
        self.messages.clear();
    }
}

/// The value references of `M`'s Float64 variables and of its enumerations.
pub fn value_references<M: Model>() -> (Vec<u32>, Vec<u32>) {
    let variables = M::description().variables;
    let of = |float: bool| {
        variables
            .iter()
            .filter(|v| matches!(v.kind, Kind::Float64 { .. }) == float)
            .map(|v| v.value_reference)
            .collect()
    };
    (of(true), of(false))
}

/// Reads every variable of `M` (the statuses depend on the state and are not checked).
pub fn read_all<M: Model>(instance: &mut Fuzzed<M>) {
    let (floats, enumerations) = value_references::<M>();
    instance.get_float64(&floats, &mut vec![0.0; floats.len()]);
    instance.get_int64(&enumerations, &mut vec![0; enumerations.len()]);
}

/// The first parameter or input of `model` outside its range or not finite: a state the
/// FMU accepts must have none (a crafted blob with a valid CRC once held u_min = NaN, and
/// fmi3GetFloat64 of the controller's u1 then panicked).
pub fn impossible_value<M: Model>(model: &M) -> Option<&'static str> {
    M::description()
        .variables
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
        .filter(|v| matches!(v.kind, Kind::Float64 { .. }))
        .find(|v| {
            let value = model.float64(v.value_reference);
            let (lo, hi) = (v.min().unwrap_or(f64::MIN), v.max().unwrap_or(f64::MAX));
            !(lo..=hi).contains(&value)
        })
        .map(|v| v.name)
}

/// A Float64 value that reaches the interesting cases often.
#[derive(Arbitrary, Debug, Clone, Copy)]
pub enum Value {
    /// The fraction u/65535 of the variable's range ([0, 1] without one).
    InRange(u16),
    Nan,
    Infinity,
    NegativeInfinity,
    Zero,
    NegativeZero,
    Max,
    Tiny,
    Subnormal,
    Any(f64),
}

impl Value {
    /// The value for `variable` (or a value between `lo` and `hi` if there is none).
    pub fn of(self, variable: Option<&Variable>, lo: f64, hi: f64) -> f64 {
        match self {
            Self::InRange(u) => {
                let lo = variable.and_then(Variable::min).unwrap_or(lo);
                let hi = variable.and_then(Variable::max).unwrap_or(hi);
                lo + (hi - lo) * (f64::from(u) / f64::from(u16::MAX))
            }
            Self::Nan => f64::NAN,
            Self::Infinity => f64::INFINITY,
            Self::NegativeInfinity => f64::NEG_INFINITY,
            Self::Zero => 0.0,
            Self::NegativeZero => -0.0,
            Self::Max => f64::MAX,
            Self::Tiny => f64::MIN_POSITIVE,
            Self::Subnormal => 5e-324,
            Self::Any(x) => x,
        }
    }
}
