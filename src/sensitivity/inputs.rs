//! The inputs of a case and ∂F/∂θ of each at the flutter point, from exact
//! formulas (Namini et al. 1992, eq. 15; [`super::point`]):
//!
//! - a table cell y (row r, derivative d, in the case's convention, form
//!   and directions, docs/method.md §1) enters linearly through the
//!   interpolation weight of its row at K_g: row i of the segment
//!   [`crate::derivatives::Table::locate`] picks has weight 1 − t, row
//!   i + 1 weight t (clamped to [0, 1] for a Polimi table, held beyond its
//!   ends), every other row 0, times the factor from the case's cell to
//!   `simiu-scanlan` in pkflutter's directions (the directions' sign, 2
//!   for `namini1992`, the Polimi relation's sign and factor q(v));
//! - a quasi-steady coefficient enters linearly (docs/method.md §6), so the
//!   set with that coefficient 1 and the others 0 is its partial; the
//!   rotation lag m enters affinely: d(m = 1) − d(m = 0);
//! - a mode's frequency fᵢ, damping ratio ζᵢ and generalized mass Mgᵢ enter
//!   the diagonal Mgᵢ(ωᵢ² − ω² + 2iζᵢωᵢω), ωᵢ = 2πfᵢ; a section's mass and
//!   inertia are the Mg of its heave/sway and torsion modes, a modal
//!   model's masses per length give Mg = ∫ m(h² + p²) + I α² dx
//!   (trapezoid rule) to the modes without `generalized_mass`;
//! - ρ multiplies the aerodynamic term;
//! - B enters through ω = UK/B, K_g = K·B_g/B and the widths B_g that
//!   default to B ([`super::widths`]).

use super::point::{contract, contract_width_slope, Linearised};
use crate::aero::FlutterSystem;
use crate::case::{Case, Dof, Structure};
use crate::derivatives::{QuasiSteady, Source, Values};
use crate::error::join;
use num_complex::Complex64;
use serde_json::Value;

/// One input: where it is, its value, wᵀ(∂F/∂θ)v, and ∂ω/∂θ at fixed
/// (U, K) (non-zero for B only).
pub struct Partial {
    pub path: String,
    pub value: f64,
    pub g: Complex64,
    pub omega_direct: f64,
}

fn partial(path: String, value: f64, g: Complex64) -> Partial {
    Partial {
        path,
        value,
        g,
        omega_direct: 0.0,
    }
}

/// The value at `path` in the case as written, else `fallback` (a default).
fn given(input: &Value, path: &str, fallback: f64) -> f64 {
    input
        .pointer(path)
        .and_then(Value::as_f64)
        .unwrap_or(fallback)
}

/// Every input with a well-defined partial (see the module documentation).
pub fn partials(
    case: &Case,
    input: &Value,
    sys: &FlutterSystem,
    follows_b: &[bool],
    lin: &Linearised,
) -> Vec<Partial> {
    let mut out = Vec::new();
    table_cells(input, sys, lin, &mut out);
    quasi_steady(sys, input, lin, &mut out);
    modes(case, input, sys, lin, &mut out);
    // ρ: −(U²/2) Σ_g K_g² Z(d)
    let g_rho: Complex64 = sys
        .groups
        .iter()
        .zip(&lin.groups)
        .map(|(g, f)| -(lin.q / sys.rho) * f.kg * f.kg * contract(&f.x, &f.values, g.width))
        .sum();
    out.push(partial(
        "/air_density".into(),
        given(input, "/air_density", case.air_density),
        g_rho,
    ));
    out.push(deck_width(case, input, sys, follows_b, lin));
    out
}

fn set_path(sys: &FlutterSystem, set: usize) -> String {
    join("/derivatives", &sys.set_names[set])
}

fn used(sys: &FlutterSystem, set: usize) -> bool {
    sys.groups.iter().any(|g| g.set == set)
}

fn table_cells(input: &Value, sys: &FlutterSystem, lin: &Linearised, out: &mut Vec<Partial>) {
    for (s, src) in sys.sets.iter().enumerate() {
        let Source::Table(t) = src else { continue };
        if !used(sys, s) {
            continue;
        }
        let base = join(&set_path(sys, s), "table");
        let origin = &t.origin;
        for (d, col) in t.columns.iter().enumerate() {
            let Some(col) = col else { continue };
            let factor = origin.factors[d];
            for (r, &internal) in col.iter().enumerate() {
                let g = lin.aero_partial(sys, s, |f| {
                    let weight = t.cell_weight(2.0 * std::f64::consts::PI / f.kg, r, d)?;
                    let mut v = Values::default();
                    v.0[d] = factor * weight;
                    Some(v)
                });
                if g == Complex64::new(0.0, 0.0) {
                    continue;
                }
                let row = origin.case_row(r, col.len());
                let path = join(&join(&base, origin.names[d]), row);
                let value = given(input, &path, internal / factor);
                out.push(partial(path, value, g));
            }
        }
    }
}

/// A quasi-steady coefficient's field.
type Field = fn(&mut QuasiSteady) -> &mut f64;

/// The quasi-steady coefficients by name, with their fields.
const COEFFICIENTS: [(&str, Field); 6] = [
    ("cl", |q| &mut q.cl),
    ("cd", |q| &mut q.cd),
    ("cm", |q| &mut q.cm),
    ("dcl_dalpha", |q| &mut q.dcl_dalpha),
    ("dcd_dalpha", |q| &mut q.dcd_dalpha),
    ("dcm_dalpha", |q| &mut q.dcm_dalpha),
];

fn quasi_steady(sys: &FlutterSystem, input: &Value, lin: &Linearised, out: &mut Vec<Partial>) {
    for (s, src) in sys.sets.iter().enumerate() {
        let Source::QuasiSteady(q) = src else {
            continue;
        };
        if !used(sys, s) {
            continue;
        }
        let base = join(&set_path(sys, s), "quasi_steady");
        for (name, field) in COEFFICIENTS {
            // linear in the six coefficients: the set with this one 1, the
            // others 0, is the partial
            let mut unit = QuasiSteady {
                cl: 0.0,
                cd: 0.0,
                cm: 0.0,
                dcl_dalpha: 0.0,
                dcd_dalpha: 0.0,
                dcm_dalpha: 0.0,
                rotation_lag: q.rotation_lag,
            };
            *field(&mut unit) = 1.0;
            let g = lin.aero_partial(sys, s, |f| Some(unit.derivatives(f.kg)));
            let mut copy = *q;
            let path = join(&base, name);
            out.push(partial(
                path.clone(),
                given(input, &path, *field(&mut copy)),
                g,
            ));
        }
        // affine in the lag
        let (mut one, mut zero) = (*q, *q);
        one.rotation_lag = 1.0;
        zero.rotation_lag = 0.0;
        let g = lin.aero_partial(sys, s, |f| {
            let (a, b) = (one.derivatives(f.kg).0, zero.derivatives(f.kg).0);
            let mut v = [0.0; 18];
            for n in 0..18 {
                v[n] = a[n] - b[n];
            }
            Some(Values(v))
        });
        let path = join(&base, "rotation_lag");
        out.push(partial(
            path.clone(),
            given(input, &path, q.rotation_lag),
            g,
        ));
    }
}

/// wᵢvᵢ ∂Fᵢᵢ/∂(fᵢ, ζᵢ, Mgᵢ).
fn mode_partials(sys: &FlutterSystem, lin: &Linearised, i: usize) -> [Complex64; 3] {
    let md = &sys.modes[i];
    let (wi, z, mg, w) = (md.omega(), md.damping_ratio, md.generalized_mass, lin.omega);
    let wv = lin.wv[i];
    let two_pi = 2.0 * std::f64::consts::PI;
    [
        wv * mg * two_pi * Complex64::new(2.0 * wi, 2.0 * z * w),
        wv * mg * Complex64::new(0.0, 2.0 * wi * w),
        wv * Complex64::new(wi * wi - w * w, 2.0 * z * wi * w),
    ]
}

fn modes(
    case: &Case,
    input: &Value,
    sys: &FlutterSystem,
    lin: &Linearised,
    out: &mut Vec<Partial>,
) {
    let n = sys.m();
    let parts: Vec<[Complex64; 3]> = (0..n).map(|i| mode_partials(sys, lin, i)).collect();
    let header = |base: &str, i: usize, out: &mut Vec<Partial>| {
        let mp = join(&join(base, "modes"), i);
        let md = &sys.modes[i];
        for (key, value, g) in [
            ("frequency_hz", md.frequency_hz, parts[i][0]),
            ("damping_ratio", md.damping_ratio, parts[i][1]),
        ] {
            let path = join(&mp, key);
            out.push(partial(path.clone(), given(input, &path, value), g));
        }
    };
    match &case.structure {
        Structure::Section(sec) => {
            let base = "/structure/section";
            for i in 0..n {
                header(base, i, out);
            }
            let (mut gm, mut gi) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
            for (i, (_, dof)) in sec.modes.iter().enumerate() {
                if *dof == Dof::Torsion {
                    gi += parts[i][2];
                } else {
                    gm += parts[i][2];
                }
            }
            out.push(partial(format!("{base}/mass"), sec.mass, gm));
            out.push(partial(format!("{base}/inertia"), sec.inertia, gi));
        }
        Structure::Modal(_) if case.structure_modes.is_some() => {
            // frequencies and masses are computed from the bridge's
            // parameters; its one damping ratio is an input
            let path = "/structure/suspension_bridge/damping_ratio".to_string();
            let g = parts.iter().map(|p| p[1]).sum();
            let value = given(
                input,
                &path,
                sys.modes.first().map_or(0.0, |m| m.damping_ratio),
            );
            out.push(partial(path, value, g));
        }
        Structure::Modal(md) => {
            let base = "/structure/modal";
            let raw_modes = input
                .pointer("/structure/modal/modes")
                .and_then(Value::as_array);
            let mut computed = Vec::new();
            for (i, part) in parts.iter().enumerate() {
                header(base, i, out);
                let has_mass = raw_modes
                    .and_then(|m| m.get(i))
                    .and_then(|m| m.get("generalized_mass"))
                    .is_some_and(|g| !g.is_null());
                if has_mass {
                    let path = join(&join(&join(base, "modes"), i), "generalized_mass");
                    let value = given(input, &path, sys.modes[i].generalized_mass);
                    out.push(partial(path, value, part[2]));
                } else {
                    computed.push(i);
                }
            }
            if computed.is_empty() {
                return;
            }
            // trapezoid weights of the stations
            let x = &md.stations;
            let ns = x.len();
            let weight: Vec<f64> = (0..ns)
                .map(|k| {
                    let left = if k > 0 { x[k] - x[k - 1] } else { 0.0 };
                    let right = if k + 1 < ns { x[k + 1] - x[k] } else { 0.0 };
                    0.5 * (left + right)
                })
                .collect();
            // ∂Mgᵢ/∂m_k = w_k (h² + p²), ∂Mgᵢ/∂I_k = w_k α²
            for (key, of) in [
                (
                    "mass_per_length",
                    (|s: &[f64; 3]| s[0] * s[0] + s[1] * s[1]) as fn(&[f64; 3]) -> f64,
                ),
                ("inertia_per_length", |s: &[f64; 3]| s[2] * s[2]),
            ] {
                let at: Vec<Complex64> = (0..ns)
                    .map(|k| {
                        computed
                            .iter()
                            .map(|&i| parts[i][2] * (weight[k] * of(&md.modes[i].shape[k])))
                            .sum()
                    })
                    .collect();
                let path = format!("{base}/{key}");
                match input.pointer(&path) {
                    Some(Value::Array(vals)) => {
                        for (k, g) in at.iter().enumerate() {
                            if *g == Complex64::new(0.0, 0.0) {
                                continue;
                            }
                            let p = join(&path, k);
                            let value = vals.get(k).and_then(Value::as_f64).unwrap_or(0.0);
                            out.push(partial(p, value, *g));
                        }
                    }
                    Some(v) => {
                        let value = v.as_f64().unwrap_or(0.0);
                        out.push(partial(path, value, at.iter().sum()));
                    }
                    None => {}
                }
            }
        }
        Structure::Frame(_) => {
            let base = "/structure/frame";
            for (i, part) in parts.iter().enumerate() {
                header(base, i, out);
                let path = join(&join(&join(base, "modes"), i), "generalized_mass");
                let value = given(input, &path, sys.modes[i].generalized_mass);
                out.push(partial(path, value, part[2]));
            }
        }
    }
}

/// ∂F/∂B at fixed (U, K): ω = UK/B (∂ω/∂B = −ω/B), K_g = K·B_g/B
/// (∂K_g/∂B = K_g(φ_g/B_g − 1/B), φ_g = 1 where B_g follows B) and the
/// widths themselves (∂Z/∂B_g where B_g follows B).
fn deck_width(
    case: &Case,
    input: &Value,
    sys: &FlutterSystem,
    follows_b: &[bool],
    lin: &Linearised,
) -> Partial {
    let b = sys.b;
    let mut g = lin.structural_omega_slope(sys) * (-lin.omega / b);
    for ((grp, f), &follows) in sys.groups.iter().zip(&lin.groups).zip(follows_b) {
        let phi = if follows { 1.0 } else { 0.0 };
        let dkg = f.kg * (phi / grp.width - 1.0 / b);
        let c = contract(&f.x, &f.values, grp.width);
        let c_slope = contract(&f.x, &f.slope, grp.width);
        g -= lin.q * (2.0 * f.kg * c + f.kg * f.kg * c_slope) * dkg;
        if follows {
            g -= lin.q * f.kg * f.kg * contract_width_slope(&f.x, &f.values, grp.width);
        }
    }
    Partial {
        path: "/deck_width".into(),
        value: given(input, "/deck_width", case.deck_width),
        g,
        omega_direct: -lin.omega / b,
    }
}
