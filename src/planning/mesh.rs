//! Collocation meshes: node positions as fractions of the duration, uniform or refined where
//! the local error estimate is largest (Betts 2010, §4.7, in its simplest form: bisection).

/// The node fractions of a uniform mesh of `intervals`.
pub fn uniform(intervals: usize) -> Vec<f64> {
    (0..=intervals)
        .map(|k| k as f64 / intervals as f64)
        .collect()
}

/// Every interval of `mesh` bisected: the mesh doubled.
pub fn doubled(mesh: &[f64]) -> Vec<f64> {
    bisected(mesh, |_| true)
}

/// `mesh` with each interval whose error in `errors` reaches `fraction` of the largest
/// bisected.
pub fn refined(mesh: &[f64], errors: &[f64], fraction: f64) -> Vec<f64> {
    let largest = errors.iter().fold(0.0f64, |m, &e| m.max(e));
    bisected(mesh, |k| largest > 0.0 && errors[k] >= fraction * largest)
}

fn bisected(mesh: &[f64], split: impl Fn(usize) -> bool) -> Vec<f64> {
    let mut out = vec![mesh[0]];
    for k in 0..mesh.len() - 1 {
        if split(k) {
            out.push(0.5 * (mesh[k] + mesh[k + 1]));
        }
        out.push(mesh[k + 1]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refinement_bisects_the_intervals_with_the_largest_errors() {
        let mesh = uniform(4);
        assert_eq!(mesh, vec![0.0, 0.25, 0.5, 0.75, 1.0]);
        assert_eq!(doubled(&mesh).len(), 9);
        let errors = [1e-3, 2e-5, 4e-4, 1e-9];
        assert_eq!(
            refined(&mesh, &errors, 0.3),
            vec![0.0, 0.125, 0.25, 0.5, 0.625, 0.75, 1.0]
        );
        assert_eq!(refined(&mesh, &[0.0; 4], 0.3), mesh);
    }
}
