//! Element matrices of a two-node line element with cubic Hermite
//! interpolation (w, w′ at each end): the deck as an Euler-Bernoulli beam, a
//! cable as a string under tension, their consistent masses, the load vector
//! of a uniform load and springs that vary along the element.
//!
//! Standard matrices (e.g. Przemieniecki 1968, *Theory of Matrix Structural
//! Analysis*, ch. 5 and 15; Cook et al. 2002, *Concepts and Applications of
//! Finite Element Analysis*, §16.3): element length h, degrees of freedom
//! `[w₁, w′₁, w₂, w′₂]`.

/// A 4 × 4 element matrix.
pub type Mat4 = [[f64; 4]; 4];

/// Bending stiffness ∫ EI N″N″ᵀ dx of a beam element with constant `ei`.
pub fn bending(ei: f64, h: f64) -> Mat4 {
    let c = ei / (h * h * h);
    let (h2, h1) = (h * h, h);
    scale(
        c,
        [
            [12.0, 6.0 * h1, -12.0, 6.0 * h1],
            [6.0 * h1, 4.0 * h2, -6.0 * h1, 2.0 * h2],
            [-12.0, -6.0 * h1, 12.0, -6.0 * h1],
            [6.0 * h1, 2.0 * h2, -6.0 * h1, 4.0 * h2],
        ],
    )
}

/// Geometric (string) stiffness ∫ T N′N′ᵀ dx under a constant tension `t`;
/// also St Venant torsion with `t` = GJ.
pub fn geometric(t: f64, h: f64) -> Mat4 {
    let c = t / (30.0 * h);
    let h2 = h * h;
    scale(
        c,
        [
            [36.0, 3.0 * h, -36.0, 3.0 * h],
            [3.0 * h, 4.0 * h2, -3.0 * h, -h2],
            [-36.0, -3.0 * h, 36.0, -3.0 * h],
            [3.0 * h, -h2, -3.0 * h, 4.0 * h2],
        ],
    )
}

/// Consistent mass ∫ μ N Nᵀ dx with a constant mass per length `mu`.
pub fn mass(mu: f64, h: f64) -> Mat4 {
    let c = mu * h / 420.0;
    let h2 = h * h;
    scale(
        c,
        [
            [156.0, 22.0 * h, 54.0, -13.0 * h],
            [22.0 * h, 4.0 * h2, 13.0 * h, -3.0 * h2],
            [54.0, 13.0 * h, 156.0, -22.0 * h],
            [-13.0 * h, -3.0 * h2, -22.0 * h, 4.0 * h2],
        ],
    )
}

/// ∫ N dx: the element's share of ∫ w dx (the load vector of a unit
/// uniform load).
pub fn integral(h: f64) -> [f64; 4] {
    [0.5 * h, h * h / 12.0, 0.5 * h, -h * h / 12.0]
}

/// Hermite shape functions at ξ = x/h ∈ [0, 1].
pub fn shape(xi: f64, h: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        1.0 - 3.0 * x2 + 2.0 * x3,
        h * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        h * (-x2 + x3),
    ]
}

/// Gauss-Legendre points and weights on [0, 1], 5 points: exact for
/// polynomials of degree 9, so for N Nᵀ (degree 6) times a spring stiffness
/// varying up to cubically along the element.
const GAUSS5: [(f64, f64); 5] = [
    (0.046_910_077_030_668, 0.118_463_442_528_094_5),
    (0.230_765_344_947_158_5, 0.239_314_335_249_683_2),
    (0.5, 0.284_444_444_444_444_4),
    (0.769_234_655_052_841_5, 0.239_314_335_249_683_2),
    (0.953_089_922_969_332, 0.118_463_442_528_094_5),
];

/// ∫ k(x) N Nᵀ dx for a distributed spring k(x) (N/m per m) over the element
/// from `x0` to `x0 + h`, by 5-point Gauss-Legendre quadrature.
pub fn spring(k: impl Fn(f64) -> f64, x0: f64, h: f64) -> Mat4 {
    let mut out = [[0.0; 4]; 4];
    for (xi, w) in GAUSS5 {
        let n = shape(xi, h);
        let kw = k(x0 + xi * h) * w * h;
        for (i, row) in out.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v += kw * n[i] * n[j];
            }
        }
    }
    out
}

/// ∫ f(x) dx over [a, b] by composite 5-point Gauss-Legendre on `parts`
/// equal parts.
pub fn quadrature(f: impl Fn(f64) -> f64, a: f64, b: f64, parts: usize) -> f64 {
    let h = (b - a) / parts as f64;
    (0..parts)
        .map(|e| {
            GAUSS5
                .iter()
                .map(|(xi, w)| w * f(a + (e as f64 + xi) * h))
                .sum::<f64>()
                * h
        })
        .sum()
}

fn scale(c: f64, m: Mat4) -> Mat4 {
    m.map(|row| row.map(|x| c * x))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spring_of_constant_stiffness_is_the_mass_matrix() {
        let (a, b) = (spring(|_| 3.0, 7.0, 2.5), mass(3.0, 2.5));
        for i in 0..4 {
            for j in 0..4 {
                assert!((a[i][j] - b[i][j]).abs() < 1e-12 * b[0][0]);
            }
        }
    }

    #[test]
    fn quadrature_integrates_a_polynomial() {
        let v = quadrature(|x| x.powi(4), 0.0, 2.0, 3);
        assert!((v - 32.0 / 5.0).abs() < 1e-12);
    }
}
