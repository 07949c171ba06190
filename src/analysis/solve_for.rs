//! The value of one numeric input that meets a target flutter speed
//! (`pkflutter --solve-for`, docs/solve-for.md): the value θ of the number
//! at a JSON pointer of the case for which the governing flutter speed
//! (`governing.velocity_m_s`, docs/results.md) equals a target, M × the
//! design speed or a given speed.
//!
//! Method: a root of r(θ) = U_f(θ) − U_target, from the value written in
//! the case, by safeguarded Newton steps.
//!
//! - The slope is the exact dU_f/dθ of the sensitivity machinery (implicit
//!   differentiation of the flutter determinant, docs/method.md) when the
//!   main structure governs and the input is among its sensitivities;
//!   otherwise (an angle of incidence or a stage governs, whose derivative
//!   is not computed, or an input without one) the slope of the secant
//!   through the last two values analysed, started by a small probe step.
//! - Before the target is crossed a step is at most |θ| (at most 10⁻³ when
//!   θ is smaller), so a value can double or go to zero but not jump by
//!   orders of magnitude; a step that does not reduce |r| is halved back
//!   toward the best value (a line search); a value the case reader
//!   refuses (outside its documented range, docs/case-format.md) is
//!   "beyond the range" and is halved back toward the last value read.
//! - Once two values give residuals of opposite sign they are kept as a
//!   bracket; a step that leaves the bracket, or a value that does not
//!   halve |r|, is replaced by bisection. U_f can kink where the critical
//!   mode (or the governing structure) changes; there the Newton slope is
//!   wrong on one side, the bracket still converges, and
//!   [`Solved::notes`] says where the change was seen.
//!
//! Tolerance: |U_f − U_target| ≤ 10⁻⁹ × U_target. The flutter speed of an
//! analysis is the refined δ = 0 crossing (docs/method.md, eq. 18b),
//! converged far below that, so the residual is a smooth function of θ at
//! that scale and the tolerance is reached in a few steps; re-running the
//! case with the returned value gives the same U_f bit for bit (the value
//! is written to the case as the same f64). When the bracket shrinks to
//! adjacent floating-point values without meeting the tolerance, U_f jumps
//! there (the flutter point leaves the wind range, or a mode's branch
//! ends) and no value meets the target: that is reported as unreachable,
//! with the best value found.
//!
//! Without flutter in the wind range a value's residual has a sign but no
//! size (`no_flutter_in_range`: above any target in the range;
//! `below_range`: below); such values serve as bracket ends only. The
//! start itself must flutter in the range. The case's `uncertainty` block
//! is left out of the analyses (it does not change the governing speed).

use crate::analysis::{add_sensitivity, analyze, Options};
use crate::case::parse_case;
use crate::error::{Error, ErrorCode};
use serde_json::Value;

/// What the governing flutter speed must equal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// M × the case's design speed (`--margin M`).
    Margin(f64),
    /// A speed in the case's wind unit (`wind.unit`; `--target-speed U`).
    Speed(f64),
}

/// The value found (`pkflutter --solve-for` prints the first five fields).
#[derive(Debug, Clone, PartialEq)]
pub struct Solved {
    /// The JSON pointer solved for.
    pub parameter: String,
    /// Its value that meets the target.
    pub value: f64,
    /// The governing flutter speed there, m/s.
    pub velocity_m_s: f64,
    /// `governing.margin` there (null without a design speed).
    pub margin: Option<f64>,
    /// Values analysed after the start.
    pub iterations: usize,
    /// The target speed, m/s.
    pub target_m_s: f64,
    /// Where the critical mode or the governing structure changed between
    /// values analysed (a kink of U_f), in words.
    pub notes: Vec<String>,
}

impl Solved {
    /// `{"parameter", "value", "velocity_m_s", "margin", "iterations"}`.
    pub fn to_json(&self) -> Value {
        serde_json::json!({
            "parameter": self.parameter,
            "value": self.value,
            "velocity_m_s": self.velocity_m_s,
            "margin": self.margin,
            "iterations": self.iterations,
        })
    }
}

/// The most values analysed before giving up.
const MAX_ITERATIONS: usize = 100;
/// The relative tolerance on the governing flutter speed.
pub const TOLERANCE: f64 = 1e-9;

/// One value analysed.
#[derive(Debug, Clone)]
struct Point {
    x: f64,
    /// U_f − target in m/s; ±infinity without flutter in the range.
    r: f64,
    /// The governing flutter speed, m/s.
    u: Option<f64>,
    margin: Option<f64>,
    /// dU_f/dθ, exact, when the main structure governs.
    slope: Option<f64>,
    /// What governs, in words (the structure and the critical mode).
    what: String,
}

/// The value of the number at `pointer` in the case `input` for which the
/// governing flutter speed meets `target` (module documentation), the
/// analyses run with `options`. Errors: `invalid_input` at the pointer
/// (named with `--solve-for`) when it points to nothing or to a
/// non-number, at `/design_speed` for a margin without a design speed, for
/// a target that is not a positive number; `no_convergence` at the pointer
/// when no value in the input's range meets the target, with the best
/// value found and the margin it gives.
pub fn solve_for(
    input: &Value,
    pointer: &str,
    target: Target,
    options: &Options,
) -> Result<Solved, Error> {
    let bad = |path: &str, m: String| Error::one(ErrorCode::InvalidInput, path, m);
    let x0 = match input.pointer(pointer) {
        None => {
            return Err(bad(
                pointer,
                format!("--solve-for \"{pointer}\": the case has nothing at this JSON pointer"),
            ))
        }
        Some(v) => v.as_f64().filter(|_| v.is_number()).ok_or_else(|| {
            bad(
                pointer,
                format!("--solve-for \"{pointer}\": the value there is {v}, not a number"),
            )
        })?,
    };
    let case = parse_case(input)?;
    let target_m_s = match target {
        Target::Margin(m) if !(m.is_finite() && m > 0.0) => {
            return Err(bad(
                "",
                format!("--margin must be a positive number, got {m}"),
            ))
        }
        Target::Speed(u) if !(u.is_finite() && u > 0.0) => {
            return Err(bad(
                "",
                format!("--target-speed must be a positive speed, got {u}"),
            ))
        }
        Target::Margin(m) => match case.design_speed {
            Some(d) => m * d,
            None => return Err(bad(
                "/design_speed",
                "--margin needs the case's design_speed (the margin is the flutter speed over it); give one, or use --target-speed".into(),
            )),
        },
        Target::Speed(u) => u * case.wind.unit.to_m_s(),
    };
    let mut work = input.clone();
    if !pointer.starts_with("/uncertainty") {
        if let Value::Object(o) = &mut work {
            o.remove("uncertainty");
        }
    }
    let eval = |x: f64, work: &mut Value| -> Result<Option<Point>, Error> {
        *work.pointer_mut(pointer).expect("the pointer was checked") = Value::from(x);
        let Ok(case) = parse_case(work) else {
            return Ok(None);
        };
        let run = analyze(&case, options)?;
        let g = &run.analysis.governing;
        let main = g.angle_deg.is_none() && g.stage.is_none();
        let where_ = match (&g.angle_deg, &g.stage) {
            (Some(a), _) => format!("angle {a}°"),
            (_, Some(s)) => format!("stage {s}"),
            _ => "the main structure".into(),
        };
        let what = match (g.velocity_m_s, g.verdict) {
            (Some(_), _) => format!("{where_}, mode {}", g.mode.as_deref().unwrap_or("?")),
            (None, "below_range") => format!("{where_} unstable below the wind range"),
            (None, _) => "no flutter in the wind range".to_string(),
        };
        let (u, margin) = (g.velocity_m_s, g.margin);
        let r = match (u, g.verdict) {
            (Some(u), _) => u - target_m_s,
            (None, "below_range") => f64::NEG_INFINITY,
            (None, _) => f64::INFINITY,
        };
        let slope = if main && u.is_some() {
            let (_, s) = add_sensitivity(&case, work, run.analysis)?;
            s.and_then(|s| s.inputs.into_iter().find(|i| i.path == pointer))
                .map(|i| i.d_velocity)
        } else {
            None
        };
        Ok(Some(Point {
            x,
            r,
            u,
            margin,
            slope,
            what,
        }))
    };
    let start = eval(x0, &mut work)?.expect("the case was read");
    if !start.r.is_finite() {
        return Err(Error::one(
            ErrorCode::InvalidInput,
            pointer,
            format!("--solve-for \"{pointer}\": the case does not flutter in its wind range at the current value {x0} ({}), so there is no flutter speed to start from; widen the wind range or start from a value that flutters", start.what),
        ));
    }
    let tol = TOLERANCE * target_m_s;
    let mut notes = Vec::new();
    let mut best = start;
    // the most recent finite value other than `best`, for the secant
    let mut prev: Option<Point> = None;
    // (below the target, above it)
    let mut bracket: Option<(Point, Point)> = None;
    let mut pending: Option<f64> = None;
    let mut bisect = false;
    let mut iterations = 0;
    let unreachable = |best: &Point, why: &str| {
        let margin = best
            .margin
            .map_or(String::new(), |m| format!(", margin {m}"));
        Error::one(
            ErrorCode::NoConvergence,
            pointer,
            format!(
                "--solve-for \"{pointer}\": no value reaches the target of {target_m_s} m/s: {why}; the best value found is {} (governing flutter speed {} m/s{margin}, {})",
                best.x,
                best.u.map_or("none".to_string(), |u| u.to_string()),
                best.what
            ),
        )
    };
    while best.r.abs() > tol {
        if iterations == MAX_ITERATIONS {
            return Err(unreachable(
                &best,
                &format!("not met after {MAX_ITERATIONS} analyses"),
            ));
        }
        let mut probe = false;
        let x = if let Some(x) = pending.take() {
            x
        } else if let Some((lo, hi)) = &bracket {
            let (a, b) = (lo.x.min(hi.x), lo.x.max(hi.x));
            if b - a <= 4.0 * f64::EPSILON * a.abs().max(b.abs()) {
                return Err(unreachable(
                    &best,
                    &format!(
                        "U_f jumps across the target between {} and {} (from {} to {})",
                        lo.x, hi.x, lo.what, hi.what
                    ),
                ));
            }
            let step = slope_of(&best, prev.as_ref()).map(|s| best.x - best.r / s);
            match step {
                Some(x) if !bisect && x > a && x < b => x,
                _ => 0.5 * (a + b),
            }
        } else {
            match slope_of(&best, prev.as_ref()) {
                Some(0.0) => {
                    return Err(unreachable(
                        &best,
                        "the flutter speed does not change with this input here",
                    ))
                }
                Some(s) => {
                    let limit = best.x.abs().max(1e-3);
                    best.x + (-best.r / s).clamp(-limit, limit)
                }
                None => {
                    probe = true;
                    best.x + 1e-4 * best.x.abs().max(1e-3)
                }
            }
        };
        iterations += 1;
        let Some(p) = eval(x, &mut work)? else {
            // beyond the input's range: step back to its end, found by
            // bisection between the best value and this one on the case
            // reader alone (no analysis)
            let edge = range_edge(&mut work, pointer, best.x, x);
            if edge == best.x {
                return Err(unreachable(
                    &best,
                    &format!(
                        "the input's range ends at {edge} (the case reader refuses values beyond)"
                    ),
                ));
            }
            pending = Some(edge);
            continue;
        };
        if p.what != best.what {
            let note = format!(
                "the governing flutter point changes between {} ({}) and {} ({}): U_f may kink there",
                best.x, best.what, p.x, p.what
            );
            if !notes.contains(&note) {
                notes.push(note);
            }
        }
        // the bracket, once the target is crossed
        let crossed = p.r.signum() != best.r.signum();
        match &mut bracket {
            Some((lo, hi)) => {
                if p.r < 0.0 {
                    *lo = p.clone();
                } else {
                    *hi = p.clone();
                }
            }
            None if crossed => {
                bracket = Some(if p.r < 0.0 {
                    (p.clone(), best.clone())
                } else {
                    (best.clone(), p.clone())
                });
            }
            None => {}
        }
        if !p.r.is_finite() {
            // a bracket end only (or, same side, too far: halve back)
            if bracket.is_none() {
                pending = Some(0.5 * (best.x + p.x));
            }
            bisect = true;
            continue;
        }
        let improved = p.r.abs() < best.r.abs();
        bisect = p.r.abs() > 0.5 * best.r.abs();
        if improved {
            prev = Some(std::mem::replace(&mut best, p));
        } else {
            if bracket.is_none() && !probe {
                // a line search: halve the step back toward the best value
                let half = 0.5 * (best.x + p.x);
                if half == best.x || half == p.x {
                    return Err(unreachable(
                        &best,
                        "the flutter speed comes no closer to it on this side (U_f is flat or at a local extremum here)",
                    ));
                }
                pending = Some(half);
            }
            prev = Some(p);
        }
    }
    Ok(Solved {
        parameter: pointer.to_string(),
        value: best.x,
        velocity_m_s: best.u.expect("a finite residual has a speed"),
        margin: best.margin,
        iterations,
        target_m_s,
        notes,
    })
}

/// The slope at `best`: the exact derivative when it has one, else the
/// secant through `prev`.
fn slope_of(best: &Point, prev: Option<&Point>) -> Option<f64> {
    best.slope.filter(|s| s.is_finite()).or_else(|| {
        let p = prev?;
        let s = (best.r - p.r) / (best.x - p.x);
        (s.is_finite() && p.x != best.x).then_some(s)
    })
}

/// The last value between `good` (read) and `refused` (refused by the case
/// reader) that the reader takes, to 10⁻¹² relative: the end of the input's
/// range on that side; `good` itself when the end is closer than that.
fn range_edge(work: &mut Value, pointer: &str, good: f64, refused: f64) -> f64 {
    let (mut a, mut b) = (good, refused);
    for _ in 0..60 {
        let m = 0.5 * (a + b);
        if m == a || m == b || (b - a).abs() <= 1e-12 * a.abs().max(b.abs()) {
            break;
        }
        *work.pointer_mut(pointer).expect("the pointer was checked") = Value::from(m);
        if parse_case(work).is_ok() {
            a = m;
        } else {
            b = m;
        }
    }
    a
}
