//! Boolean and Int64 parameters from the builders through both model descriptions, the
//! instance's getters and setters (FMI 3 and FMI 2) and the store's serialisation, on a
//! test table of three parameters: no FMU has such variables yet.

use super::build::Rows;
use super::layout::Layout;
use super::variables;
use crate::codec::{Reader, Writer};
use crate::fmi::description::Description;
use crate::fmi::export2::{get_booleans, get_integers, set_booleans};
use crate::fmi::instance::{Instance, Sink, Status, Version};
use crate::fmi::rows::{Stored, Table};
use crate::fmi::store::Store;
use crate::fmi::{Log, Model, StepFailure, arena, units};
use std::cell::RefCell;
use std::rc::Rc;
use std::sync::OnceLock;

const TOLERANCE: Stored = Stored::Rtol;
const INTEGRAL_ACTION: Stored = Stored::InputScale;
const HORIZON: Stored = Stored::OperatingAngle;

fn table() -> &'static Table {
    static TABLE: OnceLock<Table> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut rows = Rows::new(Layout::General, 1);
        let quantity = &units::DIMENSIONLESS;
        let tolerance = "a Float64 parameter";
        rows.parameter(
            TOLERANCE,
            "tolerance",
            tolerance,
            quantity,
            1e-6,
            (0.0, 1.0),
        );
        rows.boolean(INTEGRAL_ACTION, "integral_action", "a flag", false);
        rows.integer(HORIZON, "horizon", "a count", 3, (1, 10));
        let rows = rows.finish();
        let description = Description {
            model_name: "typed",
            model_identifier: "typed",
            instantiation_token: "{typed}",
            description: "a test table",
            version: "0",
            variables: variables(&rows),
            enumerations: &[],
            outputs: &[],
            initial_unknowns: &[],
            default_experiment: (0.0, 1.0, 0.1),
            model_exchange: None,
        };
        Table::new(rows, arena::leak(description))
    })
}

fn vr(stored: Stored) -> u32 {
    table().rows[table().slot(stored)].variable.value_reference
}

/// The store alone: every getter and setter reads and writes its row.
#[derive(Debug, Clone)]
struct Typed(Store);

impl Model for Typed {
    fn description() -> &'static Description {
        table().description
    }

    fn new() -> Self {
        Self(Store::new(table()))
    }

    fn float64(&self, vr: u32) -> f64 {
        self.0.at(table().checked_position(vr))
    }

    fn set_float64(&mut self, vr: u32, value: f64) {
        self.0.set_at(table().checked_position(vr), value);
    }

    fn int64(&self, vr: u32) -> i64 {
        self.float64(vr) as i64
    }

    fn set_int64(&mut self, vr: u32, value: i64) {
        self.set_float64(vr, value as f64);
    }

    fn initialize(&mut self, _: f64, _: &dyn Log) -> Result<(), String> {
        Ok(())
    }

    fn step(&mut self, _: f64, _: &dyn Log) -> Result<(), StepFailure> {
        Ok(())
    }

    fn encode(&self, out: &mut Vec<u8>) {
        self.0.encode(&mut Writer(out));
    }

    fn decode(bytes: &[u8], _: bool) -> Result<Self, String> {
        let store = Store::new(table()).decode(&mut Reader::new(bytes))?;
        Ok(Self(store))
    }
}

type Messages = Rc<RefCell<Vec<String>>>;

/// Keeps the messages; an FMI 3 importer, or an FMI 2 one for `FMI2 = true`.
#[derive(Default)]
struct Recording<const FMI2: bool>(Messages);

impl<const FMI2: bool> Sink for Recording<FMI2> {
    const VERSION: Version = if FMI2 { Version::Fmi2 } else { Version::Fmi3 };

    fn emit(&self, _: Status, _: &str, _: &str, message: &str) {
        self.0.borrow_mut().push(message.to_owned());
    }
}

fn instance<const FMI2: bool>() -> (Instance<Typed, Recording<FMI2>>, Messages) {
    let sink = Recording::<FMI2>::default();
    let messages = sink.0.clone();
    let i = Instance::new("typed", "{typed}", false, sink)
        .map_err(|(_, message)| message)
        .unwrap();
    (i, messages)
}

fn last(messages: &Messages) -> String {
    messages.borrow().last().cloned().unwrap_or_default()
}

/// Brings an FMI 2 instance to stepComplete, where every variable can be read.
fn step_in(i: &mut Instance<Typed, Recording<true>>) {
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_set_up_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
}

/// The `n` lines of `xml` from the one that names `name`, trimmed.
fn declaration(xml: &str, name: &str, n: usize) -> String {
    let lines: Vec<&str> = xml.lines().map(str::trim).collect();
    let named = format!("name=\"{name}\"");
    let k = lines.iter().position(|l| l.contains(&named)).unwrap();
    lines[k..k + n].join("\n")
}

#[test]
fn the_descriptions_declare_a_boolean_and_an_int64_parameter() {
    let d = table().description;
    let (fmi3, fmi2) = (d.to_xml(), d.to_fmi2_xml());
    let attributes = |name, vr| {
        format!(
            r#"name="{name}" valueReference="{vr}" description="a {}" causality="parameter" variability="fixed" initial="exact""#,
            if name == "horizon" { "count" } else { "flag" }
        )
    };
    let flag = attributes("integral_action", vr(INTEGRAL_ACTION));
    let count = attributes("horizon", vr(HORIZON));
    assert_eq!(
        declaration(&fmi3, "integral_action", 1),
        format!(r#"<Boolean {flag} start="false"/>"#)
    );
    assert_eq!(
        declaration(&fmi3, "horizon", 1),
        format!(r#"<Int64 {count} min="1" max="10" start="3"/>"#)
    );
    assert_eq!(
        declaration(&fmi2, "integral_action", 3),
        format!("<ScalarVariable {flag}>\n<Boolean start=\"false\"/>\n</ScalarVariable>")
    );
    assert_eq!(
        declaration(&fmi2, "horizon", 3),
        format!(
            "<ScalarVariable {count}>\n<Integer min=\"1\" max=\"10\" start=\"3\"/>\n</ScalarVariable>"
        )
    );
}

#[test]
fn booleans_and_int64s_round_trip_and_start_at_their_start_values() {
    let (mut i, _) = instance::<false>();
    let (flag, count) = (vr(INTEGRAL_ACTION), vr(HORIZON));
    let (mut flags, mut counts) = ([true], [0]);
    assert_eq!(i.get_boolean(&[flag], &mut flags), Status::Ok);
    assert_eq!(i.get_int64(&[count], &mut counts), Status::Ok);
    assert_eq!((flags, counts), ([false], [3]));
    assert_eq!(i.set_boolean(&[flag], &[true]), Status::Ok);
    assert_eq!(i.set_int64(&[count], &[10]), Status::Ok);
    assert_eq!(i.get_boolean(&[flag], &mut flags), Status::Ok);
    assert_eq!(i.get_int64(&[count], &mut counts), Status::Ok);
    assert_eq!((flags, counts), ([true], [10]));
    assert!(i.model().0.flag(INTEGRAL_ACTION));
    assert_eq!(i.model().float64(flag), 1.0, "stored as 1");
    assert_eq!(i.model().0.choice(HORIZON), 10);
}

#[test]
fn an_access_of_the_wrong_type_is_refused_naming_the_variable() {
    let (flag, count, tolerance) = (vr(INTEGRAL_ACTION), vr(HORIZON), vr(TOLERANCE));
    let (mut i, messages) = instance::<false>();
    assert_eq!(i.get_float64(&[flag], &mut [0.0]), Status::Error);
    let expected =
        format!("fmi3GetFloat64: integral_action (value reference {flag}) is of type Boolean");
    assert!(last(&messages).contains(&expected), "{}", last(&messages));
    let (mut i, messages) = instance::<false>();
    assert_eq!(i.set_int64(&[flag], &[1]), Status::Error);
    assert!(last(&messages).contains("fmi3SetInt64: integral_action"));
    let (mut i, messages) = instance::<false>();
    assert_eq!(i.get_boolean(&[count], &mut [false]), Status::Error);
    let expected = format!("fmi3GetBoolean: horizon (value reference {count}) is of type Int64");
    assert!(last(&messages).contains(&expected), "{}", last(&messages));
    let (mut i, messages) = instance::<false>();
    assert_eq!(i.set_boolean(&[tolerance], &[true]), Status::Error);
    assert!(last(&messages).contains("fmi3SetBoolean: tolerance"));
    let (mut i, messages) = instance::<true>();
    assert_eq!(i.set_float64(&[count], &[2.0]), Status::Error);
    assert!(last(&messages).contains("fmi2SetReal: horizon"));
    assert!(last(&messages).contains("is of type Integer"));
    let (mut i, messages) = instance::<true>();
    step_in(&mut i);
    assert_eq!(get_integers(&mut i, &[flag], &mut [0]), Status::Error);
    let expected =
        format!("fmi2GetInteger: integral_action (value reference {flag}) is of type Boolean");
    assert!(last(&messages).contains(&expected), "{}", last(&messages));
}

#[test]
fn an_int64_outside_its_range_is_refused_and_nothing_is_set() {
    let count = vr(HORIZON);
    for (value, bound) in [(11, "above"), (0, "below")] {
        let (mut i, messages) = instance::<false>();
        assert_eq!(i.set_int64(&[count], &[value]), Status::Error, "{bound}");
        let expected = format!("fmi3SetInt64: horizon = {value} is outside its range [1, 10]");
        assert!(last(&messages).contains(&expected), "{}", last(&messages));
        assert_eq!(i.model().int64(count), 3);
    }
    let (mut i, messages) = instance::<true>();
    assert_eq!(i.set_int64(&[count], &[-5]), Status::Error);
    assert!(last(&messages).contains("fmi2SetInteger: horizon = -5 is outside its range [1, 10]"));
}

#[test]
fn fixed_booleans_are_fixed_once_stepping() {
    let (mut i, messages) = instance::<false>();
    assert_eq!(i.enter_initialization_mode(None, 0.0, None), Status::Ok);
    assert_eq!(i.set_boolean(&[vr(INTEGRAL_ACTION)], &[true]), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(
        i.set_boolean(&[vr(INTEGRAL_ACTION)], &[false]),
        Status::Error
    );
    assert!(last(&messages).contains("integral_action cannot be set in state StepMode"));
    assert!(i.model().boolean(vr(INTEGRAL_ACTION)));
}

#[test]
fn fmi2_booleans_are_ints_and_any_but_zero_is_true() {
    let flag = vr(INTEGRAL_ACTION);
    for (set, read) in [(-7, 1), (2, 1), (1, 1), (0, 0)] {
        let (mut i, _) = instance::<true>();
        assert_eq!(set_booleans(&mut i, &[flag], &[set]), Status::Ok);
        step_in(&mut i);
        let mut value = [5];
        assert_eq!(get_booleans(&mut i, &[flag], &mut value), Status::Ok);
        assert_eq!(value, [read], "fmi2SetBoolean({set})");
    }
}

#[test]
fn saved_booleans_and_int64s_are_restored_and_bad_ones_refused() {
    let mut model = Typed::new();
    model.set_boolean(vr(INTEGRAL_ACTION), true);
    model.set_int64(vr(HORIZON), 7);
    let mut bytes = vec![];
    model.encode(&mut bytes);
    let restored = Typed::decode(&bytes, true).unwrap();
    assert!(restored.boolean(vr(INTEGRAL_ACTION)));
    assert_eq!(restored.int64(vr(HORIZON)), 7);
    for (stored, value, why) in [
        (INTEGRAL_ACTION, 0.5, "integral_action = 0.5 is not 0 or 1"),
        (
            HORIZON,
            2.5,
            "horizon = 2.5 is not a whole number in [1, 10]",
        ),
        (
            HORIZON,
            11.0,
            "horizon = 11 is not a whole number in [1, 10]",
        ),
    ] {
        let mut crafted = Typed::new();
        crafted.0.set_at(table().slot(stored), value);
        let mut bytes = vec![];
        crafted.encode(&mut bytes);
        assert_eq!(Typed::decode(&bytes, true).unwrap_err(), why);
    }
}

#[test]
#[should_panic(expected = "count: start 0 outside [1, 10]")]
fn an_int64_start_outside_its_range_is_a_table_error() {
    Rows::new(Layout::General, 1).integer(HORIZON, "count", "", 0, (1, 10));
}

#[test]
#[should_panic(expected = "or a bound beyond 32 bits")]
fn an_int64_range_beyond_fmi2_integer_is_a_table_error() {
    Rows::new(Layout::General, 1).integer(HORIZON, "count", "", 0, (0, 1 << 40));
}
