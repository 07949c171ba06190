//! The polynomial through a few points, evaluated where it is needed: the
//! extrapolation of a mode's curve to the next speed ([`super::guesses`],
//! [`super::across_knot`]).

use num_complex::Complex64;

/// The value at `x` of the polynomial through the n nodes (xᵢ, yᵢ) =
/// `node(i)`, in Lagrange's form: Σ yᵢ Π_{j≠i} (x − xⱼ)/(xᵢ − xⱼ).
pub(super) fn polynomial_at(
    x: f64,
    n: usize,
    node: impl Fn(usize) -> (f64, Complex64),
) -> Complex64 {
    let mut y = Complex64::new(0.0, 0.0);
    for i in 0..n {
        let (xi, yi) = node(i);
        let mut w = 1.0;
        for j in (0..n).filter(|&j| j != i) {
            w *= (x - node(j).0) / (xi - node(j).0);
        }
        y += yi * w;
    }
    y
}
