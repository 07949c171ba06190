//! Every warning of a result (`warnings` in docs/results.md): its code and
//! its English text are written here and nowhere else. The facts come from
//! the solution (`super::solve`) and what it says about itself
//! (`super::findings`).

use super::findings::{self, CurveExtrapolation, Divergence, Merged};
use super::solve::{Solved, StructureJob};
use crate::aero::{AeroDamping, FlutterSystem};
use crate::criterion::scanlan::Outcome;
use crate::derivatives::{Interpolation, Source};
use crate::error::join;
use crate::result::{km_h, Warning};
use crate::solver::flutter::Onset;
use crate::solver::sweep::Failure;
use crate::solver::{Method, PointFailure};

fn warn(code: &'static str, message: String) -> Warning {
    Warning {
        code,
        message,
        path: None,
        velocity_m_s: None,
        mode: None,
    }
}

/// The warnings of one solved structure, in the order the result lists
/// them: the flutter point (or why there is none), static divergence, the
/// sweep's points, then Scanlan's criterion mode by mode.
pub fn for_structure(job: &StructureJob, solved: &Solved) -> Vec<Warning> {
    let (label, sys, sw) = (job.label.as_str(), &solved.sys, &solved.sweep);
    let mut out = Vec::new();
    let divergence = findings::reported_divergence(sys, sw, job.case.wind.u_min);
    let flutter_speed = match &solved.onset {
        Onset::Flutter(fp) => {
            let k = fp.p.im;
            for set in findings::extrapolated_sets(sys, k) {
                out.push(flutter_extrapolated(label, sys, set, k, fp.velocity));
            }
            Some(fp.velocity)
        }
        Onset::UnstableAtStart {
            mode,
            velocity,
            delta,
        } => {
            out.push(unstable_at_lowest_speed(
                label,
                &sys.modes[*mode].name,
                *velocity,
                *delta,
            ));
            None
        }
        Onset::Stable => {
            out.push(no_flutter_in_range(job, solved, divergence.as_ref()));
            None
        }
    };
    if let Some(d) = &divergence {
        out.push(static_divergence(label, sys, d, flutter_speed));
    }
    out.extend(point_failures(label, sys, &sw.failures));
    // profile angles report no curves, so extrapolation along curves that are
    // not shown is not reported (flutter_extrapolated still is)
    if job.curves_shown() {
        if let Some(x) = findings::curve_extrapolation(sys, sw) {
            out.push(curve_extrapolated(label, sys, &x));
        }
    }
    // pK-F cannot tell modes apart once their roots coincide (paper, Table 3 case)
    if job.case.method == Method::Pkf {
        for m in findings::merged_modes(sw) {
            out.push(modes_merged(label, sys, &m));
        }
    }
    for (i, outcome) in solved.scanlan.iter().enumerate() {
        let name = &sys.modes[i].name;
        match outcome {
            Outcome::BelowRange => out.push(scanlan_below_range(label, name)),
            Outcome::Divergence { velocity } => {
                out.push(scanlan_divergence(label, name, *velocity))
            }
            Outcome::Flutter(_) | Outcome::None => {}
        }
    }
    out
}

/// A warning of the structure at angle of incidence `i` concerns that
/// angle, unless it names a field of its own.
pub fn at_incidence(mut w: Warning, i: usize) -> Warning {
    w.path.get_or_insert_with(|| join("/incidence", i));
    w
}

/// `sensitivity_unavailable`: the flutter speed has no sensitivities, for
/// `reason` ([`crate::sensitivity`]).
pub fn sensitivity_unavailable(reason: String, flutter_speed: Option<f64>) -> Warning {
    let mut w = warn("sensitivity_unavailable", reason);
    w.velocity_m_s = flutter_speed;
    w
}

/// The reason of [`sensitivity_unavailable`] when there is no flutter point.
pub const NO_FLUTTER_TO_DIFFERENTIATE: &str =
    "no sensitivities: there is no flutter point in the range to differentiate (see the other warnings)";

fn flutter_extrapolated(
    label: &str,
    sys: &FlutterSystem,
    set: usize,
    k: f64,
    velocity: f64,
) -> Warning {
    let beyond = if held(sys, set) {
        "its Polimi coefficients there are held at the table's end values"
    } else {
        "its derivatives there are linear extrapolations"
    };
    let mut w = warn(
        "flutter_extrapolated",
        format!(
            "{label}the flutter point (U/(NB) = {:.3}) lies outside the reduced-velocity range of derivative set \"{}\"; {beyond}",
            2.0 * std::f64::consts::PI / k,
            sys.set_names[set]
        ),
    );
    w.path = Some(join(&join("/derivatives", &sys.set_names[set]), "table"));
    w.velocity_m_s = Some(velocity);
    w
}

fn unstable_at_lowest_speed(label: &str, mode: &str, velocity: f64, delta: f64) -> Warning {
    let mut w = warn(
        "unstable_at_lowest_speed",
        format!(
            "{label}mode \"{mode}\" is already unstable (δ = {delta:.4}) at the lowest speed {velocity:.3} m/s ({:.2} km/h): flutter lies below the range; lower wind.u_min",
            km_h(velocity)
        ),
    );
    w.path = Some("/wind/u_min".into());
    w.velocity_m_s = Some(velocity);
    w.mode = Some(mode.to_string());
    w
}

/// `no_flutter_in_range`, saying up to which speed the deck is known to be
/// stable, and why no further.
fn no_flutter_in_range(
    job: &StructureJob,
    solved: &Solved,
    divergence: Option<&Divergence>,
) -> Warning {
    let (label, sw) = (job.label.as_str(), &solved.sweep);
    let u_max = job.u_max();
    let converged: usize = sw.curves.iter().map(|c| c.p.len()).sum();
    let stable_to = findings::stable_to(sw, divergence, job.case.wind.u_min, u_max);
    let message = if let Some(d) = divergence {
        let name = &solved.sys.modes[d.mode].name;
        let (u, before) = (d.velocity, d.stable_to);
        format!(
            "{label}no flutter in the range, but the frequency of mode \"{name}\" falls to zero at {u:.3} m/s (static divergence): the deck is stable only up to {before:.3} m/s ({:.2} km/h), the last speed before",
            km_h(before)
        )
    } else if converged == 0 {
        format!("{label}no flutter found, but no point of the sweep converged ({} points did not converge): the result says nothing about stability", sw.failures.len())
    } else if !sw.failures.is_empty() {
        format!(
            "{label}no flutter found in the range: δ < 0 at every converged point up to {u_max:.3} m/s ({:.2} km/h), but {} points did not converge (see the other warnings)",
            km_h(u_max),
            sw.failures.len()
        )
    } else {
        format!(
            "{label}no flutter in the range: every computed mode stays stable up to {u_max:.3} m/s ({:.2} km/h)",
            km_h(u_max)
        )
    };
    let mut w = warn("no_flutter_in_range", message);
    w.path = Some("/wind/u_max".into());
    w.velocity_m_s = Some(stable_to);
    w
}

fn static_divergence(
    label: &str,
    sys: &FlutterSystem,
    d: &Divergence,
    flutter_speed: Option<f64>,
) -> Warning {
    let name = &sys.modes[d.mode].name;
    let (u, before) = (d.velocity, d.stable_to);
    let below = match flutter_speed {
        Some(f) if f > u => {
            format!(", below the flutter speed {f:.3} m/s: divergence comes first")
        }
        _ => String::new(),
    };
    let mut w = warn(
        "static_divergence",
        format!("{label}static divergence: the frequency of mode \"{name}\" falls to zero between {before:.3} and {u:.3} m/s ({:.2} km/h){below}; the aerodynamic stiffness (e.g. a large positive A3*) cancels the structural stiffness there", km_h(u)),
    );
    w.velocity_m_s = Some(u);
    w.mode = Some(name.clone());
    w
}

/// One warning per point of the sweep without a root, the first
/// [`MAX_LISTED`] of them, then how many more.
fn point_failures(label: &str, sys: &FlutterSystem, failures: &[Failure]) -> Vec<Warning> {
    const MAX_LISTED: usize = 10;
    let mut out = Vec::new();
    for (n, f) in failures.iter().enumerate() {
        if n == MAX_LISTED {
            out.push(warn(
                "no_convergence",
                format!(
                    "{label}{} more points did not converge",
                    failures.len() - MAX_LISTED
                ),
            ));
            break;
        }
        let name = &sys.modes[f.mode].name;
        let (code, msg) = match f.reason {
            PointFailure::NoConvergence { iterations } => (
                "no_convergence",
                format!("{label}mode \"{name}\" did not converge at {:.3} m/s ({iterations} iterations); the point is left out of its curve and the sweep goes on", f.velocity),
            ),
            PointFailure::FrequencyCollapsed if sys.damping == AeroDamping::Complex => (
                "frequency_collapsed",
                format!("{label}the frequency of mode \"{name}\" fell to zero at {:.3} m/s: with \"aerodynamic_damping\": \"complex\" the mode is overdamped there (its root is real, damping ratio 1) or diverges statically (run \"harmonic\" to tell: a divergence speed is the same in both); the point is left out", f.velocity),
            ),
            PointFailure::FrequencyCollapsed => (
                "frequency_collapsed",
                format!("{label}the frequency of mode \"{name}\" fell to zero at {:.3} m/s: static divergence, or derivatives that remove all stiffness; the point is left out", f.velocity),
            ),
        };
        let mut w = warn(code, msg);
        w.velocity_m_s = Some(f.velocity);
        w.mode = Some(name.clone());
        out.push(w);
    }
    out
}

/// Whether set `set` is a Polimi table, whose coefficients are held
/// constant beyond its ends rather than extrapolated (docs/method.md §1).
fn held(sys: &FlutterSystem, set: usize) -> bool {
    matches!(&sys.sets[set], Source::Table(t) if t.interpolation == Interpolation::Polimi)
}

fn curve_extrapolated(label: &str, sys: &FlutterSystem, x: &CurveExtrapolation) -> Warning {
    let names: Vec<String> = x
        .sets
        .iter()
        .map(|&s| format!("\"{}\"", sys.set_names[s]))
        .collect();
    let how = if x.sets.iter().any(|&s| held(sys, s)) {
        "read beyond their range (Scanlan-form tables extrapolated linearly, Polimi coefficients held at the end values)"
    } else {
        "extrapolated linearly"
    };
    let mut w = warn(
        "curve_extrapolated",
        format!(
            "{label}derivative tables ({}) were {how} at {} of {} computed points (speeds {:.2} to {:.2} m/s); the curves there rest on extrapolated derivatives",
            names.join(", "),
            x.points,
            x.total,
            x.lo,
            x.hi
        ),
    );
    w.path = Some(join(
        &join("/derivatives", &sys.set_names[x.sets[0]]),
        "table",
    ));
    w
}

fn modes_merged(label: &str, sys: &FlutterSystem, m: &Merged) -> Warning {
    let mut w = warn(
        "modes_merged",
        format!(
            "{label}modes \"{}\" and \"{}\" converged to the same root from {:.3} m/s on; the pK-F iteration cannot tell them apart there (try method \"eigen\")",
            sys.modes[m.first].name, sys.modes[m.second].name, m.velocity
        ),
    );
    w.velocity_m_s = Some(m.velocity);
    w
}

fn scanlan_below_range(label: &str, mode: &str) -> Warning {
    let mut w = warn(
        "scanlan_below_range",
        format!(
            "{label}Scanlan's criterion finds mode \"{mode}\" already unstable at the lowest speed"
        ),
    );
    w.mode = Some(mode.to_string());
    w
}

fn scanlan_divergence(label: &str, mode: &str, velocity: f64) -> Warning {
    let mut w = warn(
        "scanlan_divergence",
        format!("{label}Scanlan's criterion: the stiffness of mode \"{mode}\" vanishes at about {velocity:.3} m/s (static divergence) before any damping-driven flutter"),
    );
    w.mode = Some(mode.to_string());
    w.velocity_m_s = Some(velocity);
    w
}
