//! One row per FMU variable: its metadata and where its value comes from. Reads, writes,
//! the Jacobian's rows and columns and the declared dependencies all follow from the rows'
//! sources; no value reference is matched anywhere.

use super::description::{Description, Variable};
use std::collections::HashMap;

/// A value the store keeps: a parameter or an input, by its meaning.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Stored {
    /// The neural excitation input of muscle i (plant).
    Excitation(usize),
    ExternalMoment,
    /// Signal k of y = C x as the controller's input.
    Signal(usize),
    Limb(Limb),
    /// Parameter `MuscleField` of muscle i.
    Muscle(usize, MuscleField),
    Formulation,
    PassiveForceUnits,
    HandInertia,
    Geometry,
    Rtol,
    Atol,
    Initialization,
    /// Field k of the physical state (angle, velocity, then per muscle tendon forces, fibre
    /// lengths, fibre velocities, activations).
    Initial(usize),
    Strategy,
    /// The scale r of the input weight.
    InputScale,
    /// The input weight of muscle i.
    InputWeight(usize),
    MinExcitation,
    MaxExcitation,
    OperatingAngle,
    /// A setting of the controller beyond the thesis's design (issue 16).
    Control(Control),
}

/// The controller's reference inputs, its integral-action, scheduling and delay settings and
/// the planned movement it plays.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Control {
    ReferenceAngle,
    ReferenceVelocity,
    Tracking,
    IntegralAction,
    IntegralWeight,
    Scheduling,
    ScheduleMin,
    ScheduleMax,
    SchedulePoints,
    Feedforward,
    FeedbackDelay,
    Predictor,
    ModelFollowing,
    /// The plan file's path (a String).
    MovementFile,
    MovementStart,
    /// The gains along a plan (an enumeration).
    MovementGains,
}

impl Control {
    pub const ALL: [Self; 16] = [
        Self::ReferenceAngle,
        Self::ReferenceVelocity,
        Self::Tracking,
        Self::IntegralAction,
        Self::IntegralWeight,
        Self::Scheduling,
        Self::ScheduleMin,
        Self::ScheduleMax,
        Self::SchedulePoints,
        Self::Feedforward,
        Self::FeedbackDelay,
        Self::Predictor,
        Self::ModelFollowing,
        Self::MovementFile,
        Self::MovementStart,
        Self::MovementGains,
    ];
}

/// An entry of grid point j of the controller's gain schedule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ScheduleEntry {
    Angle,
    State(usize),
    Excitation(usize),
    Gain(usize, usize),
    IntegralGain(usize),
}

/// Room for this many muscles in [`Stored::code`] (the monitor's limit).
const MUSCLES: usize = crate::params::MAX_MUSCLES;
// The first code of each group of stored values.
const SIGNAL: usize = MUSCLES;
const EXTERNAL_MOMENT: usize = SIGNAL + 2 + 3 * MUSCLES;
const LIMB: usize = EXTERNAL_MOMENT + 1;
const MUSCLE: usize = LIMB + 6;
const OPTIONS: usize = MUSCLE + 8 * MUSCLES;
const INITIAL: usize = OPTIONS + 7;
const DESIGN: usize = INITIAL + 2 + 4 * MUSCLES;
const CONTROL: usize = DESIGN + 5 + MUSCLES;
/// The number of codes [`Stored::code`] gives.
const CODES: usize = CONTROL + Control::ALL.len();

impl Stored {
    /// A dense number for every stored value of up to 24 muscles: the store's slots are an
    /// array lookup at every step and right-hand side, not a hash.
    #[inline]
    fn code(self) -> usize {
        let (m, options, design) = (MUSCLES, OPTIONS, DESIGN);
        match self {
            Self::Excitation(i) => i,
            Self::ExternalMoment => EXTERNAL_MOMENT,
            Self::Signal(k) => SIGNAL + k,
            Self::Limb(f) => LIMB + f as usize,
            Self::Muscle(i, f) => MUSCLE + 8 * i + f as usize,
            Self::Formulation => options,
            Self::PassiveForceUnits => options + 1,
            Self::HandInertia => options + 2,
            Self::Geometry => options + 3,
            Self::Rtol => options + 4,
            Self::Atol => options + 5,
            Self::Initialization => options + 6,
            Self::Initial(k) => INITIAL + k,
            Self::Strategy => design,
            Self::InputScale => design + 1,
            Self::InputWeight(i) => design + 2 + i,
            Self::MinExcitation => design + 2 + m,
            Self::MaxExcitation => design + 3 + m,
            Self::OperatingAngle => design + 4 + m,
            Self::Control(c) => CONTROL + c as usize,
        }
    }
}

/// The limb's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Limb {
    Mass,
    Length,
    ComFromDistal,
    Inertia,
    Gravity,
    HandMass,
}

/// A muscle's Table 5.1 parameters, in the order of their value references.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MuscleField {
    MuscleMass,
    OptimalLength,
    TendonSlackLength,
    MaxVelocity,
    Damping,
    MaxIsometricForce,
    ActivationTimeConstant,
    ActivationRatio,
}

impl MuscleField {
    pub const ALL: [Self; 8] = [
        Self::MuscleMass,
        Self::OptimalLength,
        Self::TendonSlackLength,
        Self::MaxVelocity,
        Self::Damping,
        Self::MaxIsometricForce,
        Self::ActivationTimeConstant,
        Self::ActivationRatio,
    ];
}

/// A physical quantity of muscle i, in the order of the plant's outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MuscleQuantity {
    Activation,
    TendonForce,
    FiberLength,
    FiberVelocity,
    TendonStrain,
}

impl MuscleQuantity {
    pub const ALL: [Self; 5] = [
        Self::Activation,
        Self::TendonForce,
        Self::FiberLength,
        Self::FiberVelocity,
        Self::TendonStrain,
    ];
}

/// A physical output of the limb.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Physical {
    Angle,
    Velocity,
    Muscle(usize, MuscleQuantity),
}

impl Physical {
    /// The row of the physical outputs' Jacobian (θ, θ̇, then blocks of M per quantity).
    pub fn index(self, muscles: usize) -> usize {
        match self {
            Self::Angle => 0,
            Self::Velocity => 1,
            Self::Muscle(i, q) => 2 + muscles * q as usize + i,
        }
    }

    /// The force–velocity state this output is, if it is one.
    pub fn state(self, muscles: usize) -> Option<usize> {
        match self {
            Self::Angle => Some(0),
            Self::Velocity => Some(1),
            Self::Muscle(i, MuscleQuantity::TendonForce) => Some(2 + i),
            Self::Muscle(i, MuscleQuantity::FiberVelocity) => Some(2 + muscles + i),
            Self::Muscle(i, MuscleQuantity::Activation) => Some(2 + 2 * muscles + i),
            Self::Muscle(..) => None,
        }
    }
}

/// Where a variable's value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Source {
    /// The independent variable, which the instance answers.
    Time,
    Stored(Stored),
    Physical(Physical),
    /// Signal k of y = C x (plant output).
    Signal(usize),
    /// The derivative of force–velocity state k.
    Derivative(usize),
    /// The slack guard of muscle i.
    Guard(usize),
    /// The excitation of muscle i that holds the initial equilibrium.
    Holding(usize),
    /// The controller's gain K[i, k].
    Gain(usize, usize),
    /// The operating state x_op[k].
    OperatingState(usize),
    /// The operating excitation u_op[i].
    OperatingExcitation(usize),
    /// The controller's excitation output of muscle i.
    Excitation(usize),
    /// The controller's integral gain Kξ of muscle i.
    IntegralGain(usize),
    /// The controller's state ξ = ∫(θ − θr) dt.
    Integral,
    /// An entry of grid point j (0-based) of the controller's schedule.
    Schedule(usize, ScheduleEntry),
}

/// One variable and where its value comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    pub variable: Variable,
    pub source: Source,
}

/// An FMU's rows in value-reference order, with its model description.
#[derive(Debug)]
pub struct Table {
    pub rows: Vec<Row>,
    pub description: &'static Description,
    /// The row of each stored value by [`Stored::code`] (`usize::MAX`: none).
    slots: Vec<usize>,
    vrs: HashMap<Source, u32>,
    /// The row of each value reference below [`DENSE`] (`u32::MAX`: none): every get and set
    /// looks one up, and a binary search cost a closed loop 0.4 µs a step (measured with
    /// `cargo xtask bench`).
    positions: Vec<u32>,
    /// The value references from [`DENSE`] on with their rows, in order.
    sparse: Vec<(u32, u32)>,
}

/// Value references below this are indexed by an array; those above, the controller's
/// schedule entries from 10⁶ on, by a sorted list: an array up to them was 6 MB to fill at
/// every load of the library, about 1 ms, which a master that unloads the library after each
/// run (fmpy, the `fmi` crate once the last instance is freed) paid at every instantiation.
const DENSE: u32 = 1 << 16;

impl Table {
    /// The table of `description`, whose variables are the rows' (leaked with it: a table
    /// lives as long as the process).
    pub fn new(rows: Vec<Row>, description: &'static Description) -> Self {
        let mut slots = vec![usize::MAX; CODES];
        for (k, r) in rows.iter().enumerate() {
            if let Source::Stored(stored) = r.source {
                slots[stored.code()] = k;
            }
        }
        let vrs = rows
            .iter()
            .map(|r| (r.source, r.variable.value_reference))
            .collect();
        let dense = rows
            .iter()
            .map(|r| r.variable.value_reference)
            .filter(|&vr| vr < DENSE)
            .max();
        let mut positions = vec![u32::MAX; dense.map_or(0, |vr| vr as usize + 1)];
        let mut sparse = vec![];
        for (k, r) in rows.iter().enumerate() {
            let k = u32::try_from(k).expect("tables have fewer rows than u32::MAX");
            match r.variable.value_reference {
                vr if vr < DENSE => positions[vr as usize] = k,
                vr => sparse.push((vr, k)),
            }
        }
        sparse.sort_unstable();
        Self {
            rows,
            description,
            slots,
            vrs,
            positions,
            sparse,
        }
    }

    /// The position of the row with value reference `vr`.
    #[inline]
    pub fn position(&self, vr: u32) -> Option<usize> {
        if vr < DENSE {
            self.positions
                .get(vr as usize)
                .filter(|&&k| k != u32::MAX)
                .map(|&k| k as usize)
        } else {
            let i = self.sparse.binary_search_by_key(&vr, |&(vr, _)| vr).ok()?;
            Some(self.sparse[i].1 as usize)
        }
    }

    /// The position of the row of `vr`, a value reference the shared layer has already
    /// checked (the models' getters and setters).
    #[inline]
    pub fn checked_position(&self, vr: u32) -> usize {
        self.position(vr)
            .expect("the layer checked the value reference")
    }

    /// The variable with value reference `vr`, by the index (the model description's
    /// search goes through the variables one by one).
    #[inline]
    pub fn variable(&'static self, vr: u32) -> Option<&'static Variable> {
        self.position(vr).map(|k| &self.rows[k].variable)
    }

    /// The source of the variable `vr`.
    pub fn source(&self, vr: u32) -> Option<Source> {
        self.position(vr).map(|k| self.rows[k].source)
    }

    /// The store slot (row position) of a stored value.
    #[inline]
    pub fn slot(&self, stored: Stored) -> usize {
        let k = self.slots[stored.code()];
        assert!(k != usize::MAX, "the table has no row for {stored:?}");
        k
    }

    /// The value reference of the row with `source`, if the table has one.
    pub fn vr(&self, source: Source) -> Option<u32> {
        self.vrs.get(&source).copied()
    }

    /// The name of the variable `vr`, or "no variable".
    pub fn name(&self, vr: u32) -> &'static str {
        self.position(vr)
            .map_or("no variable", |k| self.rows[k].variable.name)
    }
}

/// Why a row's source does not fit its causality: a parameter or input the store does not
/// keep, or an output, local or calculated value that reads a stored value instead of
/// computing it. The tables' test requires none.
#[cfg(test)]
pub fn misfit(row: &Row) -> Option<String> {
    use super::description::{Causality, Kind};
    let v = &row.variable;
    let stored = matches!(row.source, Source::Stored(_));
    let fits = match v.causality {
        Causality::Independent => row.source == Source::Time,
        Causality::Parameter | Causality::Input => stored,
        Causality::Output | Causality::Local | Causality::CalculatedParameter => {
            !stored && row.source != Source::Time
        }
    };
    let enumeration = matches!(v.kind, Kind::Enumeration { .. });
    let choice = matches!(
        row.source,
        Source::Stored(
            Stored::Formulation
                | Stored::PassiveForceUnits
                | Stored::HandInertia
                | Stored::Geometry
                | Stored::Initialization
                | Stored::Strategy
                | Stored::Control(Control::MovementGains)
        )
    );
    if !fits {
        Some(format!(
            "{} ({:?}) has the source {:?}, which does not produce it",
            v.name, v.causality, row.source
        ))
    } else if enumeration != choice {
        Some(format!(
            "{}: its type and its source {:?} disagree on being an enumeration",
            v.name, row.source
        ))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each row is found by its value reference, below [`DENSE`] and above it (the
    /// controller's schedule), and a value reference past the last row is none.
    #[test]
    fn every_value_reference_finds_its_row() {
        use crate::fmi::set::{Forearm, SetSpec};
        let tables = Forearm::tables().expect("the forearm's set is valid");
        let lqr = &tables.lqr;
        assert!(lqr.rows.iter().any(|r| r.variable.value_reference > DENSE));
        for table in [&tables.plant, lqr] {
            for (k, row) in table.rows.iter().enumerate() {
                let vr = row.variable.value_reference;
                assert_eq!(table.position(vr), Some(k), "{}", row.variable.name);
            }
            let last = table.rows.iter().map(|r| r.variable.value_reference).max();
            assert_eq!(table.position(last.expect("rows") + 1), None);
            assert_eq!(table.position(u32::MAX), None);
        }
    }

    /// Every stored value of a set of 24 muscles has its own code below [`CODES`].
    #[test]
    fn stored_values_have_distinct_dense_codes() {
        let m = MUSCLES;
        let mut all: Vec<Stored> = vec![
            Stored::ExternalMoment,
            Stored::Formulation,
            Stored::PassiveForceUnits,
            Stored::HandInertia,
            Stored::Geometry,
            Stored::Rtol,
            Stored::Atol,
            Stored::Initialization,
            Stored::Strategy,
            Stored::InputScale,
            Stored::MinExcitation,
            Stored::MaxExcitation,
            Stored::OperatingAngle,
        ];
        all.extend((0..m).map(Stored::Excitation));
        all.extend((0..m).map(Stored::InputWeight));
        all.extend((0..2 + 3 * m).map(Stored::Signal));
        all.extend((0..2 + 4 * m).map(Stored::Initial));
        all.extend(
            [
                Limb::Mass,
                Limb::Length,
                Limb::ComFromDistal,
                Limb::Inertia,
                Limb::Gravity,
                Limb::HandMass,
            ]
            .map(Stored::Limb),
        );
        for i in 0..m {
            all.extend(MuscleField::ALL.map(|f| Stored::Muscle(i, f)));
        }
        all.extend(Control::ALL.map(Stored::Control));
        let mut codes: Vec<usize> = all.iter().map(|s| s.code()).collect();
        codes.sort_unstable();
        codes.dedup();
        assert_eq!(codes.len(), all.len());
        assert_eq!(all.len(), CODES);
        assert_eq!(codes.last(), Some(&(CODES - 1)));
    }
}
