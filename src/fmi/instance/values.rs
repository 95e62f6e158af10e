//! Getting and setting values (fmi3Get/SetFloat64, Int64, Boolean and String,
//! fmi2Get/SetReal, Integer, Boolean and String): the checks of value references, types, counts, causality, state and
//! range before a value reaches the model.

use super::logging::Sink;
use super::{Instance, State, Status, Version, allowed};
use crate::fmi::description::{Causality, Kind, Variability, Variable};
use crate::fmi::{Category, Model};
use std::borrow::Cow;

/// A Float64 variable's [min, max], unbounded where it declares none.
fn range(v: &Variable) -> (f64, f64) {
    (
        v.min().unwrap_or(f64::NEG_INFINITY),
        v.max().unwrap_or(f64::INFINITY),
    )
}

/// The getters and setters a variable is accessed through.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Access {
    Float,
    /// Int64 (FMI 2: Integer): the Int64 and Enumeration variables.
    Integer,
    Boolean,
    String,
}

impl Access {
    fn of(kind: &Kind) -> Self {
        match kind {
            Kind::Float64 { .. } => Self::Float,
            Kind::Enumeration { .. } | Kind::Int64 { .. } => Self::Integer,
            Kind::Boolean { .. } => Self::Boolean,
            Kind::String { .. } => Self::String,
        }
    }
}

impl<M: Model, S: Sink> Instance<M, S> {
    /// The variable's type, for messages.
    fn kind_name(&self, kind: &Kind) -> &'static str {
        match kind {
            Kind::Float64 { .. } => self.names().float_type,
            Kind::Enumeration { .. } => self.names().enumeration_type,
            Kind::Int64 { .. } => self.names().integer_type,
            Kind::Boolean { .. } => "Boolean",
            Kind::String { .. } => "String",
        }
    }

    /// The variable `vr`, if `access` is how it is accessed.
    fn variable(
        &mut self,
        function: &str,
        vr: u32,
        access: Access,
    ) -> Result<&'static Variable, Status> {
        let Some(v) = self.model.variable(vr) else {
            return Err(self.error(format!("{function}: no variable has value reference {vr}")));
        };
        if Access::of(&v.kind) != access {
            return Err(self.error(format!(
                "{function}: {} (value reference {vr}) is of type {}",
                v.name,
                self.kind_name(&v.kind)
            )));
        }
        Ok(v)
    }

    fn check_counts(
        &mut self,
        function: &str,
        n_vrs: usize,
        n_values: usize,
    ) -> Result<(), Status> {
        if n_vrs == n_values {
            Ok(())
        } else {
            Err(self.error(format!(
                "{function}: nValues = {n_values} but the {n_vrs} value references name {n_vrs} \
                 scalar values"
            )))
        }
    }

    /// Whether `v` may be set in the current state (FMI 3.0, 2.2.6; FMI 2.0, 2.2.7 and the
    /// footnotes of 4.2.4). Inputs are accepted in every state that allows setting, in
    /// FMI 2 too: 4.2.4's footnote 1 keeps them out of "instantiated", but an input set
    /// there only acts from the start, FMI 3 and the Reference-FMUs accept it, and fmpy's
    /// simulate_fmu sets input start values there.
    fn settable(&mut self, function: &str, v: &Variable) -> Result<(), Status> {
        let ok = match (v.causality, v.variability) {
            (Causality::Input, _) => true,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, Variability::Fixed) => {
                matches!(self.state, State::Instantiated | State::InitializationMode)
            }
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let what: Cow<str> = match v.causality {
            Causality::Parameter => format!(
                "a fixed parameter, settable before {} only",
                self.names().exit_initialization_mode
            )
            .into(),
            Causality::Input => unreachable!("inputs are settable"),
            Causality::Independent => "the independent variable".into(),
            Causality::CalculatedParameter => "a calculated parameter".into(),
            Causality::Output => "an output".into(),
            Causality::Local => "a local variable".into(),
        };
        Err(self.error(format!(
            "{function}: {} cannot be set in state {}: it is {what}",
            v.name,
            self.state_name()
        )))
    }

    /// The state check of a getter; in initialisation mode, values computed from the
    /// parameters (outputs, calculated parameters) are brought up to date first. FMI 2.0
    /// (4.2.4, footnote 2) allows only those there: outputs and initial unknowns.
    fn before_get(&mut self, function: &str, vrs: &[u32]) -> Result<(), Status> {
        self.check(function, S::VERSION.get_allowed())?;
        if self.state != State::InitializationMode {
            return Ok(());
        }
        let model = &self.model;
        let variables = vrs.iter().filter_map(|&vr| model.variable(vr));
        let initial_unknown = |v: &Variable| {
            matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            ) || M::description()
                .initial_unknowns
                .iter()
                .any(|(vr, _)| *vr == v.value_reference)
        };
        if S::VERSION == Version::Fmi2
            && let Some(v) = variables.clone().find(|v| !initial_unknown(v))
        {
            return Err(self.error(format!(
                "{function}: {} cannot be read in state {}: FMI 2.0 allows only outputs and \
                 initial unknowns there",
                v.name,
                self.state_name()
            )));
        }
        let mut computed = variables.map(|v| v.causality);
        if computed.any(|c| !matches!(c, Causality::Parameter | Causality::Input)) {
            self.ensure_initialized(function)?;
        }
        Ok(())
    }

    pub fn get_float64(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        let f = self.names().get_float;
        if let Err(status) = self.before_get(f, vrs) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        let mut time = false;
        for &vr in vrs {
            match self.variable(f, vr, Access::Float) {
                Ok(v) => time |= v.causality == Causality::Independent,
                Err(status) => return status,
            }
        }
        if !time {
            self.model.float64s(vrs, values);
            return Status::Ok;
        }
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let v = self.model.variable(vr).expect("checked above");
            *value = match v.causality {
                // The instance keeps the time (the experiment, the steps).
                Causality::Independent => self.time,
                _ => self.model.float64(vr),
            };
        }
        Status::Ok
    }

    pub fn get_int64(&mut self, vrs: &[u32], values: &mut [i64]) -> Status {
        let f = self.names().get_integer;
        if let Err(status) = self.before_get(f, vrs) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            if let Err(status) = self.variable(f, vr, Access::Integer) {
                return status;
            }
            *value = self.model.int64(vr);
        }
        Status::Ok
    }

    /// fmi3SetFloat64, fmi2SetReal: every value is checked before any is applied.
    /// Non-finite values and parameters outside their range are errors; inputs outside
    /// theirs are clamped with a warning.
    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        let f = self.names().set_float;
        if let Err(status) = self.check(f, allowed::SET) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        // Every value is checked before any is set, so that a refused call changes nothing and
        // warns of nothing; the second pass finds again what the first checked (no allocation
        // per call) and clamps the inputs.
        let mut status = Status::Ok;
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = match self.variable(f, vr, Access::Float) {
                Ok(v) => v,
                Err(status) => return status,
            };
            if let Err(status) = self.settable(f, v) {
                return status;
            }
            if !value.is_finite() {
                return self.error(format!("{f}: {} = {value} is not finite", v.name));
            }
            let (min, max) = range(v);
            if !(min..=max).contains(&value) && v.causality != Causality::Input {
                return self.error(format!(
                    "{f}: {} = {value} is outside its range [{min}, {max}]",
                    v.name
                ));
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = self.model.variable(vr).expect("checked above");
            let (min, max) = range(v);
            let clamped = value.clamp(min, max);
            if clamped != value {
                self.log(
                    Category::Warning,
                    &format!(
                        "{f}: {} = {value} is outside its range [{min}, {max}]: clamped to {clamped}",
                        v.name
                    ),
                );
                status = Status::Warning;
            }
            self.model.set_float64(vr, clamped);
            if v.causality != Causality::Input {
                self.initialized = false;
            }
        }
        status
    }

    /// fmi3SetInt64, fmi2SetInteger: Enumeration values, each an item of its type, and
    /// Int64 values, each in its range.
    pub fn set_int64(&mut self, vrs: &[u32], values: &[i64]) -> Status {
        let f = self.names().set_integer;
        if let Err(status) = self.check(f, allowed::SET) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = match self.variable(f, vr, Access::Integer) {
                Ok(v) => v,
                Err(status) => return status,
            };
            if let Err(status) = self.settable(f, v) {
                return status;
            }
            match v.kind {
                Kind::Enumeration { declared_type, .. }
                    if declared_type.name_of(value).is_none() =>
                {
                    let items: Vec<String> = declared_type
                        .items
                        .iter()
                        .enumerate()
                        .map(|(k, (item, _))| format!("{} = {item}", k + 1))
                        .collect();
                    return self.error(format!(
                        "{f}: {} = {value} is not an item of {} ({})",
                        v.name,
                        declared_type.name,
                        items.join(", ")
                    ));
                }
                Kind::Int64 { min, max, .. } if !(min..=max).contains(&value) => {
                    return self.error(format!(
                        "{f}: {} = {value} is outside its range [{min}, {max}]",
                        v.name
                    ));
                }
                _ => {}
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.model.set_int64(vr, value);
        }
        self.initialized = false;
        Status::Ok
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Status {
        let f = self.names().get_boolean;
        if let Err(status) = self.before_get(f, vrs) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            if let Err(status) = self.variable(f, vr, Access::Boolean) {
                return status;
            }
            *value = self.model.boolean(vr);
        }
        Status::Ok
    }

    /// fmi3SetBoolean, fmi2SetBoolean: every value reference is checked before any value
    /// is applied.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        let f = self.names().set_boolean;
        if let Err(status) = self.check(f, allowed::SET) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        for &vr in vrs {
            let v = match self.variable(f, vr, Access::Boolean) {
                Ok(v) => v,
                Err(status) => return status,
            };
            if let Err(status) = self.settable(f, v) {
                return status;
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.model.set_boolean(vr, value);
            if self.model.variable(vr).map(|v| v.causality) != Some(Causality::Input) {
                self.initialized = false;
            }
        }
        Status::Ok
    }

    /// fmi3GetString, fmi2GetString: the texts are copied into the instance, and `values`
    /// point into those copies until the next call.
    pub fn get_string(&mut self, vrs: &[u32], values: &mut [*const std::ffi::c_char]) -> Status {
        let f = self.names().get_string;
        if let Err(status) = self.before_get(f, vrs) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        let mut texts = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            if let Err(status) = self.variable(f, vr, Access::String) {
                return status;
            }
            let text = std::ffi::CString::new(self.model.string(vr))
                .expect("set_string refuses texts with a NUL");
            texts.push(text);
        }
        for (value, text) in values.iter_mut().zip(&texts) {
            *value = text.as_ptr();
        }
        self.returned_strings = texts;
        Status::Ok
    }

    /// fmi3SetString, fmi2SetString: every value reference and text is checked before any
    /// is applied (a text the C boundary could not read carries why); the texts are copied.
    pub fn set_string(&mut self, vrs: &[u32], values: &[Result<&str, &str>]) -> Status {
        let f = self.names().set_string;
        if let Err(status) = self.check(f, allowed::SET) {
            return status;
        }
        if let Err(status) = self.check_counts(f, vrs.len(), values.len()) {
            return status;
        }
        let mut texts = Vec::with_capacity(values.len());
        for (k, (&vr, text)) in vrs.iter().zip(values).enumerate() {
            let v = match self.variable(f, vr, Access::String) {
                Ok(v) => v,
                Err(status) => return status,
            };
            if let Err(status) = self.settable(f, v) {
                return status;
            }
            match text {
                Err(why) => return self.error(format!("{f}: {}: values[{k}] {why}", v.name)),
                Ok(text) if text.contains('\0') => {
                    return self.error(format!("{f}: {} = {text:?} contains a NUL", v.name));
                }
                Ok(text) => texts.push(*text),
            }
        }
        for (&vr, text) in vrs.iter().zip(texts) {
            self.model.set_string(vr, text);
        }
        self.initialized = false;
        Status::Ok
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{Recorder, instance, last, reach2, stepping};
    use super::*;
    use crate::fmi::lqr::{self, LqrModel};
    use crate::fmi::plant::{self, PlantModel};

    #[test]
    fn the_independent_variable_reads_the_instance_time_on_both_fmus() {
        fn time_of<M: Model>(token: &str, time_vr: u32) {
            let mut i = Instance::<M, Recorder>::new("t", token, false, Recorder::default())
                .map_err(|(_, message)| message)
                .unwrap();
            let mut t = [f64::NAN];
            assert_eq!(i.enter_initialization_mode(None, 2.5, None), Status::Ok);
            assert_eq!(i.get_float64(&[time_vr], &mut t), Status::Ok);
            assert_eq!(t, [2.5], "the start time");
            assert_eq!(i.exit_initialization_mode(), Status::Ok);
            assert_eq!(i.do_step(2.5, 0.25).0, Status::Ok);
            assert_eq!(i.get_float64(&[time_vr], &mut t), Status::Ok);
            assert_eq!(t, [2.75], "the end of the step");
        }
        time_of::<PlantModel>(plant::DESCRIPTION.instantiation_token, plant::TIME);
        time_of::<LqrModel>(lqr::DESCRIPTION.instantiation_token, lqr::TIME);
    }

    #[test]
    fn values_are_checked_and_named_before_any_is_applied() {
        let (mut i, messages) = instance();
        let status = i.set_float64(&[plant::FOREARM_MASS, plant::GRAVITY], &[2.0, f64::NAN]);
        assert_eq!(status, Status::Error);
        assert!(
            last(&messages).contains("gravity = NaN"),
            "{}",
            last(&messages)
        );
        assert_eq!(
            i.model().float64(plant::FOREARM_MASS),
            1.43,
            "nothing was applied"
        );
        let (mut i, messages) = instance();
        assert_eq!(
            i.set_float64(&[plant::FOREARM_MASS], &[-1.0]),
            Status::Error
        );
        assert!(last(&messages).contains("forearm.mass = -1 is outside its range [0, 50]"));
        let (mut i, messages) = instance();
        assert_eq!(i.set_float64(&[plant::ANGLE], &[0.1]), Status::Error);
        assert!(
            last(&messages).contains("elbow.angle cannot be set"),
            "{}",
            last(&messages)
        );
        let (mut i, messages) = instance();
        assert_eq!(i.set_int64(&[plant::FORMULATION_VR], &[4]), Status::Error);
        assert!(last(&messages).contains("formulation = 4 is not an item of Formulation"));
        let (mut i, messages) = instance();
        assert_eq!(
            i.set_float64(&[plant::U1, plant::U2], &[0.5]),
            Status::Error
        );
        assert!(
            last(&messages).contains("nValues = 1"),
            "{}",
            last(&messages)
        );
        let (mut i, messages) = instance();
        assert_eq!(i.get_float64(&[9999], &mut [0.0]), Status::Error);
        assert!(last(&messages).contains("value reference 9999"));
    }

    #[test]
    fn a_get_with_an_unknown_reference_writes_no_value() {
        let (mut i, messages) = stepping();
        let mut values = [f64::NAN; 3];
        let status = i.get_float64(&[plant::U1, 9999, plant::ANGLE], &mut values);
        assert_eq!(status, Status::Error);
        assert!(last(&messages).contains("value reference 9999"));
        assert!(values.iter().all(|v| v.is_nan()), "{values:?}");
    }

    #[test]
    fn excitations_read_together_equal_those_read_one_by_one() {
        let mut i = Instance::<LqrModel, Recorder>::new(
            "lqr",
            lqr::DESCRIPTION.instantiation_token,
            false,
            Recorder::default(),
        )
        .map_err(|(_, message)| message)
        .unwrap();
        assert_eq!(i.enter_initialization_mode(None, 0.0, None), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        // A measurement away from the operating point, so that u is not u_op.
        let y: Vec<u32> = (0..8).map(|k| lqr::Y1 + k).collect();
        let mut measured = vec![0.0; 8];
        assert_eq!(i.get_float64(&y, &mut measured), Status::Ok);
        measured[0] += 0.1;
        assert_eq!(i.set_float64(&y, &measured), Status::Ok);
        // Mixed, repeated and out of order, the excitations among other variables (no time,
        // whose reads go one by one).
        let vrs = [lqr::U1 + 1, lqr::X_OP, lqr::U1, lqr::Y1, lqr::U1 + 1];
        let mut together = [f64::NAN; 5];
        assert_eq!(i.get_float64(&vrs, &mut together), Status::Ok);
        let one_by_one: Vec<f64> = vrs
            .iter()
            .map(|&vr| {
                let mut value = [f64::NAN];
                assert_eq!(i.get_float64(&[vr], &mut value), Status::Ok);
                value[0]
            })
            .collect();
        assert_eq!(together.to_vec(), one_by_one);
        let mut excitations = [f64::NAN; 2];
        assert_eq!(
            i.get_float64(&[lqr::U1, lqr::U1 + 1], &mut excitations),
            Status::Ok
        );
        assert_eq!(excitations, [one_by_one[2], one_by_one[0]]);
        assert_ne!(excitations[0], 0.0, "the law acts on the deviation");
    }

    #[test]
    fn inputs_out_of_range_are_clamped_with_a_warning() {
        let (mut i, messages) = stepping();
        assert_eq!(i.set_float64(&[plant::U1], &[1.5]), Status::Warning);
        assert!(last(&messages).contains("u1 = 1.5 is outside its range [0, 1]: clamped to 1"));
        assert_eq!(i.model().float64(plant::U1), 1.0);
    }

    #[test]
    fn a_refused_call_neither_sets_nor_warns() {
        // u1 would be clamped, but u2 = NaN refuses the call: nothing is set, and the log
        // holds the refusal alone, not a clamping that did not happen.
        let (mut i, messages) = stepping();
        let before = messages.borrow().len();
        assert_eq!(
            i.set_float64(&[plant::U1, plant::U2], &[1.5, f64::NAN]),
            Status::Error
        );
        let logged: Vec<String> = messages.borrow()[before..]
            .iter()
            .map(|(_, _, m)| m.clone())
            .collect();
        assert_eq!(logged.len(), 1, "{logged:?}");
        assert!(logged[0].contains("u2 = NaN is not finite"), "{logged:?}");
        assert_eq!(i.model().float64(plant::U1), 0.0);
    }

    #[test]
    fn fixed_parameters_are_fixed_once_stepping() {
        let (mut i, messages) = stepping();
        assert_eq!(i.set_float64(&[plant::HAND_MASS], &[5.0]), Status::Error);
        assert!(last(&messages).contains("hand_mass cannot be set in state StepMode"));
    }

    #[test]
    fn in_initialization_mode_outputs_follow_the_parameters_and_parameters_stay_readable() {
        let (mut i, _) = instance();
        i.enter_initialization_mode(None, 0.0, None);
        assert_eq!(i.set_float64(&[plant::INITIAL], &[0.3]), Status::Ok);
        let mut angle = [0.0];
        assert_eq!(i.get_float64(&[plant::ANGLE], &mut angle), Status::Ok);
        assert_eq!(angle, [0.3], "the equilibrium at the new angle");
        assert_eq!(i.set_float64(&[plant::FOREARM_MASS], &[0.0]), Status::Ok);
        let mut mass = [1.0];
        assert_eq!(i.get_float64(&[plant::FOREARM_MASS], &mut mass), Status::Ok);
        assert_eq!(mass, [0.0]);
        assert_eq!(i.get_float64(&[plant::ANGLE], &mut angle), Status::Error);
    }

    #[test]
    fn fmi2_initialization_mode_reads_outputs_and_initial_unknowns_only() {
        let (mut i, messages) = reach2(State::InitializationMode);
        assert_eq!(i.set_float64(&[plant::U1], &[0.5]), Status::Ok);
        let mut value = [0.0; 2];
        assert_eq!(
            i.get_float64(&[plant::ANGLE, plant::HOLDING_U1], &mut value),
            Status::Ok
        );
        assert_eq!(
            i.get_float64(&[plant::ANGLE, plant::FOREARM_MASS], &mut value),
            Status::Error
        );
        assert!(
            last(&messages).contains("forearm.mass cannot be read in state initializationMode"),
            "{}",
            last(&messages)
        );
    }
}
