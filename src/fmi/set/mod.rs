//! The FMUs of a muscle set: the plant's and the controller's tables generated from the set
//! (any number of muscles), and [`SetSpec`], which names the set a model type is built for.

mod build;
mod control_rows;
mod dependencies;
pub mod layout;
mod lqr_rows;
mod macros;
mod plant_rows;
/// The sets of one and twelve muscles are written as set files.
#[cfg(all(test, feature = "set-files"))]
mod tests;
#[cfg(test)]
mod typed_tests;

use super::description::{Description, Enumeration};
use super::rows::{Row, Table};
use crate::geometry::GeometryKind;
use crate::muscle_set::MuscleSet;
use crate::params::{HandInertia, PassiveForceUnits};
use build::leak;
use layout::{Layout, state_symbols};
use plant_rows::Enumerations;
use std::any::Any;
use std::sync::{Mutex, OnceLock};

use super::choice::Choice;

/// A muscle set with its two FMUs' tables, built once per process.
#[derive(Debug)]
pub struct SetTables {
    pub set: MuscleSet,
    pub plant: Table,
    pub lqr: Table,
    /// The force–velocity states' names (Model Exchange).
    pub state_names: &'static [&'static str],
    /// The controller's design at the start values, made once (a parameter study resets
    /// between runs): a `Design<N, M>` of the set's size.
    pub default_design: OnceLock<Box<dyn Any + Send + Sync>>,
}

impl SetTables {
    pub fn new(set: MuscleSet) -> Self {
        let m = set.muscles.len();
        let layout = Layout::of(&set);
        let enumerations = Enumerations::new(layout, m);
        let names: Vec<&str> = set.muscles.iter().map(|e| e.params.name).collect();
        let state_names: Vec<&'static str> = (0..2 + 3 * m)
            .map(|k| leak(crate::FormulationKind::ForceVelocity.state_name(&names, k)))
            .collect();
        let plant = plant_table(&set, layout, &enumerations);
        let lqr = lqr_table(&set, layout, &enumerations);
        Self {
            set,
            plant,
            lqr,
            state_names: crate::fmi::arena::leak_slice(state_names),
            default_design: OnceLock::new(),
        }
    }
}

fn plant_table(set: &MuscleSet, layout: Layout, e: &Enumerations) -> Table {
    let m = set.muscles.len();
    let rows = plant_rows::plant_rows(set, e);
    let (outputs, model_exchange) = dependencies::plant_structure(&rows, m);
    let initial_unknowns = dependencies::plant_initial_unknowns(&rows, layout, m);
    let (model_name, identifier, token, description) = match layout {
        Layout::Forearm => (
            "Forearm plant".to_string(),
            "forearm_plant".to_string(),
            "{5a3f2c1e-7b4d-4e8a-9c2f-3d1b6e8f0a71}".to_string(),
            "Human forearm about the elbow driven by lumped biceps and triceps Hill-type \
             musculotendon actuators with compliant tendons, muscle mass and activation \
             dynamics; outputs the proprioceptor signals y = C x"
                .to_string(),
        ),
        Layout::General => (
            format!("{} plant", set.name),
            format!("{}_plant", set.name),
            token(set, "plant"),
            format!(
                "{}: the elbow driven by {m} Hill-type musculotendon actuators ({}) with \
                 compliant tendons, muscle mass and activation dynamics; outputs the \
                 proprioceptor signals y = C x",
                set.description,
                muscle_names(set)
            ),
        ),
    };
    let enumerations: [&'static Enumeration; 5] = [
        e.formulation,
        &PassiveForceUnits::ENUMERATION,
        &HandInertia::ENUMERATION,
        &GeometryKind::ENUMERATION,
        e.initialization,
    ];
    let description = Description {
        model_name: leak(model_name),
        model_identifier: leak(identifier),
        instantiation_token: leak(token),
        description: leak(description),
        version: env!("CARGO_PKG_VERSION"),
        variables: variables(&rows),
        enumerations: crate::fmi::arena::leak_slice(enumerations.to_vec()),
        outputs: crate::fmi::arena::leak_slice(outputs),
        initial_unknowns: crate::fmi::arena::leak_slice(initial_unknowns),
        default_experiment: (0.0, 3.0, 0.001),
        model_exchange: Some(crate::fmi::arena::leak(model_exchange)),
    };
    Table::new(rows, crate::fmi::arena::leak(description))
}

fn lqr_table(set: &MuscleSet, layout: Layout, e: &Enumerations) -> Table {
    let m = set.muscles.len();
    let rows = lqr_rows::lqr_rows(set, e);
    let (outputs, initial_unknowns) = dependencies::lqr_structure(&rows);
    let (model_name, identifier, token, description) = match layout {
        Layout::Forearm => (
            "Forearm LQR controller".to_string(),
            "forearm_lqr".to_string(),
            "{c2d8e4a6-3b1f-4f7d-8e25-9a0b7c6d5e43}".to_string(),
            "LQR feedback of the forearm plant's proprioceptor signals onto its biceps and \
             triceps excitations, u = un − K (C⁻¹y − xn), designed at the operating point"
                .to_string(),
        ),
        Layout::General => (
            format!("{} LQR controller", set.name),
            format!("{}_lqr", set.name),
            token(set, "lqr"),
            format!(
                "LQR feedback of the {}_plant's proprioceptor signals onto its {m} \
                 excitations ({}), u = un − K (C⁻¹y − xn) on the state [{}], designed at the \
                 operating point",
                set.name,
                muscle_names(set),
                state_symbols(m)
            ),
        ),
    };
    let enumerations: [&'static Enumeration; 5] = [
        &PassiveForceUnits::ENUMERATION,
        &HandInertia::ENUMERATION,
        &GeometryKind::ENUMERATION,
        e.strategy,
        &super::choice::MovementGains::ENUMERATION,
    ];
    let description = Description {
        model_name: leak(model_name),
        model_identifier: leak(identifier),
        instantiation_token: leak(token),
        description: leak(description),
        version: env!("CARGO_PKG_VERSION"),
        variables: variables(&rows),
        enumerations: crate::fmi::arena::leak_slice(enumerations.to_vec()),
        outputs: crate::fmi::arena::leak_slice(outputs),
        initial_unknowns: crate::fmi::arena::leak_slice(initial_unknowns),
        default_experiment: (0.0, 3.0, 0.001),
        model_exchange: None,
    };
    Table::new(rows, crate::fmi::arena::leak(description))
}

fn muscle_names(set: &MuscleSet) -> String {
    let names: Vec<&str> = set.muscles.iter().map(|e| e.params.name).collect();
    names.join(", ")
}

fn variables(rows: &[Row]) -> &'static [super::description::Variable] {
    crate::fmi::arena::leak_slice(rows.iter().map(|r| r.variable).collect())
}

/// A deterministic instantiation token for the `fmu` ("plant", "lqr") of `set`: a UUID-like
/// form of two 64-bit FNV-1a hashes of everything the set file says, so that two sets that
/// differ in anything never share one.
fn token(set: &MuscleSet, fmu: &str) -> String {
    let text = format!("{fmu}\n{set:?}");
    let fnv = |basis: u64| {
        text.bytes().fold(basis, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
        })
    };
    let (a, b) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x6c62_272e_07bb_0142));
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

/// The set a model type is built for (Rust has no generic statics: each set's type gives
/// its tables through this).
pub trait SetSpec: Clone + std::fmt::Debug + Send + Sync + 'static {
    /// The set's tables, or why its file cannot be used (then every instantiation fails
    /// with that message).
    fn tables() -> Result<&'static SetTables, &'static str>;
}

/// What a set's library is built from: the set itself (the generated Rust expression of
/// [`MuscleSet::to_rust`], no parser needed) or, with the feature `set-files`, the set
/// file's text.
pub trait SetSource {
    fn into_set(self) -> Result<MuscleSet, String>;
}

impl SetSource for MuscleSet {
    fn into_set(self) -> Result<MuscleSet, String> {
        Ok(self)
    }
}

#[cfg(feature = "set-files")]
impl SetSource for &str {
    fn into_set(self) -> Result<MuscleSet, String> {
        MuscleSet::parse(self, "the muscle set built into this FMU").map_err(|e| e.to_string())
    }
}

#[cfg(feature = "set-files")]
impl SetSource for String {
    fn into_set(self) -> Result<MuscleSet, String> {
        self.as_str().into_set()
    }
}

/// The tables of the set `source()` gives, made once into `cell` (the body of a
/// [`SetSpec::tables`]); a set that does not parse is kept as its error.
pub fn tables_of<T: SetSource>(
    cell: &'static OnceLock<&'static Result<SetTables, String>>,
    source: impl FnOnce() -> T,
) -> Result<&'static SetTables, &'static str> {
    cell.get_or_init(|| crate::fmi::arena::leak(source().into_set().map(SetTables::new)))
        .as_ref()
        .map_err(String::as_str)
}

/// The thesis's forearm, `src/muscle_sets/forearm.toml` (compiled in as generated Rust).
#[derive(Debug, Clone, Copy)]
pub struct Forearm;

impl SetSpec for Forearm {
    fn tables() -> Result<&'static SetTables, &'static str> {
        static TABLES: OnceLock<&'static Result<SetTables, String>> = OnceLock::new();
        tables_of(&TABLES, crate::muscle_set::forearm_set)
    }
}

/// The tables of every set described so far.
fn described(set: &MuscleSet) -> &'static SetTables {
    static DESCRIBED: Mutex<Vec<&'static SetTables>> = Mutex::new(vec![]);
    let mut described = DESCRIBED.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(known) = described.iter().find(|t| t.set == *set) {
        return known;
    }
    let tables: &'static SetTables = crate::fmi::arena::leak(SetTables::new(set.clone()));
    described.push(tables);
    tables
}

/// The plant FMU's model description of `set` (any size), as the FMU built for it has:
/// for the packager, which writes modelDescription.xml without compiling the library.
pub fn plant_description(set: &MuscleSet) -> &'static Description {
    described(set).plant.description
}

/// The controller FMU's model description of `set`.
pub fn lqr_description(set: &MuscleSet) -> &'static Description {
    described(set).lqr.description
}
