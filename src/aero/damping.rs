//! Which velocity the self-excited damping forces act on: the two in-wind
//! definitions of a mode's frequency and damping (docs/method.md §3).

/// The velocity that multiplies the aerodynamic damping matrix Agd in the
/// flutter matrix of eq. 15, F(p) = Mg (U/B)² p² + Dg (U/B) p + Kg − ½ρU² (Ags(K) + c(p) Agd(K)),
/// K = Im p:
///
/// - `Harmonic` (the paper, eqs. 13-14): c = iK/B, the damping forces of
///   undamped harmonic motion at the response frequency;
/// - `Complex`: c = p/B, the damping forces act on the velocity μ·ξ of the
///   decaying (or growing) motion ξ = R exp(μt), μ = pU/B (the complex
///   root; ζ = −Re μ/|μ|, f = |Im μ|/2π as the IABSE TG3.1 benchmark
///   states its in-wind values).
///
/// The two agree where Re p = 0, so every flutter point (δ = 0) is the same;
/// they differ away from it, most for heavily damped modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AeroDamping {
    #[default]
    Harmonic,
    Complex,
}

impl AeroDamping {
    /// The case format's name (`aerodynamic_damping`).
    pub fn as_str(self) -> &'static str {
        match self {
            AeroDamping::Harmonic => "harmonic",
            AeroDamping::Complex => "complex",
        }
    }

    /// From the case format's name.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "harmonic" => Some(AeroDamping::Harmonic),
            "complex" => Some(AeroDamping::Complex),
            _ => None,
        }
    }

    /// Re c(p)·B: the real part that `Complex` adds to the factor of Agd
    /// (its imaginary part K = Im p is the same in both).
    #[inline(always)]
    pub fn real_part(self, p: num_complex::Complex64) -> f64 {
        match self {
            AeroDamping::Harmonic => 0.0,
            AeroDamping::Complex => p.re,
        }
    }
}
