//! The FMUs' enumeration parameters as Rust enums, each with one mapping onto the items of
//! its FMI enumeration type: item k of [`Choice::ENUMERATION`] is `ALL[k]`, FMI value k + 1.

use super::description::Enumeration;
use crate::control::lqr::Strategy;
use crate::formulation::FormulationKind;
use crate::geometry::GeometryKind;
use crate::params::{HandInertia, PassiveForceUnits};

/// An enumeration parameter of an FMU.
pub trait Choice: Copy + Eq + Default + 'static {
    /// Every value, in the order of the FMI items.
    const ALL: &'static [Self];
    /// The FMI type: its items name and describe `ALL`, in that order.
    const ENUMERATION: Enumeration;

    /// The FMI value (1-based).
    fn value(self) -> i64 {
        let k = Self::ALL.iter().position(|&c| c == self);
        k.expect("ALL lists every value") as i64 + 1
    }

    /// The value with FMI value `value`, if it is an item.
    fn from_value(value: i64) -> Option<Self> {
        let k = usize::try_from(value.checked_sub(1)?).ok()?;
        Self::ALL.get(k).copied()
    }

    /// The FMI item name.
    fn item(self) -> &'static str {
        Self::ENUMERATION.items[(self.value() - 1) as usize].0
    }
}

/// How the plant FMU chooses its initial state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Initialization {
    /// Held still at `initial.elbow.angle`: the operating point.
    #[default]
    Equilibrium,
    /// At rest, tendons at slack length, no activation (Chapter V).
    RestSlack,
    /// From the `initial.*` values of the formulation's states.
    Explicit,
}

impl Choice for FormulationKind {
    const ALL: &'static [Self] = &Self::ALL;
    const ENUMERATION: Enumeration = Enumeration {
        name: "Formulation",
        description: "State formulation of Chapter V",
        items: &[
            ("full", "10 states: θ, θ̇, Ft, lm, l̇m, a (5.3)"),
            ("length_velocity", "8 states: θ, θ̇, lm, l̇m, a (5.11)"),
            (
                "force_velocity",
                "8 states: θ, θ̇, Ft, l̇m, a (5.15), the thesis's choice",
            ),
        ],
    };
}

impl Choice for PassiveForceUnits {
    const ALL: &'static [Self] = &[Self::Newtons, Self::MaxIsometricForce];
    const ENUMERATION: Enumeration = Enumeration {
        name: "PassiveForceUnits",
        description: "Scale of the parallel elastic force Fpe (3.25)",
        items: &[
            ("newtons", "Fpe in N, as the thesis's code adds it"),
            (
                "max_isometric_force",
                "Fpe as a fraction of Fo, as the thesis's text reads",
            ),
        ],
    };
}

impl Choice for HandInertia {
    const ALL: &'static [Self] = &[Self::Ignored, Self::PointMass];
    const ENUMERATION: Enumeration = Enumeration {
        name: "HandInertia",
        description: "Whether the hand mass adds to the moment of inertia",
        items: &[
            ("ignored", "gravity moment only, as (4.15)"),
            (
                "point_mass",
                "also Mw l² in J (a deviation from the thesis)",
            ),
        ],
    };
}

impl Choice for GeometryKind {
    const ALL: &'static [Self] = &Self::ALL;
    const ENUMERATION: Enumeration = Enumeration {
        name: "Geometry",
        description: "Where the moment arms come from",
        items: &[
            (
                "thesis",
                "the thesis's separate fits of moment arms (4.2), (4.3) and paths (A.3), (A.4): its model",
            ),
            (
                "consistent",
                "one fit: the moment arms (4.2), (4.3), each path their integral: conservative",
            ),
        ],
    };
}

impl Choice for Initialization {
    const ALL: &'static [Self] = &[Self::Equilibrium, Self::RestSlack, Self::Explicit];
    const ENUMERATION: Enumeration = Enumeration {
        name: "Initialization",
        description: "How the initial state is chosen",
        items: &[
            (
                "equilibrium",
                "held still at initial.elbow.angle by the biceps alone: the operating point \
                 (6.29); holding.u1 gives the excitation that holds it",
            ),
            (
                "rest_slack",
                "at rest at initial.elbow.angle, tendons at slack length, no activation (Chapter V)",
            ),
            (
                "explicit",
                "from the initial.* values of the formulation's states (the others follow from them)",
            ),
        ],
    };
}

/// The controller's gains along a planned movement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MovementGains {
    /// The time-varying LQR of the linearisation along the plan.
    #[default]
    TimeVarying,
    /// The gain schedule's at the plan's angle.
    Scheduled,
}

impl Choice for MovementGains {
    const ALL: &'static [Self] = &[Self::TimeVarying, Self::Scheduled];
    const ENUMERATION: Enumeration = Enumeration {
        name: "MovementGains",
        description: "The feedback gains along a planned movement",
        items: &[
            (
                "time_varying",
                "the finite-horizon LQR of the linearisation along the plan (discrete Riccati \
                 recursion backward from the infinite-horizon design at its end)",
            ),
            (
                "scheduled",
                "the gain schedule's gains at the plan's angle (schedule.* grid)",
            ),
        ],
    };
}

impl Default for Strategy {
    /// Q = CᵀC, the controller FMU's default.
    fn default() -> Self {
        Self::FullState
    }
}

impl Choice for Strategy {
    const ALL: &'static [Self] = &Self::ALL;
    const ENUMERATION: Enumeration = Enumeration {
        name: "Strategy",
        description: "LQR state weight Q of Chapter VIII",
        items: &[
            ("joint_position", "Q(1,1) = 1/π, all else 0"),
            (
                "muscle_length",
                "Q(1,1) = (r1(0)² + r2(0)²)/0.2, all else 0",
            ),
            ("full_state", "Q = CᵀC"),
        ],
    };
}

/// The item descriptions of `C` with those of `replaced` (item name, description) changed:
/// the thesis's forearm describes some items by its own two muscles.
pub fn with_items<C: Choice>(replaced: &[(&str, String)]) -> Enumeration {
    let items: Vec<(&'static str, &'static str)> = C::ENUMERATION
        .items
        .iter()
        .map(|&(name, description)| {
            let new = replaced.iter().find(|(n, _)| *n == name);
            (
                name,
                new.map_or(description, |(_, d)| crate::fmi::arena::leak_str(d.clone())),
            )
        })
        .collect();
    Enumeration {
        items: crate::fmi::arena::leak_slice(items),
        ..C::ENUMERATION
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn round_trips<C: Choice + std::fmt::Debug>(names: impl Fn(C) -> &'static str) {
        assert_eq!(C::ALL.len(), C::ENUMERATION.items.len());
        for (k, &c) in C::ALL.iter().enumerate() {
            assert_eq!(c.value(), k as i64 + 1);
            assert_eq!(C::from_value(c.value()), Some(c));
            assert_eq!(c.item(), names(c), "{c:?}");
        }
        assert_eq!(C::from_value(0), None);
        assert_eq!(C::from_value(C::ALL.len() as i64 + 1), None);
    }

    /// The core's own names for its enums are the FMI items.
    #[test]
    fn every_item_maps_onto_its_value_and_back() {
        round_trips::<FormulationKind>(FormulationKind::name);
        round_trips::<GeometryKind>(GeometryKind::name);
        round_trips::<Strategy>(Strategy::name);
        round_trips::<PassiveForceUnits>(|c| match c {
            PassiveForceUnits::Newtons => "newtons",
            PassiveForceUnits::MaxIsometricForce => "max_isometric_force",
        });
        round_trips::<HandInertia>(|c| match c {
            HandInertia::Ignored => "ignored",
            HandInertia::PointMass => "point_mass",
        });
        round_trips::<Initialization>(|c| match c {
            Initialization::Equilibrium => "equilibrium",
            Initialization::RestSlack => "rest_slack",
            Initialization::Explicit => "explicit",
        });
        round_trips::<MovementGains>(|c| match c {
            MovementGains::TimeVarying => "time_varying",
            MovementGains::Scheduled => "scheduled",
        });
    }

    #[test]
    fn defaults_are_the_published_starts() {
        assert_eq!(FormulationKind::default().item(), "force_velocity");
        assert_eq!(Strategy::default().item(), "full_state");
        assert_eq!(Initialization::default().item(), "equilibrium");
        assert_eq!(GeometryKind::default().item(), "thesis");
    }
}
