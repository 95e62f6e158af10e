//! Numbers the thesis prints, kept to check the model and its analyses against; the model
//! never uses them. Where the OCR lost a sign, it is restored as `shared/spec/model.md`
//! gives it.

/// The linearisation (7.1) as printed (force–velocity state order).
#[rustfmt::skip]
pub const STATE_MATRIX: [[f64; 8]; 8] = [
    [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [730.61, -7.153, -0.4934, 0.1942, 0.0, 0.0, 0.0, 0.0],
    [0.0, 6888.09, 0.0, 0.0, -173242.99, 0.0, 0.0, 0.0],
    [0.0, -2112.68, 0.0, 0.0, 0.0, -203274.94, 0.0, 0.0],
    [1305.93, 0.0, 2.4911, 0.0, -514.82, 0.0, -3995.87, 0.0],
    [-1461.59, 0.0, 0.0, 3.493, 0.0, -420.17, 0.0, -5990.77],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -20.463, 0.0],
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -20.0],
];

/// The input matrix (7.5) as printed: B(7,1) = B(8,2) = 1/τ = 100 (simulation.m), all else 0.
pub const INPUT_GAIN: f64 = 100.0;

/// The eigenvalues printed under (7.1), (re, im), in the printed order λ1…λ8.
pub const EIGENVALUES: [(f64, f64); 8] = [
    (27.305833945171, 0.0),
    (-39.049990376535, 0.0),
    (-209.938134589428, 816.289551012281),
    (-209.938134589428, -816.289551012281),
    (-255.259918027473, 606.541414990671),
    (-255.259918027473, -606.541414990671),
    (-20.462915557642, 0.0),
    (-20.0, 0.0),
];

/// simulation.m's nominal point (printed to fewer digits in (6.31)): tendon forces Ft1, Ft2
/// in N, biceps activation a1 and excitation u1; every other state and u2 are zero.
pub const NOMINAL_TENDON_FORCE: [f64; 2] = [48.81338308368773, 0.00579507754982];
pub const NOMINAL_ACTIVATION: f64 = 0.0282777126953;
pub const NOMINAL_EXCITATION: f64 = 0.0057864447052;

/// The "accurate" initial fibre lengths of Section 5.1 (both tendons at slack length, θ = 0),
/// in m.
pub const ACCURATE_FIBER_LENGTH: [f64; 2] = [0.1248828696, 0.110530630185];
/// The "inaccurate" initial fibre lengths (5.8), in m.
pub const INACCURATE_FIBER_LENGTH: [f64; 2] = [0.12, 0.11];

/// Matlab ode45 CPU times on a Macintosh G3 (Section 5.1), Full model, passive, 3 s: from
/// the accurate and from the inaccurate initial fibre lengths, in s.
pub const MATLAB_SECONDS: [f64; 2] = [11.2, 45.1];

/// The state matrix as an nalgebra matrix.
pub fn state_matrix() -> nalgebra::SMatrix<f64, 8, 8> {
    nalgebra::SMatrix::from_fn(|i, k| STATE_MATRIX[i][k])
}

/// The input matrix as an nalgebra matrix.
pub fn input_matrix() -> nalgebra::SMatrix<f64, 8, 2> {
    let mut b = nalgebra::SMatrix::zeros();
    b[(6, 0)] = INPUT_GAIN;
    b[(7, 1)] = INPUT_GAIN;
    b
}
