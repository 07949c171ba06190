//! Selberg's empirical formula for the flutter speed of a flat-plate-like
//! section, a sanity check (docs/method.md §7):
//! U_f ≈ 3.72·f_α·B·√( m·r·(1 − (f_h/f_α)²) / (ρB³) ), r = √(I/m),
//! with B the full deck width.

/// Selberg's flutter speed in m/s; None when f_h ≥ f_α (formula not valid).
pub fn flutter_speed(
    b: f64,
    rho: f64,
    mass: f64,
    inertia: f64,
    f_heave: f64,
    f_torsion: f64,
) -> Option<f64> {
    let ratio = f_heave / f_torsion;
    if ratio >= 1.0 {
        return None;
    }
    let r = (inertia / mass).sqrt();
    Some(3.72 * f_torsion * b * (mass * r * (1.0 - ratio * ratio) / (rho * b.powi(3))).sqrt())
}
