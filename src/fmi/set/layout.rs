//! Where a set's variables sit and what they are called: the thesis's forearm keeps its
//! published value references and names (`u1`, `holding.u1`, `R1`); every other set gets the
//! general layout of docs/muscle_sets.md ("FMU variables of a set"), with room for 24 muscles.

use crate::fmi::rows::{Control, Limb, MuscleQuantity, Physical, ScheduleEntry, Source, Stored};
use crate::muscle_set::MuscleSet;

/// The two layouts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// The set named `forearm`: the published FMUs forearm_plant and forearm_lqr.
    Forearm,
    General,
}

/// The first value reference of each general block (1-based indices follow it).
mod general {
    pub const EXCITATION: u32 = 0;
    pub const EXTERNAL_MOMENT: u32 = 99;
    pub const SIGNAL: u32 = 1000;
    pub const ANGLE: u32 = 2001;
    pub const VELOCITY: u32 = 2002;
    /// Muscle quantity q of muscle i at 2100 + 100 q + i + 1.
    pub const MUSCLE_OUTPUT: u32 = 2100;
    pub const DERIVATIVE: u32 = 3000;
    pub const GUARD: u32 = 4000;
    pub const INITIAL: u32 = 5000;
    pub const HOLDING: u32 = 6000;
    pub const INPUT_WEIGHT: u32 = 510;
    /// K[i, k] at 7000 + 100 i + k (1-based i, k).
    pub const GAIN: u32 = 7000;
    pub const OPERATING_STATE: u32 = 9500;
    pub const OPERATING_EXCITATION: u32 = 9600;
    /// Parameter f (0-based, in `MuscleField` order) of muscle i at 10000 + 100 i + f.
    pub const MUSCLE_PARAMETER: u32 = 10000;
}

/// The controller's settings of issues 16 and 17, in both layouts.
fn control_vr(c: Control) -> u32 {
    match c {
        Control::ReferenceAngle => 540,
        Control::ReferenceVelocity => 541,
        Control::Tracking => 542,
        Control::IntegralAction => 543,
        Control::IntegralWeight => 544,
        Control::Scheduling => 545,
        Control::ScheduleMin => 546,
        Control::ScheduleMax => 547,
        Control::SchedulePoints => 548,
        Control::Feedforward => 549,
        Control::FeedbackDelay => 550,
        Control::Predictor => 551,
        Control::ModelFollowing => 553,
        Control::MovementFile => 554,
        Control::MovementStart => 555,
        Control::MovementGains => 556,
    }
}

const INTEGRAL: u32 = 552;
/// Kξ of muscle i at 560 + i (0-based): room for 24 muscles.
const INTEGRAL_GAIN: u32 = 560;

/// Grid point j (0-based) of the schedule at 1 000 000 + 10 000 (j + 1): its angle at +0,
/// un_i at +100 + i, Kξ_i at +200 + i, xn_k at +300 + k, K[i,k] at +1000 + 100 i + k
/// (1-based i, k).
fn schedule_vr(j: usize, entry: ScheduleEntry) -> u32 {
    let n = |k: usize| k as u32;
    1_000_000
        + 10_000 * (n(j) + 1)
        + match entry {
            ScheduleEntry::Angle => 0,
            ScheduleEntry::Excitation(i) => 100 + n(i) + 1,
            ScheduleEntry::IntegralGain(i) => 200 + n(i) + 1,
            ScheduleEntry::State(k) => 300 + n(k) + 1,
            ScheduleEntry::Gain(i, k) => 1000 + 100 * (n(i) + 1) + n(k) + 1,
        }
}

impl Layout {
    pub fn of(set: &MuscleSet) -> Self {
        // The published forearm layout has room for two muscles only.
        if set.name == "forearm" && set.muscles.len() == 2 {
            Self::Forearm
        } else {
            Self::General
        }
    }

    /// The value reference of the variable with `source` for `m` muscles (the controller's
    /// excitation outputs sit where the plant's inputs do, its signal inputs where the
    /// plant's signal outputs do).
    pub fn vr(self, source: Source, m: usize) -> u32 {
        let n = |k: usize| k as u32;
        let shared = match source {
            Source::Time => Some(0),
            Source::Stored(Stored::Limb(f)) => Some(100 + n(limb_index(f))),
            Source::Stored(Stored::Formulation) => Some(200),
            Source::Stored(Stored::PassiveForceUnits) => Some(201),
            Source::Stored(Stored::HandInertia) => Some(202),
            Source::Stored(Stored::Geometry) => Some(203),
            Source::Stored(Stored::Rtol) => Some(210),
            Source::Stored(Stored::Atol) => Some(211),
            Source::Stored(Stored::Initialization) => Some(300),
            Source::Stored(Stored::Strategy) => Some(500),
            Source::Stored(Stored::InputScale) => Some(501),
            Source::Stored(Stored::MinExcitation) => Some(504),
            Source::Stored(Stored::MaxExcitation) => Some(505),
            Source::Stored(Stored::OperatingAngle) => Some(506),
            Source::Stored(Stored::Control(c)) => Some(control_vr(c)),
            Source::Integral => Some(INTEGRAL),
            Source::IntegralGain(i) => Some(INTEGRAL_GAIN + n(i)),
            Source::Schedule(j, entry) => Some(schedule_vr(j, entry)),
            _ => None,
        };
        if let Some(vr) = shared {
            return vr;
        }
        match self {
            Self::Forearm => match source {
                Source::Stored(Stored::Excitation(i)) | Source::Excitation(i) => 1 + n(i),
                Source::Stored(Stored::ExternalMoment) => 3,
                Source::Signal(k) | Source::Stored(Stored::Signal(k)) => 11 + n(k),
                Source::Physical(Physical::Angle) => 21,
                Source::Physical(Physical::Velocity) => 22,
                Source::Physical(Physical::Muscle(i, q)) => 23 + 2 * n(quantity_index(q)) + n(i),
                Source::Derivative(k) => 40 + n(k),
                Source::Guard(i) => 50 + n(i),
                Source::Stored(Stored::Muscle(i, f)) => 110 + 10 * n(i) + n(f as usize),
                Source::Stored(Stored::Initial(k)) => 310 + n(k),
                Source::Holding(i) => 400 + n(i),
                Source::Stored(Stored::InputWeight(i)) => 502 + n(i),
                Source::Gain(i, k) => 600 + n(2 + 3 * m) * n(i) + n(k),
                Source::OperatingState(k) => 620 + n(k),
                Source::OperatingExcitation(i) => 630 + n(i),
                _ => unreachable!("{source:?} has a shared value reference"),
            },
            Self::General => {
                use general::*;
                match source {
                    Source::Stored(Stored::Excitation(i)) | Source::Excitation(i) => {
                        EXCITATION + n(i) + 1
                    }
                    Source::Stored(Stored::ExternalMoment) => EXTERNAL_MOMENT,
                    Source::Signal(k) | Source::Stored(Stored::Signal(k)) => SIGNAL + n(k) + 1,
                    Source::Physical(Physical::Angle) => ANGLE,
                    Source::Physical(Physical::Velocity) => VELOCITY,
                    Source::Physical(Physical::Muscle(i, q)) => {
                        MUSCLE_OUTPUT + 100 * n(quantity_index(q)) + n(i) + 1
                    }
                    Source::Derivative(k) => DERIVATIVE + n(k) + 1,
                    Source::Guard(i) => GUARD + n(i) + 1,
                    Source::Stored(Stored::Muscle(i, f)) => {
                        MUSCLE_PARAMETER + 100 * (n(i) + 1) + n(f as usize)
                    }
                    Source::Stored(Stored::Initial(k)) => INITIAL + n(k) + 1,
                    Source::Holding(i) => HOLDING + n(i) + 1,
                    Source::Stored(Stored::InputWeight(i)) => INPUT_WEIGHT + n(i) + 1,
                    Source::Gain(i, k) => GAIN + 100 * (n(i) + 1) + n(k) + 1,
                    Source::OperatingState(k) => OPERATING_STATE + n(k) + 1,
                    Source::OperatingExcitation(i) => OPERATING_EXCITATION + n(i) + 1,
                    _ => unreachable!("{source:?} has a shared value reference"),
                }
            }
        }
    }

    /// The name of muscle `i`'s excitation (the plant's input, the controller's output).
    pub fn excitation_name(self, set: &MuscleSet, i: usize) -> String {
        match self {
            Self::Forearm => format!("u{}", i + 1),
            Self::General => format!("{}.excitation", set.muscles[i].params.name),
        }
    }

    /// The name of the excitation of muscle `i` that holds the initial equilibrium.
    pub fn holding_name(self, set: &MuscleSet, i: usize) -> String {
        format!("holding.{}", self.excitation_name(set, i))
    }

    /// The name of muscle `i`'s input weight.
    pub fn input_weight_name(self, set: &MuscleSet, i: usize) -> String {
        match self {
            Self::Forearm => format!("R{}", i + 1),
            Self::General => format!("{}.input_weight", set.muscles[i].params.name),
        }
    }
}

fn limb_index(f: Limb) -> usize {
    match f {
        Limb::Mass => 0,
        Limb::Length => 1,
        Limb::ComFromDistal => 2,
        Limb::Inertia => 3,
        Limb::Gravity => 4,
        Limb::HandMass => 5,
    }
}

fn quantity_index(q: MuscleQuantity) -> usize {
    MuscleQuantity::ALL
        .iter()
        .position(|&x| x == q)
        .expect("ALL lists every quantity")
}

/// What the variables' descriptions call muscle `i`: its set description up to " (", e.g.
/// `biceps group` for `biceps group (flexors)`.
pub fn label(set: &MuscleSet, i: usize) -> &str {
    let d = &set.muscles[i].description;
    d.split_once(" (").map_or(d.as_str(), |(head, _)| head)
}

/// The muscle's name with its first letter in upper case (`Biceps`).
pub fn capitalized(name: &str) -> String {
    let mut chars = name.chars();
    chars.next().map_or_else(String::new, |c| {
        c.to_uppercase().chain(chars).collect::<String>()
    })
}

/// The force–velocity state's symbols: `θ, θ̇, Ft1, Ft2, l̇m1, l̇m2, a1, a2` for two muscles.
pub fn state_symbols(m: usize) -> String {
    let mut symbols = vec!["θ".to_string(), "θ̇".to_string()];
    for prefix in ["Ft", "l̇m", "a"] {
        symbols.extend((1..=m).map(|n| format!("{prefix}{n}")));
    }
    symbols.join(", ")
}
