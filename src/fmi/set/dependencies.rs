//! The declared dependencies (Outputs, InitialUnknowns, ModelExchange), from the rows'
//! sources: what each computed value structurally depends on, by source, turned into value
//! references through the rows.

use super::layout::Layout;
use crate::fmi::description::{Causality, EVERY_KNOWN, ModelExchange};
use crate::fmi::rows::{Limb, MuscleField, MuscleQuantity, Physical, Row, Source, Stored};

type Unknowns = Vec<(u32, &'static [u32])>;

/// The rows' value references of `sources`, ascending, leaked.
fn vrs(rows: &[Row], sources: impl IntoIterator<Item = Source>) -> &'static [u32] {
    let mut list: Vec<u32> = sources
        .into_iter()
        .map(|s| {
            rows.iter()
                .find(|r| r.source == s)
                .unwrap_or_else(|| panic!("no row for {s:?}"))
                .variable
                .value_reference
        })
        .collect();
    list.sort_unstable();
    list.dedup();
    crate::fmi::arena::leak_slice(list)
}

fn state(k: usize, m: usize) -> Source {
    let muscle = |q| Source::Physical(Physical::Muscle((k - 2) % m, q));
    match k {
        0 => Source::Physical(Physical::Angle),
        1 => Source::Physical(Physical::Velocity),
        k if k < 2 + m => muscle(MuscleQuantity::TendonForce),
        k if k < 2 + 2 * m => muscle(MuscleQuantity::FiberVelocity),
        _ => muscle(MuscleQuantity::Activation),
    }
}

const ANGLE: Source = Source::Physical(Physical::Angle);
const VELOCITY: Source = Source::Physical(Physical::Velocity);

fn of(i: usize, q: MuscleQuantity) -> Source {
    Source::Physical(Physical::Muscle(i, q))
}

/// The force–velocity states (and for der(θ̇) the external moment, for da/dt the
/// excitation) a computed plant value depends on: the non-zero pattern of the analytic
/// Jacobian with every tendon taut.
fn state_dependencies(source: Source, m: usize) -> Vec<Source> {
    use MuscleQuantity::*;
    match source {
        Source::Signal(0) | Source::Physical(Physical::Angle) | Source::Derivative(1) => {
            if source == Source::Derivative(1) {
                let mut d = vec![Source::Stored(Stored::ExternalMoment), ANGLE, VELOCITY];
                d.extend((0..m).map(|i| of(i, TendonForce)));
                d
            } else {
                vec![ANGLE]
            }
        }
        Source::Signal(1) | Source::Physical(Physical::Velocity) | Source::Derivative(0) => {
            vec![VELOCITY]
        }
        Source::Signal(k) => {
            let i = (k - 2) % m;
            match (k - 2) / m {
                0 => vec![of(i, TendonForce)],
                1 => vec![ANGLE, of(i, TendonForce), of(i, FiberVelocity)],
                _ => vec![of(i, Activation)],
            }
        }
        Source::Physical(Physical::Muscle(i, q)) => match q {
            Activation | TendonForce | FiberVelocity => vec![of(i, q)],
            FiberLength => vec![ANGLE, of(i, TendonForce)],
            TendonStrain => vec![of(i, TendonForce)],
        },
        Source::Derivative(k) => {
            let i = (k - 2) % m;
            match (k - 2) / m {
                0 => vec![ANGLE, VELOCITY, of(i, TendonForce), of(i, FiberVelocity)],
                1 => vec![
                    ANGLE,
                    of(i, Activation),
                    of(i, TendonForce),
                    of(i, FiberVelocity),
                ],
                _ => vec![Source::Stored(Stored::Excitation(i)), of(i, Activation)],
            }
        }
        Source::Guard(i) => vec![ANGLE, VELOCITY, of(i, TendonForce), of(i, FiberVelocity)],
        _ => unreachable!("{source:?} is no computed plant value"),
    }
}

/// The plant's Outputs and ModelExchange.
pub fn plant_structure(rows: &[Row], m: usize) -> (Unknowns, ModelExchange) {
    let outputs = rows
        .iter()
        .filter(|r| r.variable.causality == Causality::Output)
        .map(|r| {
            let deps = vrs(rows, state_dependencies(r.source, m));
            (r.variable.value_reference, deps)
        })
        .collect();
    let vr = |s: Source| vrs(rows, [s])[0];
    let derivatives = (0..2 + 3 * m)
        .map(|k| {
            let derivative = Source::Derivative(k);
            let deps = vrs(rows, state_dependencies(derivative, m));
            (vr(derivative), vr(state(k, m)), deps)
        })
        .collect::<Vec<_>>();
    let event_indicators = (0..m)
        .map(|i| {
            let deps = vrs(rows, state_dependencies(Source::Guard(i), m));
            (vr(Source::Guard(i)), deps)
        })
        .collect::<Vec<_>>();
    (
        outputs,
        ModelExchange {
            derivatives: crate::fmi::arena::leak_slice(derivatives),
            event_indicators: crate::fmi::arena::leak_slice(event_indicators),
        },
    )
}

fn muscle(i: usize, f: MuscleField) -> Source {
    Source::Stored(Stored::Muscle(i, f))
}

fn stored(s: Stored) -> Source {
    Source::Stored(s)
}

/// The parameters the static balance at the initial angle depends on: the limb's weight
/// (not its inertia), each muscle's force–length and tendon laws, the options that shape
/// them, and the initial angle.
fn balance(m: usize) -> Vec<Source> {
    let mut d: Vec<Source> = [
        Limb::Mass,
        Limb::Length,
        Limb::ComFromDistal,
        Limb::Gravity,
        Limb::HandMass,
    ]
    .map(|f| stored(Stored::Limb(f)))
    .into();
    for i in 0..m {
        d.extend(
            [
                MuscleField::OptimalLength,
                MuscleField::TendonSlackLength,
                MuscleField::MaxIsometricForce,
            ]
            .map(|f| muscle(i, f)),
        );
    }
    d.extend(
        [
            Stored::PassiveForceUnits,
            Stored::Geometry,
            Stored::Initialization,
        ]
        .map(stored),
    );
    d.push(stored(Stored::Initial(0)));
    d
}

/// The initial states of block `block` (0 tendon force, 1 fibre length, 2 fibre velocity,
/// 3 activation) of every muscle.
fn initial_block(block: usize, m: usize) -> impl Iterator<Item = Source> {
    (0..m).map(move |i| stored(Stored::Initial(2 + block * m + i)))
}

/// The plant's InitialUnknowns: every output, derivative and holding excitation, in
/// value-reference order, with the parameters it depends on.
pub fn plant_initial_unknowns(rows: &[Row], layout: Layout, m: usize) -> Unknowns {
    use MuscleQuantity::*;
    let initialization = stored(Stored::Initialization);
    let state_balance = || {
        let mut d = balance(m);
        d.push(stored(Stored::Formulation));
        d.extend(initial_block(0, m));
        d.extend(initial_block(1, m));
        d.extend(initial_block(3, m));
        d
    };
    rows.iter()
        .filter_map(|r| {
            let deps: Vec<Source> = match r.source {
                Source::Signal(0) | Source::Physical(Physical::Angle) => {
                    vec![initialization, stored(Stored::Initial(0))]
                }
                Source::Signal(1) | Source::Physical(Physical::Velocity) => {
                    vec![initialization, stored(Stored::Initial(1))]
                }
                Source::Physical(Physical::Muscle(_, FiberVelocity)) => {
                    let mut d = vec![initialization];
                    d.extend(initial_block(2, m));
                    d
                }
                Source::Signal(k) if (k - 2) / m == 1 => {
                    let mut d = state_balance();
                    d.extend(initial_block(2, m));
                    d
                }
                Source::Signal(_) | Source::Physical(_) => state_balance(),
                Source::Derivative(_) => rows
                    .iter()
                    .filter(|r| {
                        !matches!(r.source, Source::Stored(Stored::Rtol | Stored::Atol))
                            && matches!(
                                r.variable.causality,
                                Causality::Parameter | Causality::Input
                            )
                    })
                    .map(|r| r.source)
                    .collect(),
                // The thesis's forearm declares its triceps never holds (the biceps does).
                Source::Holding(i) if layout == Layout::Forearm && i > 0 => vec![],
                Source::Holding(i) => {
                    let mut d = balance(m);
                    d.push(muscle(i, MuscleField::ActivationRatio));
                    d
                }
                _ => return None,
            };
            Some((r.variable.value_reference, vrs(rows, deps)))
        })
        .collect()
}

/// The controller's Outputs and InitialUnknowns: the excitations follow the signals
/// (feedthrough) and, at initialisation, the design; the design's results follow the
/// plant's and the design's parameters.
pub fn lqr_structure(rows: &[Row]) -> (Unknowns, Unknowns) {
    let inputs: Vec<Source> = rows
        .iter()
        .filter(|r| r.variable.causality == Causality::Input)
        .map(|r| r.source)
        .collect();
    let design: Vec<Source> = rows
        .iter()
        .filter(|r| r.variable.causality == Causality::Parameter)
        .map(|r| r.source)
        .collect();
    let input_vrs = vrs(rows, inputs.iter().copied());
    let design_vrs = vrs(rows, design.iter().copied());
    let excitation_vrs = vrs(rows, inputs.into_iter().chain(design));
    let mut outputs = vec![];
    let mut initial_unknowns = vec![];
    for r in rows {
        let vr = r.variable.value_reference;
        match r.source {
            Source::Excitation(_) => {
                outputs.push((vr, input_vrs));
                initial_unknowns.push((vr, excitation_vrs));
            }
            // A state: it depends on no input at the instant, and starts at 0.
            Source::Integral => {
                outputs.push((vr, &[][..]));
                initial_unknowns.push((vr, &[][..]));
            }
            Source::Gain(..)
            | Source::OperatingState(_)
            | Source::OperatingExcitation(_)
            | Source::IntegralGain(_) => {
                initial_unknowns.push((vr, design_vrs));
            }
            // Thousands of them: their lists would make the description megabytes long.
            Source::Schedule(..) => initial_unknowns.push((vr, EVERY_KNOWN)),
            _ => {}
        }
    }
    (outputs, initial_unknowns)
}
