//! The verdict of a case (`governing` in docs/results.md): which of its
//! structures (the main one, each angle of incidence of the profile, paper
//! Fig. 12, each construction stage) flutters at the lowest speed (eq. 18b,
//! the refined δ = 0 crossing), and whether that is above the design speed.

use super::findings;
use super::solve::{Solved, StructureJob};
use crate::result::{km_h, Flutter, Governing};
use crate::solver::flutter::Onset;

/// What the sweep of one structure showed, beyond its flutter point.
#[derive(Debug, Clone, PartialEq)]
pub enum Standing {
    /// A refined crossing: the structure's `flutter`.
    Flutters,
    /// Some mode is unstable at its first converged speed (m/s): flutter
    /// lies below the range.
    BelowRange { mode: String, velocity: f64 },
    /// No flutter in the range; stable up to this speed (m/s)
    /// ([`findings::stable_to`]).
    StableTo(f64),
}

/// The [`Standing`] of a solved structure.
pub fn standing(job: &StructureJob, solved: &Solved) -> Standing {
    match &solved.onset {
        Onset::Flutter(_) => Standing::Flutters,
        Onset::UnstableAtStart { mode, velocity, .. } => Standing::BelowRange {
            mode: solved.sys.modes[*mode].name.clone(),
            velocity: *velocity,
        },
        Onset::Stable => {
            let u_min = job.case.wind.u_min;
            let divergence = findings::reported_divergence(&solved.sys, &solved.sweep, u_min);
            Standing::StableTo(findings::stable_to(
                &solved.sweep,
                divergence.as_ref(),
                u_min,
                job.u_max(),
            ))
        }
    }
}

/// What the verdict takes of a structure's flutter point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point<'a> {
    pub velocity_m_s: f64,
    pub frequency_hz: f64,
    pub mode: &'a str,
}

impl<'a> From<&'a Flutter> for Point<'a> {
    fn from(f: &'a Flutter) -> Self {
        Point {
            velocity_m_s: f.velocity_m_s,
            frequency_hz: f.frequency_hz,
            mode: &f.mode,
        }
    }
}

/// One structure of the case as the verdict sees it.
pub struct Candidate<'a> {
    /// The profile angle, for a structure of the profile.
    pub angle_deg: Option<f64>,
    /// The stage's name, for a stage.
    pub stage: Option<&'a str>,
    pub flutter: Option<Point<'a>>,
    pub standing: &'a Standing,
}

/// The verdict over `candidates` (main structure first, then the profile's
/// angles, then the stages, in the case's order; ties go to the first),
/// against the design speed in m/s:
///
/// - `below_range` when some structure is already unstable at the lowest
///   speed (the first such one is named): its flutter speed is below the
///   range, so `passes` is false when that speed is at most the design
///   speed, else null;
/// - `no_flutter_in_range` when no structure flutters in the range:
///   `stable_to_m_s` is the lowest speed up to which they are all known to
///   be stable (the structure with it is named), `passes` whether that
///   reaches the design speed;
/// - otherwise the lowest flutter speed governs: `no_design_speed` without
///   a design speed, `fails` below it, `passes` at or above it.
pub fn verdict(candidates: &[Candidate], design: Option<f64>) -> Governing {
    let none = Governing {
        verdict: "no_design_speed",
        passes: None,
        velocity_m_s: None,
        velocity_km_h: None,
        frequency_hz: None,
        mode: None,
        angle_deg: None,
        stage: None,
        margin: None,
        stable_to_m_s: None,
        margin_at_least: None,
    };
    let at = |c: &Candidate, g: Governing| Governing {
        angle_deg: c.angle_deg,
        stage: c.stage.map(str::to_string),
        ..g
    };
    if let Some((c, mode, u)) = candidates.iter().find_map(|c| match c.standing {
        Standing::BelowRange { mode, velocity } => Some((c, mode, *velocity)),
        _ => None,
    }) {
        let g = Governing {
            verdict: "below_range",
            passes: design.filter(|d| u <= *d).map(|_| false),
            mode: Some(mode.clone()),
            ..none
        };
        return at(c, g);
    }
    let lowest = candidates
        .iter()
        .filter_map(|c| c.flutter.map(|f| (c, f)))
        .min_by(|a, b| a.1.velocity_m_s.total_cmp(&b.1.velocity_m_s));
    match lowest {
        Some((c, f)) => {
            let u = f.velocity_m_s;
            let (verdict, passes) = match design {
                None => ("no_design_speed", None),
                Some(d) if u < d => ("fails", Some(false)),
                Some(_) => ("passes", Some(true)),
            };
            let g = Governing {
                verdict,
                passes,
                velocity_m_s: Some(u),
                velocity_km_h: Some(km_h(u)),
                frequency_hz: Some(f.frequency_hz),
                mode: Some(f.mode.to_string()),
                margin: design.map(|d| u / d),
                ..none
            };
            at(c, g)
        }
        None => {
            let stable = candidates
                .iter()
                .filter_map(|c| match c.standing {
                    Standing::StableTo(u) => Some((c, *u)),
                    _ => None,
                })
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let Some((c, u)) = stable else {
                // unreachable for a case (its main structure is a candidate
                // and has a standing), kept total
                return Governing {
                    verdict: "no_flutter_in_range",
                    ..none
                };
            };
            let g = Governing {
                verdict: "no_flutter_in_range",
                passes: design.map(|d| u >= d),
                stable_to_m_s: Some(u),
                margin_at_least: design.map(|d| u / d),
                ..none
            };
            at(c, g)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn flutter(u: f64, mode: &str) -> Point<'_> {
        Point {
            velocity_m_s: u,
            frequency_hz: 0.2,
            mode,
        }
    }

    #[test]
    fn the_lowest_flutter_speed_governs_and_ties_go_to_the_first() {
        let (a, b) = (flutter(50.0, "t"), flutter(40.0, "h"));
        let fl = Standing::Flutters;
        let c = [
            Candidate {
                angle_deg: None,
                stage: None,
                flutter: Some(a),
                standing: &fl,
            },
            Candidate {
                angle_deg: Some(3.0),
                stage: None,
                flutter: Some(b),
                standing: &fl,
            },
            Candidate {
                angle_deg: None,
                stage: Some("s"),
                flutter: Some(b),
                standing: &fl,
            },
        ];
        let g = verdict(&c, Some(45.0));
        assert_eq!((g.verdict, g.passes), ("fails", Some(false)));
        assert_eq!((g.angle_deg, g.stage.as_deref()), (Some(3.0), None));
        assert_eq!(g.mode.as_deref(), Some("h"));
        assert_eq!(g.margin, Some(40.0 / 45.0));
        let g = verdict(&c, Some(40.0));
        assert_eq!(
            (g.verdict, g.passes),
            ("passes", Some(true)),
            "at the design speed"
        );
        assert_eq!(verdict(&c, None).verdict, "no_design_speed");
    }

    #[test]
    fn without_flutter_it_passes_only_up_to_what_is_known() {
        let (to_u_max, shorter) = (Standing::StableTo(100.0), Standing::StableTo(70.0));
        let c = [
            Candidate {
                angle_deg: None,
                stage: None,
                flutter: None,
                standing: &to_u_max,
            },
            Candidate {
                angle_deg: None,
                stage: Some("s"),
                flutter: None,
                standing: &shorter,
            },
        ];
        let g = verdict(&c, Some(80.0));
        assert_eq!((g.verdict, g.passes), ("no_flutter_in_range", Some(false)));
        assert_eq!(
            (g.stable_to_m_s, g.stage.as_deref()),
            (Some(70.0), Some("s"))
        );
        assert_eq!(g.margin_at_least, Some(70.0 / 80.0));
        assert_eq!((g.velocity_m_s, g.margin), (None, None));
        let g = verdict(&c, Some(60.0));
        assert_eq!(g.passes, Some(true));
        let g = verdict(&c, None);
        assert_eq!(
            (g.verdict, g.passes, g.margin_at_least),
            ("no_flutter_in_range", None, None)
        );
    }

    #[test]
    fn flutter_below_the_range_comes_first() {
        let a = flutter(30.0, "t");
        let (fl, below) = (
            Standing::Flutters,
            Standing::BelowRange {
                mode: "h".into(),
                velocity: 20.0,
            },
        );
        let c = [
            Candidate {
                angle_deg: None,
                stage: None,
                flutter: Some(a),
                standing: &fl,
            },
            Candidate {
                angle_deg: Some(-3.0),
                stage: None,
                flutter: None,
                standing: &below,
            },
        ];
        let g = verdict(&c, Some(25.0));
        assert_eq!((g.verdict, g.passes), ("below_range", Some(false)));
        assert_eq!(
            (g.angle_deg, g.mode.as_deref(), g.velocity_m_s),
            (Some(-3.0), Some("h"), None)
        );
        assert_eq!(
            verdict(&c, Some(15.0)).passes,
            None,
            "below 20 m/s, maybe above 15"
        );
    }
}
