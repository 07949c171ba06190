//! The flutter-mode CSV (docs/results.md, "Flutter mode (`mechanismCsv`)"):
//! the mechanism of every flutter point of a result document
//! (`flutter.participation`, `energy`, `dof_share`, `deck_motion`;
//! docs/results.md), one row per value, in long form.

use super::csv::csv_field;
use super::document::{elements, field, inconsistent, optional, At, Field};
use crate::error::Error;
use serde_json::Value;
use std::fmt::Write;

/// Header row of [`mechanism_csv`].
pub const HEADER: &str = "structure,angle_deg,quantity,set,name,x_m,value,phase_deg,share\n";

/// The mechanism of a result document as CSV (columns `HEADER`): the main
/// structure's flutter point (`structure` = `main`), each profile angle's
/// (`profile`, with `angle_deg`), each stage's (its name); structures
/// without flutter have no rows. `quantity` is one of
///
/// - `participation`: `name` the mode, `value` |vᵢ|, `phase_deg` arg vᵢ;
/// - `structural_damping`: `value` W_s (J per cycle);
/// - `work`: `set`, `name` the derivative, `value` W_d, `share` W_d/W_s
///   (empty when W_s = 0);
/// - `dof_share`: `name` heave, sway or torsion, `value` the share;
/// - `heave`, `sway` (m), `torsion` (rad), `torsion_edge` (m): the deck
///   motion at `x_m`, `value` the amplitude, `phase_deg` (not for the edge).
pub fn mechanism_csv(result: &Value) -> Result<String, Error> {
    let root = At::root(result);
    let mut out = String::from(HEADER);
    block(&mut out, "main", "", root)?;
    if let Some(profile) = optional(root, "profile")? {
        for point in elements(profile.at())? {
            let angle = field(point.at(), "angle_deg")?.at().number()?;
            block(&mut out, "profile", &angle.to_string(), point.at())?;
        }
    }
    if let Some(stages) = optional(root, "stages")? {
        for stage in elements(stages.at())? {
            let name = field(stage.at(), "name")?;
            block(&mut out, name.at().string()?, "", stage.at())?;
        }
    }
    Ok(out)
}

fn block(out: &mut String, structure: &str, angle: &str, at: At) -> Result<(), Error> {
    let Some(fl) = optional(at, "flutter")? else {
        return Ok(());
    };
    let s = csv_field(structure);
    let mut row = |quantity: &str,
                   set: &str,
                   name: &str,
                   x: String,
                   value: f64,
                   phase: String,
                   share: String| {
        let _ = writeln!(
            out,
            "{s},{angle},{quantity},{},{},{x},{value},{phase},{share}",
            csv_field(set),
            csv_field(name)
        );
    };
    for p in elements(field(fl.at(), "participation")?.at())? {
        let name = field(p.at(), "mode")?;
        let amp = field(p.at(), "amplitude")?.at().number()?;
        let phase = field(p.at(), "phase_deg")?.at().number()?;
        row(
            "participation",
            "",
            name.at().string()?,
            String::new(),
            amp,
            phase.to_string(),
            String::new(),
        );
    }
    let energy = field(fl.at(), "energy")?;
    let ws = field(energy.at(), "structural_damping")?.at().number()?;
    row(
        "structural_damping",
        "",
        "",
        String::new(),
        ws,
        String::new(),
        String::new(),
    );
    for t in elements(field(energy.at(), "terms")?.at())? {
        let set = field(t.at(), "set")?;
        let d = field(t.at(), "derivative")?;
        let work = field(t.at(), "work")?.at().number()?;
        let share = match optional(t.at(), "share")? {
            Some(f) => f.at().number()?.to_string(),
            None => String::new(),
        };
        row(
            "work",
            set.at().string()?,
            d.at().string()?,
            String::new(),
            work,
            String::new(),
            share,
        );
    }
    let shares = field(fl.at(), "dof_share")?;
    for key in ["heave", "sway", "torsion"] {
        let v = field(shares.at(), key)?.at().number()?;
        row(
            "dof_share",
            "",
            key,
            String::new(),
            v,
            String::new(),
            String::new(),
        );
    }
    let dm = field(fl.at(), "deck_motion")?;
    let x = field(dm.at(), "x")?.at().numbers()?;
    for key in ["heave", "sway", "torsion"] {
        let m = field(dm.at(), key)?;
        let amp = column(&m, "amplitude", x.len())?;
        let phase = column(&m, "phase_deg", x.len())?;
        for k in 0..x.len() {
            row(
                key,
                "",
                "",
                x[k].to_string(),
                amp[k],
                phase[k].to_string(),
                String::new(),
            );
        }
        if key == "torsion" {
            let edge = column(&m, "edge_amplitude_m", x.len())?;
            for k in 0..x.len() {
                row(
                    "torsion_edge",
                    "",
                    "",
                    x[k].to_string(),
                    edge[k],
                    String::new(),
                    String::new(),
                );
            }
        }
    }
    Ok(())
}

/// A deck-motion column with one value per x.
fn column(m: &Field, key: &str, n: usize) -> Result<Vec<f64>, Error> {
    let f = field(m.at(), key)?;
    let v = f.at().numbers()?;
    if v.len() != n {
        return Err(inconsistent(
            &f.path,
            format!(
                "{key} has {} values but deck_motion.x has {n}; it needs one per x",
                v.len()
            ),
        ));
    }
    Ok(v)
}
