//! The units and quantities of both FMUs' variables.

use super::description::{Quantity, Unit};

const fn unit(name: &'static str, kg: i8, m: i8, s: i8, rad: i8) -> Unit {
    Unit {
        name,
        kg,
        m,
        s,
        rad,
    }
}

pub const ONE: Unit = unit("1", 0, 0, 0, 0);
pub const SECOND: Unit = unit("s", 0, 0, 1, 0);
pub const RADIAN: Unit = unit("rad", 0, 0, 0, 1);
pub const RADIAN_PER_SECOND: Unit = unit("rad/s", 0, 0, -1, 1);
pub const METRE: Unit = unit("m", 0, 1, 0, 0);
pub const METRE_PER_SECOND: Unit = unit("m/s", 0, 1, -1, 0);
pub const METRE_PER_SECOND2: Unit = unit("m/s2", 0, 1, -2, 0);
pub const KILOGRAM: Unit = unit("kg", 1, 0, 0, 0);
pub const KILOGRAM_METRE2: Unit = unit("kg.m2", 1, 2, 0, 0);
pub const KILOGRAM_PER_SECOND: Unit = unit("kg/s", 1, 0, -1, 0);
pub const NEWTON: Unit = unit("N", 1, 1, -2, 0);
pub const NEWTON_METRE: Unit = unit("N.m", 1, 2, -2, 0);

pub const TIME: Quantity = Quantity {
    name: "Time",
    unit: &SECOND,
};
pub const DIMENSIONLESS: Quantity = Quantity {
    name: "Dimensionless",
    unit: &ONE,
};
pub const ANGLE: Quantity = Quantity {
    name: "Angle",
    unit: &RADIAN,
};
pub const ANGULAR_VELOCITY: Quantity = Quantity {
    name: "AngularVelocity",
    unit: &RADIAN_PER_SECOND,
};
pub const LENGTH: Quantity = Quantity {
    name: "Length",
    unit: &METRE,
};
pub const VELOCITY: Quantity = Quantity {
    name: "Velocity",
    unit: &METRE_PER_SECOND,
};
pub const ACCELERATION: Quantity = Quantity {
    name: "Acceleration",
    unit: &METRE_PER_SECOND2,
};
pub const MASS: Quantity = Quantity {
    name: "Mass",
    unit: &KILOGRAM,
};
pub const MOMENT_OF_INERTIA: Quantity = Quantity {
    name: "MomentOfInertia",
    unit: &KILOGRAM_METRE2,
};
pub const DAMPING: Quantity = Quantity {
    name: "TranslationalDampingConstant",
    unit: &KILOGRAM_PER_SECOND,
};
pub const FORCE: Quantity = Quantity {
    name: "Force",
    unit: &NEWTON,
};
pub const TORQUE: Quantity = Quantity {
    name: "Torque",
    unit: &NEWTON_METRE,
};
pub const RADIAN_PER_SECOND2: Unit = unit("rad/s2", 0, 0, -2, 1);
pub const NEWTON_PER_SECOND: Unit = unit("N/s", 1, 1, -3, 0);
pub const PER_SECOND: Unit = unit("1/s", 0, 0, -1, 0);
pub const ANGULAR_ACCELERATION: Quantity = Quantity {
    name: "AngularAcceleration",
    unit: &RADIAN_PER_SECOND2,
};
pub const FORCE_RATE: Quantity = Quantity {
    name: "ForceRate",
    unit: &NEWTON_PER_SECOND,
};
pub const RATE: Quantity = Quantity {
    name: "Rate",
    unit: &PER_SECOND,
};

pub const PER_RADIAN: Unit = unit("1/rad", 0, 0, 0, -1);
pub const SECOND_PER_RADIAN: Unit = unit("s/rad", 0, 0, 1, -1);
pub const PER_NEWTON: Unit = unit("1/N", -1, -1, 2, 0);
pub const SECOND_PER_METRE: Unit = unit("s/m", 0, -1, 1, 0);
/// Feedback gains from a state deviation onto a dimensionless excitation.
pub const GAIN_PER_ANGLE: Quantity = Quantity {
    name: "GainPerAngle",
    unit: &PER_RADIAN,
};
pub const GAIN_PER_ANGULAR_VELOCITY: Quantity = Quantity {
    name: "GainPerAngularVelocity",
    unit: &SECOND_PER_RADIAN,
};
pub const GAIN_PER_FORCE: Quantity = Quantity {
    name: "GainPerForce",
    unit: &PER_NEWTON,
};
pub const GAIN_PER_VELOCITY: Quantity = Quantity {
    name: "GainPerVelocity",
    unit: &SECOND_PER_METRE,
};

pub const RADIAN_SECOND: Unit = unit("rad.s", 0, 0, 1, 1);
pub const PER_RADIAN_SECOND: Unit = unit("1/(rad.s)", 0, 0, -1, -1);
pub const PER_SECOND2: Unit = unit("1/s2", 0, 0, -2, 0);
/// The angle error's integral ξ = ∫(θ − θr) dt.
pub const ANGLE_INTEGRAL: Quantity = Quantity {
    name: "AngleIntegral",
    unit: &RADIAN_SECOND,
};
pub const GAIN_PER_ANGLE_INTEGRAL: Quantity = Quantity {
    name: "GainPerAngleIntegral",
    unit: &PER_RADIAN_SECOND,
};
/// The integral action's weight relative to the angle's.
pub const INTEGRAL_WEIGHT: Quantity = Quantity {
    name: "IntegralWeight",
    unit: &PER_SECOND2,
};
