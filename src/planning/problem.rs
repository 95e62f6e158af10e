//! What a movement plan is asked to do: the postures, the duration, the cost and the mesh.

use crate::params::InvalidValue;

/// The collocation scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scheme {
    /// Trapezoidal rule: second order, one collocation point per mesh node.
    Trapezoidal,
    /// Hermite–Simpson in separated form (Betts 2010, §4.6.6; Moco's default): the interval
    /// midpoints' states are variables, their excitations the mean of the interval's ends,
    /// so the excitations are piecewise linear. Fourth order in the states.
    #[default]
    HermiteSimpson,
}

impl Scheme {
    pub fn name(self) -> &'static str {
        match self {
            Self::Trapezoidal => "trapezoidal",
            Self::HermiteSimpson => "hermite_simpson",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        [Self::Trapezoidal, Self::HermiteSimpson]
            .into_iter()
            .find(|s| s.name() == name)
    }
}

/// The duration of the movement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Duration {
    /// Fixed, in s.
    Fixed(f64),
    /// Free between the bounds (s), its guess the first; the cost's `final_time` weight prices
    /// it.
    Free { guess: f64, min: f64, max: f64 },
}

impl Duration {
    /// The fixed duration, or the free one's first guess.
    pub fn guess(self) -> f64 {
        match self {
            Self::Fixed(t) | Self::Free { guess: t, .. } => t,
        }
    }
}

/// The cost's weights: J = ∫ (wu Σu² + wa Σa² + wF Σ(Ft/Fo)² + wj θ⃛²) dt + wT·T.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cost {
    /// Summed squared excitations (1/s).
    pub excitation: f64,
    /// Summed squared activations (1/s).
    pub activation: f64,
    /// Summed squared tendon forces relative to each muscle's Fo (1/s).
    pub tendon_force: f64,
    /// Squared angular jerk (s⁵/rad²).
    pub jerk: f64,
    /// The duration itself (1/s), for a free duration.
    pub final_time: f64,
}

impl Default for Cost {
    /// Minimum summed squared excitation.
    fn default() -> Self {
        Self {
            excitation: 1.0,
            activation: 0.0,
            tendon_force: 0.0,
            jerk: 0.0,
            final_time: 0.0,
        }
    }
}

/// A point-to-point movement from rest to rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    /// Start angle θ0 in rad: the arm rests there in its equilibrium (`operating_point`).
    pub from: f64,
    /// End angle θ1 in rad, held at rest: every rate zero, the co-contraction free.
    pub to: f64,
    pub duration: Duration,
    pub cost: Cost,
    pub scheme: Scheme,
    /// Mesh intervals.
    pub intervals: usize,
    /// IPOPT's convergence and constraint tolerance (scaled problem).
    pub tolerance: f64,
}

impl Problem {
    /// The reach of issue 17 and Moco's comparison: minimum summed squared excitation,
    /// Hermite–Simpson on 50 intervals.
    pub fn reach(from: f64, to: f64, duration: f64) -> Self {
        Self {
            from,
            to,
            duration: Duration::Fixed(duration),
            cost: Cost::default(),
            scheme: Scheme::default(),
            intervals: 50,
            tolerance: 1e-8,
        }
    }

    /// Checks every number, naming the first one that is out of range.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        let check = |name: &str, v: f64, ok: bool, reason: &'static str| {
            if ok && v.is_finite() {
                Ok(())
            } else {
                Err(InvalidValue::new(name, v, reason))
            }
        };
        check("from", self.from, true, "must be finite")?;
        check("to", self.to, true, "must be finite")?;
        match self.duration {
            Duration::Fixed(t) => check("duration", t, t > 0.0, "must be positive")?,
            Duration::Free { guess, min, max } => {
                check("min_duration", min, min > 0.0, "must be positive")?;
                check("max_duration", max, max > min, "must exceed min_duration")?;
                check(
                    "duration",
                    guess,
                    (min..=max).contains(&guess),
                    "must lie in the bounds",
                )?;
            }
        }
        let c = &self.cost;
        for (name, w) in [
            ("excitation_weight", c.excitation),
            ("activation_weight", c.activation),
            ("tendon_force_weight", c.tendon_force),
            ("jerk_weight", c.jerk),
            ("final_time_weight", c.final_time),
        ] {
            check(name, w, w >= 0.0, "must be zero or positive")?;
        }
        if c.final_time > 0.0 && matches!(self.duration, Duration::Fixed(_)) {
            return Err(InvalidValue::new(
                "final_time_weight",
                c.final_time,
                "prices a free duration only: give the duration's bounds too",
            ));
        }
        if c.excitation + c.activation + c.tendon_force + c.jerk + c.final_time == 0.0 {
            return Err(InvalidValue::new(
                "excitation_weight",
                c.excitation,
                "the cost needs a positive weight: with all weights zero every movement is optimal",
            ));
        }
        let intervals = self.intervals as f64;
        check(
            "intervals",
            intervals,
            (2..=5000).contains(&self.intervals),
            "must lie in [2, 5000]",
        )?;
        check(
            "tolerance",
            self.tolerance,
            self.tolerance > 0.0,
            "must be positive",
        )
    }
}
