//! Generalized masses from masses per length along the deck: the trapezoid
//! rule over the stations, which is what lumping half of each interval's
//! load at its ends amounts to (Namini et al. 1992, Fig. 2; docs/method.md §2).

/// Trapezoid weights of the stations: w_k = (x_{k+1} − x_{k−1})/2 at
/// interior points, half the first or last interval at the ends.
pub fn trapezoid_weights(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|k| {
            let left = if k > 0 { x[k] - x[k - 1] } else { 0.0 };
            let right = if k + 1 < n { x[k + 1] - x[k] } else { 0.0 };
            0.5 * (left + right)
        })
        .collect()
}

/// Mg = ∫ m (h² + p²) + I α² dx of a mode with shape (h, p, α) at the
/// stations, by the trapezoid rule with `weights`
/// ([`trapezoid_weights`]); `mass` and `inertia` are per length at the
/// stations.
pub fn generalized_mass(weights: &[f64], mass: &[f64], inertia: &[f64], shape: &[[f64; 3]]) -> f64 {
    (0..weights.len())
        .map(|k| {
            weights[k]
                * (mass[k] * (shape[k][0].powi(2) + shape[k][1].powi(2))
                    + inertia[k] * shape[k][2].powi(2))
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_sum_to_the_length_and_integrate_a_uniform_mode() {
        let x = [0.0, 1.0, 3.0, 6.0];
        let w = trapezoid_weights(&x);
        assert_eq!(w, vec![0.5, 1.5, 2.5, 1.5]);
        // a uniform heave of 2 m on 3 kg/m over 6 m: 3·2²·6
        let shape = [[2.0, 0.0, 0.0]; 4];
        let g = generalized_mass(&w, &[3.0; 4], &[7.0; 4], &shape);
        assert_eq!(g, 72.0);
        // a uniform twist of 0.5 rad with 8 kg·m²/m: 8·0.25·6
        let shape = [[0.0, 0.0, 0.5]; 4];
        assert_eq!(generalized_mass(&w, &[3.0; 4], &[8.0; 4], &shape), 12.0);
    }
}
