//! Variable tables and the modelDescription.xml generated from them.

use std::fmt::Write as _;

/// An FMI 3 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Independent,
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    /// Computed from the state but not published as an output: the state derivatives and
    /// the event indicators.
    Local,
}

/// An FMI 3 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
}

/// An FMI 3 initial attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// An SI unit with its base-unit exponents.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Unit {
    pub name: &'static str,
    /// Exponents of kg, m, s and rad (the only base units this model needs).
    pub kg: i8,
    pub m: i8,
    pub s: i8,
    pub rad: i8,
}

/// A physical quantity: a Float64Type of the model description with its unit. Variables
/// carry their unit through it (`declaredType`), as the Reference-FMUs do.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Quantity {
    pub name: &'static str,
    pub unit: &'static Unit,
}

/// An enumeration type with its items, numbered from 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Enumeration {
    pub name: &'static str,
    pub description: &'static str,
    /// Item names and descriptions.
    pub items: &'static [(&'static str, &'static str)],
}

impl Enumeration {
    /// The item called `name`, as its FMI value (1-based).
    pub fn value_of(&self, name: &str) -> Option<i64> {
        self.items
            .iter()
            .position(|(item, _)| *item == name)
            .map(|k| k as i64 + 1)
    }

    /// The name of the item with FMI value `value`.
    pub fn name_of(&self, value: i64) -> Option<&'static str> {
        usize::try_from(value - 1)
            .ok()
            .and_then(|k| self.items.get(k))
            .map(|(name, _)| *name)
    }
}

/// The type and value attributes of a variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    Float64 {
        quantity: &'static Quantity,
        start: Option<f64>,
        min: Option<f64>,
        max: Option<f64>,
    },
    Enumeration {
        declared_type: &'static Enumeration,
        start: i64,
    },
    /// A flag, stored as 0 or 1.
    Boolean { start: bool },
    /// An integer in [min, max] (FMI 2 Integer: the range must fit in 32 bits).
    Int64 { start: i64, min: i64, max: i64 },
    /// Text (UTF-8), copied into the instance when set.
    String { start: &'static str },
}

/// One variable of an FMU's table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub value_reference: u32,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub kind: Kind,
}

impl Variable {
    /// The lower bound of a Float64 variable.
    pub fn min(&self) -> Option<f64> {
        match self.kind {
            Kind::Float64 { min, .. } => min,
            Kind::Enumeration { .. }
            | Kind::Boolean { .. }
            | Kind::Int64 { .. }
            | Kind::String { .. } => None,
        }
    }

    /// The upper bound of a Float64 variable.
    pub fn max(&self) -> Option<f64> {
        match self.kind {
            Kind::Float64 { max, .. } => max,
            Kind::Enumeration { .. }
            | Kind::Boolean { .. }
            | Kind::Int64 { .. }
            | Kind::String { .. } => None,
        }
    }
}

/// The rows of `parts` in one table (a table is built from shared pieces at compile time).
pub const fn join<const N: usize>(parts: &[&[Variable]]) -> [Variable; N] {
    let mut rows = [parts[0][0]; N];
    let mut k = 0;
    let mut p = 0;
    while p < parts.len() {
        let mut i = 0;
        while i < parts[p].len() {
            rows[k] = parts[p][i];
            k += 1;
            i += 1;
        }
        p += 1;
    }
    assert!(k == N, "the parts do not fill the table");
    rows
}

/// What modelDescription.xml says about an FMU besides its variables.
#[derive(Debug, Clone, Copy)]
pub struct Description {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub instantiation_token: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub variables: &'static [Variable],
    pub enumerations: &'static [&'static Enumeration],
    /// Output value references and the inputs each depends on directly (none: no
    /// feedthrough).
    pub outputs: &'static [(u32, &'static [u32])],
    /// Variables computed during initialisation and the parameters they depend on.
    pub initial_unknowns: &'static [(u32, &'static [u32])],
    pub default_experiment: (f64, f64, f64),
    /// The Model Exchange interface, with directional derivatives in both interfaces; None:
    /// co-simulation only.
    pub model_exchange: Option<&'static ModelExchange>,
}

/// The description of a model whose muscle set cannot be used: it has no variables, and
/// instantiation fails with the set's error before anything reads it.
pub static UNUSABLE: Description = Description {
    model_name: "unusable",
    model_identifier: "unusable",
    instantiation_token: "",
    description: "a model whose muscle set could not be read",
    version: env!("CARGO_PKG_VERSION"),
    variables: &[],
    enumerations: &[],
    outputs: &[],
    initial_unknowns: &[],
    default_experiment: (0.0, 1.0, 0.001),
    model_exchange: None,
};

/// What the model description says about a Model Exchange interface.
#[derive(Debug, Clone, Copy)]
pub struct ModelExchange {
    /// The continuous states in order: (derivative, state, the knowns the derivative
    /// depends on), by value reference.
    pub derivatives: &'static [(u32, u32, &'static [u32])],
    /// The event indicators in order, with the states they depend on.
    pub event_indicators: &'static [(u32, &'static [u32])],
}

/// Log categories every FMU of this project offers, with their descriptions.
pub const LOG_CATEGORIES: [(&str, &str); 6] = [
    (
        "logEvents",
        "Mode changes: tendons turning slack or taut, initialisation, resets",
    ),
    ("logStatusWarning", "Calls that returned fmi3Warning"),
    ("logStatusDiscard", "Calls that returned fmi3Discard"),
    ("logStatusError", "Calls that returned fmi3Error"),
    ("logStatusFatal", "Calls that returned fmi3Fatal"),
    ("logAll", "Every call and every message"),
];

fn xml_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A float as FMI wants it: shortest round-trip form, with a decimal point or exponent.
fn number(value: f64) -> String {
    let text = format!("{value:?}");
    if text.contains(['.', 'e', 'E', 'i', 'N']) {
        text
    } else {
        format!("{text}.0")
    }
}

impl Description {
    /// The quantities the variables use, each once, in order of first use.
    fn quantities(&self) -> Vec<&'static Quantity> {
        let mut quantities: Vec<&'static Quantity> = vec![];
        for v in self.variables {
            if let Kind::Float64 { quantity, .. } = v.kind
                && !quantities.iter().any(|q| q.name == quantity.name)
            {
                quantities.push(quantity);
            }
        }
        quantities
    }

    /// The units of those quantities, each once.
    fn units(&self) -> Vec<&'static Unit> {
        let mut units: Vec<&'static Unit> = vec![];
        for q in self.quantities() {
            if !units.iter().any(|u| u.name == q.unit.name) {
                units.push(q.unit);
            }
        }
        units
    }

    /// The variable with value reference `vr`.
    pub fn variable(&self, vr: u32) -> Option<&'static Variable> {
        self.variables.iter().find(|v| v.value_reference == vr)
    }

    /// The state whose derivative the variable `vr` is, if it is one.
    pub fn derivative_of(&self, vr: u32) -> Option<u32> {
        self.model_exchange?
            .derivatives
            .iter()
            .find(|(derivative, ..)| *derivative == vr)
            .map(|(_, state, _)| *state)
    }

    /// The variable called `name`.
    pub fn variable_named(&self, name: &str) -> Option<&'static Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// `<UnitDefinitions>`, the same in both versions.
    fn unit_definitions(&self, x: &mut String) {
        let e = xml_escape;
        let _ = writeln!(x, "  <UnitDefinitions>");
        for unit in self.units() {
            let mut base = String::new();
            for (symbol, exponent) in [
                ("kg", unit.kg),
                ("m", unit.m),
                ("s", unit.s),
                ("rad", unit.rad),
            ] {
                if exponent != 0 {
                    let _ = write!(base, r#" {symbol}="{exponent}""#);
                }
            }
            if base.is_empty() {
                let _ = writeln!(x, r#"    <Unit name="{}"/>"#, e(unit.name));
            } else {
                let _ = writeln!(x, r#"    <Unit name="{}">"#, e(unit.name));
                let _ = writeln!(x, "      <BaseUnit{base}/>");
                let _ = writeln!(x, "    </Unit>");
            }
        }
        let _ = writeln!(x, "  </UnitDefinitions>");
    }

    /// `<LogCategories>` (their descriptions name the statuses with `prefix`) and
    /// `<DefaultExperiment>`, the same in both versions.
    fn log_categories_and_default_experiment(&self, x: &mut String, prefix: &str) {
        let _ = writeln!(x, "  <LogCategories>");
        for (name, description) in LOG_CATEGORIES {
            let _ = writeln!(
                x,
                r#"    <Category name="{name}" description="{}"/>"#,
                xml_escape(&description.replace("fmi3", prefix))
            );
        }
        let _ = writeln!(x, "  </LogCategories>");
        let (start, stop, step) = self.default_experiment;
        let _ = writeln!(
            x,
            r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
            number(start),
            number(stop),
            number(step)
        );
    }

    /// The FMI 2.0 modelDescription.xml of the same FMU: the same variables and value
    /// references as ScalarVariables, the quantities as SimpleTypes, the model structure
    /// by index, and the co-simulation capabilities of the fmi2 entry points.
    pub fn to_fmi2_xml(&self) -> String {
        let mut x = String::new();
        let e = xml_escape;
        let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
        let _ = writeln!(
            x,
            r#"<fmiModelDescription fmiVersion="2.0" modelName="{}" guid="{}" description="{}" version="{}" generationTool="forearm (cargo xtask)" variableNamingConvention="structured"{}>"#,
            e(self.model_name),
            e(self.instantiation_token),
            e(self.description),
            e(self.version),
            self.model_exchange
                .map(|me| format!(
                    r#" numberOfEventIndicators="{}""#,
                    me.event_indicators.len()
                ))
                .unwrap_or_default(),
        );
        let derivatives = self.model_exchange.is_some();
        if derivatives {
            let _ = writeln!(
                x,
                r#"  <ModelExchange modelIdentifier="{}" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>"#,
                e(self.model_identifier)
            );
        }
        let _ = writeln!(
            x,
            r#"  <CoSimulation modelIdentifier="{}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="{derivatives}"/>"#,
            e(self.model_identifier)
        );
        self.unit_definitions(&mut x);
        let _ = writeln!(x, "  <TypeDefinitions>");
        for q in self.quantities() {
            let _ = writeln!(x, r#"    <SimpleType name="{}">"#, e(q.name));
            let _ = writeln!(
                x,
                r#"      <Real quantity="{}" unit="{}"/>"#,
                e(q.name),
                e(q.unit.name)
            );
            let _ = writeln!(x, "    </SimpleType>");
        }
        for t in self.enumerations {
            let _ = writeln!(
                x,
                r#"    <SimpleType name="{}" description="{}">"#,
                e(t.name),
                e(t.description)
            );
            let _ = writeln!(x, "      <Enumeration>");
            for (k, (item, description)) in t.items.iter().enumerate() {
                let _ = writeln!(
                    x,
                    r#"        <Item name="{}" value="{}" description="{}"/>"#,
                    e(item),
                    k + 1,
                    e(description)
                );
            }
            let _ = writeln!(x, "      </Enumeration>");
            let _ = writeln!(x, "    </SimpleType>");
        }
        let _ = writeln!(x, "  </TypeDefinitions>");
        self.log_categories_and_default_experiment(&mut x, "fmi2");
        let _ = writeln!(x, "  <ModelVariables>");
        for v in self.variables {
            let derivative = self.derivative_of(v.value_reference).map(|s| self.index(s));
            x.push_str(&fmi2_variable_xml(v, derivative));
        }
        let _ = writeln!(x, "  </ModelVariables>");
        let _ = writeln!(x, "  <ModelStructure>");
        let _ = writeln!(x, "    <Outputs>");
        for (vr, dependencies) in self.outputs {
            let _ = writeln!(x, "      {}", self.fmi2_unknown(*vr, dependencies));
        }
        let _ = writeln!(x, "    </Outputs>");
        if let Some(me) = self.model_exchange {
            let _ = writeln!(x, "    <Derivatives>");
            for (derivative, _, dependencies) in me.derivatives {
                let _ = writeln!(x, "      {}", self.fmi2_unknown(*derivative, dependencies));
            }
            let _ = writeln!(x, "    </Derivatives>");
        }
        let _ = writeln!(x, "    <InitialUnknowns>");
        let mut initial_unknowns = self.initial_unknowns.to_vec();
        initial_unknowns.sort_by_key(|(vr, _)| self.index(*vr));
        for (vr, dependencies) in initial_unknowns {
            let _ = writeln!(x, "      {}", self.fmi2_unknown(vr, dependencies));
        }
        let _ = writeln!(x, "    </InitialUnknowns>");
        let _ = writeln!(x, "  </ModelStructure>");
        let _ = writeln!(x, "</fmiModelDescription>");
        x
    }

    /// The FMI 2 ScalarVariable index (1-based position in ModelVariables) of `vr`.
    fn index(&self, vr: u32) -> usize {
        self.variables
            .iter()
            .position(|v| v.value_reference == vr)
            .map(|k| k + 1)
            .unwrap_or_else(|| panic!("value reference {vr} is not in the table"))
    }

    /// An FMI 2 `<Unknown>`: the variable and its dependencies by index, ascending.
    fn fmi2_unknown(&self, vr: u32, dependencies: &[u32]) -> String {
        let index = self.index(vr);
        if std::ptr::eq(dependencies, EVERY_KNOWN) {
            return format!(r#"<Unknown index="{index}"/>"#);
        }
        if dependencies.is_empty() {
            return format!(r#"<Unknown index="{index}" dependencies=""/>"#);
        }
        let mut indices: Vec<usize> = dependencies.iter().map(|&d| self.index(d)).collect();
        indices.sort_unstable();
        let list: Vec<String> = indices.iter().map(usize::to_string).collect();
        let kinds = vec!["dependent"; indices.len()];
        format!(
            r#"<Unknown index="{index}" dependencies="{}" dependenciesKind="{}"/>"#,
            list.join(" "),
            kinds.join(" ")
        )
    }

    /// The FMI 3.0 modelDescription.xml text.
    pub fn to_xml(&self) -> String {
        let mut x = String::new();
        let e = xml_escape;
        let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
        let _ = writeln!(
            x,
            r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" description="{}" version="{}" instantiationToken="{}" generationTool="forearm (cargo xtask)" variableNamingConvention="structured">"#,
            e(self.model_name),
            e(self.description),
            e(self.version),
            e(self.instantiation_token),
        );
        let derivatives = self.model_exchange.is_some();
        if derivatives {
            let _ = writeln!(
                x,
                r#"  <ModelExchange modelIdentifier="{}" needsCompletedIntegratorStep="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>"#,
                e(self.model_identifier)
            );
        }
        let _ = writeln!(
            x,
            r#"  <CoSimulation modelIdentifier="{}" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="{derivatives}" providesAdjointDerivatives="{derivatives}" canHandleVariableCommunicationStepSize="true" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>"#,
            e(self.model_identifier)
        );
        self.unit_definitions(&mut x);
        let _ = writeln!(x, "  <TypeDefinitions>");
        for q in self.quantities() {
            let _ = writeln!(
                x,
                r#"    <Float64Type name="{}" unit="{}"/>"#,
                e(q.name),
                e(q.unit.name)
            );
        }
        for t in self.enumerations {
            let _ = writeln!(
                x,
                r#"    <EnumerationType name="{}" description="{}">"#,
                e(t.name),
                e(t.description)
            );
            for (k, (item, description)) in t.items.iter().enumerate() {
                let _ = writeln!(
                    x,
                    r#"      <Item name="{}" value="{}" description="{}"/>"#,
                    e(item),
                    k + 1,
                    e(description)
                );
            }
            let _ = writeln!(x, "    </EnumerationType>");
        }
        let _ = writeln!(x, "  </TypeDefinitions>");
        self.log_categories_and_default_experiment(&mut x, "fmi3");
        let _ = writeln!(x, "  <ModelVariables>");
        for v in self.variables {
            x.push_str(&variable_xml(v, self.derivative_of(v.value_reference)));
        }
        let _ = writeln!(x, "  </ModelVariables>");
        let _ = writeln!(x, "  <ModelStructure>");
        for (vr, dependencies) in self.outputs {
            let _ = writeln!(x, "    {}", unknown("Output", *vr, dependencies));
        }
        if let Some(me) = self.model_exchange {
            for (derivative, _, dependencies) in me.derivatives {
                let _ = writeln!(
                    x,
                    "    {}",
                    unknown("ContinuousStateDerivative", *derivative, dependencies)
                );
            }
        }
        for (vr, dependencies) in self.initial_unknowns {
            let _ = writeln!(x, "    {}", unknown("InitialUnknown", *vr, dependencies));
        }
        if let Some(me) = self.model_exchange {
            for (vr, dependencies) in me.event_indicators {
                let _ = writeln!(x, "    {}", unknown("EventIndicator", *vr, dependencies));
            }
        }
        let _ = writeln!(x, "  </ModelStructure>");
        let _ = writeln!(x, "</fmiModelDescription>");
        x
    }
}

/// The dependency list that stands for every known (the attribute left out, as both
/// standards read it), recognised by its address (a non-empty static, which no empty list
/// shares).
pub static EVERY_KNOWN: &[u32] = &[u32::MAX];

fn unknown(element: &str, vr: u32, dependencies: &[u32]) -> String {
    if std::ptr::eq(dependencies, EVERY_KNOWN) {
        return format!(r#"<{element} valueReference="{vr}"/>"#);
    }
    if dependencies.is_empty() {
        return format!(r#"<{element} valueReference="{vr}" dependencies=""/>"#);
    }
    let list: Vec<String> = dependencies.iter().map(u32::to_string).collect();
    let kinds = vec!["dependent"; dependencies.len()];
    format!(
        r#"<{element} valueReference="{vr}" dependencies="{}" dependenciesKind="{}"/>"#,
        list.join(" "),
        kinds.join(" ")
    )
}

/// An FMI 3 variable; `derivative`: the state it is the derivative of.
fn variable_xml(v: &Variable, derivative: Option<u32>) -> String {
    let e = xml_escape;
    let mut attributes = format!(
        r#"name="{}" valueReference="{}" description="{}" causality="{}" variability="{}""#,
        e(v.name),
        v.value_reference,
        e(v.description),
        causality_name(v.causality),
        variability_name(v.variability)
    );
    if let Some(initial) = v.initial {
        let _ = write!(attributes, r#" initial="{}""#, initial_name(initial));
    }
    match v.kind {
        Kind::Float64 {
            quantity,
            start,
            min,
            max,
        } => {
            let _ = write!(attributes, r#" declaredType="{}""#, e(quantity.name));
            if let Some(state) = derivative {
                let _ = write!(attributes, r#" derivative="{state}""#);
            }
            for (name, value) in [("min", min), ("max", max), ("start", start)] {
                if let Some(value) = value {
                    let _ = write!(attributes, r#" {name}="{}""#, number(value));
                }
            }
            format!("    <Float64 {attributes}/>\n")
        }
        Kind::Enumeration {
            declared_type,
            start,
        } => format!(
            "    <Enumeration {attributes} declaredType=\"{}\" start=\"{start}\"/>\n",
            e(declared_type.name)
        ),
        Kind::Boolean { start } => format!("    <Boolean {attributes} start=\"{start}\"/>\n"),
        Kind::Int64 { start, min, max } => {
            format!("    <Int64 {attributes} min=\"{min}\" max=\"{max}\" start=\"{start}\"/>\n")
        }
        // FMI 3 gives a String's start as a child element (2.4.7.6).
        Kind::String { start } => format!(
            "    <String {attributes}>\n      <Start value=\"{}\"/>\n    </String>\n",
            e(start)
        ),
    }
}

/// A ScalarVariable of the FMI 2 model description. The FMI 3 causalities, variabilities
/// and initial values all exist in FMI 2.0 with the same meaning (2.2.7: the independent
/// variable without start, parameters exact, calculated parameters and outputs calculated,
/// inputs with a start and no initial); Float64 is Real, Int64 Integer, an Enumeration, a
/// Boolean and a String keep their types.
/// `derivative`: the index of the state it is the derivative of.
fn fmi2_variable_xml(v: &Variable, derivative: Option<usize>) -> String {
    let e = xml_escape;
    let mut x = format!(
        r#"    <ScalarVariable name="{}" valueReference="{}" description="{}" causality="{}" variability="{}""#,
        e(v.name),
        v.value_reference,
        e(v.description),
        causality_name(v.causality),
        variability_name(v.variability)
    );
    if let Some(initial) = v.initial {
        let _ = write!(x, r#" initial="{}""#, initial_name(initial));
    }
    x.push_str(">\n");
    match v.kind {
        Kind::Float64 {
            quantity,
            start,
            min,
            max,
        } => {
            let _ = write!(x, r#"      <Real declaredType="{}""#, e(quantity.name));
            if let Some(state) = derivative {
                let _ = write!(x, r#" derivative="{state}""#);
            }
            for (name, value) in [("min", min), ("max", max), ("start", start)] {
                if let Some(value) = value {
                    let _ = write!(x, r#" {name}="{}""#, number(value));
                }
            }
            x.push_str("/>\n");
        }
        Kind::Enumeration {
            declared_type,
            start,
        } => {
            let _ = writeln!(
                x,
                r#"      <Enumeration declaredType="{}" start="{start}"/>"#,
                e(declared_type.name)
            );
        }
        Kind::Boolean { start } => {
            let _ = writeln!(x, r#"      <Boolean start="{start}"/>"#);
        }
        Kind::Int64 { start, min, max } => {
            let _ = writeln!(
                x,
                r#"      <Integer min="{min}" max="{max}" start="{start}"/>"#
            );
        }
        Kind::String { start } => {
            let _ = writeln!(x, r#"      <String start="{}"/>"#, e(start));
        }
    }
    x.push_str("    </ScalarVariable>\n");
    x
}

fn causality_name(causality: Causality) -> &'static str {
    match causality {
        Causality::Independent => "independent",
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability_name(variability: Variability) -> &'static str {
    match variability {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Continuous => "continuous",
    }
}

fn initial_name(initial: Initial) -> &'static str {
    match initial {
        Initial::Exact => "exact",
        Initial::Calculated => "calculated",
    }
}

/// Checks every FMU's table must pass: value references strictly increasing (so unique
/// and binary-searchable) and the checked-in model descriptions (FMI 3, FMI 2) equal to
/// the generated ones.
#[cfg(test)]
pub fn assert_table_is_published(description: &Description, fmi3: &str, fmi2: &str) {
    for pair in description.variables.windows(2) {
        assert!(
            pair[0].value_reference < pair[1].value_reference,
            "{} is out of value-reference order",
            pair[1].name
        );
    }
    for (checked_in, generated, suffix) in [
        (fmi3, description.to_xml(), ""),
        (fmi2, description.to_fmi2_xml(), "_fmi2"),
    ] {
        assert!(
            checked_in == generated,
            "modelDescription/{}{suffix}.xml drifted from the table: run `cargo xtask \
             model-descriptions`",
            description.model_identifier
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_a_decimal_point_and_round_trip() {
        assert_eq!(number(0.0), "0.0");
        assert_eq!(number(3.0), "3.0");
        assert_eq!(number(0.001), "0.001");
        assert_eq!(number(1e-12), "1e-12");
        let value = 0.1 + 0.2;
        assert_eq!(number(value).parse::<f64>().unwrap(), value);
    }

    #[test]
    fn enumerations_number_their_items_from_one() {
        const E: Enumeration = Enumeration {
            name: "T",
            description: "",
            items: &[("a", ""), ("b", "")],
        };
        assert_eq!(E.value_of("b"), Some(2));
        assert_eq!(E.name_of(1), Some("a"));
        assert_eq!(E.name_of(0), None);
        assert_eq!(E.name_of(3), None);
    }

    #[test]
    fn text_is_escaped() {
        assert_eq!(
            xml_escape(r#"a<b & "c">"#),
            "a&lt;b &amp; &quot;c&quot;&gt;"
        );
    }
}
