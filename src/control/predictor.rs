//! A model-based predictor over a feedback delay: the present state from the state of d ago
//! and the excitations sent since, by the linear model ż = A z + B v (z = x − xn, v = u − un)
//! with each excitation held over its communication interval, as the master applies it:
//! z ← Φ(Δ) z + Γ(Δ) v per interval of length Δ ([`super::delay::discretize`]). The
//! deviations are taken about the equilibrium the law holds now (a scheduled one moves with
//! the reference), with the A and B of the design's.

use super::delay::discretize;
use super::linearize::Linearization;
use nalgebra::{DMatrix, SMatrix, SVector};

/// The linear model of a design and its sampled solution for the last interval length used.
#[derive(Debug, Clone, PartialEq)]
pub struct Predictor<const N: usize, const M: usize> {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    /// (Δ, Φ(Δ), Γ(Δ)) of the communication step, formed once.
    step: Option<(f64, SMatrix<f64, N, N>, SMatrix<f64, N, M>)>,
}

impl<const N: usize, const M: usize> Predictor<N, M> {
    pub fn new(lin: &Linearization<N, M>) -> Self {
        Self {
            a: DMatrix::from_column_slice(N, N, lin.a.as_slice()),
            b: DMatrix::from_column_slice(N, M, lin.b.as_slice()),
            step: None,
        }
    }

    fn sampled(&self, dt: f64) -> (SMatrix<f64, N, N>, SMatrix<f64, N, M>) {
        if let Some((h, phi, gamma)) = &self.step
            && (dt - h).abs() <= 1e-12 * h
        {
            return (*phi, *gamma);
        }
        let (phi, gamma) = discretize(&self.a, &self.b, dt);
        (
            SMatrix::from_column_slice(phi.as_slice()),
            SMatrix::from_column_slice(gamma.as_slice()),
        )
    }

    /// Forms Φ and Γ of the communication step `h` once, for the intervals of that length.
    pub fn prepare(&mut self, h: f64) {
        if self.step.as_ref().is_none_or(|(s, ..)| *s != h) && h > 0.0 {
            let (phi, gamma) = discretize(&self.a, &self.b, h);
            self.step = Some((
                h,
                SMatrix::from_column_slice(phi.as_slice()),
                SMatrix::from_column_slice(gamma.as_slice()),
            ));
        }
    }

    /// The state after `segments` (each a duration and the excitation held over it) from
    /// the state `x`, the deviations taken about the equilibrium `(x_op, u_op)`.
    pub fn predict(
        &self,
        x: &[f64; N],
        (x_op, u_op): (&[f64; N], &[f64; M]),
        segments: impl Iterator<Item = (f64, [f64; M])>,
    ) -> [f64; N] {
        let mut z = SVector::from(*x) - SVector::from(*x_op);
        for (dt, u) in segments {
            if dt <= 0.0 {
                continue;
            }
            let (phi, gamma) = self.sampled(dt);
            let v = SVector::from(u) - SVector::from(*u_op);
            z = phi * z + gamma * v;
        }
        (z + SVector::from(*x_op)).into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::lqr::{InputWeights, Strategy, design};
    use crate::params::Params;

    #[test]
    fn the_prediction_is_the_linear_models_solution() {
        // Against an independent solution of the linear model: RK4 with a 1 µs step.
        let p = Params::default();
        let d = design::<8, 2>(&p, 0.0, Strategy::FullState, InputWeights::default()).unwrap();
        let lin = &d.linearization;
        let mut predictor = Predictor::new(lin);
        predictor.prepare(0.001);
        let mut x = lin.x;
        x[0] += 0.05;
        x[2] += 10.0;
        let segments: Vec<(f64, [f64; 2])> = (0..30)
            .map(|k| (0.001, [lin.u[0] + 0.01 * (k as f64).sin(), 0.02]))
            .chain(std::iter::once((0.0004, [0.1, 0.0])))
            .collect();
        let predicted = predictor.predict(&x, (&lin.x, &lin.u), segments.iter().copied());
        let mut z = SVector::from(x) - SVector::from(lin.x);
        for (dt, u) in &segments {
            let v = SVector::from(*u) - SVector::from(lin.u);
            let f = |z: &SVector<f64, 8>| lin.a * z + lin.b * v;
            let steps = (dt / 1e-6).round() as usize;
            let h = dt / steps as f64;
            for _ in 0..steps {
                let k1 = f(&z);
                let k2 = f(&(z + k1 * (h / 2.0)));
                let k3 = f(&(z + k2 * (h / 2.0)));
                let k4 = f(&(z + k3 * h));
                z += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
            }
        }
        let expected = z + SVector::from(lin.x);
        for k in 0..8 {
            let scale = crate::control::lqr::nominal::<8, 2>(&p)[k];
            assert!(
                (predicted[k] - expected[k]).abs() < 1e-9 * scale,
                "state {k}: {} vs {}",
                predicted[k],
                expected[k]
            );
        }
    }
}
