//! The curves CSV: one row per structure, mode and converged speed of the
//! pre- and postflutter curves (paper Figs. 13-16).

use super::csv::csv_field;
use super::document::{elements, field, inconsistent, optional, At};
use crate::error::Error;
use crate::result::km_h;
use serde_json::Value;
use std::fmt::Write;

/// Header row of [`curves_csv`].
pub const HEADER: &str =
    "structure,mode,velocity_m_s,velocity_km_h,delta,damping_ratio,frequency_hz\n";

/// The curves of a result document as CSV (columns `HEADER`): the main
/// structure (`structure` = `main`), then each construction stage (its
/// name); profile angles carry no curves. km/h = 3.6 × m/s.
pub fn curves_csv(result: &Value) -> Result<String, Error> {
    let root = At::root(result);
    let mut out = String::from(HEADER);
    write_structure(&mut out, "main", root)?;
    if let Some(stages) = optional(root, "stages")? {
        for stage in elements(stages.at())? {
            let name = field(stage.at(), "name")?;
            write_structure(&mut out, name.at().string()?, stage.at())?;
        }
    }
    Ok(out)
}

fn write_structure(out: &mut String, label: &str, structure: At) -> Result<(), Error> {
    let label = csv_field(label);
    for mode in elements(field(structure, "modes")?.at())? {
        let name = csv_field(field(mode.at(), "name")?.at().string()?);
        let curve = field(mode.at(), "curve")?;
        let column = |key: &str| -> Result<Vec<f64>, Error> {
            let f = field(curve.at(), key)?;
            f.at().numbers()
        };
        let u = column("velocity_m_s")?;
        let delta = column("delta")?;
        let zeta = column("damping_ratio")?;
        let freq = column("frequency_hz")?;
        for (key, len) in [
            ("delta", delta.len()),
            ("damping_ratio", zeta.len()),
            ("frequency_hz", freq.len()),
        ] {
            if len != u.len() {
                return Err(inconsistent(
                    &format!("{}/{key}", curve.path),
                    format!(
                        "the curve has {len} values of {key} but {} speeds; every curve column needs one value per speed",
                        u.len()
                    ),
                ));
            }
        }
        for k in 0..u.len() {
            // writing to a String cannot fail
            let _ = writeln!(
                out,
                "{label},{name},{},{},{},{},{}",
                u[k],
                km_h(u[k]),
                delta[k],
                zeta[k],
                freq[k]
            );
        }
    }
    Ok(())
}
