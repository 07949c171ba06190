//! Writing the result document (docs/results.md): a solved structure into
//! its [`StructureResult`], the structures of a case into the
//! [`Analysis`], and the last check that no number in it is NaN or
//! infinite.

use super::governing::{self, Candidate, Standing};
use super::solve::{Solved, StructureJob};
use crate::case::{Case, Incidence};
use crate::criterion::scanlan::Outcome;
use crate::result::*;
use crate::solver::first_crossing::FirstCrossing;
use crate::solver::flutter::{self, Onset};

/// The result of one solved structure: its flutter point with the
/// mechanism there, each mode's properties, onset and curves, and
/// Scanlan's criterion per mode.
pub fn structure_result(job: &StructureJob, solved: &Solved) -> StructureResult {
    let sys = &solved.sys;
    let flutter = match &solved.onset {
        Onset::Flutter(fp) => {
            let k = fp.p.im;
            Some(Flutter {
                velocity_m_s: fp.velocity,
                velocity_km_h: km_h(fp.velocity),
                frequency_hz: flutter::frequency_hz(sys, fp.velocity, fp.p),
                reduced_velocity: 2.0 * std::f64::consts::PI / k,
                reduced_frequency: k,
                mode: sys.modes[fp.mode].name.clone(),
                kind: fp.kind.as_str(),
                mechanism: crate::mechanism::compute(sys, job.structure, fp.velocity, k),
            })
        }
        Onset::UnstableAtStart { .. } | Onset::Stable => None,
    };
    let modes = sys
        .modes
        .iter()
        .zip(&solved.sweep.curves)
        .zip(&solved.crossings)
        .map(|((md, c), crossing)| ModeResult {
            name: md.name.clone(),
            natural_frequency_hz: md.frequency_hz,
            mechanical_damping_ratio: md.damping_ratio,
            generalized_mass: md.generalized_mass,
            onset: crossing.map(|(u, p)| ModeOnset {
                velocity_m_s: u,
                velocity_km_h: km_h(u),
                frequency_hz: flutter::frequency_hz(sys, u, p),
            }),
            curve: Curve {
                velocity_m_s: c.velocity.clone(),
                delta: c.p.iter().map(|p| flutter::delta(*p)).collect(),
                damping_ratio: c.p.iter().map(|p| flutter::damping_ratio(*p)).collect(),
                frequency_hz: c
                    .velocity
                    .iter()
                    .zip(&c.p)
                    .map(|(u, p)| flutter::frequency_hz(sys, *u, *p))
                    .collect(),
            },
        })
        .collect();
    let scanlan = solved
        .scanlan
        .iter()
        .enumerate()
        .map(|(i, outcome)| match outcome {
            Outcome::Flutter(s) => Some(Scanlan {
                mode: sys.modes[i].name.clone(),
                velocity_m_s: s.velocity,
                velocity_km_h: km_h(s.velocity),
                frequency_hz: s.frequency_hz,
            }),
            Outcome::BelowRange | Outcome::Divergence { .. } | Outcome::None => None,
        })
        .collect();
    StructureResult {
        flutter,
        modes,
        scanlan,
    }
}

/// One angle of a flutter profile: its flutter point, Scanlan's criterion
/// and the margin to the design speed.
pub fn profile_point(case: &Case, inc: &Incidence, r: StructureResult) -> ProfilePoint {
    ProfilePoint {
        angle_deg: inc.angle_deg,
        derivatives: case.set_names[inc.set].clone(),
        margin: case
            .design_speed
            .zip(r.flutter.as_ref())
            .map(|(d, f)| f.velocity_m_s / d),
        flutter: r.flutter,
        scanlan: r.scanlan,
    }
}

/// The whole result document of a case from the results of its
/// structures: the margin of the lowest flutter speed (main and profile)
/// to the design speed, the verdict over every structure (`standings`:
/// main, profile angles, stages, in that order, [`governing::verdict`]),
/// and the uncertainty of the main flutter speed when the case asks for it.
pub fn analysis(
    case: &Case,
    main: StructureResult,
    profile: Option<Vec<ProfilePoint>>,
    stages: Option<Vec<StageResult>>,
    standings: &[Standing],
    warnings: Vec<Warning>,
    samples: Option<&[FirstCrossing]>,
) -> Analysis {
    let governing = {
        let structures = std::iter::once((None, None, &main.flutter))
            .chain(
                profile
                    .iter()
                    .flatten()
                    .map(|p| (Some(p.angle_deg), None, &p.flutter)),
            )
            .chain(
                stages
                    .iter()
                    .flatten()
                    .map(|s| (None, Some(s.name.as_str()), &s.result.flutter)),
            );
        let candidates: Vec<Candidate> = structures
            .zip(standings)
            .map(|((angle_deg, stage, flutter), standing)| Candidate {
                angle_deg,
                stage,
                flutter: flutter.as_ref().map(Into::into),
                standing,
            })
            .collect();
        assert_eq!(
            candidates.len(),
            standings.len(),
            "one standing per structure"
        );
        governing::verdict(&candidates, case.design_speed)
    };
    let lowest = main
        .flutter
        .iter()
        .chain(profile.iter().flatten().filter_map(|p| p.flutter.as_ref()))
        .map(|f| f.velocity_m_s)
        .fold(f64::INFINITY, f64::min);
    let margin = case
        .design_speed
        .filter(|_| lowest.is_finite())
        .map(|d| lowest / d);
    let main_point = main
        .flutter
        .as_ref()
        .map(|f| (f.velocity_m_s, f.reduced_frequency));
    let uncertainty = crate::uncertainty::for_case(case, main_point, samples);
    Analysis {
        name: case.name.clone(),
        method: case.method.as_str(),
        aerodynamic_damping: case.aerodynamic_damping.as_str(),
        derivative_convention: case.convention.map(|c| c.to_json()),
        air_density: case.air_density,
        deck_width: case.deck_width,
        wind_m_s: [case.wind.u_min, case.wind.u_max, case.wind.u_step],
        main,
        profile,
        design_speed_m_s: case.design_speed,
        margin,
        governing,
        stages,
        structure_modes: case.structure_modes.as_ref().map(|m| m.to_json()),
        uncertainty,
        warnings,
        version: env!("CARGO_PKG_VERSION"),
    }
}
