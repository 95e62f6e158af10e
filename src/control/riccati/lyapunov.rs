//! The Lyapunov equation AᵀX + XA + Q = 0 by the method of Bartels & Stewart (1972): with
//! the real Schur form A = UTUᵀ (U orthogonal, T upper quasi-triangular with 1 × 1 and
//! 2 × 2 diagonal blocks), Y = UᵀXU solves TᵀY + YT = −UᵀQU, a triangular system solved
//! block by block: O(n³) for the Schur form and for each right-hand side.

use super::{QR_SWEEPS_PER_DIM, RiccatiError};
use nalgebra::{DMatrix, Dyn, Schur};

/// nalgebra's real Schur form of `x`. Its QR iteration deflates a subdiagonal entry once
/// it is below ε(|tᵢᵢ| + |tⱼⱼ|); on some graded matrices rounding keeps one just above that
/// and the iteration runs out (seen on a 20-state closed loop near cheap control, which
/// more iterations did not help). Then the threshold is relaxed to 8ε and 64ε: a backward
/// error of that size, where the QR algorithm's own is a modest multiple of ε anyway.
pub(super) fn real_schur(x: &DMatrix<f64>) -> Option<Schur<f64, Dyn>> {
    let sweeps = QR_SWEEPS_PER_DIM * x.nrows();
    [1.0, 8.0, 64.0]
        .into_iter()
        .find_map(|factor| Schur::try_new(x.clone(), factor * f64::EPSILON, sweeps))
}

/// A factored Lyapunov operator X ↦ AᵀX + XA, to solve for one or more right-hand sides.
pub(super) struct SchurLyapunov {
    a: DMatrix<f64>,
    u: DMatrix<f64>,
    t: DMatrix<f64>,
    /// The diagonal blocks of T: first row and size (1 or 2).
    blocks: Vec<(usize, usize)>,
}

impl SchurLyapunov {
    /// The real Schur form of `a`.
    pub(super) fn new(a: &DMatrix<f64>) -> Result<Self, RiccatiError> {
        let (u, t) = real_schur(a)
            .ok_or(RiccatiError::Decomposition(
                "real Schur form of the Lyapunov equation's matrix",
            ))?
            .unpack();
        let blocks = diagonal_blocks(&t).ok_or(RiccatiError::Decomposition(
            "real Schur form of the Lyapunov equation's matrix (not quasi-triangular)",
        ))?;
        Ok(Self {
            a: a.clone(),
            u,
            t,
            blocks,
        })
    }

    /// X with AᵀX + XA + Q = 0, after one step of iterative refinement with the residual;
    /// None if the equation is singular (λᵢ + λⱼ = 0 for eigenvalues of A) or overflows.
    pub(super) fn solve(&self, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let mut x = self.solve_once(q)?;
        x += self.solve_once(&(self.a.tr_mul(&x) + &x * &self.a + q))?;
        x.iter().all(|v| v.is_finite()).then_some(x)
    }

    fn solve_once(&self, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let c = -(self.u.tr_mul(q) * &self.u);
        let y = self.triangular(c)?;
        Some(&self.u * y * self.u.transpose())
    }

    /// Y with TᵀY + YT = C, block (I, J) from
    /// T_IIᵀY_IJ + Y_IJT_JJ = C_IJ − Σ_{K<I} T_KIᵀY_KJ − Σ_{K<J} Y_IKT_KJ,
    /// column block by column block, each from the top: every Y on the right is known.
    fn triangular(&self, c: DMatrix<f64>) -> Option<DMatrix<f64>> {
        let t = &self.t;
        let mut y = c;
        for &(j0, q) in &self.blocks {
            for &(i0, p) in &self.blocks {
                let mut rhs = [[0.0; 2]; 2];
                for (a, row) in rhs.iter_mut().enumerate().take(p) {
                    for (b, entry) in row.iter_mut().enumerate().take(q) {
                        let (i, j) = (i0 + a, j0 + b);
                        let above: f64 = (0..i0).map(|k| t[(k, i)] * y[(k, j)]).sum();
                        let left: f64 = (0..j0).map(|k| y[(i, k)] * t[(k, j)]).sum();
                        *entry = y[(i, j)] - above - left;
                    }
                }
                let block = small_sylvester(
                    |a, b| t[(i0 + a, i0 + b)],
                    |a, b| t[(j0 + a, j0 + b)],
                    p,
                    q,
                    rhs,
                )?;
                for (a, row) in block.iter().enumerate().take(p) {
                    for (b, value) in row.iter().enumerate().take(q) {
                        y[(i0 + a, j0 + b)] = *value;
                    }
                }
            }
        }
        Some(y)
    }
}

/// The diagonal blocks of the quasi-triangular `t`: a non-zero subdiagonal entry starts a
/// 2 × 2 block. None if two follow each other (not a Schur form).
fn diagonal_blocks(t: &DMatrix<f64>) -> Option<Vec<(usize, usize)>> {
    let n = t.nrows();
    let mut blocks = Vec::with_capacity(n);
    let mut i = 0;
    while i < n {
        let size = if i + 1 < n && t[(i + 1, i)] != 0.0 {
            2
        } else {
            1
        };
        if size == 2 && i + 2 < n && t[(i + 2, i + 1)] != 0.0 {
            return None;
        }
        blocks.push((i, size));
        i += size;
    }
    Some(blocks)
}

/// Z (p × q, p, q ≤ 2) with SᵀZ + ZR = F, S = s(·,·) p × p and R = r(·,·) q × q: the
/// Kronecker form (I ⊗ Sᵀ + Rᵀ ⊗ I) vec Z = vec F of at most 4 unknowns, by Gaussian
/// elimination with complete pivoting (as LAPACK's dlasy2). None if singular.
fn small_sylvester(
    s: impl Fn(usize, usize) -> f64,
    r: impl Fn(usize, usize) -> f64,
    p: usize,
    q: usize,
    f: [[f64; 2]; 2],
) -> Option<[[f64; 2]; 2]> {
    let size = p * q;
    let mut k = [[0.0; 4]; 4];
    let mut rhs = [0.0; 4];
    // Unknown z[a][b] is number a + p·b (column-major vec).
    for b in 0..q {
        for a in 0..p {
            let row = a + p * b;
            rhs[row] = f[a][b];
            for l in 0..p {
                k[row][l + p * b] += s(l, a);
            }
            for l in 0..q {
                k[row][a + p * l] += r(l, b);
            }
        }
    }
    let mut order = [0, 1, 2, 3];
    for step in 0..size {
        let (mut best, mut pivot_row, mut pivot_col) = (0.0, step, step);
        for (i, row) in k.iter().enumerate().take(size).skip(step) {
            for (j, value) in row.iter().enumerate().take(size).skip(step) {
                if value.abs() > best {
                    (best, pivot_row, pivot_col) = (value.abs(), i, j);
                }
            }
        }
        if best == 0.0 {
            return None;
        }
        k.swap(step, pivot_row);
        rhs.swap(step, pivot_row);
        for row in k.iter_mut() {
            row.swap(step, pivot_col);
        }
        order.swap(step, pivot_col);
        let (pivot, below) = k.split_at_mut(step + 1);
        let pivot = &pivot[step];
        for (i, row) in below.iter_mut().enumerate().take(size - step - 1) {
            let factor = row[step] / pivot[step];
            for (entry, p) in row.iter_mut().zip(pivot).take(size).skip(step) {
                *entry -= factor * p;
            }
            rhs[step + 1 + i] -= factor * rhs[step];
        }
    }
    let mut solution = [0.0; 4];
    for i in (0..size).rev() {
        let known: f64 = (i + 1..size).map(|j| k[i][j] * solution[j]).sum();
        solution[i] = (rhs[i] - known) / k[i][i];
    }
    let mut z = [[0.0; 2]; 2];
    for (position, &unknown) in order.iter().enumerate().take(size) {
        z[unknown % p][unknown / p] = solution[position];
    }
    Some(z)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn residual(a: &DMatrix<f64>, x: &DMatrix<f64>, q: &DMatrix<f64>) -> f64 {
        let scale = 2.0 * a.abs().tr_mul(&x.abs()).norm() + q.norm();
        (a.tr_mul(x) + x * a + q).norm() / scale
    }

    #[test]
    fn small_sylvester_solves_every_block_shape() {
        let s = [[-3.0, 2.0], [-5.0, -1.0]];
        let r = [[-2.0, 0.5], [-4.0, -2.5]];
        let f = [[1.0, -2.0], [3.0, 0.25]];
        for (p, q) in [(1, 1), (1, 2), (2, 1), (2, 2)] {
            let z = small_sylvester(|a, b| s[a][b], |a, b| r[a][b], p, q, f).expect("regular");
            for a in 0..p {
                for b in 0..q {
                    let stz: f64 = (0..p).map(|l| s[l][a] * z[l][b]).sum();
                    let zr: f64 = (0..q).map(|l| z[a][l] * r[l][b]).sum();
                    assert!((stz + zr - f[a][b]).abs() <= 1e-14, "{p}×{q}: {z:?}");
                }
            }
        }
        // Sᵀ and −R share the eigenvalue 1: singular.
        let singular = small_sylvester(|_, _| 1.0, |_, _| -1.0, 1, 1, f);
        assert_eq!(singular, None);
    }

    #[test]
    fn complex_pairs_and_real_eigenvalues_mixed() {
        // Eigenvalues −1 ± 5i, −2, −0.5 ± 0.1i, −7 in coordinates rotated by an orthogonal
        // (Householder) matrix, so the Schur form has two 2 × 2 blocks among 1 × 1 ones.
        let n = 6;
        let mut blocks = DMatrix::zeros(n, n);
        blocks[(0, 0)] = -1.0;
        blocks[(0, 1)] = 5.0;
        blocks[(1, 0)] = -5.0;
        blocks[(1, 1)] = -1.0;
        blocks[(2, 2)] = -2.0;
        blocks[(3, 3)] = -0.5;
        blocks[(3, 4)] = 0.1;
        blocks[(4, 3)] = -0.1;
        blocks[(4, 4)] = -0.5;
        blocks[(5, 5)] = -7.0;
        for i in 0..n {
            for j in i + 1..n {
                if blocks[(i, j)] == 0.0 {
                    blocks[(i, j)] = 0.3 * (i + 2 * j) as f64 - 1.0;
                }
            }
        }
        let v = DMatrix::from_fn(n, 1, |i, _| 1.0 + i as f64);
        let h = DMatrix::identity(n, n) - &v * v.transpose() * (2.0 / v.norm_squared());
        let a = &h * blocks * &h;
        let q = DMatrix::from_fn(n, n, |i, j| 1.0 / (1.0 + i as f64 + j as f64));
        let solver = SchurLyapunov::new(&a).expect("Schur form");
        assert!(solver.blocks.iter().filter(|(_, size)| *size == 2).count() == 2);
        let x = solver.solve(&q).expect("regular");
        assert!(residual(&a, &x, &q) <= 1e-15, "{:e}", residual(&a, &x, &q));
        // The Hilbert matrix Q is positive definite and A is Hurwitz: X ≻ 0 and symmetric.
        assert!((&x - x.transpose()).norm() <= 1e-14 * x.norm());
        assert!(x.symmetric_eigenvalues().min() > 0.0);
    }

    #[test]
    fn not_a_schur_form_is_detected() {
        let t = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 3.0, 1.0, 1.0, 2.0, 0.0, 1.0, 1.0]);
        assert_eq!(diagonal_blocks(&t), None);
        let t = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 3.0, -1.0, 1.0, 2.0, 0.0, 0.0, 1.0]);
        assert_eq!(diagonal_blocks(&t), Some(vec![(0, 2), (2, 1)]));
    }
}
