//! A finite-element model along a span hinged at both ends: one or two
//! fields (deck, cable), each of cubic Hermite line elements
//! ([`super::element`]), with bending, tension (string) and stretching
//! stiffness, consistent mass, and a distributed spring between two fields
//! (the hangers as pendulums). Its modes are those of the generalized
//! symmetric eigenproblem K φ = ω² M φ ([`super::eigen`]).
//!
//! Boundary conditions: w = 0 at both ends of every field, w′ free (hinged
//! deck at rigid towers; a cable fixed at the tower saddles; in torsion a
//! fork support, free to warp).

use super::band::SymBand;
use super::element;
use nalgebra::DMatrix;

/// K = `k` + Σ c g gᵀ over `stretch` (a cable's stretching couples every
/// DOF, so it is kept apart from the band), and M = `m`.
pub struct Matrices {
    pub k: SymBand,
    pub m: SymBand,
    pub stretch: Vec<(f64, Vec<f64>)>,
}

impl Matrices {
    /// K and M as dense matrices (for the dense solver).
    pub fn dense(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = self.k.n;
        let mut k = DMatrix::from_fn(n, n, |i, j| self.k.get(i, j));
        for (c, g) in &self.stretch {
            for i in 0..n {
                for j in 0..n {
                    k[(i, j)] += c * g[i] * g[j];
                }
            }
        }
        (k, DMatrix::from_fn(n, n, |i, j| self.m.get(i, j)))
    }

    /// y = K x.
    pub fn k_mul(&self, x: &[f64], y: &mut [f64]) {
        self.k.mul(x, y);
        for (c, g) in &self.stretch {
            let gx: f64 = g.iter().zip(x).map(|(a, b)| a * b).sum();
            y.iter_mut().zip(g).for_each(|(v, gi)| *v += c * gx * gi);
        }
    }
}

/// One field: a line with stiffnesses and mass per length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    /// Bending stiffness EI (N·m²), or warping stiffness EI_w in torsion.
    pub bending: f64,
    /// Tension (N) acting as string stiffness, plus GJ in torsion.
    pub tension: f64,
    /// Stretching: adds `stretch · (∫ w dx)²/2` to the strain energy (a
    /// cable's additional tension from the deflection, Irvine 1981).
    pub stretch: f64,
    /// Mass (or mass moment of inertia) per length.
    pub mass: f64,
}

/// The model: `elements` equal elements over `span`.
pub struct LineModel<'a> {
    pub span: f64,
    pub elements: usize,
    pub fields: Vec<Field>,
    /// A distributed spring k(x) (per length) on w₀ − w₁ of fields 0 and 1.
    pub coupling: Option<&'a dyn Fn(f64) -> f64>,
}

impl LineModel<'_> {
    /// Degrees of freedom of one field: w at the interior nodes, w′ at all.
    pub fn field_dofs(&self) -> usize {
        2 * self.elements
    }

    /// Global index of field `f`'s (node, component) (component 0 = w,
    /// 1 = w′); `None` for a restrained w at an end.
    pub fn index(&self, f: usize, node: usize, comp: usize) -> Option<usize> {
        let n = self.elements;
        let local = match (node, comp) {
            (0, 0) => return None,
            (i, 0) if i == n => return None,
            (0, _) => 0,
            (i, 0) => 2 * i - 1,
            (i, _) if i == n => 2 * n - 1,
            (i, _) => 2 * i,
        };
        // fields interleaved node by node, so that the matrices are banded
        Some(local * self.fields.len() + f)
    }

    /// Total degrees of freedom.
    pub fn dofs(&self) -> usize {
        self.field_dofs() * self.fields.len()
    }

    /// Half-bandwidth of K and M.
    pub fn bandwidth(&self) -> usize {
        4 * self.fields.len() - 1
    }

    fn element_indices(&self, f: usize, e: usize) -> [Option<usize>; 4] {
        [
            self.index(f, e, 0),
            self.index(f, e, 1),
            self.index(f, e + 1, 0),
            self.index(f, e + 1, 1),
        ]
    }

    /// The stiffness and mass matrices.
    pub fn matrices(&self) -> Matrices {
        let n = self.dofs();
        let b = self.bandwidth();
        let mut k = SymBand::zeros(n, b);
        let mut m = SymBand::zeros(n, b);
        let mut stretch = Vec::new();
        let h = self.span / self.elements as f64;
        // lower triangle only: each (i, j) with i ≥ j once
        let add = |a: &mut SymBand, i: usize, j: usize, v: f64| {
            if i >= j {
                let inside = a.add_lower(i, j, v);
                debug_assert!(inside, "({i}, {j}) outside the band");
            }
        };
        for (f, fd) in self.fields.iter().enumerate() {
            let mut g = vec![0.0; n];
            let (kb, kg, me) = (
                element::bending(fd.bending, h),
                element::geometric(fd.tension, h),
                element::mass(fd.mass, h),
            );
            let ge = element::integral(h);
            for e in 0..self.elements {
                let idx = self.element_indices(f, e);
                for a in 0..4 {
                    let Some(i) = idx[a] else { continue };
                    g[i] += ge[a];
                    for bb in 0..4 {
                        let Some(j) = idx[bb] else { continue };
                        add(&mut k, i, j, kb[a][bb] + kg[a][bb]);
                        add(&mut m, i, j, me[a][bb]);
                    }
                }
            }
            if fd.stretch != 0.0 {
                stretch.push((fd.stretch, g));
            }
        }
        if let (Some(spring), true) = (self.coupling, self.fields.len() >= 2) {
            for e in 0..self.elements {
                let ks = element::spring(spring, e as f64 * h, h);
                let (i0, i1) = (self.element_indices(0, e), self.element_indices(1, e));
                for a in 0..4 {
                    for bb in 0..4 {
                        let v = ks[a][bb];
                        // energy ½ k (w₀ − w₁)²
                        for (ia, ib, sign) in [
                            (i0[a], i0[bb], 1.0),
                            (i1[a], i1[bb], 1.0),
                            (i0[a], i1[bb], -1.0),
                            (i1[a], i0[bb], -1.0),
                        ] {
                            if let (Some(i), Some(j)) = (ia, ib) {
                                add(&mut k, i, j, sign * v);
                            }
                        }
                    }
                }
            }
        }
        Matrices { k, m, stretch }
    }

    /// The values w at the nodes of field `f` in a vector of all DOFs.
    pub fn nodal_values(&self, phi: &[f64], f: usize) -> Vec<f64> {
        (0..=self.elements)
            .map(|i| self.index(f, i, 0).map_or(0.0, |j| phi[j]))
            .collect()
    }
}
