//! The stored values of an FMU's settable variables, initialised from its table.

use super::description::{Causality, Kind, Variable};
use crate::codec::{Reader, Writer};

/// Float64 values by table position (outputs' entries unused) and the enumeration values
/// of the variables `choices` names.
#[derive(Debug, Clone, PartialEq)]
pub struct Store<const N: usize, const K: usize> {
    variables: &'static [Variable; N],
    choices: [u32; K],
    values: [f64; N],
    selected: [i64; K],
}

impl<const N: usize, const K: usize> Store<N, K> {
    /// Every variable at its declared start value.
    pub fn new(variables: &'static [Variable; N], choices: [u32; K]) -> Self {
        let values = variables.map(|v| match v.kind {
            Kind::Float64 { start, .. } => start.unwrap_or(0.0),
            Kind::Enumeration { .. } => 0.0,
        });
        let selected = choices.map(|vr| match Self::find(variables, vr).map(|v| v.kind) {
            Some(Kind::Enumeration { start, .. }) => start,
            _ => panic!("value reference {vr} is no enumeration of the table"),
        });
        Self {
            variables,
            choices,
            values,
            selected,
        }
    }

    fn find(variables: &[Variable; N], vr: u32) -> Option<&Variable> {
        variables
            .binary_search_by_key(&vr, |v| v.value_reference)
            .ok()
            .map(|k| &variables[k])
    }

    fn position(&self, vr: u32) -> Option<usize> {
        self.variables
            .binary_search_by_key(&vr, |v| v.value_reference)
            .ok()
    }

    /// The value of a Float64 variable (NaN for an unknown value reference).
    pub fn value(&self, vr: u32) -> f64 {
        self.position(vr).map_or(f64::NAN, |k| self.values[k])
    }

    pub fn set_value(&mut self, vr: u32, value: f64) {
        if let Some(k) = self.position(vr) {
            self.values[k] = value;
        }
    }

    /// The value of an enumeration (0 for an unknown value reference).
    pub fn choice(&self, vr: u32) -> i64 {
        self.choices
            .iter()
            .position(|&c| c == vr)
            .map_or(0, |k| self.selected[k])
    }

    pub fn set_choice(&mut self, vr: u32, value: i64) {
        if let Some(k) = self.choices.iter().position(|&c| c == vr) {
            self.selected[k] = value;
        }
    }

    pub fn encode(&self, w: &mut Writer) {
        w.f64s(&self.values);
        for &c in &self.selected {
            w.u8(u8::try_from(c).expect("enumeration items are few"));
        }
    }

    /// Reads what [`Store::encode`] wrote into a store of the same table. A blob with an
    /// intact checksum can still hold values fmi3SetFloat64 would refuse (a foreign or
    /// crafted writer): every value must be finite, every parameter and input within its
    /// range, and every enumeration value an item of its type.
    pub fn decode(&self, r: &mut Reader) -> Result<Self, String> {
        let malformed = |e: crate::codec::Malformed| e.0.to_string();
        let mut store = self.clone();
        store.values = r.f64s().map_err(malformed)?;
        for (v, &value) in self.variables.iter().zip(&store.values) {
            if !value.is_finite() {
                return Err(format!("{} = {value} is not finite", v.name));
            }
            let (min, max) = (
                v.min().unwrap_or(f64::NEG_INFINITY),
                v.max().unwrap_or(f64::INFINITY),
            );
            let stored = matches!(v.causality, Causality::Parameter | Causality::Input);
            if stored && !(min..=max).contains(&value) {
                return Err(format!(
                    "{} = {value} is outside its range [{min}, {max}]",
                    v.name
                ));
            }
        }
        for k in 0..K {
            let value = i64::from(r.u8().map_err(malformed)?);
            let Some(Kind::Enumeration { declared_type, .. }) =
                Self::find(self.variables, self.choices[k]).map(|v| v.kind)
            else {
                unreachable!("checked in new");
            };
            if declared_type.name_of(value).is_none() {
                return Err(format!("{} = {value} is no item", declared_type.name));
            }
            store.selected[k] = value;
        }
        Ok(store)
    }
}
