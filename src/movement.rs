//! A planned movement: the excitations and the states over time, as `cargo xtask optimize`
//! writes them and the controller FMU reads them (docs/planning.md).
//!
//! The file is CSV, one header line and one row per collocation point in increasing time:
//! `time`, the excitations (`u1,u2` for the forearm, `<muscle>.excitation` for other sets),
//! `elbow.angle`, `elbow.velocity`, then each muscle's `activation`, each `tendon_force`, each
//! `fiber_length` and each `fiber_velocity`, under the plant's output names and in SI units.

use crate::formulation::PhysicalState;
use std::io::{self, Write};
use thiserror::Error;

/// Excitations and states at increasing times.
#[derive(Debug, Clone, PartialEq)]
pub struct Movement<const M: usize> {
    /// Times in s, strictly increasing.
    pub time: Vec<f64>,
    /// Excitations at each time, in [0, 1].
    pub excitation: Vec<[f64; M]>,
    /// States at each time.
    pub state: Vec<PhysicalState<M>>,
}

/// Why a plan file could not be read.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MovementError {
    #[error("plan header: column {position} must be `{expected}`, found `{found}`")]
    Header {
        position: usize,
        expected: String,
        found: String,
    },
    #[error("plan line {line}: {found} values where the header has {expected}")]
    Width {
        line: usize,
        found: usize,
        expected: usize,
    },
    #[error("plan line {line}, column `{column}`: `{text}` is not a finite number")]
    Value {
        line: usize,
        column: String,
        text: String,
    },
    #[error("plan line {line}: time {time} s does not come after the line before")]
    Time { line: usize, time: f64 },
    #[error("plan line {line}, column `{column}` = {value}: excitations lie in [0, 1]")]
    Excitation {
        line: usize,
        column: String,
        value: f64,
    },
    #[error("plan has {rows} rows; a movement needs at least 2")]
    Short { rows: usize },
}

/// The plan file's columns for muscles named `muscles` whose excitations are named
/// `excitations`.
pub fn header<const M: usize>(muscles: [&str; M], excitations: &[String; M]) -> Vec<String> {
    let mut h = vec!["time".to_string()];
    h.extend(excitations.iter().cloned());
    h.push("elbow.angle".into());
    h.push("elbow.velocity".into());
    for quantity in [
        "activation",
        "tendon_force",
        "fiber_length",
        "fiber_velocity",
    ] {
        h.extend(muscles.iter().map(|m| format!("{m}.{quantity}")));
    }
    h
}

fn row<const M: usize>(t: f64, u: &[f64; M], s: &PhysicalState<M>) -> Vec<f64> {
    let mut r = vec![t];
    r.extend(u);
    r.push(s.angle);
    r.push(s.velocity);
    for block in [
        s.activation,
        s.tendon_force,
        s.fiber_length,
        s.fiber_velocity,
    ] {
        r.extend(block);
    }
    r
}

impl<const M: usize> Movement<M> {
    /// Writes the plan file (values in Rust's shortest round-trip form, so reading gives
    /// back the same numbers).
    pub fn write_csv(
        &self,
        muscles: [&str; M],
        excitations: &[String; M],
        w: &mut impl Write,
    ) -> io::Result<()> {
        writeln!(w, "{}", header(muscles, excitations).join(","))?;
        for ((t, u), s) in self.time.iter().zip(&self.excitation).zip(&self.state) {
            let values: Vec<String> = row(*t, u, s).iter().map(f64::to_string).collect();
            writeln!(w, "{}", values.join(","))?;
        }
        Ok(())
    }

    /// Reads a plan file written for muscles named `muscles` with excitations `excitations`.
    pub fn read_csv(
        muscles: [&str; M],
        excitations: &[String; M],
        text: &str,
    ) -> Result<Self, MovementError> {
        let columns = header(muscles, excitations);
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let found: Vec<&str> = lines
            .next()
            .map(|(_, l)| l.split(',').map(str::trim).collect())
            .unwrap_or_default();
        for (position, expected) in columns.iter().enumerate() {
            let found = found.get(position).copied().unwrap_or("");
            if found != expected {
                return Err(MovementError::Header {
                    position: position + 1,
                    expected: expected.clone(),
                    found: found.to_string(),
                });
            }
        }
        let mut m = Self {
            time: Vec::new(),
            excitation: Vec::new(),
            state: Vec::new(),
        };
        for (index, line) in lines {
            let line_number = index + 1;
            let values = parse_row(&columns, line_number, line)?;
            m.push_row(&columns, line_number, &values)?;
        }
        if m.time.len() < 2 {
            return Err(MovementError::Short { rows: m.time.len() });
        }
        Ok(m)
    }

    fn push_row(
        &mut self,
        columns: &[String],
        line: usize,
        v: &[f64],
    ) -> Result<(), MovementError> {
        let t = v[0];
        if self.time.last().is_some_and(|&last| t <= last) {
            return Err(MovementError::Time { line, time: t });
        }
        let block = |k: usize| -> [f64; M] { std::array::from_fn(|i| v[3 + M + k * M + i]) };
        let excitation: [f64; M] = std::array::from_fn(|i| v[1 + i]);
        if let Some(i) = (0..M).find(|&i| !(0.0..=1.0).contains(&excitation[i])) {
            return Err(MovementError::Excitation {
                line,
                column: columns[1 + i].clone(),
                value: excitation[i],
            });
        }
        self.time.push(t);
        self.excitation.push(excitation);
        self.state.push(PhysicalState {
            angle: v[1 + M],
            velocity: v[2 + M],
            activation: block(0),
            tendon_force: block(1),
            fiber_length: block(2),
            fiber_velocity: block(3),
        });
        Ok(())
    }

    /// The excitations and the state at `t`, interpolated linearly between rows and held at
    /// the first and the last row outside them.
    pub fn at(&self, t: f64) -> ([f64; M], PhysicalState<M>) {
        let n = self.time.len();
        let k = self.time.partition_point(|&s| s <= t).clamp(1, n - 1);
        let (t0, t1) = (self.time[k - 1], self.time[k]);
        let w = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
        let mix = |a: f64, b: f64| a + w * (b - a);
        let mix_m =
            |a: &[f64; M], b: &[f64; M]| -> [f64; M] { std::array::from_fn(|i| mix(a[i], b[i])) };
        let (s0, s1) = (&self.state[k - 1], &self.state[k]);
        let state = PhysicalState {
            angle: mix(s0.angle, s1.angle),
            velocity: mix(s0.velocity, s1.velocity),
            tendon_force: mix_m(&s0.tendon_force, &s1.tendon_force),
            fiber_length: mix_m(&s0.fiber_length, &s1.fiber_length),
            fiber_velocity: mix_m(&s0.fiber_velocity, &s1.fiber_velocity),
            activation: mix_m(&s0.activation, &s1.activation),
        };
        (mix_m(&self.excitation[k - 1], &self.excitation[k]), state)
    }

    /// The first and the last time in s.
    pub fn span(&self) -> (f64, f64) {
        (self.time[0], self.time[self.time.len() - 1])
    }
}

fn parse_row(columns: &[String], line: usize, text: &str) -> Result<Vec<f64>, MovementError> {
    let fields: Vec<&str> = text.split(',').map(str::trim).collect();
    if fields.len() != columns.len() {
        return Err(MovementError::Width {
            line,
            found: fields.len(),
            expected: columns.len(),
        });
    }
    fields
        .iter()
        .zip(columns)
        .map(|(field, column)| match field.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(MovementError::Value {
                line,
                column: column.clone(),
                text: field.to_string(),
            }),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names() -> [String; 2] {
        ["u1".to_string(), "u2".to_string()]
    }

    fn sample() -> Movement<2> {
        let state = |angle: f64| PhysicalState {
            angle,
            velocity: -1.5 * angle,
            tendon_force: [100.0 * angle.abs(), 0.1],
            fiber_length: [0.1, 0.2 + angle / 7.0],
            fiber_velocity: [1e-3, -2e-3],
            activation: [0.3, 0.05],
        };
        Movement {
            time: vec![0.0, 0.1, 0.25],
            excitation: vec![[0.1, 0.0], [0.5, 0.2], [1.0 / 3.0, 0.0]],
            state: vec![state(0.0), state(-0.3), state(-std::f64::consts::FRAC_PI_4)],
        }
    }

    fn text(m: &Movement<2>) -> String {
        let mut out = Vec::new();
        m.write_csv(["biceps", "triceps"], &names(), &mut out)
            .unwrap();
        String::from_utf8(out).unwrap()
    }

    #[test]
    fn a_written_plan_reads_back_exactly() {
        let m = sample();
        let t = text(&m);
        assert!(t.starts_with(
            "time,u1,u2,elbow.angle,elbow.velocity,biceps.activation,triceps.activation,\
             biceps.tendon_force,triceps.tendon_force,biceps.fiber_length,triceps.fiber_length,\
             biceps.fiber_velocity,triceps.fiber_velocity\n"
        ));
        let back = Movement::read_csv(["biceps", "triceps"], &names(), &t).unwrap();
        assert_eq!(back, m);
    }

    #[test]
    fn interpolates_between_rows_and_holds_outside() {
        let m = sample();
        let (u, s) = m.at(0.05);
        assert!((u[0] - 0.3).abs() < 1e-15 && (s.angle + 0.15).abs() < 1e-15);
        assert_eq!(m.at(-1.0).1, m.state[0]);
        assert_eq!(m.at(9.0).0, m.excitation[2]);
        assert_eq!(m.at(0.1).1, m.state[1]);
    }

    #[test]
    fn errors_name_the_line_column_and_value() {
        let good = text(&sample());
        let swap = good.replacen("u1,u2", "u2,u1", 1);
        let err = Movement::read_csv(["biceps", "triceps"], &names(), &swap).unwrap_err();
        assert_eq!(
            err.to_string(),
            "plan header: column 2 must be `u1`, found `u2`"
        );
        let bad = good.replacen("\n0.1,0.5,", "\n0.1,nan,", 1);
        let err = Movement::read_csv(["biceps", "triceps"], &names(), &bad).unwrap_err();
        assert_eq!(
            err.to_string(),
            "plan line 3, column `u1`: `nan` is not a finite number"
        );
        let high = good.replacen("\n0.1,0.5,", "\n0.1,1.5,", 1);
        let err = Movement::read_csv(["biceps", "triceps"], &names(), &high).unwrap_err();
        assert!(err.to_string().contains("`u1` = 1.5"), "{err}");
        let back = good.replacen("\n0.25,", "\n0.05,", 1);
        let err = Movement::read_csv(["biceps", "triceps"], &names(), &back).unwrap_err();
        assert!(matches!(err, MovementError::Time { line: 4, .. }), "{err}");
        let short: String = good.lines().take(2).collect::<Vec<_>>().join("\n");
        let err = Movement::read_csv(["biceps", "triceps"], &names(), &short).unwrap_err();
        assert_eq!(err, MovementError::Short { rows: 1 });
        let cut = good.replacen(",-0.002\n", "\n", 1);
        let err = Movement::read_csv(["biceps", "triceps"], &names(), &cut).unwrap_err();
        assert!(
            matches!(err, MovementError::Width { found: 12, .. }),
            "{err}"
        );
    }
}
