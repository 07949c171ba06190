//! The exact, slow, independent flutter oracle of docs/method.md §7: the
//! reference the tests hold the pK-F sweep ([`super::pkf`], [`super::sweep`],
//! [`super::flutter`]) and the eigen solver ([`super::eigen`]) against.
//!
//! For harmonic motion ξ = x e^{iωt} at the flutter point, eq. 15 of Namini
//! et al. (1992) with p = iK (δ = 0, eq. 16) and ω = (U/B) K (eq. 17) reads
//!
//! ```text
//! det[ −ω² Mg + iω Dg + Kg − ½ρU² (Qs(K) + (iK/B) Qd(K)) ] = 0,   ω = UK/B,
//! ```
//!
//! with U and ω real. Dividing by U² and writing λ = 1/U, at fixed K this is
//! the quadratic eigenproblem
//!
//! ```text
//! (A0 λ² + A1 λ + A2) x = 0,   A0 = Kg,  A1 = (iK/B) Dg,
//!                              A2 = −(K/B)² Mg − ½ρ (Qs(K) + (iK/B) Qd(K)),
//! ```
//!
//! whose leading coefficient Kg is diagonal and invertible. A flutter point is
//! a K at which some eigenvalue λ is real and positive; then U = 1/λ and
//! ω = UK/B. The oracle sweeps K on a fine logarithmic grid, follows the 2m
//! eigenvalues from one grid point to the next by nearest-neighbour matching
//! (halving the step where the matching is ambiguous), detects sign changes
//! of Im λ on branches with Re λ > 0, and refines each by bisection in K to
//! about 1e-13 relative, re-matching the followed eigenvalue at every step.
//!
//! It shares no iteration with the pK-F sweep: no secant, no prorating, no
//! stepping in U, no iteration on K = Im p. It is slow, by design: the cost
//! is (grid points + bisection steps) × one 2m×2m eigenvalue problem, i.e.
//! it grows like grid size × (2m)³. Use it in tests, not in production runs.
//!
//! For a single mode Im λ ≈ (K/B)(½ρU Qd_ii − Dg)/(2 Kg λ): negative when the
//! mode is damped, positive when it is not. Im λ also crosses zero where a
//! mode re-stabilises at a higher speed, so [`flutter_points`] lists every
//! crossing and [`lowest`] the one at the lowest speed in range.

use super::qep::quadratic_eigenvalues;
use crate::aero::system::{AeroMatrices, FlutterSystem};
use num_complex::Complex64;

/// A speed at which the structure oscillates harmonically (δ = 0, eq. 16).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OraclePoint {
    /// Wind speed U in m/s.
    pub velocity: f64,
    /// Response frequency ω/2π in Hz, ω = UK/B (eq. 17).
    pub frequency_hz: f64,
    /// Reduced frequency K = Bω/U.
    pub k: f64,
}

/// Resolution of the oracle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Grid points per decade of K (before adaptive halving).
    pub points_per_decade: usize,
    /// Bisection stops when the K bracket is below `k_tol`·K.
    pub k_tol: f64,
    /// The grid covers ω from `omega_low`·ω_min to `omega_high`·ω_max, with
    /// ω_min, ω_max the lowest and highest natural frequencies (rad/s).
    pub omega_low: f64,
    pub omega_high: f64,
    /// Maximum number of halvings of one grid step when matching is ambiguous.
    pub max_halvings: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            points_per_decade: 400,
            k_tol: 1e-13,
            omega_low: 0.05,
            omega_high: 3.0,
            max_halvings: 30,
        }
    }
}

/// Every harmonic crossing (δ = 0) with U in [`u_min`, `u_max`], sorted by
/// velocity, with the default [`Options`].
pub fn flutter_points(sys: &FlutterSystem, u_min: f64, u_max: f64) -> Vec<OraclePoint> {
    flutter_points_with(sys, u_min, u_max, &Options::default())
}

/// The crossing at the lowest speed in [`u_min`, `u_max`] (onset of flutter,
/// unless the system is already unstable at `u_min`, in which case it may be
/// a re-stabilisation).
pub fn lowest(sys: &FlutterSystem, u_min: f64, u_max: f64) -> Option<OraclePoint> {
    flutter_points(sys, u_min, u_max).into_iter().next()
}

/// The oracle's eigenvalue problem at one K, with reusable buffers.
struct Pencil<'a> {
    sys: &'a FlutterSystem,
    aero: AeroMatrices,
    a0: Vec<Complex64>,
    a1: Vec<Complex64>,
    a2: Vec<Complex64>,
}

impl<'a> Pencil<'a> {
    fn new(sys: &'a FlutterSystem) -> Self {
        let m = sys.m();
        let z = vec![Complex64::new(0.0, 0.0); m * m];
        Pencil {
            sys,
            aero: AeroMatrices::zeros(m),
            a0: z.clone(),
            a1: z.clone(),
            a2: z,
        }
    }

    /// The eigenvalues scaled as μ = λ/K = 1/(UK) = 1/(Bω): for a mode
    /// untouched by the wind μ = 1/(Bωᵢ) at every K, so branches move slowly
    /// and nearest-neighbour matching on μ is well posed. Rows are divided
    /// by Kg_i (eigenvalues unchanged).
    fn spectrum(&mut self, k: f64) -> Option<Vec<Complex64>> {
        let sys = self.sys;
        let m = sys.m();
        sys.aero_into(k, &mut self.aero);
        let kb = k / sys.b;
        let hr = 0.5 * sys.rho;
        for i in 0..m {
            let mode = &sys.modes[i];
            let inv = 1.0 / mode.kg();
            for j in 0..m {
                let idx = i * m + j;
                let mut a2 = Complex64::new(-hr * self.aero.qs[idx], -hr * kb * self.aero.qd[idx]);
                let (mut a0, mut a1) = (0.0, 0.0);
                if i == j {
                    a2 -= kb * kb * mode.generalized_mass;
                    a1 = kb * mode.dg();
                    a0 = mode.kg();
                }
                self.a0[idx] = Complex64::new(a0 * inv, 0.0);
                self.a1[idx] = Complex64::new(0.0, a1 * inv);
                self.a2[idx] = a2 * inv;
            }
        }
        // (A0 λ² + A1 λ + A2) x = 0: A0 is the leading coefficient
        let ev = quadratic_eigenvalues(&self.a0, &self.a1, &self.a2, m).ok()?;
        Some(ev.into_iter().map(|l| l / k).collect())
    }
}

/// Greedy nearest-neighbour matching: `perm[i]` = index in `cur` of the
/// eigenvalue continuing `prev[i]`. Also reports whether the matching is
/// ambiguous (some branch moved more than a third of the way to another
/// distinct eigenvalue).
fn match_spectra(prev: &[Complex64], cur: &[Complex64]) -> (Vec<usize>, bool) {
    let n = prev.len();
    let mut pairs: Vec<(f64, usize, usize)> = Vec::with_capacity(n * n);
    for (i, a) in prev.iter().enumerate() {
        for (j, b) in cur.iter().enumerate() {
            pairs.push(((a - b).norm(), i, j));
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut perm = vec![usize::MAX; n];
    let mut taken = vec![false; n];
    let mut left = n;
    for &(_, i, j) in &pairs {
        if left == 0 {
            break;
        }
        if perm[i] == usize::MAX && !taken[j] {
            perm[i] = j;
            taken[j] = true;
            left -= 1;
        }
    }
    let scale = cur.iter().chain(prev).map(|z| z.norm()).fold(0.0, f64::max);
    let degenerate = 1e-10 * scale;
    let mut ambiguous = false;
    for (i, a) in prev.iter().enumerate() {
        let mine = cur[perm[i]];
        let d = (a - mine).norm();
        for (j, b) in cur.iter().enumerate() {
            if j == perm[i] || (b - mine).norm() <= degenerate {
                continue;
            }
            if 3.0 * d > (a - b).norm() {
                ambiguous = true;
            }
        }
    }
    (perm, ambiguous)
}

/// One followed eigenvalue at one K.
#[derive(Debug, Clone, Copy)]
struct Sample {
    k: f64,
    mu: Complex64,
}

/// Is Im μ clearly non-zero (beyond rounding of an eigenvalue of size `scale`)?
fn significant(mu: Complex64, scale: f64) -> bool {
    mu.im.abs() > 1e-11 * scale
}

/// Bisection in K on the sign of Im μ of the followed eigenvalue between `a`
/// and `b` (opposite signs); at each step the eigenvalue nearest to the
/// linear interpolation of the bracket is taken.
fn bisect(pencil: &mut Pencil, mut a: Sample, mut b: Sample, opts: &Options) -> Option<Sample> {
    for _ in 0..200 {
        if (b.k - a.k).abs() <= opts.k_tol * a.k.max(b.k) {
            break;
        }
        let kc = 0.5 * (a.k + b.k);
        let spec = pencil.spectrum(kc)?;
        let t = (kc - a.k) / (b.k - a.k);
        let guess = a.mu + (b.mu - a.mu) * t;
        let mu = spec
            .into_iter()
            .min_by(|x, y| (x - guess).norm().total_cmp(&(y - guess).norm()))?;
        let c = Sample { k: kc, mu };
        if mu.im == 0.0 {
            return Some(c);
        }
        if (mu.im > 0.0) == (a.mu.im > 0.0) {
            a = c;
        } else {
            b = c;
        }
    }
    // the followed eigenvalue must be continuous across the final bracket;
    // a jump means two branches were swapped, not a crossing
    if (b.mu - a.mu).norm() > 1e-6 * a.mu.norm().max(b.mu.norm()) {
        return None;
    }
    let t = a.mu.im / (a.mu.im - b.mu.im);
    Some(Sample {
        k: a.k + (b.k - a.k) * t,
        mu: a.mu + (b.mu - a.mu) * t,
    })
}

/// Every crossing with U in [`u_min`, `u_max`], sorted by velocity, at the
/// given resolution. Needs 0 < u_min < u_max and positive natural frequencies.
/// Crossings with a response frequency outside the covered band
/// [`Options::omega_low`·ω_min, `Options::omega_high`·ω_max] are not found.
pub fn flutter_points_with(
    sys: &FlutterSystem,
    u_min: f64,
    u_max: f64,
    opts: &Options,
) -> Vec<OraclePoint> {
    let m = sys.m();
    if m == 0 || u_min.is_nan() || u_max.is_nan() || u_min <= 0.0 || u_max <= u_min {
        return Vec::new();
    }
    let omegas = sys.modes.iter().map(|md| md.omega());
    let w_min = omegas.clone().fold(f64::INFINITY, f64::min);
    let w_max = omegas.fold(0.0, f64::max);
    if w_min.is_nan() || w_min <= 0.0 || !w_max.is_finite() {
        return Vec::new();
    }
    let k_lo = sys.b * opts.omega_low * w_min / u_max;
    let k_hi = sys.b * opts.omega_high * w_max / u_min;
    let decades = (k_hi / k_lo).log10();
    let n = ((decades * opts.points_per_decade as f64).ceil() as usize).max(2);
    let grid = |j: usize| k_lo * (k_hi / k_lo).powf(j as f64 / n as f64);

    let mut pencil = Pencil::new(sys);
    let mut brackets: Vec<(Sample, Sample)> = Vec::new();
    let Some(mut mu) = pencil.spectrum(grid(0)) else {
        return Vec::new();
    };
    let mut k = grid(0);
    let scale = |s: &[Complex64]| s.iter().map(|z| z.norm()).fold(0.0, f64::max);
    // per branch: the last sample with a clearly signed Im μ
    let sc = scale(&mu);
    let mut last: Vec<Option<Sample>> = mu
        .iter()
        .map(|&z| significant(z, sc).then_some(Sample { k, mu: z }))
        .collect();

    for j in 1..=n {
        let k_target = grid(j);
        // advance from k to k_target, halving the step while matching is ambiguous
        while k < k_target {
            let mut step_to = k_target;
            let mut halvings = 0;
            let (next, perm) = loop {
                let Some(spec) = pencil.spectrum(step_to) else {
                    return finish(sys, brackets, &mut pencil, u_min, u_max, opts);
                };
                let (perm, ambiguous) = match_spectra(&mu, &spec);
                if !ambiguous || halvings >= opts.max_halvings {
                    break (spec, perm);
                }
                step_to = (k * step_to).sqrt();
                halvings += 1;
            };
            let sc = scale(&next);
            for (i, slot) in last.iter_mut().enumerate() {
                let z = next[perm[i]];
                mu[i] = z;
                if !significant(z, sc) {
                    continue;
                }
                let here = Sample { k: step_to, mu: z };
                if let Some(prev) = *slot {
                    if (prev.mu.im > 0.0) != (z.im > 0.0) && (prev.mu.re > 0.0 || z.re > 0.0) {
                        brackets.push((prev, here));
                    }
                }
                *slot = Some(here);
            }
            k = step_to;
        }
    }
    finish(sys, brackets, &mut pencil, u_min, u_max, opts)
}

/// Refine the brackets and keep the crossings in range.
fn finish(
    sys: &FlutterSystem,
    brackets: Vec<(Sample, Sample)>,
    pencil: &mut Pencil,
    u_min: f64,
    u_max: f64,
    opts: &Options,
) -> Vec<OraclePoint> {
    let mut out: Vec<OraclePoint> = Vec::new();
    for (a, b) in brackets {
        // U = 1/(K Re μ) at both ends; skip brackets clearly out of range
        let ua = 1.0 / (a.k * a.mu.re);
        let ub = 1.0 / (b.k * b.mu.re);
        let (lo, hi) = if a.mu.re > 0.0 && b.mu.re > 0.0 {
            (ua.min(ub), ua.max(ub))
        } else {
            (0.0, f64::INFINITY)
        };
        if hi < 0.9 * u_min || lo > 1.1 * u_max {
            continue;
        }
        let Some(s) = bisect(pencil, a, b, opts) else {
            continue;
        };
        let lambda = s.mu * s.k;
        if lambda.re.is_nan() || lambda.re <= 0.0 {
            continue;
        }
        let u = 1.0 / lambda.re;
        if u < u_min || u > u_max {
            continue;
        }
        out.push(OraclePoint {
            velocity: u,
            frequency_hz: u * s.k / (sys.b * 2.0 * std::f64::consts::PI),
            k: s.k,
        });
    }
    out.sort_by(|a, b| a.velocity.total_cmp(&b.velocity));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::{AeroGroup, ModeProps, ShapeIntegrals};
    use crate::derivatives::{QuasiSteady, Source, Table};
    use crate::solver::eigen::EigenSolver;
    use crate::solver::flutter::{frequency_hz, locate, Onset};
    use crate::solver::pkf::PkfSolver;
    use crate::solver::sweep::{run, speeds};
    use crate::solver::PointSolver;
    use std::f64::consts::PI;

    fn mode(name: &str, f: f64, zeta: f64, mg: f64) -> ModeProps {
        ModeProps {
            name: name.into(),
            frequency_hz: f,
            damping_ratio: zeta,
            generalized_mass: mg,
        }
    }

    /// One torsional mode, quasi-steady derivatives: A2* = m·CM′/K and
    /// A3* = CM′/K² make Qd_αα = m B³ CM′ w and Qs_αα = B² CM′ w constant in K.
    fn torsion_only(cm_slope: f64, lag: f64) -> FlutterSystem {
        let b = 20.0;
        let w = 1.0;
        let mut integrals = ShapeIntegrals::zeros(1);
        integrals.add_point(w, &[[0.0, 0.0, 1.0]]);
        FlutterSystem {
            b,
            rho: 1.225,
            damping: Default::default(),
            modes: vec![mode("torsion", 1.0, 0.005, 1.0e6)],
            sets: vec![Source::QuasiSteady(QuasiSteady {
                cl: 0.0,
                cd: 0.0,
                cm: 0.0,
                dcl_dalpha: 0.0,
                dcd_dalpha: 0.0,
                dcm_dalpha: cm_slope,
                rotation_lag: lag,
            })],
            set_names: vec!["qs".into()],
            groups: vec![AeroGroup {
                set: 0,
                width: b,
                integrals,
            }],
        }
    }

    #[test]
    fn single_torsional_mode_matches_the_analytic_answer() {
        let sys = torsion_only(1.0, 0.25);
        let md = &sys.modes[0];
        let b = sys.b;
        let qd = 0.25 * b.powi(3) * 1.0;
        let qs = b * b * 1.0;
        // check the generalized matrices really are constant
        for k in [0.1, 1.0, 3.0] {
            let a = sys.aero(k);
            assert!((a.qd[0] - qd).abs() < 1e-12 * qd && (a.qs[0] - qs).abs() < 1e-12 * qs);
        }
        // damping: Dg = ½ρU Qd; frequency: Kg − ½ρU²Qs − ω²Mg = 0
        let u = 2.0 * md.dg() / (sys.rho * qd);
        let omega = ((md.kg() - 0.5 * sys.rho * u * u * qs) / md.generalized_mass).sqrt();
        let pts = flutter_points(&sys, 5.0, 300.0);
        assert_eq!(pts.len(), 1, "{pts:?}");
        let p = lowest(&sys, 5.0, 300.0).unwrap();
        assert!(
            (p.velocity - u).abs() < 1e-9 * u,
            "U = {} vs {u}",
            p.velocity
        );
        let f = omega / (2.0 * PI);
        assert!(
            (p.frequency_hz - f).abs() < 1e-9 * f,
            "f = {} vs {f}",
            p.frequency_hz
        );
        assert!((p.k - b * omega / u).abs() < 1e-9 * p.k);
        // out of range: nothing
        assert!(lowest(&sys, 5.0, 0.9 * u).is_none());
        assert!(lowest(&sys, 1.1 * u, 300.0).is_none());
    }

    #[test]
    fn stabilising_derivatives_give_no_crossing() {
        // A2* < 0 everywhere: positive aerodynamic damping, never flutters
        let sys = torsion_only(-1.0, 0.25);
        assert!(flutter_points(&sys, 1.0, 500.0).is_empty());
        // and an undamped, aerodynamically undamped mode: Im λ ≡ 0 is no crossing
        let mut still = torsion_only(1.0, 0.0);
        still.modes[0].damping_ratio = 0.0;
        assert!(flutter_points(&still, 1.0, 500.0).is_empty());
    }

    /// Flat-plate section model, heave and torsion.
    fn plate(b: f64, fh: f64, fa: f64, zeta: f64, mass: f64, inertia: f64) -> FlutterSystem {
        let mut integrals = ShapeIntegrals::zeros(2);
        integrals.add_point(1.0, &[[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
        FlutterSystem {
            b,
            rho: 1.225,
            damping: Default::default(),
            modes: vec![
                mode("heave", fh, zeta, mass),
                mode("torsion", fa, zeta, inertia),
            ],
            sets: vec![Source::Theodorsen],
            set_names: vec!["plate".into()],
            groups: vec![AeroGroup {
                set: 0,
                width: b,
                integrals,
            }],
        }
    }

    fn pk_flutter(
        sys: &FlutterSystem,
        solver: &mut dyn PointSolver,
        u0: f64,
        u1: f64,
    ) -> (f64, f64) {
        let sweep = run(sys, &speeds(u0, u1, 2.0), solver);
        match locate(sys, &sweep, solver) {
            Onset::Flutter(f) => (f.velocity, frequency_hz(sys, f.velocity, f.p)),
            other => panic!("no flutter found: {other:?}"),
        }
    }

    #[test]
    fn flat_plate_section_agrees_with_pkf_eigen_and_selberg() {
        let (b, fh, fa, mass, r) = (30.0, 0.2, 0.5, 20_000.0, 9.0);
        let sys = plate(b, fh, fa, 0.005, mass, mass * r * r);
        let o = lowest(&sys, 5.0, 300.0).expect("the plate flutters");
        // harmonic at the oracle point: the normalised determinant vanishes
        let mut ws = crate::solver::determinant::Workspace::new(2);
        let f = crate::solver::determinant::flutter_determinant(
            &sys,
            o.velocity,
            Complex64::new(0.0, o.k),
            &mut ws,
        );
        assert!(f.norm() < 1e-10, "|F| = {}", f.norm());
        let (up, fp) = pk_flutter(&sys, &mut PkfSolver::new(2), 5.0, 300.0);
        assert!(
            (up - o.velocity).abs() < 1e-7 * o.velocity,
            "pK-F {up} vs oracle {}",
            o.velocity
        );
        assert!((fp - o.frequency_hz).abs() < 1e-7 * o.frequency_hz);
        let (ue, fe) = pk_flutter(&sys, &mut EigenSolver::new(2), 5.0, 300.0);
        assert!(
            (ue - o.velocity).abs() < 1e-7 * o.velocity,
            "eigen {ue} vs oracle {}",
            o.velocity
        );
        assert!((fe - o.frequency_hz).abs() < 1e-7 * o.frequency_hz);
        // Selberg: U ≈ 3.72 fα B √(m r (1 − (fh/fα)²) / (ρ B³)), within ~15 %
        let selberg =
            3.72 * fa * b * (mass * r * (1.0 - (fh / fa).powi(2)) / (sys.rho * b.powi(3))).sqrt();
        assert!(
            (o.velocity / selberg - 1.0).abs() < 0.15,
            "oracle {} vs Selberg {selberg}",
            o.velocity
        );
    }

    /// Table of `simiu-scanlan` derivatives against U/(NB) (columns by index).
    fn table(vr: &[f64], cols: &[(usize, &[f64])]) -> Source {
        let mut columns: [Option<Vec<f64>>; 18] = Default::default();
        for &(i, v) in cols {
            columns[i] = Some(v.to_vec());
        }
        Source::Table(Box::new(Table::new(vr.to_vec(), columns)))
    }

    #[test]
    fn restabilising_torsion_has_two_crossings_lowest_first() {
        // A3* = 0 keeps ω = ωα; A2*(U/NB) piecewise linear, positive in the
        // middle: damping Dg = ½ρU·K B³ A2* G, i.e. A2* = 4ζI/(ρB⁴G) =: c,
        // crossed going up on [2, 6] and going down on [10, 14]
        let mut sys = torsion_only(0.0, 0.0);
        sys.sets = vec![table(
            &[2.0, 6.0, 10.0, 14.0],
            &[(13, &[-0.1, 0.3, 0.3, -0.1])],
        )];
        let md = &sys.modes[0];
        let c = 4.0 * md.damping_ratio * md.generalized_mass / (sys.rho * sys.b.powi(4));
        let (vr1, vr2) = (2.0 + (c + 0.1) / 0.1, 10.0 + (0.3 - c) / 0.1);
        let nb = md.frequency_hz * sys.b;
        let pts = flutter_points(&sys, 5.0, 400.0);
        assert_eq!(pts.len(), 2, "{pts:?}");
        for (p, vr) in pts.iter().zip([vr1, vr2]) {
            assert!(
                (p.velocity - vr * nb).abs() < 1e-9 * vr * nb,
                "{} vs {}",
                p.velocity,
                vr * nb
            );
            assert!((p.frequency_hz - md.frequency_hz).abs() < 1e-9 * md.frequency_hz);
        }
        let first = lowest(&sys, 5.0, 400.0).unwrap();
        assert_eq!(first, pts[0]);
        // starting inside the unstable range, the lowest crossing is the
        // re-stabilisation
        let inside = lowest(&sys, 0.5 * (vr1 + vr2) * nb, 400.0).unwrap();
        assert!((inside.velocity - vr2 * nb).abs() < 1e-9 * vr2 * nb);
    }

    #[test]
    fn scanlan_box_three_modes_agree_with_pkf_and_eigen() {
        // docs/method.md §6 box-girder table (namini1992 values doubled to
        // simiu-scanlan), bending + sway + torsion with Luling-like
        // frequencies; masses are illustrative
        let vr = [2.0, 4.0, 6.0, 8.0, 10.0, 12.0];
        let x2 = |v: [f64; 6]| v.map(|x| 2.0 * x);
        let (a1, a2, a3) = (
            x2([0.0, 0.0, 0.75, 0.70, 0.68, 0.70]),
            x2([0.0, -0.03, -0.05, -0.10, -0.14, -0.16]),
            x2([0.0, 0.0, 0.50, 1.00, 1.46, 1.69]),
        );
        let (h1, h2, h3) = (
            x2([-0.67, -1.50, -2.05, -3.25, -4.25, -5.50]),
            x2([0.0, 0.0, 0.70, 2.25, 4.25, 8.90]),
            x2([0.0, -0.05, -1.25, -3.35, -4.00, -5.00]),
        );
        let b = 28.0;
        let mut integrals = ShapeIntegrals::zeros(3);
        integrals.add_point(1.0, &[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.2, 0.0, 1.0]]);
        let sys = FlutterSystem {
            b,
            rho: 1.225,
            damping: Default::default(),
            modes: vec![
                mode("bending", 0.4282, 0.01, 20_000.0),
                mode("sway", 0.7092, 0.01, 20_000.0),
                mode("torsion", 1.2240, 0.01, 20_000.0 * 64.0),
            ],
            sets: vec![table(
                &vr,
                &[
                    (0, &h1),
                    (1, &h2),
                    (2, &h3),
                    (12, &a1),
                    (13, &a2),
                    (14, &a3),
                ],
            )],
            set_names: vec!["box".into()],
            groups: vec![AeroGroup {
                set: 0,
                width: b,
                integrals,
            }],
        };
        let o = lowest(&sys, 5.0, 600.0).expect("flutters in range");
        let (up, fp) = pk_flutter(&sys, &mut PkfSolver::new(3), 5.0, 600.0);
        let (ue, fe) = pk_flutter(&sys, &mut EigenSolver::new(3), 5.0, 600.0);
        for (name, u, f) in [("pK-F", up, fp), ("eigen", ue, fe)] {
            assert!(
                (u - o.velocity).abs() < 1e-7 * o.velocity,
                "{name} {u} vs oracle {}",
                o.velocity
            );
            assert!(
                (f - o.frequency_hz).abs() < 1e-7 * o.frequency_hz,
                "{name} {f} Hz vs {}",
                o.frequency_hz
            );
        }
    }
}
