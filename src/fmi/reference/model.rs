//! The reference FMU's model: its four parameters and the movement they made at the last
//! initialisation, evaluated at the communication point.

use super::{DESCRIPTION, PARAMETERS};
use crate::codec::{Reader, Writer};
use crate::fmi::description::{Description, Kind};
use crate::fmi::{Category, Log, Model, StepFailure};
use crate::trajectory::MinimumJerk;

/// `start_angle`, `target_angle`, `start_time`, `duration` in value-reference order.
type Parameters = [f64; 4];

#[derive(Debug, Clone)]
pub struct ReferenceModel {
    /// The parameters as set.
    parameters: Parameters,
    /// The movement of the last initialisation (of the start values until the first): the
    /// outputs follow it whatever was set since.
    movement: MinimumJerk,
    /// The present communication point.
    time: f64,
}

/// The movement `parameters` describe; the error names the parameter at fault.
/// The shortest movement (s).
const MIN_DURATION: f64 = 1e-3;

fn movement([from, to, start, duration]: Parameters) -> Result<MinimumJerk, String> {
    let names = ["start_angle", "target_angle", "start_time", "duration"];
    if let Some((name, value)) = names
        .iter()
        .zip([from, to, start, duration])
        .find(|(_, v)| !v.is_finite())
    {
        return Err(format!("{name} = {value} is not finite"));
    }
    // Shorter, and the velocity and acceleration (∝ 1/duration, 1/duration²) lose their
    // digits: at 1e-300 s the acceleration is ∞ · 0.
    if duration < MIN_DURATION {
        return Err(format!(
            "duration = {duration} s: a movement needs at least {MIN_DURATION} s"
        ));
    }
    Ok(MinimumJerk {
        from,
        to,
        start,
        duration,
    })
}

/// The position of parameter `vr` in [`Parameters`].
fn index(vr: u32) -> usize {
    (vr - PARAMETERS) as usize
}

impl ReferenceModel {
    fn start_values() -> Parameters {
        std::array::from_fn(|k| {
            let vr = PARAMETERS + k as u32;
            match DESCRIPTION.variable(vr).map(|v| v.kind) {
                Some(Kind::Float64 {
                    start: Some(start), ..
                }) => start,
                kind => unreachable!("parameter {vr} is a Float64 with a start value: {kind:?}"),
            }
        })
    }
}

impl Model for ReferenceModel {
    fn description() -> &'static Description {
        &DESCRIPTION
    }

    fn new() -> Self {
        let parameters = Self::start_values();
        Self {
            parameters,
            movement: movement(parameters).expect("the start values make a movement (tested)"),
            time: 0.0,
        }
    }

    fn float64(&self, vr: u32) -> f64 {
        let point = self.movement.at(self.time);
        match vr {
            super::ANGLE => point.angle,
            super::VELOCITY => point.velocity,
            super::ACCELERATION => point.acceleration,
            _ => self.parameters[index(vr)],
        }
    }

    fn set_float64(&mut self, vr: u32, value: f64) {
        self.parameters[index(vr)] = value;
    }

    fn int64(&self, vr: u32) -> i64 {
        unreachable!("the layer checked the type: no Int64 variable has value reference {vr}")
    }

    fn set_int64(&mut self, vr: u32, _: i64) {
        unreachable!("the layer checked the type: no Int64 variable has value reference {vr}")
    }

    fn initialize(&mut self, start_time: f64, log: &dyn Log) -> Result<(), String> {
        self.movement = movement(self.parameters)?;
        self.time = start_time;
        let m = self.movement;
        log.log(
            Category::Events,
            &format!(
                "minimum-jerk movement from {} rad to {} rad over [{}, {}] s",
                m.from,
                m.to,
                m.start,
                m.start + m.duration
            ),
        );
        Ok(())
    }

    fn step(&mut self, t_end: f64, _: &dyn Log) -> Result<(), StepFailure> {
        self.time = t_end;
        Ok(())
    }

    fn encode(&self, out: &mut Vec<u8>) {
        let m = self.movement;
        Writer(out)
            .f64s(&self.parameters)
            .f64s(&[m.from, m.to, m.start, m.duration])
            .f64(self.time);
    }

    fn decode(bytes: &[u8], _initialized: bool) -> Result<Self, String> {
        let malformed = |e: crate::codec::Malformed| format!("malformed reference state: {}", e.0);
        let mut r = Reader::new(bytes);
        let parameters: Parameters = r.f64s().map_err(malformed)?;
        let made = r.f64s().map_err(malformed)?;
        let time = r.f64().map_err(malformed)?;
        r.finish().map_err(malformed)?;
        if let Some(v) = parameters.iter().find(|v| !v.is_finite()) {
            return Err(format!("malformed reference state: a parameter is {v}"));
        }
        if !time.is_finite() {
            return Err(format!("malformed reference state: time = {time}"));
        }
        let movement =
            movement(made).map_err(|e| format!("malformed reference state: its movement's {e}"))?;
        Ok(Self {
            parameters,
            movement,
            time,
        })
    }
}
