//! Integral action (LQI): the angle error's integral ξ = ∫(θ − θr) dt as one more state.
//!
//! The augmented model ż = A z + B v, ξ̇ = e₁ᵀ z (z = x − xn, v = u − un) is
//! [[A, 0], [e₁ᵀ, 0]], [[B], [0]]; its LQR under Q_aug = diag(Q, q_ξ) and R gives
//! [K, Kξ] with u = un − K z − Kξ ξ. The weight q_ξ = w · Q(1,1) takes the strategy's own
//! angle weight as its scale (w in 1/s²), so that one w means the same for every strategy:
//! a step in θ costs w times as much after 1 s of its integral as the step itself.

use super::linearize::{InputMatrix, StateMatrix};
use super::lqr::{DesignError, Gain, InputWeights, input_weight};
use super::riccati::solve_care;
use nalgebra::DMatrix;

/// The LQI gains [K, Kξ] of (A, B) under Q, the input weights and the relative integral
/// weight `w`, with the largest real part of the augmented closed loop's eigenvalues.
pub fn integral_gains<const N: usize, const M: usize>(
    a: &StateMatrix<N>,
    b: &InputMatrix<N, M>,
    q: &StateMatrix<N>,
    weights: InputWeights<M>,
    w: f64,
) -> Result<(Gain<N, M>, [f64; M], f64), DesignError> {
    let angle_weight = q[(0, 0)];
    let q_xi = w * angle_weight;
    if !(q_xi.is_finite() && q_xi > 0.0) {
        return Err(DesignError::IntegralWeight(w));
    }
    let r = input_weight(weights)?;
    let n = N + 1;
    let mut a_aug = DMatrix::zeros(n, n);
    a_aug.view_mut((0, 0), (N, N)).copy_from(a);
    a_aug[(N, 0)] = 1.0;
    let mut b_aug = DMatrix::zeros(n, M);
    b_aug.view_mut((0, 0), (N, M)).copy_from(b);
    let mut q_aug = DMatrix::zeros(n, n);
    q_aug.view_mut((0, 0), (N, N)).copy_from(q);
    q_aug[(N, N)] = q_xi;
    let solution = solve_care(&a_aug, &b_aug, &q_aug, &r)?;
    let gain = Gain::<N, M>::from_fn(|i, k| solution.gain[(i, k)]);
    let integral: [f64; M] = std::array::from_fn(|i| solution.gain[(i, N)]);
    Ok((gain, integral, solution.closed_loop_abscissa))
}

#[cfg(test)]
mod tests {
    use crate::control::lqr::{InputWeights, Strategy, design, design_with};
    use crate::params::Params;
    use nalgebra::{DMatrix, SMatrix};

    #[test]
    fn the_augmented_loop_is_stable_and_the_integral_gain_opposes_the_error() {
        let p = Params::default();
        for strategy in Strategy::ALL {
            let d = design_with::<8, 2>(&p, 0.0, strategy, InputWeights::default(), Some(10.0))
                .unwrap();
            assert!(d.closed_loop_abscissa < 0.0, "{strategy:?}");
            // θ above θr (extension) is corrected by the biceps (flexor): Kξ1 < 0 raises u1.
            assert!(
                d.integral_gain[0] < 0.0,
                "{strategy:?}: {:?}",
                d.integral_gain
            );
            // The eigenvalues of the augmented A − BK, formed here independently.
            let lin = &d.linearization;
            let mut closed = DMatrix::zeros(9, 9);
            let bk = lin.b * d.gain;
            for i in 0..8 {
                for k in 0..8 {
                    closed[(i, k)] = lin.a[(i, k)] - bk[(i, k)];
                }
                for j in 0..2 {
                    closed[(i, 8)] -= lin.b[(i, j)] * d.integral_gain[j];
                }
            }
            closed[(8, 0)] = 1.0;
            let abscissa = closed
                .complex_eigenvalues()
                .iter()
                .fold(f64::NEG_INFINITY, |m, l| m.max(l.re));
            assert!(
                (abscissa - d.closed_loop_abscissa).abs() < 1e-6 * abscissa.abs(),
                "{abscissa} vs {}",
                d.closed_loop_abscissa
            );
        }
    }

    #[test]
    fn a_vanishing_integral_weight_gives_back_the_lqr_gain() {
        let p = Params::default();
        let plain = design::<8, 2>(&p, 0.0, Strategy::FullState, InputWeights::default()).unwrap();
        let lqi = design_with::<8, 2>(
            &p,
            0.0,
            Strategy::FullState,
            InputWeights::default(),
            Some(1e-12),
        )
        .unwrap();
        let difference: SMatrix<f64, 2, 8> = lqi.gain - plain.gain;
        assert!(difference.norm() < 1e-5 * plain.gain.norm(), "{difference}");
    }

    #[test]
    fn a_bad_integral_weight_is_named() {
        let p = Params::default();
        for w in [0.0, -1.0, f64::NAN] {
            let err = design_with::<8, 2>(
                &p,
                0.0,
                Strategy::JointPosition,
                InputWeights::default(),
                Some(w),
            )
            .unwrap_err();
            assert!(err.to_string().contains("integral_weight"), "{err}");
        }
    }
}
