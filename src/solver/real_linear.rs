//! The real-linear model of the flutter determinant used by the pK-F
//! iteration ([`super::pkf`]), and its memory along a mode's curve.
//!
//! F(p) of eq. 15 depends on p also through K = Im p (the aerodynamic
//! matrices at K and the factor iK), so it is not an analytic function of p:
//! near a point F(p + δ) ≈ F(p) + a·δ + b·δ̄, with b = ∂F/∂p̄ = (i/2)·∂F/∂K
//! at fixed p. The complex secant of eq. 19 fits a alone and so converges
//! only linearly; with b as well, Newton and Broyden steps converge fast.

use num_complex::Complex64;

/// F(p + δ) ≈ F(p) + a·δ + b·δ̄.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jacobian {
    pub a: Complex64,
    pub b: Complex64,
}

impl Jacobian {
    /// The model of the paper's secant (eq. 19): a = ΔF/Δp, b = 0.
    pub fn secant(dp: Complex64, df: Complex64) -> Self {
        Jacobian {
            a: df / dp,
            b: Complex64::new(0.0, 0.0),
        }
    }

    /// The step δ with a·δ + b·δ̄ = −f (the 2×2 real Newton step), or None
    /// when the model is singular (|a| = |b|) or not finite.
    pub fn newton_step(&self, f: Complex64) -> Option<Complex64> {
        let den = self.a.norm_sqr() - self.b.norm_sqr();
        if den == 0.0 || !den.is_finite() {
            return None;
        }
        let step = (self.b * f.conj() - f * self.a.conj()) / den;
        step.is_finite().then_some(step)
    }

    /// Broyden's rank-one update for the step `dp` that changed F by `df`:
    /// afterwards a·dp + b·dp̄ = df (the secant condition), and the model is
    /// unchanged in the direction orthogonal to dp (in the real plane).
    pub fn update(&mut self, dp: Complex64, df: Complex64) {
        let r = df - (self.a * dp + self.b * dp.conj());
        let n2 = 2.0 * dp.norm_sqr();
        self.a += r * dp.conj() / n2;
        self.b += r * dp / n2;
    }
}

/// A converged root and the model of F there.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Root {
    u: f64,
    p: Complex64,
    jac: Jacobian,
}

/// The models at a mode's last two roots on its curve, oldest first.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RootMemory {
    roots: [Option<Root>; 2],
}

impl RootMemory {
    /// The model expected at speed `u`: extrapolated linearly in U from the
    /// last two roots when `u` lies beyond the last by at most two of their
    /// steps (the sweep's next speed), else the last root's; none at the
    /// last root's own speed.
    pub fn expected_at(&self, u: f64) -> Option<Jacobian> {
        match self.roots {
            // another solve at the last root's speed looks for another root
            [_, Some(r1)] if r1.u == u => None,
            [Some(r0), Some(r1)] => {
                let t = (u - r1.u) / (r1.u - r0.u);
                Some(if t > 0.0 && t <= 2.0 {
                    Jacobian {
                        a: r1.jac.a + (r1.jac.a - r0.jac.a) * t,
                        b: r1.jac.b + (r1.jac.b - r0.jac.b) * t,
                    }
                } else {
                    r1.jac
                })
            }
            [_, last] => last.map(|r| r.jac),
        }
    }

    /// Record a converged root. Another root at the same speed (a solve from
    /// other starting values) replaces the one before.
    pub fn remember(&mut self, u: f64, p: Complex64, jac: Jacobian) {
        if !matches!(self.roots[1], Some(r) if r.u == u) {
            self.roots[0] = self.roots[1];
        }
        self.roots[1] = Some(Root { u, p, jac });
    }

    /// The sweep kept root `p` at speed `u`: a remembered root at that speed
    /// that is another one (a root the sweep gave to another mode) is
    /// forgotten, so that the models follow the mode's own curve.
    pub fn keep(&mut self, u: f64, p: Complex64) {
        let mine = |r: Option<Root>| r.filter(|r| r.u != u || r.p == p);
        self.roots = match (mine(self.roots[0]), mine(self.roots[1])) {
            (r0, Some(r1)) => [r0, Some(r1)],
            (r0, None) => [None, r0],
        };
    }

    pub fn forget(&mut self) {
        self.roots = [None, None];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    #[test]
    fn newton_step_solves_the_real_linear_model() {
        let j = Jacobian {
            a: c(2.0, 1.0),
            b: c(0.3, -0.4),
        };
        let f = c(0.7, -1.1);
        let d = j.newton_step(f).unwrap();
        let r = f + j.a * d + j.b * d.conj();
        assert!(r.norm() < 1e-15, "{r}");
        // |a| = |b|: the real 2×2 map is singular
        let s = Jacobian {
            a: c(1.0, 0.0),
            b: c(0.0, 1.0),
        };
        assert_eq!(s.newton_step(f), None);
    }

    #[test]
    fn broyden_update_meets_the_secant_condition_and_recovers_an_affine_map() {
        // F(p) = f0 + a p + b p̄ exactly: two updates along independent
        // directions recover a and b
        let (a, b, f0) = (c(1.5, -0.5), c(0.2, 0.6), c(0.1, 0.2));
        let f = |p: Complex64| f0 + a * p + b * p.conj();
        let mut j = Jacobian::secant(c(1.0, 0.0), f(c(1.0, 0.0)) - f(c(0.0, 0.0)));
        for dp in [c(0.0, 1.0), c(0.3, 0.2)] {
            let p0 = c(0.4, 0.1);
            j.update(dp, f(p0 + dp) - f(p0));
            let r = f(p0 + dp) - f(p0) - (j.a * dp + j.b * dp.conj());
            assert!(r.norm() < 1e-14);
        }
        assert!(
            (j.a - a).norm() < 1e-12 && (j.b - b).norm() < 1e-12,
            "{j:?}"
        );
    }

    #[test]
    fn memory_extrapolates_along_the_curve_and_forgets_roots_given_away() {
        let j = |x: f64| Jacobian {
            a: c(x, 0.0),
            b: c(0.0, x),
        };
        let mut m = RootMemory::default();
        assert_eq!(m.expected_at(1.0), None);
        m.remember(1.0, c(0.0, 1.0), j(1.0));
        assert_eq!(m.expected_at(1.0), None);
        assert_eq!(m.expected_at(2.0), Some(j(1.0)));
        m.remember(2.0, c(0.0, 0.9), j(2.0));
        assert_eq!(m.expected_at(3.0), Some(j(3.0)));
        // far away or backwards: the last model as it is
        assert_eq!(m.expected_at(9.0), Some(j(2.0)));
        assert_eq!(m.expected_at(1.5), Some(j(2.0)));
        // a second root at speed 3 replaces the first; the sweep keeps the
        // first one, given to this mode: the other is forgotten
        m.remember(3.0, c(0.0, 0.8), j(5.0));
        m.remember(3.0, c(0.1, 0.8), j(7.0));
        assert_eq!(m.expected_at(3.0), None);
        assert_eq!(m.expected_at(30.0), Some(j(7.0)));
        m.keep(3.0, c(0.0, 0.8));
        assert_eq!(m.expected_at(3.5), Some(j(2.0)));
        m.keep(2.0, c(0.0, 0.9));
        assert_eq!(m.expected_at(3.5), Some(j(2.0)));
        m.forget();
        assert_eq!(m.expected_at(3.5), None);
    }
}
