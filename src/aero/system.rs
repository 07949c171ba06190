//! The generalized flutter system of Namini et al. (1992), eq. 9:
//! Mg ξ̈ + Dg ξ̇ + Kg ξ = ½ρU² (Ags ξ + (1/U) Agd ξ̇).
//!
//! The generalized aerodynamic matrices are linear in the derivatives, so
//! they are stored as shape integrals ∫ φᵢᵃ φⱼᵇ dx (a, b ∈ {h, p, α}) per
//! aerodynamic group (one derivative set and deck width), computed once;
//! at each K they are combined with the 3×3 per-length coefficients of
//! [`super::coefficients`]. For a space frame this equals Φᵀ A Φ with the
//! member matrices of eqs. 5-6 (half the member load at each end is the
//! trapezoid rule).

use super::coefficients::{
    damping_scales, per_length, stiffness_scales, DAMPING_DERIVATIVES, STIFFNESS_DERIVATIVES,
};
use super::family_blocks::FamilyBlocks;
use crate::derivatives::Source;

/// One mode's structural properties.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeProps {
    pub name: String,
    /// Natural frequency in Hz.
    pub frequency_hz: f64,
    /// Mechanical damping ratio (fraction of critical).
    pub damping_ratio: f64,
    /// Generalized mass (units that go with the shape normalisation).
    pub generalized_mass: f64,
}

impl ModeProps {
    pub fn omega(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.frequency_hz
    }
    /// Generalized stiffness Kg = ω²Mg.
    pub fn kg(&self) -> f64 {
        self.omega().powi(2) * self.generalized_mass
    }
    /// Generalized viscous damping Dg = 2ζωMg.
    pub fn dg(&self) -> f64 {
        2.0 * self.damping_ratio * self.omega() * self.generalized_mass
    }
}

/// ∫ φᵢᵃ φⱼᵇ dx for every pair of modes: `ab[a][b][i*m + j]`.
///
/// `support[a]` lists (increasing) the modes i that have a non-zero
/// a-component at some point added with a non-zero weight; every entry
/// `ab[a][b][i*m + j]` with `i ∉ support[a]` or `j ∉ support[b]` is exactly
/// +0.0. Pure heave, sway or torsion modes make each `ab[a][b]` a block of
/// about (m/3)² entries, and [`FlutterSystem::aero_into`] only visits the
/// block. Skipping the zeros is exact: a +0.0 entry adds ±0.0, which leaves
/// every sum as it was.
#[derive(Debug, Clone)]
pub struct ShapeIntegrals {
    pub m: usize,
    pub ab: [[Vec<f64>; 3]; 3],
    pub support: [Vec<usize>; 3],
    /// [`OneTermPlan`], made on first use after the last [`Self::add_point`].
    plan: std::sync::OnceLock<Option<OneTermPlan>>,
    /// [`FamilyBlocks`], made on first use after the last [`Self::add_point`].
    blocks: std::sync::OnceLock<Option<FamilyBlocks>>,
    /// `diagonal[i][3a + b]` = `ab[a][b][i*m + i]`, made on first use after
    /// the last [`Self::add_point`] (what [`FlutterSystem::aero_diagonal_stiffness`]
    /// and [`FlutterSystem::aero_diagonal_damping`] read, one contiguous row per mode).
    diagonal: std::sync::OnceLock<Vec<[f64; 9]>>,
}

/// Equal integrals are equal whatever has been derived from them yet.
impl PartialEq for ShapeIntegrals {
    fn eq(&self, other: &Self) -> bool {
        self.m == other.m && self.ab == other.ab && self.support == other.support
    }
}

/// When every entry (i, j) has at most one non-zero ∫φᵢᵃφⱼᵇ over the nine
/// (a, b) (each mode moves in one degree of freedom: pure heave, sway or
/// torsion modes), the entry's pair `ab = 3a + b` (9: none) and its value:
/// [`FlutterSystem::aero_into_rows`] then makes one flat pass over the m×m
/// entries instead of nine block loops. Same terms, in the same order.
#[derive(Debug, Clone, PartialEq)]
struct OneTermPlan {
    ab: Vec<u8>,
    value: Vec<f64>,
}

impl OneTermPlan {
    fn of(ab: &[[Vec<f64>; 3]; 3], m: usize) -> Option<Self> {
        let mut plan = OneTermPlan {
            ab: vec![9; m * m],
            value: vec![0.0; m * m],
        };
        for (a, row) in ab.iter().enumerate() {
            for (b, vals) in row.iter().enumerate() {
                for (e, &x) in vals.iter().enumerate() {
                    if x != 0.0 {
                        if plan.ab[e] != 9 {
                            return None;
                        }
                        plan.ab[e] = (3 * a + b) as u8;
                        plan.value[e] = x;
                    }
                }
            }
        }
        Some(plan)
    }
}

impl ShapeIntegrals {
    pub fn zeros(m: usize) -> Self {
        let z = || vec![0.0; m * m];
        ShapeIntegrals {
            m,
            ab: [[z(), z(), z()], [z(), z(), z()], [z(), z(), z()]],
            support: [Vec::new(), Vec::new(), Vec::new()],
            plan: std::sync::OnceLock::new(),
            blocks: std::sync::OnceLock::new(),
            diagonal: std::sync::OnceLock::new(),
        }
    }

    /// The integrals sorted into mode families ([`FamilyBlocks`]), or None
    /// when a mode has more than one degree of freedom.
    pub fn family_blocks(&self) -> Option<&FamilyBlocks> {
        self.blocks
            .get_or_init(|| FamilyBlocks::of(&self.ab, &self.support, self.m))
            .as_ref()
    }

    /// The diagonal integrals ∫φᵢᵃφᵢᵇ dx of every mode i, `[i][3a + b]`.
    fn diagonal(&self) -> &[[f64; 9]] {
        self.diagonal.get_or_init(|| {
            let m = self.m;
            (0..m)
                .map(|i| std::array::from_fn(|e| self.ab[e / 3][e % 3][i * m + i]))
                .collect()
        })
    }

    fn one_term_plan(&self) -> Option<&OneTermPlan> {
        self.plan
            .get_or_init(|| OneTermPlan::of(&self.ab, self.m))
            .as_ref()
    }

    /// Add w·(shape_i^a · shape_j^b) for one point with (h, p, α) values per mode.
    ///
    /// Only the modes with a non-zero component at this point are visited:
    /// a zero factor would add ±0.0, which changes no sum (the sums start
    /// at +0.0 and never become −0.0), so the result is bit for bit that of
    /// the full double loop.
    pub fn add_point(&mut self, w: f64, shape: &[[f64; 3]]) {
        let m = self.m;
        if w == 0.0 {
            return;
        }
        self.plan.take();
        self.blocks.take();
        self.diagonal.take();
        // nz[a*m ..][..count[a]]: modes with a non-zero a-component here,
        // in increasing order, and val[a*m ..] those components
        let mut nz = vec![0usize; 3 * m];
        let mut val = vec![0.0f64; 3 * m];
        let mut count = [0usize; 3];
        for (a, c) in count.iter_mut().enumerate() {
            // once every mode is in the support, no search is needed
            let full = self.support[a].len() == m;
            for (i, s) in shape.iter().enumerate().take(m) {
                if s[a] != 0.0 {
                    nz[a * m + *c] = i;
                    val[a * m + *c] = s[a];
                    *c += 1;
                    if !full {
                        if let Err(pos) = self.support[a].binary_search(&i) {
                            self.support[a].insert(pos, i);
                        }
                    }
                }
            }
        }
        for a in 0..3 {
            let rows = &nz[a * m..a * m + count[a]];
            let row_vals = &val[a * m..a * m + count[a]];
            for b in 0..3 {
                let cols = &nz[b * m..b * m + count[b]];
                let col_vals = &val[b * m..b * m + count[b]];
                let dst = &mut self.ab[a][b];
                for (&i, &sa) in rows.iter().zip(row_vals) {
                    let si = w * sa;
                    if si == 0.0 {
                        continue;
                    }
                    let row = &mut dst[i * m..(i + 1) * m];
                    if cols.len() == m {
                        // every mode: the columns are 0..m, one contiguous pass
                        for (r, &v) in row.iter_mut().zip(col_vals) {
                            *r += si * v;
                        }
                    } else {
                        for (&j, &v) in cols.iter().zip(col_vals) {
                            row[j] += si * v;
                        }
                    }
                }
            }
        }
    }
}

/// Members or deck portions that share one derivative set and one width.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroGroup {
    /// Index into [`FlutterSystem::sets`].
    pub set: usize,
    /// Deck width of this portion in m (the B of eqs. 1-6).
    pub width: f64,
    pub integrals: ShapeIntegrals,
}

/// Everything the solvers need: the generalized equation of motion (eq. 9).
#[derive(Debug, Clone, PartialEq)]
pub struct FlutterSystem {
    /// Reference deck width B in m; K = Bω/U.
    pub b: f64,
    /// Air density ρ in kg/m³.
    pub rho: f64,
    pub modes: Vec<ModeProps>,
    pub sets: Vec<Source>,
    pub set_names: Vec<String>,
    pub groups: Vec<AeroGroup>,
    /// The velocity the aerodynamic damping acts on (docs/method.md §3).
    pub damping: super::damping::AeroDamping,
}

/// Generalized aerodynamic matrices at one K, row-major m×m:
/// generalized force = ½ρU² (qs ξ + (1/U) qd ξ̇) (eq. 9).
#[derive(Debug, Clone, PartialEq)]
pub struct AeroMatrices {
    pub qs: Vec<f64>,
    pub qd: Vec<f64>,
}

impl AeroMatrices {
    pub fn zeros(m: usize) -> Self {
        AeroMatrices {
            qs: vec![0.0; m * m],
            qd: vec![0.0; m * m],
        }
    }
}

impl FlutterSystem {
    pub fn m(&self) -> usize {
        self.modes.len()
    }

    /// Generalized aerodynamic matrices at reduced frequency K = Bω/U
    /// (B = reference width); a group of width Bg sees K·Bg/B.
    ///
    /// Only the non-zero block of each shape integral is visited
    /// ([`ShapeIntegrals::support`]); the sums are those of the dense loop,
    /// bit for bit.
    pub fn aero_into(&self, k: f64, out: &mut AeroMatrices) {
        self.aero_into_slices(k, &mut out.qs, &mut out.qd);
    }

    /// [`Self::aero_into`] into any two m×m row-major buffers.
    pub fn aero_into_slices(&self, k: f64, qs: &mut [f64], qd: &mut [f64]) {
        self.aero_into_rows(k, qs, qd, self.m());
    }

    /// [`Self::aero_into_slices`] with row stride `n` ≥ m: entry (i, j) at
    /// `i*n + j`, the columns past m set to zero (the pK-F determinant writes
    /// them straight into the padded rows its LU works on,
    /// [`crate::lanes::padded`]). The sums are the same for every stride.
    pub fn aero_into_rows(&self, k: f64, qs: &mut [f64], qd: &mut [f64], n: usize) {
        let m = self.m();
        debug_assert!(n >= m);
        let (qs, qd) = (&mut qs[..m * n], &mut qd[..m * n]);
        qs.fill(0.0);
        qd.fill(0.0);
        for g in &self.groups {
            let kg = k * g.width / self.b;
            let ev = self.sets[g.set].eval(kg);
            let (cs, cd) = per_length(&ev.values, kg, g.width);
            if let Some(plan) = g.integrals.one_term_plan() {
                // coefficient of pair 3a + b; slot 9 (no term) adds +0.0·0.0,
                // which changes no sum; indices masked to the table's 16
                let (mut s16, mut d16) = ([0.0; 16], [0.0; 16]);
                for a in 0..3 {
                    for b in 0..3 {
                        (s16[3 * a + b], d16[3 * a + b]) = (cs[a][b], cd[a][b]);
                    }
                }
                let rows = qs.chunks_exact_mut(n).zip(qd.chunks_exact_mut(n));
                let plan_rows = plan.ab.chunks_exact(m).zip(plan.value.chunks_exact(m));
                for ((qs, qd), (ab, value)) in rows.zip(plan_rows) {
                    let entries = qs.iter_mut().zip(qd.iter_mut());
                    for ((qs, qd), (&k, &x)) in entries.zip(ab.iter().zip(value)) {
                        let k = (k & 15) as usize;
                        *qs += s16[k] * x;
                        *qd += d16[k] * x;
                    }
                }
                continue;
            }
            let sup = &g.integrals.support;
            for a in 0..3 {
                for b in 0..3 {
                    let (s, d) = (cs[a][b], cd[a][b]);
                    if s == 0.0 && d == 0.0 {
                        continue;
                    }
                    let src = &g.integrals.ab[a][b];
                    if sup[a].len() == m && sup[b].len() == m {
                        let rows = qs.chunks_exact_mut(n).zip(qd.chunks_exact_mut(n));
                        for ((qs, qd), src) in rows.zip(src.chunks_exact(m)) {
                            for ((qs, qd), x) in qs.iter_mut().zip(qd.iter_mut()).zip(src) {
                                *qs += s * x;
                                *qd += d * x;
                            }
                        }
                        continue;
                    }
                    for &i in &sup[a] {
                        let (r, c) = (i * n, i * m);
                        let (qs, qd, src) = (&mut qs[r..r + m], &mut qd[r..r + m], &src[c..c + m]);
                        for &j in &sup[b] {
                            let x = src[j];
                            qs[j] += s * x;
                            qd[j] += d * x;
                        }
                    }
                }
            }
        }
    }

    /// Qs_ii of [`Self::aero`] at K (Scanlan's frequency, eq. 28, needs only
    /// this), bit for bit, in O(groups) instead of O(groups·m²) and without
    /// allocating.
    pub fn aero_diagonal_stiffness(&self, k: f64, i: usize) -> f64 {
        self.diagonal_half(k, i, &STIFFNESS_DERIVATIVES, stiffness_scales)
    }

    /// Qd_ii of [`Self::aero`] at K (Scanlan's net damping and the flutter
    /// kind need only this), bit for bit, as [`Self::aero_diagonal_stiffness`].
    pub fn aero_diagonal_damping(&self, k: f64, i: usize) -> f64 {
        self.diagonal_half(k, i, &DAMPING_DERIVATIVES, damping_scales)
    }

    /// Σ over groups and pairs (a, b), in the order of [`Self::aero`]'s sums, of
    /// scale·derivative·∫φᵢᵃφᵢᵇ, evaluating only the nine derivatives of this
    /// half. Bit for bit the same sum: the terms keep their order; a term
    /// whose coefficient is exactly ±0.0 (skipped here, or an absent table
    /// column, which [`crate::derivatives::Table::eval`] gives as +0.0) would
    /// add ±0.0·x = ±0.0 with x finite (a shape integral), and a sum that
    /// starts at +0.0 never becomes −0.0, so adding ±0.0 changes nothing;
    /// the derivatives are [`Source::eval`]'s ([`Source::eval_columns`]) and
    /// the coefficient is `per_length`'s product.
    fn diagonal_half(
        &self,
        k: f64,
        i: usize,
        which: &[usize; 9],
        scales: fn(f64, f64) -> [f64; 9],
    ) -> f64 {
        let mut q = 0.0;
        for g in &self.groups {
            let kg = k * g.width / self.b;
            let scale = scales(kg, g.width);
            let x = &g.integrals.diagonal()[i];
            let d = self.sets[g.set].eval_columns(kg, which);
            for e in 0..9 {
                let c = scale[e] * d[e];
                if c != 0.0 {
                    q += c * x[e];
                }
            }
        }
        q
    }

    pub fn aero(&self, k: f64) -> AeroMatrices {
        let mut out = AeroMatrices::zeros(self.m());
        self.aero_into(k, &mut out);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::derivatives::{QuasiSteady, Table};

    fn mode(i: usize) -> ModeProps {
        ModeProps {
            name: format!("m{i}"),
            frequency_hz: 0.1 + 0.05 * i as f64,
            damping_ratio: 0.005,
            generalized_mass: 1.0e6,
        }
    }

    /// A table with every third column absent and one present column of
    /// zeros (reduced velocities 1..12, so K = 2π/vr also extrapolates).
    fn table(seed: f64) -> Source {
        let vr: Vec<f64> = (1..=12).map(f64::from).collect();
        let columns = std::array::from_fn(|d| match d % 3 {
            0 => None,
            1 if d == 4 => Some(vec![0.0; vr.len()]),
            _ => Some(
                vr.iter()
                    .map(|v| (seed * v + d as f64).sin() * (1.0 + 0.3 * v))
                    .collect(),
            ),
        });
        Source::Table(Box::new(Table::new(vr, columns)))
    }

    /// `m` modes sampled at 40 points per group: `mixed` gives every mode all
    /// three components (a frame), otherwise mode i moves only in i mod 3.
    fn system(m: usize, mixed: bool) -> FlutterSystem {
        let sets = vec![
            table(0.37),
            Source::Theodorsen,
            Source::QuasiSteady(QuasiSteady {
                cl: 0.1,
                cd: 0.8,
                cm: 0.02,
                dcl_dalpha: 4.5,
                dcd_dalpha: 0.0,
                dcm_dalpha: 1.1,
                rotation_lag: 0.25,
            }),
            table(1.9),
        ];
        let widths = [31.0, 12.5, 4.0, 31.0];
        let groups = (0..sets.len())
            .map(|g| {
                let mut integrals = ShapeIntegrals::zeros(m);
                for p in 0..40 {
                    let x = p as f64 / 39.0 + g as f64;
                    let shape: Vec<[f64; 3]> = (0..m)
                        .map(|i| {
                            std::array::from_fn(|a| {
                                if mixed || a == i % 3 {
                                    ((i + 1) as f64 * x + a as f64).sin()
                                } else {
                                    0.0
                                }
                            })
                        })
                        .collect();
                    integrals.add_point(0.5 + (p % 3) as f64 * 0.25, &shape);
                }
                AeroGroup {
                    set: g,
                    width: widths[g],
                    integrals,
                }
            })
            .collect();
        FlutterSystem {
            b: 31.0,
            rho: 1.225,
            damping: Default::default(),
            modes: (0..m).map(mode).collect(),
            set_names: (0..sets.len()).map(|s| format!("s{s}")).collect(),
            sets,
            groups,
        }
    }

    fn systems() -> Vec<FlutterSystem> {
        let mut out = vec![
            system(1, false),
            system(5, false),
            system(7, true),
            system(3, true),
        ];
        // one group only, and the groups one at a time
        for g in 0..4 {
            let mut s = system(4, g % 2 == 0);
            s.groups = vec![s.groups[g].clone()];
            out.push(s);
        }
        // (the cases of examples/ are left to scripts/compare-to-saved.sh:
        // reading them here would make `aero` import `case`, tests/module_cycles.rs)
        out
    }

    const KS: [f64; 7] = [0.01, 0.08, 0.3, 0.61, 1.0, 2.5, 9.0];

    #[test]
    fn diagonal_halves_equal_the_full_matrices_bit_for_bit() {
        for sys in systems() {
            let m = sys.m();
            for k in KS {
                let full = sys.aero(k);
                for i in 0..m {
                    let (qs, qd) = (
                        sys.aero_diagonal_stiffness(k, i),
                        sys.aero_diagonal_damping(k, i),
                    );
                    assert_eq!(qs.to_bits(), full.qs[i * m + i].to_bits());
                    assert_eq!(qd.to_bits(), full.qd[i * m + i].to_bits());
                }
            }
        }
    }

    #[test]
    fn diagonal_follows_points_added_after_first_use() {
        let mut sys = system(3, true);
        let before = sys.aero_diagonal_stiffness(0.3, 1);
        sys.groups[0]
            .integrals
            .add_point(2.0, &[[1.0, 0.5, 0.2]; 3]);
        let after = sys.aero_diagonal_stiffness(0.3, 1);
        assert_ne!(before, after);
        assert_eq!(after.to_bits(), sys.aero(0.3).qs[4].to_bits());
    }
}
