//! The stored values of an FMU's settable variables, initialised from its table.

use super::description::{Causality, Kind};
use super::rows::{Stored, Table};
use crate::codec::{Reader, Writer};

/// One value per row of the table (computed rows' entries unused), enumerations and Int64
/// values as their FMI value, Booleans as 0 or 1; the String rows' texts beside them.
#[derive(Clone)]
pub struct Store {
    table: &'static Table,
    values: Vec<f64>,
    /// The text of each String row (its position in the table), in table order.
    texts: Vec<(usize, String)>,
}

impl std::fmt::Debug for Store {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let model = self.table.description.model_identifier;
        f.debug_struct("Store")
            .field("table", &model)
            .field("values", &self.values)
            .field("texts", &self.texts)
            .finish()
    }
}

impl Store {
    /// Every variable at its declared start value.
    pub fn new(table: &'static Table) -> Self {
        let values = table
            .rows
            .iter()
            .map(|r| match r.variable.kind {
                Kind::Float64 { start, .. } => start.unwrap_or(0.0),
                Kind::Enumeration { start, .. } | Kind::Int64 { start, .. } => start as f64,
                Kind::Boolean { start } => f64::from(u8::from(start)),
                Kind::String { .. } => 0.0,
            })
            .collect();
        let texts = table
            .rows
            .iter()
            .enumerate()
            .filter_map(|(k, r)| match r.variable.kind {
                Kind::String { start } => Some((k, start.to_string())),
                _ => None,
            })
            .collect();
        Self {
            table,
            values,
            texts,
        }
    }

    /// The table the values are of.
    #[inline]
    pub fn table(&self) -> &'static Table {
        self.table
    }

    /// The text of a stored String variable.
    pub fn text(&self, stored: Stored) -> &str {
        self.text_at(self.table.slot(stored))
    }

    /// The text of the String row at `position`.
    pub fn text_at(&self, position: usize) -> &str {
        &self.texts[self.text_index(position)].1
    }

    /// Sets the String row at `position`.
    pub fn set_text_at(&mut self, position: usize, text: &str) {
        let k = self.text_index(position);
        self.texts[k].1 = text.to_string();
    }

    fn text_index(&self, position: usize) -> usize {
        self.texts
            .iter()
            .position(|(k, _)| *k == position)
            .expect("the layer checked that the row is a String")
    }

    /// The value of a stored Float64 variable.
    #[inline]
    pub fn value(&self, stored: Stored) -> f64 {
        self.values[self.table.slot(stored)]
    }

    /// The FMI value of a stored enumeration or Int64.
    #[inline]
    pub fn choice(&self, stored: Stored) -> i64 {
        self.values[self.table.slot(stored)] as i64
    }

    /// The value of a stored Boolean.
    #[inline]
    pub fn flag(&self, stored: Stored) -> bool {
        self.values[self.table.slot(stored)] != 0.0
    }

    /// The value of the row at `position`.
    #[inline]
    pub fn at(&self, position: usize) -> f64 {
        self.values[position]
    }

    /// Sets the row at `position` (an enumeration takes its FMI value).
    #[inline]
    pub fn set_at(&mut self, position: usize, value: f64) {
        self.values[position] = value;
    }

    fn is_enumeration(&self, k: usize) -> bool {
        matches!(self.table.rows[k].variable.kind, Kind::Enumeration { .. })
    }

    /// The Float64 values (0 for enumerations), then one byte per enumeration in table order,
    /// then the texts of the String rows (UTF-8, length first).
    pub fn encode(&self, w: &mut Writer) {
        for (k, &value) in self.values.iter().enumerate() {
            w.f64(if self.is_enumeration(k) { 0.0 } else { value });
        }
        for (k, &value) in self.values.iter().enumerate() {
            if self.is_enumeration(k) {
                w.u8(u8::try_from(value as i64).expect("enumeration items are few"));
            }
        }
        for (_, text) in &self.texts {
            w.bytes(text.as_bytes());
        }
    }

    /// Reads what [`Store::encode`] wrote into a store of the same table. A blob with an
    /// intact checksum can still hold values fmi3SetFloat64 would refuse (a foreign or
    /// crafted writer): every value must be finite, every parameter and input within its
    /// range, every Boolean 0 or 1, every Int64 a whole number in its range, every
    /// enumeration value an item of its type, and every text UTF-8.
    pub fn decode(&self, r: &mut Reader) -> Result<Self, String> {
        let malformed = |e: crate::codec::Malformed| e.0.to_string();
        let mut store = self.clone();
        for (k, row) in self.table.rows.iter().enumerate() {
            let value = r.f64().map_err(malformed)?;
            let v = &row.variable;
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
            if let Some(why) = not_discrete(&v.kind, value) {
                return Err(format!("{} = {value} {why}", v.name));
            }
            if !self.is_enumeration(k) {
                store.values[k] = value;
            }
        }
        for (k, row) in self.table.rows.iter().enumerate() {
            let Kind::Enumeration { declared_type, .. } = row.variable.kind else {
                continue;
            };
            let value = i64::from(r.u8().map_err(malformed)?);
            if declared_type.name_of(value).is_none() {
                return Err(format!("{} = {value} is no item", declared_type.name));
            }
            store.values[k] = value as f64;
        }
        for (k, text) in &mut store.texts {
            let bytes = r.bytes().map_err(malformed)?;
            *text = std::str::from_utf8(bytes)
                .map_err(|_| format!("{} is not UTF-8", self.table.rows[*k].variable.name))?
                .to_string();
        }
        Ok(store)
    }
}

/// Why `value` cannot be the stored value of a Boolean or Int64 of `kind`, if it cannot.
fn not_discrete(kind: &Kind, value: f64) -> Option<String> {
    match *kind {
        Kind::Boolean { .. } if value != 0.0 && value != 1.0 => Some("is not 0 or 1".into()),
        Kind::Int64 { min, max, .. }
            if value.fract() != 0.0 || !(min as f64..=max as f64).contains(&value) =>
        {
            Some(format!("is not a whole number in [{min}, {max}]"))
        }
        _ => None,
    }
}
