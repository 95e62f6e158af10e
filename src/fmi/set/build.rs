//! The one builder style of every table: a row from its source, name, description and kind,
//! with the value reference the layout gives the source.

use super::layout::Layout;
use crate::fmi::choice::Choice;
use crate::fmi::description::{Causality, Enumeration, Initial, Kind, Quantity, Variability};
use crate::fmi::rows::{Row, Source, Stored};

/// Text that lives as long as the process (tables are built once per process and set).
pub fn leak(text: impl Into<String>) -> &'static str {
    crate::fmi::arena::leak_str(text)
}

/// Rows under construction for one layout and muscle count.
pub struct Rows {
    pub layout: Layout,
    pub muscles: usize,
    pub rows: Vec<Row>,
}

/// Bounds of a Float64 variable.
pub type Bounds = (Option<f64>, Option<f64>);
pub const UNBOUNDED: Bounds = (None, None);
pub const UNIT_INTERVAL: Bounds = (Some(0.0), Some(1.0));

impl Rows {
    pub fn new(layout: Layout, muscles: usize) -> Self {
        Self {
            layout,
            muscles,
            rows: vec![],
        }
    }

    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        source: Source,
        name: impl Into<String>,
        description: impl Into<String>,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        kind: Kind,
    ) {
        self.rows.push(Row {
            variable: crate::fmi::description::Variable {
                name: leak(name),
                value_reference: self.layout.vr(source, self.muscles),
                description: leak(description),
                causality,
                variability,
                initial,
                kind,
            },
            source,
        });
    }

    #[allow(clippy::too_many_arguments)]
    pub fn float(
        &mut self,
        source: Source,
        name: impl Into<String>,
        description: impl Into<String>,
        (causality, variability, initial): (Causality, Variability, Option<Initial>),
        quantity: &'static Quantity,
        start: Option<f64>,
        (min, max): Bounds,
    ) {
        let kind = Kind::Float64 {
            quantity,
            start,
            min,
            max,
        };
        self.push(
            source,
            name,
            description,
            causality,
            variability,
            initial,
            kind,
        );
    }

    /// A fixed parameter with its start value and range.
    pub fn parameter(
        &mut self,
        stored: Stored,
        name: impl Into<String>,
        description: impl Into<String>,
        quantity: &'static Quantity,
        start: f64,
        (min, max): (f64, f64),
    ) {
        self.float(
            Source::Stored(stored),
            name,
            description,
            PARAMETER,
            quantity,
            Some(start),
            (Some(min), Some(max)),
        );
    }

    /// A continuous output, calculated.
    pub fn output(
        &mut self,
        source: Source,
        name: impl Into<String>,
        description: impl Into<String>,
        quantity: &'static Quantity,
        bounds: Bounds,
    ) {
        self.float(source, name, description, OUTPUT, quantity, None, bounds);
    }

    /// A continuous local (state derivatives, event indicators).
    pub fn local(
        &mut self,
        source: Source,
        name: impl Into<String>,
        description: impl Into<String>,
        quantity: &'static Quantity,
    ) {
        let local = (
            Causality::Local,
            Variability::Continuous,
            Some(Initial::Calculated),
        );
        self.float(source, name, description, local, quantity, None, UNBOUNDED);
    }

    /// A parameter calculated at initialisation.
    pub fn calculated(
        &mut self,
        source: Source,
        name: impl Into<String>,
        description: impl Into<String>,
        quantity: &'static Quantity,
        bounds: Bounds,
    ) {
        let calculated = (
            Causality::CalculatedParameter,
            Variability::Fixed,
            Some(Initial::Calculated),
        );
        self.float(
            source,
            name,
            description,
            calculated,
            quantity,
            None,
            bounds,
        );
    }

    /// An enumeration parameter of type `declared_type`, starting at `C`'s default.
    pub fn choice<C: Choice>(
        &mut self,
        stored: Stored,
        name: &str,
        description: &str,
        declared_type: &'static Enumeration,
    ) {
        let kind = Kind::Enumeration {
            declared_type,
            start: C::default().value(),
        };
        self.fixed(stored, name, description, kind);
    }

    /// A fixed Boolean parameter.
    pub fn boolean(&mut self, stored: Stored, name: &str, description: &str, start: bool) {
        self.fixed(stored, name, description, Kind::Boolean { start });
    }

    /// A fixed Int64 parameter in [min, max], which must fit in 32 bits (FMI 2 Integer).
    pub fn integer(
        &mut self,
        stored: Stored,
        name: &str,
        description: &str,
        start: i64,
        (min, max): (i64, i64),
    ) {
        let fits = |n: i64| i32::try_from(n).is_ok();
        assert!(
            fits(min) && fits(max) && (min..=max).contains(&start),
            "{name}: start {start} outside [{min}, {max}], or a bound beyond 32 bits"
        );
        self.fixed(stored, name, description, Kind::Int64 { start, min, max });
    }

    /// A fixed String parameter.
    pub fn text(&mut self, stored: Stored, name: &str, description: &str, start: &'static str) {
        self.fixed(stored, name, description, Kind::String { start });
    }

    /// A fixed parameter of `kind`, set exactly.
    fn fixed(&mut self, stored: Stored, name: &str, description: &str, kind: Kind) {
        let (causality, variability, initial) = PARAMETER;
        let source = Source::Stored(stored);
        self.push(
            source,
            name,
            description,
            causality,
            variability,
            initial,
            kind,
        );
    }

    /// The rows in value-reference order.
    pub fn finish(mut self) -> Vec<Row> {
        self.rows.sort_by_key(|r| r.variable.value_reference);
        self.rows
    }
}

pub const PARAMETER: (Causality, Variability, Option<Initial>) = (
    Causality::Parameter,
    Variability::Fixed,
    Some(Initial::Exact),
);
pub const OUTPUT: (Causality, Variability, Option<Initial>) = (
    Causality::Output,
    Variability::Continuous,
    Some(Initial::Calculated),
);
pub const INPUT: (Causality, Variability, Option<Initial>) =
    (Causality::Input, Variability::Continuous, None);
