//! The summary CSV: one row per structure and mode with the pK-F flutter
//! point (on the critical mode's row), Scanlan's criterion, the mode's
//! properties and the design-speed margin; then one `governing` row with the
//! verdict over every structure (docs/results.md, `governing`).

use super::csv::csv_field;
use super::document::{elements, field, inconsistent, optional, At, Field};
use crate::error::Error;
use serde_json::Value;

/// Header row of [`summary_csv`].
pub const HEADER: &str = "structure,angle_deg,derivatives,mode,pkf_velocity_m_s,pkf_velocity_km_h,pkf_frequency_hz,kind,scanlan_velocity_m_s,scanlan_velocity_km_h,scanlan_frequency_hz,natural_frequency_hz,mechanical_damping_ratio,generalized_mass,margin,verdict,passes,stage\n";

/// The summary of a result document as CSV (columns `HEADER`): rows of the
/// main structure (`structure` = `main`), then of each profile angle
/// (`profile`, with `angle_deg` and `derivatives`; the modes are the main
/// structure's), then of each construction stage (its name). The flutter
/// columns and `margin` (flutter speed / design speed) are filled on the
/// critical mode's row only; the Scanlan columns where the criterion finds
/// flutter. The last row is the document's `governing` verdict
/// (`governing_row`); `verdict`, `passes` and `stage` are empty on every
/// other row. Empty cells mean "none".
pub fn summary_csv(result: &Value) -> Result<String, Error> {
    let root = At::root(result);
    let mut out = String::from(HEADER);
    let main_modes = field(root, "modes")?;
    let margin = optional(root, "margin")?;
    block(&mut out, "main", None, root, &main_modes, margin.as_ref())?;
    if let Some(profile) = optional(root, "profile")? {
        for point in elements(profile.at())? {
            let angle = field(point.at(), "angle_deg")?.at().number()?;
            let set = field(point.at(), "derivatives")?;
            let set = set.at().string()?;
            let margin = optional(point.at(), "margin")?;
            block(
                &mut out,
                "profile",
                Some((angle, set)),
                point.at(),
                &main_modes,
                margin.as_ref(),
            )?;
        }
    }
    if let Some(stages) = optional(root, "stages")? {
        for stage in elements(stages.at())? {
            let name = field(stage.at(), "name")?;
            let modes = field(stage.at(), "modes")?;
            block(
                &mut out,
                name.at().string()?,
                None,
                stage.at(),
                &modes,
                None,
            )?;
        }
    }
    governing_row(&mut out, &field(root, "governing")?)?;
    Ok(out)
}

/// The `governing` row: `structure` = `governing`, the governing angle
/// (`angle_deg`), mode, flutter speed and frequency (`pkf_*`), `margin`,
/// `verdict`, `passes` (`true`, `false` or empty) and the governing
/// `stage`; the other cells empty.
fn governing_row(out: &mut String, g: &Field) -> Result<(), Error> {
    let number = |key| -> Result<String, Error> {
        Ok(match optional(g.at(), key)? {
            Some(f) => f.at().number()?.to_string(),
            None => String::new(),
        })
    };
    let text = |key| -> Result<String, Error> {
        Ok(match optional(g.at(), key)? {
            Some(f) => csv_field(f.at().string()?),
            None => String::new(),
        })
    };
    let passes = match optional(g.at(), "passes")? {
        None => String::new(),
        Some(f) => match f.v.as_bool() {
            Some(b) => b.to_string(),
            None => {
                return Err(inconsistent(
                    &f.path,
                    format!("governing.passes is {}, expected true, false or null", f.v),
                ))
            }
        },
    };
    let verdict = field(g.at(), "verdict")?;
    let row = [
        "governing".to_string(),
        number("angle_deg")?,
        String::new(),
        text("mode")?,
        number("velocity_m_s")?,
        number("velocity_km_h")?,
        number("frequency_hz")?,
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        String::new(),
        number("margin")?,
        csv_field(verdict.at().string()?),
        passes,
        text("stage")?,
    ];
    out.push_str(&row.join(","));
    out.push('\n');
    Ok(())
}

/// The rows of one structure: `at` holds `flutter` and `scanlan`; `modes`
/// the mode results (for a profile angle, the main structure's).
fn block(
    out: &mut String,
    label: &str,
    angle: Option<(f64, &str)>,
    at: At,
    modes: &Field,
    margin: Option<&Field>,
) -> Result<(), Error> {
    let modes = elements(modes.at())?;
    let scanlan = field(at, "scanlan")?;
    let scanlan_items = elements(scanlan.at())?;
    if scanlan_items.len() != modes.len() {
        return Err(inconsistent(
            &scanlan.path,
            format!(
                "scanlan has {} entries but there are {} modes; it needs one entry (or null) per mode",
                scanlan_items.len(),
                modes.len()
            ),
        ));
    }
    let flutter = optional(at, "flutter")?;
    let critical = match &flutter {
        Some(f) => Some(field(f.at(), "mode")?.at().string()?),
        None => None,
    };
    let margin = margin.map(|m| m.at().number()).transpose()?;
    let (angle, set) = match angle {
        Some((a, s)) => (a.to_string(), csv_field(s)),
        None => (String::new(), String::new()),
    };
    for (mode, sc) in modes.iter().zip(&scanlan_items) {
        let name = field(mode.at(), "name")?.at().string()?;
        let mut row = vec![
            csv_field(label),
            angle.clone(),
            set.clone(),
            csv_field(name),
        ];
        match (&flutter, critical == Some(name)) {
            (Some(f), true) => {
                for key in ["velocity_m_s", "velocity_km_h", "frequency_hz"] {
                    row.push(field(f.at(), key)?.at().number()?.to_string());
                }
                row.push(csv_field(field(f.at(), "kind")?.at().string()?));
            }
            _ => row.extend(std::iter::repeat_n(String::new(), 4)),
        }
        if sc.v.is_null() {
            row.extend(std::iter::repeat_n(String::new(), 3));
        } else {
            for key in ["velocity_m_s", "velocity_km_h", "frequency_hz"] {
                row.push(field(sc.at(), key)?.at().number()?.to_string());
            }
        }
        for key in [
            "natural_frequency_hz",
            "mechanical_damping_ratio",
            "generalized_mass",
        ] {
            row.push(field(mode.at(), key)?.at().number()?.to_string());
        }
        let crit = flutter.is_some() && critical == Some(name);
        row.push(match margin {
            Some(m) if crit => m.to_string(),
            _ => String::new(),
        });
        // verdict, passes, stage: the governing row's only
        row.extend(std::iter::repeat_n(String::new(), 3));
        out.push_str(&row.join(","));
        out.push('\n');
    }
    Ok(())
}
