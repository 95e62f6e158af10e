//! Model parameters in SI units, with the Table 5.1 / data.m defaults, and their validation.

use crate::codec::{Malformed, Reader, Writer};
use crate::geometry::{Geometry, GeometryKind, Path, geometry};
use thiserror::Error;

/// How the parallel elastic force Fpe of (3.25) is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PassiveForceUnits {
    /// Fpe in newtons, as asys.m adds it: the reading that reproduces the printed nominal
    /// triceps force of 0.0058 N (the default).
    #[default]
    Newtons,
    /// Fpe as a fraction of Fo, as the text calls it a normalised force.
    MaxIsometricForce,
}

/// Whether the mass held in the hand adds to the link's moment of inertia.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HandInertia {
    /// As (4.15) and asys.m: the hand mass adds a gravity moment only (the default).
    #[default]
    Ignored,
    /// A deviation from the thesis: the hand mass is a point mass at the distal end, adding
    /// Mw l² to J.
    PointMass,
}

/// Modelling choices where the thesis admits more than one reading.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ModelOptions {
    pub passive_force_units: PassiveForceUnits,
    pub hand_inertia: HandInertia,
    pub geometry: GeometryKind,
}

/// The most muscles a set may have: the physiological monitor keeps four bits per muscle in
/// 128 (and the integrator's mode one per muscle).
pub const MAX_MUSCLES: usize = 24;

/// Parameters of one musculotendon actuator (the Table 5.1 set) and its path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MuscleParams {
    /// The muscle's name, the prefix of its FMU variables (`biceps`, `BIClong`).
    pub name: &'static str,
    /// Muscle mass Mm in kg.
    pub muscle_mass: f64,
    /// Optimal fibre length lo in m.
    pub optimal_length: f64,
    /// Tendon slack length lts in m.
    pub tendon_slack_length: f64,
    /// Maximal shortening velocity vmax in m/s.
    pub max_velocity: f64,
    /// Passive fibre viscosity Bm in kg/s.
    pub damping: f64,
    /// Maximal isometric force Fo in N.
    pub max_isometric_force: f64,
    /// Activation time constant τ in s.
    pub activation_time_constant: f64,
    /// Ratio β of the activation to the deactivation time constant, in (0, 1].
    pub activation_ratio: f64,
    /// The musculotendon path.
    pub path: Path,
}

/// All parameters of a limb with `M` muscles; the thesis's forearm (`M = 2`, biceps and
/// triceps groups, Table 5.1 / data.m) is the default.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params<const M: usize = 2> {
    /// Forearm mass m in kg.
    pub forearm_mass: f64,
    /// Forearm length l in m.
    pub forearm_length: f64,
    /// Distance c of the centre of mass from the distal end in m.
    pub com_from_distal: f64,
    /// Moment of inertia I of the forearm about its centre of mass in kg·m².
    pub forearm_inertia: f64,
    /// Gravitational acceleration g in m/s².
    pub gravity: f64,
    /// Mass Mw held in the hand in kg.
    pub hand_mass: f64,
    pub muscles: [MuscleParams; M],
    pub options: ModelOptions,
}

impl Default for Params<2> {
    /// The thesis's forearm, `src/muscle_sets/forearm.toml`.
    fn default() -> Self {
        *crate::muscle_set::forearm()
    }
}

impl<const M: usize> Params<M> {
    /// The geometry of muscle `i` at the forearm angle `theta` (rad).
    #[inline(always)]
    pub fn geometry(&self, i: usize, theta: f64) -> Geometry {
        geometry(&self.muscles[i].path, self.options.geometry, theta)
    }

    /// The muscles' names, in order.
    pub fn names(&self) -> [&'static str; M] {
        self.muscles.map(|m| m.name)
    }
}

/// A parameter or input value the model cannot work with.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{name} = {value}: {reason}")]
pub struct InvalidValue {
    /// The variable's name as the FMUs publish it, e.g. `biceps.muscle_mass`.
    pub name: String,
    pub value: f64,
    pub reason: &'static str,
}

impl InvalidValue {
    pub fn new(name: impl Into<String>, value: f64, reason: &'static str) -> Self {
        Self {
            name: name.into(),
            value,
            reason,
        }
    }
}

/// Accepts a finite `value > 0`.
fn positive(name: String, value: f64) -> Result<(), InvalidValue> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(InvalidValue::new(
            name,
            value,
            "must be finite and positive",
        ))
    }
}

/// Checks that a neural excitation is finite and in [0, 1].
pub fn check_excitation(name: impl std::fmt::Display, u: f64) -> Result<(), InvalidValue> {
    if u.is_finite() && (0.0..=1.0).contains(&u) {
        Ok(())
    } else {
        Err(InvalidValue::new(
            name.to_string(),
            u,
            "must be a finite excitation in [0, 1]",
        ))
    }
}

impl MuscleParams {
    fn encode(&self, w: &mut Writer) {
        w.f64s(&[
            self.muscle_mass,
            self.optimal_length,
            self.tendon_slack_length,
            self.max_velocity,
            self.damping,
            self.max_isometric_force,
            self.activation_time_constant,
            self.activation_ratio,
        ]);
    }

    /// Reads what [`MuscleParams::encode`] wrote onto `self`'s name and path.
    fn decode(&self, r: &mut Reader) -> Result<Self, Malformed> {
        let [m, lo, lts, vmax, bm, fo, tau, beta] = r.f64s()?;
        Ok(Self {
            muscle_mass: m,
            optimal_length: lo,
            tendon_slack_length: lts,
            max_velocity: vmax,
            damping: bm,
            max_isometric_force: fo,
            activation_time_constant: tau,
            activation_ratio: beta,
            ..*self
        })
    }
}

impl<const M: usize> Params<M> {
    /// Writes every settable parameter and option (see [`crate::codec`]); the names and paths
    /// belong to the muscle set and are not written.
    pub fn encode(&self, w: &mut Writer) {
        w.f64s(&[
            self.forearm_mass,
            self.forearm_length,
            self.com_from_distal,
            self.forearm_inertia,
            self.gravity,
            self.hand_mass,
        ]);
        for muscle in &self.muscles {
            muscle.encode(w);
        }
        w.u8(match self.options.passive_force_units {
            PassiveForceUnits::Newtons => 0,
            PassiveForceUnits::MaxIsometricForce => 1,
        });
        w.u8(match self.options.hand_inertia {
            HandInertia::Ignored => 0,
            HandInertia::PointMass => 1,
        });
        w.u8(match self.options.geometry {
            GeometryKind::Thesis => 0,
            GeometryKind::Consistent => 1,
        });
    }

    /// Reads what [`Params::encode`] wrote, onto the names and paths of `set`.
    pub fn decode(set: &Self, r: &mut Reader) -> Result<Self, Malformed> {
        let [m, l, c, i, g, mw] = r.f64s()?;
        let mut muscles = set.muscles;
        for muscle in &mut muscles {
            *muscle = muscle.decode(r)?;
        }
        let passive_force_units = match r.u8()? {
            0 => PassiveForceUnits::Newtons,
            1 => PassiveForceUnits::MaxIsometricForce,
            _ => return Err(Malformed("unknown passive force units")),
        };
        let hand_inertia = match r.u8()? {
            0 => HandInertia::Ignored,
            1 => HandInertia::PointMass,
            _ => return Err(Malformed("unknown hand inertia option")),
        };
        let geometry = match r.u8()? {
            0 => GeometryKind::Thesis,
            1 => GeometryKind::Consistent,
            _ => return Err(Malformed("unknown geometry")),
        };
        Ok(Self {
            forearm_mass: m,
            forearm_length: l,
            com_from_distal: c,
            forearm_inertia: i,
            gravity: g,
            hand_mass: mw,
            muscles,
            options: ModelOptions {
                passive_force_units,
                hand_inertia,
                geometry,
            },
        })
    }

    /// Rejects values that make no physical sense, naming the first offending parameter.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        positive("forearm.mass".into(), self.forearm_mass)?;
        positive("forearm.length".into(), self.forearm_length)?;
        positive("forearm.inertia".into(), self.forearm_inertia)?;
        positive("gravity".into(), self.gravity)?;
        let c = self.com_from_distal;
        if !(c.is_finite() && c >= 0.0 && c <= self.forearm_length) {
            return Err(InvalidValue::new(
                "forearm.com_from_distal",
                c,
                "must lie on the forearm, in [0, forearm.length]",
            ));
        }
        if !(self.hand_mass.is_finite() && self.hand_mass >= 0.0) {
            return Err(InvalidValue::new(
                "hand_mass",
                self.hand_mass,
                "must be finite and not negative",
            ));
        }
        for p in &self.muscles {
            let name = |field: &str| format!("{}.{field}", p.name);
            positive(name("muscle_mass"), p.muscle_mass)?;
            positive(name("optimal_length"), p.optimal_length)?;
            positive(name("tendon_slack_length"), p.tendon_slack_length)?;
            positive(name("max_velocity"), p.max_velocity)?;
            positive(name("max_isometric_force"), p.max_isometric_force)?;
            positive(name("activation_time_constant"), p.activation_time_constant)?;
            if !(p.damping.is_finite() && p.damping >= 0.0) {
                return Err(InvalidValue::new(
                    name("damping"),
                    p.damping,
                    "must be finite and not negative",
                ));
            }
            let beta = p.activation_ratio;
            if !(beta.is_finite() && beta > 0.0 && beta <= 1.0) {
                return Err(InvalidValue::new(
                    name("activation_ratio"),
                    beta,
                    "must lie in (0, 1]",
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rejected(change: impl FnOnce(&mut Params)) -> InvalidValue {
        let mut p: Params = Params::default();
        change(&mut p);
        p.validate().expect_err("validation should fail")
    }

    #[test]
    fn encoding_round_trips() {
        let mut p = Params::default();
        p.muscles[1].damping = 12.5;
        p.options.geometry = GeometryKind::Consistent;
        p.options.hand_inertia = HandInertia::PointMass;
        let mut bytes = Vec::new();
        p.encode(&mut Writer(&mut bytes));
        let mut r = Reader::new(&bytes);
        assert_eq!(Params::decode(&Params::default(), &mut r).unwrap(), p);
        r.finish().unwrap();
        let mut bad = bytes.clone();
        *bad.last_mut().unwrap() = 9;
        assert!(Params::decode(&Params::default(), &mut Reader::new(&bad)).is_err());
    }

    #[test]
    fn defaults_are_valid() {
        Params::default().validate().unwrap();
    }

    type Change = Box<dyn FnOnce(&mut Params)>;

    #[test]
    fn nonsense_is_rejected_with_the_parameter_named() {
        let cases: Vec<(Change, &str, f64)> = vec![
            (Box::new(|p| p.forearm_mass = 0.0), "forearm.mass", 0.0),
            (
                Box::new(|p| p.forearm_length = -0.3),
                "forearm.length",
                -0.3,
            ),
            (
                Box::new(|p| p.forearm_inertia = f64::NAN),
                "forearm.inertia",
                f64::NAN,
            ),
            (
                Box::new(|p| p.gravity = f64::INFINITY),
                "gravity",
                f64::INFINITY,
            ),
            (
                Box::new(|p| p.com_from_distal = 0.5),
                "forearm.com_from_distal",
                0.5,
            ),
            (Box::new(|p| p.hand_mass = -1.0), "hand_mass", -1.0),
            (
                Box::new(|p| p.muscles[0].muscle_mass = 0.0),
                "biceps.muscle_mass",
                0.0,
            ),
            (
                Box::new(|p| p.muscles[1].optimal_length = -0.1),
                "triceps.optimal_length",
                -0.1,
            ),
            (
                Box::new(|p| p.muscles[0].tendon_slack_length = 0.0),
                "biceps.tendon_slack_length",
                0.0,
            ),
            (
                Box::new(|p| p.muscles[1].max_velocity = 0.0),
                "triceps.max_velocity",
                0.0,
            ),
            (
                Box::new(|p| p.muscles[0].damping = -1.0),
                "biceps.damping",
                -1.0,
            ),
            (
                Box::new(|p| p.muscles[1].max_isometric_force = -5.0),
                "triceps.max_isometric_force",
                -5.0,
            ),
            (
                Box::new(|p| p.muscles[0].activation_time_constant = 0.0),
                "biceps.activation_time_constant",
                0.0,
            ),
            (
                Box::new(|p| p.muscles[1].activation_ratio = 0.0),
                "triceps.activation_ratio",
                0.0,
            ),
            (
                Box::new(|p| p.muscles[0].activation_ratio = 1.5),
                "biceps.activation_ratio",
                1.5,
            ),
        ];
        for (change, name, value) in cases {
            let err = rejected(change);
            assert_eq!(err.name, name);
            assert!(err.value == value || (err.value.is_nan() && value.is_nan()));
            let message = err.to_string();
            assert!(message.starts_with(name), "{message}");
        }
    }

    #[test]
    fn excitations_outside_the_unit_interval_are_rejected() {
        check_excitation("u1", 0.0).unwrap();
        check_excitation("u1", 1.0).unwrap();
        for bad in [-1e-9, 1.0 + 1e-9, f64::NAN, f64::INFINITY] {
            let err = check_excitation("u2", bad).unwrap_err();
            assert_eq!(err.name, "u2");
        }
    }
}
